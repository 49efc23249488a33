#include "core/gait_learning.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <stdexcept>

#include "core/walk_csv.hpp"
#include "core/statistics.hpp"

namespace walker {

namespace {


double wrap_two_pi(double a) {
  a = std::fmod(a, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  return a >= kTwoPi ? 0.0 : a;
}

// Upward crossings of `level`, times linearly interpolated in t_s.
std::vector<double> upward_crossings(const std::vector<double>& t, const std::vector<double>& v, double level) {
  std::vector<double> out;
  for (std::size_t i = 1; i < v.size(); ++i)
    if (v[i - 1] < level && v[i] >= level)
      out.push_back(t[i - 1] + (level - v[i - 1]) / (v[i] - v[i - 1]) * (t[i] - t[i - 1]));
  return out;
}

// One stride of one series resampled at `samples` phases.
std::vector<double> resample_stride(const WalkCsv& csv, const std::vector<double>& series, double t0, double t1,
                                    int samples) {
  std::vector<double> out(static_cast<std::size_t>(samples));
  for (int j = 0; j < samples; ++j) out[j] = csv.interpolate(series, t0 + (t1 - t0) * j / samples);
  return out;
}

double rms_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0.0;
  for (std::size_t j = 0; j < a.size(); ++j) sum += (a[j] - b[j]) * (a[j] - b[j]);
  return std::sqrt(sum / static_cast<double>(a.size()));
}

// Samples c[j] at phase 2 pi j / size, linear in between, wrapping around.
double periodic_interpolate(const std::vector<double>& c, double phase_rad) {
  const double u = wrap_two_pi(phase_rad) / kTwoPi * static_cast<double>(c.size());
  const std::size_t j = std::min(static_cast<std::size_t>(u), c.size() - 1);
  const double a = u - static_cast<double>(j);
  return c[j] + a * (c[(j + 1) % c.size()] - c[j]);
}


// Restores a caller's stream formatting after we print fixed-point tables.
struct FormatGuard {
  explicit FormatGuard(std::ostream* o) : os(o), flags(o ? o->flags() : std::ios::fmtflags{}), prec(o ? o->precision() : 0) {}
  ~FormatGuard() {
    if (os) os->flags(flags), os->precision(prec);
  }
  std::ostream* os;
  std::ios::fmtflags flags;
  std::streamsize prec;
};

bool is_leg(int k) { return k != index(Dof::torso); }

void log_rms_row(std::ostream& log, const std::string& label, const DofArray& rms) {
  log << std::setw(4) << label;
  double worst = 0.0;
  for (int k = 0; k < kDofCount; ++k) {
    log << std::setw(9) << std::fixed << std::setprecision(3) << rms[k];
    if (is_leg(k)) worst = std::max(worst, rms[k]);
  }
  log << std::setw(10) << worst << "\n";
}

void log_rms_header(std::ostream& log) {
  log << std::setw(4) << "N";
  for (int k = 0; k < kDofCount; ++k) log << std::setw(9) << kDofThesisNames[k];
  log << std::setw(10) << "worst_leg" << "\n";
}

}  // namespace

std::vector<std::pair<std::string, double>> named_values(const GaitLearningSettings& s) {
  return {
      {"stride.reference_dof", static_cast<double>(index(s.stride.reference_dof))},
      {"stride.max_period_mismatch", s.stride.max_period_mismatch},
      {"stride.max_shape_rms_deg", s.stride.max_shape_rms_deg},
      {"stride.shape_samples", static_cast<double>(s.stride.shape_samples)},
      {"stride.min_strides", static_cast<double>(s.stride.min_strides)},
      {"cycle_samples", static_cast<double>(s.cycle_samples)},
      {"pool.gamma", s.pool.hopf.gamma},
      {"pool.mu", s.pool.hopf.mu},
      {"pool.epsilon", s.pool.hopf.epsilon},
      {"pool.eta", s.pool.eta},
      {"pool.phase_rate", s.pool.phase_rate},
      {"dt_s", s.dt_s},
      {"duration_s", s.duration_s},
      {"averaging_s", s.averaging_s},
      {"normalized_half_range", s.normalized_half_range},
      {"min_half_range_rad", s.min_half_range_rad},
      {"initial_detune", s.initial_detune},
      {"oscillators", static_cast<double>(s.oscillators)},
      {"max_oscillators", static_cast<double>(s.max_oscillators)},
      {"target_rms_deg", s.target_rms_deg},
      {"max_fundamental_mismatch", s.max_fundamental_mismatch},
  };
}

SteadyWalk detect_steady_walk(const WalkCsv& csv, const StrideDetectionSettings& s) {
  const std::vector<double>& t = csv.t_s();
  const std::vector<double>& ref = csv.dof(s.reference_dof);
  const auto [lo, hi] = std::minmax_element(ref.begin(), ref.end());
  const std::vector<double> cross = upward_crossings(t, ref, 0.5 * (*lo + *hi));
  const std::string where = "steady walk in '" + csv.path() + "'";
  if (static_cast<int>(cross.size()) < s.min_strides + 1)
    throw std::runtime_error(where + ": only " + std::to_string(cross.size()) + " upward crossings of " +
                             std::string(kDofMotorNames[index(s.reference_dof)]));

  // Per stride: duration and the shape of every DOF.
  const std::size_t strides = cross.size() - 1;
  std::vector<double> duration(strides);
  std::vector<std::array<std::vector<double>, kDofCount>> shape(strides);
  for (std::size_t j = 0; j < strides; ++j) {
    duration[j] = cross[j + 1] - cross[j];
    for (int k = 0; k < kDofCount; ++k)
      shape[j][k] = resample_stride(csv, csv.dof(static_cast<Dof>(k)), cross[j], cross[j + 1], s.shape_samples);
  }
  const double typical = median(duration);
  auto regular = [&](std::size_t j) {
    return std::abs(duration[j] - typical) <= s.max_period_mismatch * typical;
  };
  auto agree = [&](std::size_t j) {  // strides j and j + 1
    if (std::abs(duration[j] - duration[j + 1]) > s.max_period_mismatch * typical) return false;
    for (int k = 0; k < kDofCount; ++k)
      if (rms_diff(shape[j][k], shape[j + 1][k]) * kDegPerRad > s.max_shape_rms_deg) return false;
    return true;
  };

  // Longest run of regular strides whose neighbours agree; ties go to the run
  // closest to the middle of the file.
  const double file_mid = 0.5 * (t.front() + t.back());
  std::size_t best_a = 0, best_len = 0;
  double best_dist = 0.0;
  for (std::size_t a = 0; a < strides; ++a) {
    if (!regular(a)) continue;
    std::size_t b = a;
    while (b + 1 < strides && regular(b + 1) && agree(b)) ++b;
    const std::size_t len = b - a + 1;
    const double dist = std::abs(0.5 * (cross[a] + cross[b + 1]) - file_mid);
    if (len > best_len || (len == best_len && dist < best_dist)) {
      best_a = a;
      best_len = len;
      best_dist = dist;
    }
  }
  if (static_cast<int>(best_len) < s.min_strides)
    throw std::runtime_error(where + ": no " + std::to_string(s.min_strides) + " consecutive agreeing strides");

  SteadyWalk w;
  w.stride_start_s.assign(cross.begin() + static_cast<long>(best_a),
                          cross.begin() + static_cast<long>(best_a + best_len + 1));
  w.t_begin_s = w.stride_start_s.front();
  w.t_end_s = w.stride_start_s.back();
  w.period_s = (w.t_end_s - w.t_begin_s) / static_cast<double>(best_len);
  w.first_row = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), w.t_begin_s) - t.begin());
  w.last_row = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), w.t_end_s) - t.begin()) - 1;
  return w;
}

