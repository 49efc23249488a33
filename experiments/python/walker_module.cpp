// The Python module walker._walker (pybind11): the trial kernel, the table runner, the gain
// search and the result tables, over the same library code as the `walker` command, so that the
// checks and their messages are the command's. JSON crosses as text (walker/__init__.py turns it
// into dicts and DataFrames); a recording crosses as numpy arrays. Every call that runs trials
// releases the GIL while they run.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstring>
#include <string>
#include <vector>

#include "core/config_reader.hpp"
#include "core/data_paths.hpp"
#include "core/gait_file.hpp"
#include "core/output_folder.hpp"
#include "core/usage_error.hpp"
#include "experiments/report/table_trials.hpp"
#include "experiments/studies/optimize_request.hpp"
#include "experiments/studies/optimize_result.hpp"
#include "experiments/studies/reproduction.hpp"
#include "search/result_table.hpp"
#include "search/trial_json.hpp"
#include "sim/measure_registry.hpp"
#include "sim/setup_file.hpp"
#include "sim/trial.hpp"

namespace py = pybind11;
using walker::ConfigError;
using walker::UsageError;

namespace {

using ojson = nlohmann::ordered_json;

// A setup from the module's JSON text (empty: the file `name` names, as walker run --config).
walker::TrialSetup module_setup(const std::string& text, const std::string& name) {
  if (text.empty()) return walker::read_setup_file(name);
  walker::ConfigReader cfg(walker::parse_json_text(text, name), name);
  walker::TrialSetup s = walker::read_trial_setup(cfg);
  cfg.finish();
  return s;
}

// An array of `rows` x `width` doubles from rows of `width` contiguous doubles.
template <typename Row>
py::array_t<double> module_matrix(const std::vector<Row>& rows, std::vector<py::ssize_t> shape) {
  static_assert(sizeof(Row) % sizeof(double) == 0, "rows of doubles");
  shape.insert(shape.begin(), static_cast<py::ssize_t>(rows.size()));
  py::array_t<double> a(shape);
  if (!rows.empty()) std::memcpy(a.mutable_data(), rows.data(), rows.size() * sizeof(Row));
  return a;
}

py::dict module_recording(const walker::TrialRecording& rec) {
  py::dict d;
  const py::ssize_t n = static_cast<py::ssize_t>(rec.t_s.size());
  const py::ssize_t bodies = static_cast<py::ssize_t>(rec.geometry.bodies.size());
  d["record_dt_s"] = rec.record_dt_s;
  d["t_s"] = py::array_t<double>(n, rec.t_s.data());
  d["alpha_rad"] = module_matrix(rec.alpha_rad, {walker::kDofCount});
  d["theta_rad"] = module_matrix(rec.theta_rad, {walker::kDofCount});
  d["angle_rad"] = module_matrix(rec.angle_rad, {walker::kDofCount});
  d["beta_rad"] = module_matrix(rec.beta_rad, {walker::kDofCount});
  d["sole_force_N"] = module_matrix(rec.sole_force_N, {8});
  d["lateral_cop_N"] = module_matrix(rec.lateral_cop_N, {2});
  d["cop_m"] = module_matrix(rec.cop_m, {2, 3});
  d["com_m"] = module_matrix(rec.com_m, {3});
  d["torso_position_m"] = module_matrix(rec.torso_position_m, {3});
  d["tilt_rad"] = module_matrix(rec.tilt_rad, {2});
  d["torso_yaw_rad"] = py::array_t<double>(n, rec.torso_yaw_rad.data());
  py::list phase;
  for (int s : rec.stance) phase.append(walker::to_string(static_cast<walker::Stance>(s)));
  d["support_phase"] = phase;
  py::array_t<double> position({n, bodies, py::ssize_t{3}}), quaternion({n, bodies, py::ssize_t{4}});
  py::array_t<bool> touching({n, bodies});
  auto p = position.mutable_unchecked<3>();
  auto q = quaternion.mutable_unchecked<3>();
  auto t = touching.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i)
    for (py::ssize_t b = 0; b < bodies; ++b) {
      const walker::BodyPose& pose = rec.body_pose[static_cast<std::size_t>(i)][static_cast<std::size_t>(b)];
      for (int k = 0; k < 3; ++k) p(i, b, k) = pose.position_m[k];
      for (int k = 0; k < 4; ++k) q(i, b, k) = pose.quaternion_wxyz[k];
      t(i, b) = (rec.bodies_touching[static_cast<std::size_t>(i)] >> b) & 1u;
    }
  d["body_position_m"] = position;
  d["body_quaternion_wxyz"] = quaternion;
  d["bodies_touching"] = touching;
  py::list dofs, names, masses;
  for (const auto& n_dof : walker::kDofThesisNames) dofs.append(std::string(n_dof));
  for (const auto& b : rec.geometry.bodies) names.append(b.name), masses.append(b.mass_kg);
  d["dofs"] = dofs;
  d["bodies"] = names;
  d["body_mass_kg"] = masses;
  d["total_mass_kg"] = rec.geometry.total_mass_kg;
  py::list events;
  for (const walker::TrialEvent& e : rec.events) {
    py::dict ev;
    ev["t_s"] = e.t_s;
    ev["kind"] = walker::to_string(e.kind);
    if (e.foot >= 0) ev["foot"] = e.foot == 0 ? "left" : "right";
    if (!e.cause.empty()) ev["cause"] = e.cause;
    if (e.kind == walker::TrialEventKind::fell) ev["links"] = e.links;
    events.append(ev);
  }
  d["events"] = events;
  return d;
}

