#pragma once
// The walk file's driven DOFs as one trajectory (the arms are held, sim/hoap2_model.cpp): what
// `walker replay` plays and what alpha_source file (core/alpha_source.hpp) plays as alpha(t).
// Read by path from ../shared/reference, never copied into the project.
#include <memory>
#include <string>
#include <vector>

#include "core/dof.hpp"
#include "core/walk_csv.hpp"

namespace walker {

struct Trajectory {
  std::vector<double> t_s;
  std::vector<DofArray> angle_rad;

  // Linear interpolation between the rows in t_s, clamped at both ends.
  DofArray angles_at(double t_s) const;
};

Trajectory trajectory_from_csv(const WalkCsv& csv);

// The trajectory of the CSV at `path`, read once per process and shared read-only by every
// trial (thread-safe). Throws std::runtime_error naming the path, and saying that the walk
// file is read from the reference folder and never copied here, when it cannot be read.
std::shared_ptr<const Trajectory> load_walk_trajectory(const std::string& path);

}  // namespace walker
