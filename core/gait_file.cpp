#include "core/gait_file.hpp"

#include "core/atomic_file.hpp"
#include "core/config_reader.hpp"
#include "core/data_paths.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace walker {

namespace {

using Json = nlohmann::ordered_json;  // keeps DofArray order in the file

constexpr const char* kFormat = "walker.learned_gait";
constexpr int kVersion = 1;
constexpr const char* kModel =
    "angle = offset + sum_i amplitude_i cos(theta_i); theta_0 = wrap(Psi + phase_0); "
    "theta_i = (frequency_i / frequency_0) theta_0 + phase_i; wrap to [0, 2pi); "
    "Psi = stride clock phase, 0 at the upward mid-crossing of rleg_joint_2";

double wrap_phase_two_pi(double a) {
  const double two_pi = 2.0 * M_PI;
  a = std::fmod(a, two_pi);
  if (a < 0.0) a += two_pi;
  if (a >= two_pi) a -= two_pi;
  return a;
}

Json dof_array_json(const DofArray& v) {
  Json j = Json::object();
  for (int i = 0; i < kDofCount; ++i) j[std::string(kDofThesisNames[i])] = v[i];
  return j;
}

std::vector<std::string> dof_names() {
  std::vector<std::string> names;
  for (int i = 0; i < kDofCount; ++i) names.emplace_back(kDofThesisNames[i]);
  return names;
}

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

// Reader with the key path in every error.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  // A ConfigError (exit 2): a broken gait file is an input mistake, not a failed run.
  [[noreturn]] void fail(const std::string& key_path, const std::string& what) const {
    throw ConfigError(source_, "", "gait file: " + what + " '" + key_path + "'");
  }
  // Every key of obj must be one of `allowed`: a misspelt key is never silently ignored.
  void only(const Json& obj, const std::string& path, const std::vector<std::string>& allowed) const {
    if (!obj.is_object()) fail(path, "expected an object at");
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      if (std::find(allowed.begin(), allowed.end(), it.key()) != allowed.end()) continue;
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw ConfigError(source_, "", "gait file: unknown key '" + join(path, it.key()) + "' (expected one of: " + list + ")");
    }
  }
  const Json& get(const Json& obj, const std::string& key, const std::string& path) const {
    if (!obj.is_object()) fail(path, "expected an object at");
    const auto it = obj.find(key);
    if (it == obj.end()) fail(join(path, key), "missing key");
    return *it;
  }
  double number(const Json& obj, const std::string& key, const std::string& path) const {
    const Json& v = get(obj, key, path);
    if (!v.is_number()) fail(join(path, key), "expected a number at");
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(join(path, key), "non-finite number at");
    return d;
  }
  std::string string(const Json& obj, const std::string& key, const std::string& path) const {
    const Json& v = get(obj, key, path);
    if (!v.is_string()) fail(join(path, key), "expected a string at");
    return v.get<std::string>();
  }
  DofArray dof_array(const Json& obj, const std::string& key, const std::string& path) const {
    const Json& a = get(obj, key, path);
    const std::string p = join(path, key);
    only(a, p, dof_names());
    DofArray out{};
    for (int i = 0; i < kDofCount; ++i) out[i] = number(a, std::string(kDofThesisNames[i]), p);
    return out;
  }

 private:
  std::string source_;
};

}  // namespace

std::string default_gait_path() { return "core/data/hoap2_gait.json"; }

double DofGait::angle_at_phase_rad(double clock_phase_rad) const {
  double angle = offset_rad;
  if (oscillators.empty()) return angle;
  const OscillatorGait& f = oscillators[0];
  const double theta0 = wrap_phase_two_pi(clock_phase_rad + f.phase_rad);
  angle += f.amplitude_rad * std::cos(theta0);
  for (std::size_t i = 1; i < oscillators.size(); ++i) {
    const OscillatorGait& o = oscillators[i];
    angle += o.amplitude_rad * std::cos(o.frequency_rad_s / f.frequency_rad_s * theta0 + o.phase_rad);
  }
  return angle;
}

double LearnedGait::frequency_rad_s() const { return 2.0 * M_PI / period_s; }

std::string gait_to_json_text(const LearnedGait& gait) {
  Json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["model"] = kModel;
  j["period_s"] = gait.period_s;
  j["oscillators_per_dof"] = gait.oscillators_per_dof;
  Json dofs = Json::object();
  for (int i = 0; i < kDofCount; ++i) {
    const DofGait& d = gait.dofs[i];
    Json jd;
    jd["motor"] = std::string(kDofMotorNames[i]);
    jd["offset_rad"] = d.offset_rad;
    Json oscs = Json::array();
    for (const OscillatorGait& o : d.oscillators)
      oscs.push_back(Json{{"frequency_rad_s", o.frequency_rad_s},
                          {"amplitude_rad", o.amplitude_rad},
                          {"phase_rad", o.phase_rad}});
    jd["oscillators"] = oscs;
    dofs[std::string(kDofThesisNames[i])] = jd;
  }
  j["dofs"] = dofs;

  const GaitProvenance& p = gait.provenance;
  Json jp;
  jp["source_path"] = p.source_path;
  jp["first_row"] = p.first_row;
  jp["last_row"] = p.last_row;
  jp["t_begin_s"] = p.t_begin_s;
  jp["t_end_s"] = p.t_end_s;
  jp["strides"] = p.strides;
  Json settings = Json::object();
  for (const auto& [name, value] : p.learning_settings) settings[name] = value;
  jp["learning_settings"] = settings;
  jp["rms_error_deg"] = dof_array_json(p.rms_error_deg);
  jp["rms_error_vs_strides_deg"] = dof_array_json(p.rms_error_vs_strides_deg);
  Json by_n = Json::array();
  for (const auto& [n, rms] : p.rms_error_by_n_deg)
    by_n.push_back(Json{{"oscillators", n}, {"rms_error_deg", dof_array_json(rms)}});
  jp["rms_error_by_n_deg"] = by_n;
  j["provenance"] = jp;
  return j.dump(2) + "\n";
}