// (setup JSON, result JSON, recording or None)
py::tuple module_run(const std::string& text, const std::string& name, bool record, double record_hz,
                     const std::string& gait_path) {
  walker::TrialSetup setup = module_setup(text, name);
  walker::require_effective(setup, "");
  try {
    setup.steps_per_control();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(name, "", e.what());
  }
  if (!(record_hz > 0.0) || record_hz > 1000.0) throw UsageError("record_hz: " + std::to_string(record_hz) + " is outside (0, 1000] Hz");
  walker::RecordOptions options;
  options.record = record;
  options.record_dt_s = 1.0 / record_hz;
  const auto gait = walker::load_gait(gait_path.empty() ? walker::default_gait_path() : gait_path);
  walker::TrialResult r;
  {
    py::gil_scoped_release release;
    r = walker::run_trial(walker::hoap2_model(), gait, setup, options);
  }
  py::object recording = py::none();
  if (r.recording) recording = module_recording(*r.recording);
  return py::make_tuple(setup.to_json().dump(), walker::to_json(r).dump(), recording);
}

// The batch options walker/__init__.py sends, onto a request (as read_batch_options does).
void module_batch_options(const std::string& text, walker::BatchRequest& r) {
  const nlohmann::json o = nlohmann::json::parse(text);
  r.run.threads = o.at("threads").get<int>();
  if (r.run.threads < 0 || r.run.threads > 256) throw UsageError("threads: " + std::to_string(r.run.threads) + " is outside [0, 256]");
  r.run.quick = o.at("quick").get<bool>();
  r.run.repeats = o.at("repeats").get<int>();
  if (r.run.repeats < 0 || r.run.repeats > 64) throw UsageError("repeats: " + std::to_string(r.run.repeats) + " is outside [0, 64]");
  r.run.fragile_repeats = o.at("fragile_repeats").get<int>();
  if (r.run.fragile_repeats < 0 || r.run.fragile_repeats > 64)
    throw UsageError("fragile_repeats: " + std::to_string(r.run.fragile_repeats) + " is outside [0, 64]");
  r.run.resume = o.at("resume").get<bool>();
  r.force = o.at("force").get<bool>();
  if (r.run.resume && r.force) throw UsageError("resume and force contradict each other");
  r.run.show_progress = o.at("progress").get<bool>();
  r.out_dir = o.at("out").get<std::string>();
  if (r.out_dir.empty() && (r.run.resume || r.force)) throw UsageError("resume and force need out (a folder with a checkpoint)");
  if (!o.at("gait").get<std::string>().empty()) r.gait_path = o.at("gait").get<std::string>();
  // The model: the sections a batch command takes as options, applied to every row.
  walker::ConfigReader model(o.at("model"), "model");
  model.allow({"readings", "scales", "controller", "physics"});
  for (const auto& [section, v] : o.at("model").items())
    if (section != "readings" && section != "scales" && section != "controller" && section != "physics")
      model.fail(section, "not a model section (readings, scales, controller, physics): a spec's rows set the rest");
  r.run.model.read(model);
  model.finish();
  try {
    r.run.model.steps_per_control();
  } catch (const std::invalid_argument& e) {
    throw ConfigError("model", "", e.what());
  }
  r.command = "walker.sweep/reproduce (Python)";
}

std::string module_sweep(const std::string& spec_text, const std::string& name, const std::string& options) {
  walker::SweepRequest r;
  module_batch_options(options, r);
  r.spec_path = name;
  if (!spec_text.empty()) r.spec_doc = walker::parse_json_text(spec_text, name);
  walker::BatchOutcome o;
  {
    py::gil_scoped_release release;
    o = walker::run_sweep(r);
  }
  return o.tables.at(0).dump();
}