double GaitCycle::at_phase_rad(Dof d, double phase_rad) const {
  return periodic_interpolate(angle_rad[index(d)], phase_rad);
}

GaitCycle average_cycle(const WalkCsv& csv, const SteadyWalk& walk, int samples) {
  GaitCycle cycle;
  cycle.period_s = walk.period_s;
  const int strides = walk.strides();
  for (int k = 0; k < kDofCount; ++k) {
    std::vector<double>& c = cycle.angle_rad[k];
    c.assign(static_cast<std::size_t>(samples), 0.0);
    for (int j = 0; j < strides; ++j) {
      const std::vector<double> one = resample_stride(csv, csv.dof(static_cast<Dof>(k)), walk.stride_start_s[j],
                                                      walk.stride_start_s[j + 1], samples);
      for (int i = 0; i < samples; ++i) c[i] += one[i] / strides;
    }
  }
  return cycle;
}

DofGait learn_dof(const std::vector<double>& cycle_rad, double period_s, int n, const GaitLearningSettings& s) {
  if (n < 1) throw std::invalid_argument("learn_dof: need at least one oscillator");
  const auto [lo, hi] = std::minmax_element(cycle_rad.begin(), cycle_rad.end());
  const double mid = 0.5 * (*lo + *hi);
  const double half = std::max(0.5 * (*hi - *lo), s.min_half_range_rad);
  const double scale = s.normalized_half_range / half;  // rad -> learning units

  // The averaged cycle repeated forever, and its phase: the clock of eq. 13.
  const TimeSignal clock = [period_s](double t) { return wrap_two_pi(kTwoPi * t / period_s); };
  const TimeSignal teaching = [&](double t) { return scale * (periodic_interpolate(cycle_rad, clock(t)) - mid); };

  const double omega_stride = kTwoPi / period_s;
  std::vector<double> omega0;
  for (int i = 0; i < n; ++i) omega0.push_back((i + 1) * (1.0 + s.initial_detune) * omega_stride);
  OscillatorPool pool(s.pool, omega0);

  // Integrate; average the parameters over the last averaging_s (phases as unit vectors).
  const long steps = std::lround(s.duration_s / s.dt_s);
  const long avg_from = steps - std::lround(s.averaging_s / s.dt_s);
  std::vector<double> sum_w(n, 0.0), sum_a(n, 0.0), sum_c(n, 0.0), sum_s(n, 0.0);
  double sum_offset = 0.0;
  long count = 0;
  for (long k = 0; k < steps; ++k) {
    pool.step(static_cast<double>(k) * s.dt_s, s.dt_s, teaching, clock);
    if (k < avg_from) continue;
    for (int i = 0; i < n; ++i) {
      const PoolOscillator& o = pool.oscillator(i);
      sum_w[i] += o.omega_rad_s;
      sum_a[i] += o.alpha;
      sum_c[i] += std::cos(o.phi_rad);
      sum_s[i] += std::sin(o.phi_rad);
    }
    sum_offset += pool.offset();
    ++count;
  }
  if (count == 0) throw std::invalid_argument("learn_dof: averaging window longer than learning");

  DofGait g;
  g.offset_rad = mid + sum_offset / count / scale;
  for (int i = 0; i < n; ++i) {
    OscillatorGait o;
    o.frequency_rad_s = sum_w[i] / count;
    o.amplitude_rad = sum_a[i] / count / scale;
    o.phase_rad = wrap_two_pi(std::atan2(sum_s[i], sum_c[i]));
    g.oscillators.push_back(o);
  }
  for (int i = 0; i < n; ++i)
    if (!(g.oscillators[i].frequency_rad_s > 0.0) ||
        g.oscillators[i].frequency_rad_s < g.oscillators[0].frequency_rad_s)
      throw std::runtime_error("learn_dof: oscillator " + std::to_string(i) + " ended at " +
                               std::to_string(g.oscillators[i].frequency_rad_s) +
                               " rad/s, not above oscillator 0; learning diverged");
  const bool moving = 0.5 * (*hi - *lo) >= s.min_half_range_rad;
  if (moving && std::abs(g.oscillators[0].frequency_rad_s / omega_stride - 1.0) > s.max_fundamental_mismatch)
    throw std::runtime_error("learn_dof: lowest oscillator ended at " +
                             std::to_string(g.oscillators[0].frequency_rad_s) + " rad/s, stride is " +
                             std::to_string(omega_stride) + " rad/s");
  return g;
}