LearnedGait gait_from_json_text(const std::string& text, const std::string& source) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError(source, "", std::string("gait file: not valid JSON: ") + e.what());
  }
  const Reader r(source);
  r.only(j, "", {"format", "version", "model", "period_s", "oscillators_per_dof", "dofs", "provenance"});
  if (r.string(j, "format", "") != kFormat) r.fail("format", "unexpected value at");
  if (r.number(j, "version", "") != kVersion) r.fail("version", "unsupported value at");

  LearnedGait g;
  g.period_s = r.number(j, "period_s", "");
  if (!(g.period_s > 0.0)) r.fail("period_s", "must be > 0:");
  g.oscillators_per_dof = static_cast<int>(r.number(j, "oscillators_per_dof", ""));
  const Json& dofs = r.get(j, "dofs", "");
  r.only(dofs, "dofs", dof_names());
  for (int i = 0; i < kDofCount; ++i) {
    const std::string name(kDofThesisNames[i]);
    const std::string path = "dofs." + name;
    const Json& jd = r.get(dofs, name, "dofs");
    r.only(jd, path, {"motor", "offset_rad", "oscillators"});
    DofGait& d = g.dofs[i];
    d.offset_rad = r.number(jd, "offset_rad", path);
    const Json& oscs = r.get(jd, "oscillators", path);
    if (!oscs.is_array() || oscs.empty()) r.fail(path + ".oscillators", "expected a non-empty array at");
    for (std::size_t k = 0; k < oscs.size(); ++k) {
      const std::string op = path + ".oscillators[" + std::to_string(k) + "]";
      r.only(oscs[k], op, {"frequency_rad_s", "amplitude_rad", "phase_rad"});
      OscillatorGait o;
      o.frequency_rad_s = r.number(oscs[k], "frequency_rad_s", op);
      o.amplitude_rad = r.number(oscs[k], "amplitude_rad", op);
      o.phase_rad = r.number(oscs[k], "phase_rad", op);
      if (!(o.frequency_rad_s > 0.0)) r.fail(op + ".frequency_rad_s", "must be > 0:");
      d.oscillators.push_back(o);
    }
    for (const OscillatorGait& o : d.oscillators)
      if (o.frequency_rad_s < d.oscillators[0].frequency_rad_s)
        r.fail(path + ".oscillators[0]", "oscillator 0 must have the lowest frequency:");
  }

  const Json& jp = r.get(j, "provenance", "");
  r.only(jp, "provenance", {"source_path", "first_row", "last_row", "t_begin_s", "t_end_s", "strides", "learning_settings",
                            "rms_error_deg", "rms_error_vs_strides_deg", "rms_error_by_n_deg"});
  GaitProvenance& p = g.provenance;
  p.source_path = r.string(jp, "source_path", "provenance");
  p.first_row = static_cast<std::size_t>(r.number(jp, "first_row", "provenance"));
  p.last_row = static_cast<std::size_t>(r.number(jp, "last_row", "provenance"));
  p.t_begin_s = r.number(jp, "t_begin_s", "provenance");
  p.t_end_s = r.number(jp, "t_end_s", "provenance");
  p.strides = static_cast<int>(r.number(jp, "strides", "provenance"));
  const Json& settings = r.get(jp, "learning_settings", "provenance");
  if (!settings.is_object()) r.fail("provenance.learning_settings", "expected an object at");
  for (auto it = settings.begin(); it != settings.end(); ++it)
    p.learning_settings.emplace_back(it.key(), r.number(settings, it.key(), "provenance.learning_settings"));
  p.rms_error_deg = r.dof_array(jp, "rms_error_deg", "provenance");
  p.rms_error_vs_strides_deg = r.dof_array(jp, "rms_error_vs_strides_deg", "provenance");
  const Json& by_n = r.get(jp, "rms_error_by_n_deg", "provenance");
  if (!by_n.is_array()) r.fail("provenance.rms_error_by_n_deg", "expected an array at");
  for (std::size_t k = 0; k < by_n.size(); ++k) {
    const std::string bp = "provenance.rms_error_by_n_deg[" + std::to_string(k) + "]";
    r.only(by_n[k], bp, {"oscillators", "rms_error_deg"});
    p.rms_error_by_n_deg.emplace_back(static_cast<int>(r.number(by_n[k], "oscillators", bp)),
                                      r.dof_array(by_n[k], "rms_error_deg", bp));
  }
  return g;
}

void write_gait_file(const LearnedGait& gait, const std::string& path) {
  write_text_atomic(path, gait_to_json_text(gait));
}

LearnedGait read_gait_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, "", "gait file: cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return gait_from_json_text(text.str(), path);
}

std::shared_ptr<const LearnedGait> load_gait(const std::string& path) {
  return std::make_shared<const LearnedGait>(read_gait_file(resolve_data_path(path)));
}

}  // namespace walker
