#include "experiments/report/trajectory_figures.hpp"

#include "core/atomic_file.hpp"
#include "core/svg_plot.hpp"
#include "sim/trial_setup.hpp"

namespace walker {

namespace {

struct FigureTrial {
  std::string file;
  std::string title;
  Dof dof;
  std::vector<std::pair<std::string, double>> values;
  std::string ankle_variant;
};

PlotSpec joint_plot(const TrialRecording& rec, Dof dof, const std::string& title) {
  PlotSpec p;
  p.title = title;
  p.x_label = "t [s]";
  p.y_label = std::string(kDofThesisNames[index(dof)]) + " [rad]";
  PlotSeries alpha{"CPG", {}, {}, "#7f7f7f", 1.0, true};
  PlotSeries theta{"desired", {}, {}, "#d62728", 1.2, false};
  PlotSeries real{"real", {}, {}, "#1f77b4", 1.2, false};
  for (size_t i = 0; i < rec.t_s.size(); ++i) {
    alpha.x.push_back(rec.t_s[i]), alpha.y.push_back(rec.alpha_rad[i][index(dof)]);
    theta.x.push_back(rec.t_s[i]), theta.y.push_back(rec.theta_rad[i][index(dof)]);
    real.x.push_back(rec.t_s[i]), real.y.push_back(rec.angle_rad[i][index(dof)]);
  }
  p.series = {alpha, theta, real};
  return p;
}

// The reflex alone: beta = desired - CPG (the thesis's "difference" panels).
PlotSpec beta_plot(const TrialRecording& rec, Dof dof) {
  PlotSpec p;
  p.title = "reflex beta = desired - CPG";
  p.x_label = "t [s]";
  p.y_label = "beta [rad]";
  PlotSeries beta{"beta", {}, {}, "#2ca02c", 1.2, false};
  for (size_t i = 0; i < rec.t_s.size(); ++i)
    beta.x.push_back(rec.t_s[i]), beta.y.push_back(rec.theta_rad[i][index(dof)] - rec.alpha_rad[i][index(dof)]);
  p.series = {beta};
  return p;
}

}  // namespace

std::vector<std::string> write_trajectory_figures(std::shared_ptr<const LearnedGait> gait, const TrialSetup& model,
                                                  const std::string& dir, double seconds) {
  const std::vector<FigureTrial> trials = {
      {"ankle2_eq15.svg", "right ankle2, eq. 15, B = 1/10000 (thesis Fig. 13-14)", Dof::r_ankle2, {{"ankle", 1}, {"B", 1e-4}}, "eq15"},
      {"ankle2_eq16.svg", "right ankle2, eq. 16 (thesis Fig. 15-16)", Dof::r_ankle2, {{"ankle", 1}}, "eq16"},
      {"ankle2_eq17.svg", "right ankle2, eq. 17, B3 = 1/30 (thesis Fig. 18-19)", Dof::r_ankle2, {{"ankle", 1}, {"B_ankle", 1.0 / 30}}, "eq17"},
      {"knee.svg", "right knee, knee reflex 300 ms (thesis Fig. 22-23)", Dof::r_knee, {{"knee", 1}, {"B_knee", 300}}, ""},
      {"hip2.svg", "right hip2, hip reflex B1 = 2040, B2 = 100 (thesis Fig. 26-27)", Dof::r_hip2, {{"hip", 1}}, ""},
  };
  std::vector<std::string> files;
  for (const auto& ft : trials) {
    TrialSetup s = model;
    s.set("speed", 1.1);
    s.set("duration_s", seconds);
    for (const auto& [k, v] : ft.values) s.set(k, v);
    if (!ft.ankle_variant.empty()) s.set_text("ankle_variant", ft.ankle_variant);
    RecordOptions record;
    record.record = true;
    const TrialResult r = run_trial(hoap2_model(), gait, s, record);
    write_text_atomic(dir + "/" + ft.file,
                    render_svg_grid({joint_plot(*r.recording, ft.dof, ft.title + ", speed 1.1"), beta_plot(*r.recording, ft.dof)},
                                    1, 900, 300));
    files.push_back(ft.file);
  }
  return files;
}

}  // namespace walker