double cycle_rms_error_deg(const DofGait& gait, const std::vector<double>& cycle_rad) {
  double sum = 0.0;
  const std::size_t m = cycle_rad.size();
  for (std::size_t j = 0; j < m; ++j) {
    const double e = gait.angle_at_phase_rad(kTwoPi * static_cast<double>(j) / static_cast<double>(m)) - cycle_rad[j];
    sum += e * e;
  }
  return std::sqrt(sum / static_cast<double>(m)) * kDegPerRad;
}

double strides_rms_error_deg(const DofGait& gait, const WalkCsv& csv, const SteadyWalk& walk, Dof d) {
  const std::vector<double>& t = csv.t_s();
  const std::vector<double>& v = csv.dof(d);
  double sum = 0.0;
  long count = 0;
  std::size_t j = 0;  // stride index, rows are in time order
  for (std::size_t row = walk.first_row; row <= walk.last_row; ++row) {
    if (t[row] >= walk.t_end_s) break;
    while (t[row] >= walk.stride_start_s[j + 1]) ++j;
    const double phase = kTwoPi * (t[row] - walk.stride_start_s[j]) / (walk.stride_start_s[j + 1] - walk.stride_start_s[j]);
    const double e = gait.angle_at_phase_rad(phase) - v[row];
    sum += e * e;
    ++count;
  }
  return std::sqrt(sum / static_cast<double>(std::max(count, 1L))) * kDegPerRad;
}