std::vector<std::pair<std::string, std::string>> module_reproduce(const std::string& options) {
  walker::ReproduceRequest r;
  module_batch_options(options, r);
  r.command = "walker.reproduce (Python)";
  const nlohmann::json doc = nlohmann::json::parse(options);  // named: a temporary's member would dangle
  for (const auto& id : doc.at("only")) r.only.push_back(id.get<std::string>());
  if (r.out_dir.empty()) r.replays = walker::ReplayTables::none;
  walker::BatchOutcome o;
  {
    py::gil_scoped_release release;
    o = walker::reproduce(r);
  }
  std::vector<std::pair<std::string, std::string>> out;
  for (std::size_t i = 0; i < o.specs.size(); ++i) out.emplace_back(o.specs[i].id, o.tables.at(i).dump());
  return out;
}

// (names, columns): numbers as float64 arrays (NaN where empty), flags and texts as lists
// (None where empty).
py::tuple module_table_columns(const std::string& text, const std::string& name) {
  const ojson table = text.empty() ? walker::read_json_file(name) : ojson::parse(text);
  const walker::TrialTable t = walker::table_trials(table, name);
  py::list names, columns;
  for (const walker::TrialColumn& c : t.columns) {
    names.append(c.name);
    if (c.type == walker::TrialCellType::number) {
      columns.append(py::array_t<double>(static_cast<py::ssize_t>(c.numbers.size()), c.numbers.data()));
      continue;
    }
    py::list cells;
    for (std::size_t i = 0; i < t.trials; ++i) {
      if (!c.present[i]) cells.append(py::none());
      else if (c.type == walker::TrialCellType::flag) cells.append(py::bool_(c.numbers[i] != 0.0));
      else cells.append(c.texts[i]);
    }
    columns.append(cells);
  }
  return py::make_tuple(names, columns);
}

std::string module_optimize(const std::string& text, const std::string& name, const std::string& out, bool progress,
                            const std::string& gait_path) {
  walker::OptimizeSettings s;
  walker::read_optimize_config_doc(walker::parse_json_text(text, name), name, s);
  if (!out.empty()) walker::require_output_file(out, "out");
  walker::GainSearchSpec spec = walker::make_gain_search_spec(s);
  walker::TrialContext ctx;
  ctx.gait = walker::load_gait(gait_path.empty() ? walker::default_gait_path() : gait_path);
  ojson table;
  {
    py::gil_scoped_release release;
    const walker::OptimizeRun run = walker::run_optimize(spec, ctx, progress);
    table = walker::optimize_result_table(s, spec, run, "walker.optimize (Python)", true);
  }
  if (!out.empty()) walker::write_result_table(out, table);
  return table.dump();
}

std::string module_settings() {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const walker::Setting& s : walker::trial_registry()->settings()) {
    nlohmann::ordered_json j;
    j["name"] = s.name;
    j["section"] = s.section;
    j["kind"] = s.kind == walker::SettingKind::number ? "number" : s.kind == walker::SettingKind::flag ? "flag" : "choice";
    j["unit"] = s.unit;
    j["default"] = walker::setting_value_text(s, s.default_value);
    j["min"] = s.kind == walker::SettingKind::number ? nlohmann::ordered_json(s.min_value) : nlohmann::ordered_json();
    j["max"] = s.kind == walker::SettingKind::number ? nlohmann::ordered_json(s.max_value) : nlohmann::ordered_json();
    j["choices"] = s.choice_list();
    j["needs"] = s.owner;
    j["help"] = s.help;
    out.push_back(j);
  }
  return out.dump();
}

std::string module_measures() {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const walker::Measure& m : walker::measure_registry())
    out.push_back({{"name", m.name}, {"unit", m.unit}, {"scope", m.scope == walker::MeasureScope::trial ? "trial" : "row"},
                   {"how", m.how}});
  return out.dump();
}

}  // namespace

PYBIND11_MODULE(_walker, m) {
  m.doc() = "walker's C++ core; use the walker package (walker/__init__.py)";
  // Usage and config mistakes: the messages the walker command prints before exiting 2.
  static py::exception<ConfigError> walker_error(m, "WalkerError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ConfigError& e) {
      walker_error(e.what());
    } catch (const UsageError& e) {
      walker_error(e.what());
    }
  });
  m.def("set_fallback_data_root", &walker::set_fallback_data_root);
  m.def("data_root", &walker::data_root);
  m.def("run", &module_run);
  m.def("sweep", &module_sweep);
  m.def("reproduce", &module_reproduce);
  m.def("table_columns", &module_table_columns);
  m.def("export_csv", [](const std::string& text, const std::string& name) {
    const ojson table = text.empty() ? walker::read_json_file(name) : ojson::parse(text);
    return walker::trials_csv(walker::table_trials(table, name));
  });
  m.def("optimize", &module_optimize);
  m.def("settings", &module_settings);
  m.def("measures", &module_measures);
}
