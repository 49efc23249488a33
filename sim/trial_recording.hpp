#pragma once
// What a trial records (TrialOptions::record): time series sampled every record_dt_s for
// figures, the CSV and the replay viewer, the events of every control step, and the model's
// geometry once. The file format built on it is experiments/RECORDING.md.
// Recording only reads the simulation: a trial's result is the same with it on or off.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/dof.hpp"
#include "core/sensor_frame.hpp"
#include "core/support_phase.hpp"
#include "sim/hoap2_model.hpp"
#include "sim/robot_sim.hpp"

namespace walker {

struct RecordedShape {
  std::string link;                      // model link it belongs to
  GeomRole role = GeomRole::body;
  bool sphere = false;                   // else a box
  std::array<double, 3> size_m{};        // box: full edges; sphere: radius x 3
  std::array<double, 3> offset_m{};      // centre in the body frame
  std::array<double, 4> rotation_wxyz{};  // shape axes in the body frame
};

struct RecordedBody {
  std::string name;                      // its root link
  std::vector<std::string> links;        // every link welded into it
  double mass_kg = 0.0;
  std::vector<RecordedShape> shapes;
};

// Written once. The ground is the plane z = 0 (normal +z) whatever the slope: a slope tilts
// gravity instead, so a viewer turns the world until gravity points down.
struct RecordedGeometry {
  std::vector<RecordedBody> bodies;      // body i of every frame's pose
  std::array<double, 3> gravity_mps2{};
  double total_mass_kg = 0.0;
  std::array<int, 2> foot_body{};        // left, right
  // Sole sensor corners S0..S7 (core/sensor_frame.hpp order) in their foot body's frame.
  std::array<std::array<double, 3>, 8> sole_corner_m{};
};

struct BodyPose {
  std::array<double, 3> position_m{};    // centre of mass, world
  std::array<double, 4> quaternion_wxyz{};
};

enum class TrialEventKind { landed, lifted, fell, diverged };
const char* to_string(TrialEventKind k);

struct TrialEvent {
  double t_s = 0.0;
  TrialEventKind kind = TrialEventKind::landed;
  int foot = -1;                         // landed, lifted: 0 left, 1 right
  std::string cause;                     // fell: FallCause (sim/fall_detector.hpp)
  std::vector<std::string> links;        // fell: links other than the feet touching the ground
};

// Time series (thesis Fig. 13-35 and the viewer). One sample per record_dt_s, and a last one
// at the end of the trial (the fall), where the controller's alpha, theta, beta are held.
struct TrialRecording {
  double record_dt_s = 0.0;              // as run: a whole number of control steps
  std::vector<double> t_s;               // from the CPG start
  std::vector<DofArray> alpha_rad;       // CPG output
  std::vector<DofArray> theta_rad;       // desired = alpha + beta, as commanded (clipped to limits)
  std::vector<DofArray> angle_rad;       // real (measured)
  std::vector<DofArray> beta_rad;        // reflex outputs
  std::vector<std::array<double, 8>> sole_force_N;
  std::vector<std::array<double, 2>> lateral_cop_N;  // left, right foot (eq. 15's c)
  std::vector<std::array<std::array<double, 3>, 2>> cop_m;  // left, right CoP, world; NaN unloaded
  std::vector<std::array<double, 3>> com_m;
  std::vector<std::array<double, 3>> torso_position_m;
  std::vector<std::array<double, 2>> tilt_rad;       // roll, pitch
  std::vector<double> torso_yaw_rad;                 // atan2 of the torso x axis, (-pi, pi]
  std::vector<int> stance;                           // core/support_phase.hpp Stance
  std::vector<std::vector<BodyPose>> body_pose;      // [frame][body]
  std::vector<std::uint32_t> bodies_touching;        // bit b: body b touches the ground
  std::vector<TrialEvent> events;
  RecordedGeometry geometry;
};

// Fills a TrialRecording from inside the trial loop.
class TrialRecorder {
 public:
  TrialRecorder(TrialRecording& rec, const Hoap2Model& model, const RobotSim& robot, double record_dt_s);
  // Every control step, after the targets are set: the events always, a sample when `sample`.
  void control_step(const RobotSim& robot, const SensorFrame& frame, const SupportState& support,
                    const DofArray& alpha, const DofArray& beta, bool sample);
  // After the loop: the fall event and the last sample (none for a diverged state).
  void finish(const RobotSim& robot, double t_s, bool fell, bool diverged, const std::string& cause);

 private:
  void add_sample(const RobotSim& robot, const SensorFrame& frame, double t_s);
  TrialRecording& rec_;
  const Hoap2Model& model_;
  DofArray alpha_{}, theta_{}, beta_{};
  int stance_ = 0;
};

}  // namespace walker
