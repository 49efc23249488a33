#include "core/walk_trajectory.hpp"

#include <algorithm>
#include <map>
#include <mutex>
#include <stdexcept>

namespace walker {

DofArray Trajectory::angles_at(double t) const {
  if (t_s.empty()) throw std::logic_error("Trajectory: no rows");
  if (t <= t_s.front()) return angle_rad.front();
  if (t >= t_s.back()) return angle_rad.back();
  const std::size_t hi = static_cast<std::size_t>(std::upper_bound(t_s.begin(), t_s.end(), t) - t_s.begin());
  const std::size_t lo = hi - 1;
  const double a = (t - t_s[lo]) / (t_s[hi] - t_s[lo]);
  DofArray out{};
  for (int d = 0; d < kDofCount; ++d) out[d] = angle_rad[lo][d] + a * (angle_rad[hi][d] - angle_rad[lo][d]);
  return out;
}

Trajectory trajectory_from_csv(const WalkCsv& csv) {
  Trajectory t;
  t.t_s = csv.t_s();
  t.angle_rad.assign(csv.rows(), DofArray{});
  for (int d = 0; d < kDofCount; ++d) {
    const auto& series = csv.dof(static_cast<Dof>(d));
    for (size_t i = 0; i < csv.rows(); ++i) t.angle_rad[i][d] = series[i];
  }
  return t;
}

std::shared_ptr<const Trajectory> load_walk_trajectory(const std::string& path) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const Trajectory>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[path];
  if (!slot) {
    try {
      slot = std::make_shared<const Trajectory>(trajectory_from_csv(WalkCsv::read(path)));
    } catch (const std::exception& e) {
      cache.erase(path);
      throw std::runtime_error(std::string("the walk file is needed here (alpha_source file, cpg_start teacher): ") +
                               e.what() + "; it is read from the reference folder (../shared/reference or "
                               "$WALKER_REFERENCE_DIR), never copied into the project");
    }
  }
  return slot;
}

}  // namespace walker