LearnedGait learn_gait(const WalkCsv& csv, const GaitLearningSettings& s, std::ostream* log) {
  const SteadyWalk walk = detect_steady_walk(csv, s.stride);
  const GaitCycle cycle = average_cycle(csv, walk, s.cycle_samples);
  const FormatGuard guard(log);
  if (log) {
    *log << "steady walk: " << walk.strides() << " strides, t_s " << std::fixed << std::setprecision(3)
         << walk.t_begin_s << " .. " << walk.t_end_s << " (rows " << walk.first_row << " .. " << walk.last_row
         << "), period " << std::setprecision(4) << walk.period_s << " s\n";
    *log << "RMS error over a cycle (deg), learned vs averaged cycle:\n";
    log_rms_header(*log);
  }

  std::vector<int> ns;
  if (s.oscillators > 0) {
    ns.push_back(s.oscillators);
  } else {
    for (int n = 1; n <= s.max_oscillators; ++n) ns.push_back(n);
  }

  LearnedGait gait;
  GaitProvenance& p = gait.provenance;
  bool chosen = false;
  for (int n : ns) {
    std::array<DofGait, kDofCount> dofs;
    DofArray rms{};
    double worst_leg = 0.0;
    for (int k = 0; k < kDofCount; ++k) {
      dofs[k] = learn_dof(cycle.angle_rad[k], walk.period_s, n, s);
      rms[k] = cycle_rms_error_deg(dofs[k], cycle.angle_rad[k]);
      if (is_leg(k)) worst_leg = std::max(worst_leg, rms[k]);
    }
    p.rms_error_by_n_deg.emplace_back(n, rms);
    if (log) log_rms_row(*log, std::to_string(n), rms);
    // The smallest N meeting the target (or the one N asked for).
    if (!chosen && (s.oscillators > 0 || worst_leg <= s.target_rms_deg)) {
      chosen = true;
      gait.oscillators_per_dof = n;
      gait.dofs = dofs;
      p.rms_error_deg = rms;
    }
  }
  if (!chosen)
    throw std::runtime_error("learn_gait: no N <= " + std::to_string(s.max_oscillators) +
                             " brings every leg DOF within " + std::to_string(s.target_rms_deg) + " deg RMS");

  gait.period_s = walk.period_s;
  p.source_path = csv.path();
  p.first_row = walk.first_row;
  p.last_row = walk.last_row;
  p.t_begin_s = walk.t_begin_s;
  p.t_end_s = walk.t_end_s;
  p.strides = walk.strides();
  p.learning_settings = named_values(s);
  for (int k = 0; k < kDofCount; ++k)
    p.rms_error_vs_strides_deg[k] = strides_rms_error_deg(gait.dofs[k], csv, walk, static_cast<Dof>(k));
  if (log) {
    *log << "chosen N = " << gait.oscillators_per_dof << "; vs every row of the window:\n";
    log_rms_row(*log, "", p.rms_error_vs_strides_deg);
  }
  return gait;
}

LearnedGait learn_gait_from_csv(const std::string& csv_path, const GaitLearningSettings& s, std::ostream* log) {
  return learn_gait(WalkCsv::read(csv_path), s, log);
}

int run_learn(const std::string& csv_path, const std::string& out_path, std::ostream& log) {
  try {
    const LearnedGait gait = learn_gait_from_csv(csv_path, GaitLearningSettings{}, &log);
    write_gait_file(gait, out_path);
    log << "wrote " << out_path << "\n";
    return 0;
  } catch (const std::exception& e) {
    log << "learn failed: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace walker
