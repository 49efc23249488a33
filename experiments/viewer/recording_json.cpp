#include "experiments/viewer/recording_json.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <sstream>

#include "core/config_reader.hpp"
#include "core/support_phase.hpp"
#include "search/trial_json.hpp"
#include "sim/trial_setup.hpp"

namespace walker {

namespace {

using ojson = nlohmann::ordered_json;

// Fixed-point steps: 0.1 mm, 1e-4 (quaternions, rad, s), 0.01 N.
constexpr double kPositionScale = 1e-4, kUnitScale = 1e-4, kForceScale = 0.01;

struct ColumnSpec {
  const char* name;
  const char* unit;
  double scale;
  int width;      // per frame; per body when per_body
  bool per_body;
};

// Every numeric column, in file order.
const std::vector<ColumnSpec>& numeric_columns() {
  static const std::vector<ColumnSpec> c = {
      {"t_s", "s", kUnitScale, 1, false},
      {"body_position_m", "m", kPositionScale, 3, true},
      {"body_quaternion_wxyz", "1", kUnitScale, 4, true},
      {"sole_force_N", "N", kForceScale, 8, false},
      {"cop_m", "m", kPositionScale, 6, false},
      {"lateral_cop_N", "N", kForceScale, 2, false},
      {"com_m", "m", kPositionScale, 3, false},
      {"torso_position_m", "m", kPositionScale, 3, false},
      {"tilt_rad", "rad", kUnitScale, 2, false},
      {"torso_yaw_rad", "rad", kUnitScale, 1, false},
      {"alpha_rad", "rad", kUnitScale, kDofCount, false},
      {"theta_rad", "rad", kUnitScale, kDofCount, false},
      {"angle_rad", "rad", kUnitScale, kDofCount, false},
      {"beta_rad", "rad", kUnitScale, kDofCount, false},
  };
  return c;
}

const std::vector<std::string>& support_phase_names() {
  static const std::vector<std::string> n = {to_string(Stance::none), to_string(Stance::left), to_string(Stance::right),
                                             to_string(Stance::double_support)};
  return n;
}

// Geometry and event numbers: 1e-6, which drops float noise such as 0.030000000000000002.
double tidy(double v) { return std::round(v * 1e6) / 1e6; }

ojson tidy3(const std::array<double, 3>& v) { return ojson::array({tidy(v[0]), tidy(v[1]), tidy(v[2])}); }

// A fixed-point integer, or null when the value is not finite or does not fit.
void push_fixed(ojson& data, double v, double scale) {
  const double q = std::round(v / scale);
  if (!std::isfinite(q) || std::abs(q) > 9e15) data.push_back(nullptr);
  else data.push_back(static_cast<std::int64_t>(q));
}

const char* role_name(GeomRole r) {
  switch (r) {
    case GeomRole::body: return "body";
    case GeomRole::foot: return "foot";
    case GeomRole::sole: return "sole";
  }
  return "?";
}

ojson geometry_json(const RecordedGeometry& g) {
  ojson j;
  // The ground's tilt against gravity, uphill along +x (gravity (-g sin s, 0, -g cos s)).
  const double slope_deg = std::atan2(-g.gravity_mps2[0], -g.gravity_mps2[2]) * 180.0 / M_PI;
  j["ground"] = {{"point_m", {0, 0, 0}}, {"normal", {0, 0, 1}}, {"slope_deg", tidy(slope_deg)}};
  j["gravity_mps2"] = tidy3(g.gravity_mps2);
  j["total_mass_kg"] = tidy(g.total_mass_kg);
  ojson dofs = ojson::array();
  for (const auto& n : kDofThesisNames) dofs.push_back(std::string(n));
  j["dofs"] = dofs;
  ojson sensors = ojson::array();
  const char* corner[] = {"front-left", "front-right", "rear-right", "rear-left"};
  for (int k = 0; k < 8; ++k)
    sensors.push_back({{"name", "S" + std::to_string(k)},
                       {"foot", k < kSensorsPerFoot ? "left" : "right"},
                       {"corner", corner[k % kSensorsPerFoot]},
                       {"body", g.foot_body[k < kSensorsPerFoot ? 0 : 1]},
                       {"position_m", tidy3(g.sole_corner_m[k])}});
  j["sole_sensors"] = sensors;
  j["feet"] = {{"left", {{"body", g.foot_body[0]}}}, {"right", {{"body", g.foot_body[1]}}}};
  ojson bodies = ojson::array();
  for (const RecordedBody& b : g.bodies) {
    ojson body;
    body["name"] = b.name;
    body["links"] = b.links;
    body["mass_kg"] = tidy(b.mass_kg);
    ojson shapes = ojson::array();
    for (const RecordedShape& s : b.shapes) {
      ojson sh;
      sh["link"] = s.link;
      sh["role"] = role_name(s.role);
      sh["type"] = s.sphere ? "sphere" : "box";
      if (s.sphere) sh["radius_m"] = tidy(s.size_m[0]);
      else sh["size_m"] = tidy3(s.size_m);
      sh["offset_m"] = tidy3(s.offset_m);
      sh["rotation_wxyz"] = {tidy(s.rotation_wxyz[0]), tidy(s.rotation_wxyz[1]), tidy(s.rotation_wxyz[2]),
                             tidy(s.rotation_wxyz[3])};
      shapes.push_back(sh);
    }
    body["shapes"] = shapes;
    bodies.push_back(body);
  }
  j["bodies"] = bodies;
  return j;
}

// The values of one column for frame i, in order.
void frame_values(const TrialRecording& r, const std::string& name, size_t i, std::vector<double>& v) {
  v.clear();
  auto add = [&](const auto& a) { v.insert(v.end(), a.begin(), a.end()); };
  if (name == "t_s") v.push_back(r.t_s[i]);
  else if (name == "body_position_m") for (const BodyPose& p : r.body_pose[i]) add(p.position_m);
  else if (name == "body_quaternion_wxyz") for (const BodyPose& p : r.body_pose[i]) add(p.quaternion_wxyz);
  else if (name == "sole_force_N") add(r.sole_force_N[i]);
  else if (name == "cop_m") add(r.cop_m[i][0]), add(r.cop_m[i][1]);
  else if (name == "lateral_cop_N") add(r.lateral_cop_N[i]);
  else if (name == "com_m") add(r.com_m[i]);
  else if (name == "torso_position_m") add(r.torso_position_m[i]);
  else if (name == "tilt_rad") add(r.tilt_rad[i]);
  else if (name == "torso_yaw_rad") v.push_back(r.torso_yaw_rad[i]);
  else if (name == "alpha_rad") add(r.alpha_rad[i]);
  else if (name == "theta_rad") add(r.theta_rad[i]);
  else if (name == "angle_rad") add(r.angle_rad[i]);
  else if (name == "beta_rad") add(r.beta_rad[i]);
  else throw std::logic_error("recording column " + name);
}

// --- Checking. --------------------------------------------------------------------

class Checker {
 public:
  explicit Checker(std::string file) : file_(std::move(file)) {}
  [[noreturn]] void fail(const std::string& path, const std::string& message) const {
    throw ConfigError(file_, path, message);
  }
  static std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

  const nlohmann::json& object(const nlohmann::json& j, const std::string& path) const {
    if (!j.is_object()) fail(path, std::string("expected an object, found ") + j.type_name());
    return j;
  }
  const nlohmann::json& array(const nlohmann::json& j, const std::string& path) const {
    if (!j.is_array()) fail(path, std::string("expected an array, found ") + j.type_name());
    return j;
  }
  const nlohmann::json& member(const nlohmann::json& obj, const std::string& path, const std::string& key) const {
    object(obj, path);
    const auto it = obj.find(key);
    if (it == obj.end()) fail(join(path, key), "missing key");
    return *it;
  }
  double number(const nlohmann::json& j, const std::string& path) const {
    if (!j.is_number()) fail(path, std::string("expected a number, found ") + j.type_name());
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(path, "not finite");
    return v;
  }
  long long integer(const nlohmann::json& j, const std::string& path, long long lo, long long hi) const {
    if (!j.is_number_integer()) fail(path, "expected a whole number, found " + describe_json_value(j));
    const long long v = j.get<long long>();
    if (v < lo || v > hi) fail(path, std::to_string(v) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  }
  std::string string(const nlohmann::json& j, const std::string& path, const std::vector<std::string>& allowed = {}) const {
    if (!j.is_string()) fail(path, std::string("expected a string, found ") + j.type_name());
    const std::string s = j.get<std::string>();
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), s) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(path, "'" + s + "' is not one of " + list);
    }
    return s;
  }
  void vector3(const nlohmann::json& j, const std::string& path) const {
    if (!array(j, path).is_array() || j.size() != 3) fail(path, "expected 3 numbers");
    for (size_t i = 0; i < 3; ++i) number(j[i], path + "[" + std::to_string(i) + "]");
  }
  void only_keys(const nlohmann::json& obj, const std::string& path, const std::set<std::string>& keys) const {
    for (const auto& [k, v] : obj.items())
      if (!keys.count(k)) fail(join(path, k), "unknown key");
  }

 private:
  std::string file_;
};

std::string at(const std::string& path, size_t i) { return path + "[" + std::to_string(i) + "]"; }

}  // namespace

ojson recording_json(const TrialRecording& rec, const TrialResult& result, const ojson& setup, const ojson& context) {
  const size_t n = rec.t_s.size();
  ojson j;
  j["format"] = kRecordingFormat;
  j["version"] = kRecordingVersion;
  j["about"] = "A walker trial recording: experiments/RECORDING.md documents every field. "
               "Frame values are fixed-point: value = integer x scale, in the column's unit.";
  j["context"] = context;
  j["setup"] = setup;
  j["result"] = to_json(result);
  j["geometry"] = geometry_json(rec.geometry);
  ojson frames;
  frames["count"] = n;
  frames["record_dt_s"] = tidy(rec.record_dt_s);
  std::vector<double> values;
  for (const ColumnSpec& c : numeric_columns()) {
    const int width = c.width * (c.per_body ? static_cast<int>(rec.geometry.bodies.size()) : 1);
    ojson data = ojson::array();
    for (size_t i = 0; i < n; ++i) {
      frame_values(rec, c.name, i, values);
      if (static_cast<int>(values.size()) != width) throw std::logic_error(std::string("recording column ") + c.name);
      for (double v : values) push_fixed(data, v, c.scale);
    }
    frames[c.name] = {{"unit", c.unit}, {"scale", c.scale}, {"width", width}, {"data", std::move(data)}};
  }
  ojson phases = ojson::array();
  for (int s : rec.stance) phases.push_back(to_string(static_cast<Stance>(s)));
  frames["support_phase"] = {{"values", support_phase_names()}, {"data", phases}};
  ojson touching = ojson::array();
  for (std::uint32_t mask : rec.bodies_touching) {
    ojson list = ojson::array();
    for (int b = 0; b < 32; ++b)
      if ((mask >> b) & 1U) list.push_back(b);
    touching.push_back(list);
  }
  frames["bodies_touching"] = {{"data", touching}};
  j["frames"] = frames;
  ojson events = ojson::array();
  for (const TrialEvent& e : rec.events) {
    ojson ev;
    ev["t_s"] = tidy(e.t_s);
    ev["kind"] = to_string(e.kind);
    if (e.foot >= 0) ev["foot"] = e.foot == 0 ? "left" : "right";
    if (e.kind == TrialEventKind::fell || e.kind == TrialEventKind::diverged) ev["cause"] = e.cause;
    if (e.kind == TrialEventKind::fell) ev["links"] = e.links;
    events.push_back(ev);
  }
  j["events"] = events;
  return j;
}

void check_recording(const nlohmann::json& doc, const std::string& file) {
  const Checker c(file);
  c.object(doc, "");
  if (!doc.contains("format"))
    c.fail("format", "missing key: not a walker recording (`walker run --record FILE.json` writes one)");
  const std::string format = c.string(doc["format"], "format");
  if (format != kRecordingFormat) c.fail("format", "'" + format + "' is not " + kRecordingFormat);
  const long long version = c.integer(c.member(doc, "", "version"), "version", 0, 1000000);
  if (version != kRecordingVersion)
    c.fail("version", "version " + std::to_string(version) + " is not supported (this walker reads version " +
                          std::to_string(kRecordingVersion) + ")");
  c.only_keys(doc, "", {"format", "version", "about", "context", "setup", "result", "geometry", "frames", "events"});
  c.object(c.member(doc, "", "context"), "context");
  c.object(c.member(doc, "", "setup"), "setup");
  // The setup reads as a setup of this workbench, strictly (a speed of 99 is no trial of it).
  {
    ConfigReader whole(nlohmann::json{{"setup", doc["setup"]}}, file);
    ConfigReader setup = whole.child("setup");
    TrialSetup t;
    t.read(setup);
    setup.finish();
  }

  const nlohmann::json& result = c.member(doc, "", "result");
  c.string(c.member(result, "result", "status"), "result.status", {"walking", "fell", "diverged"});
  c.string(c.member(result, "result", "fall_cause"), "result.fall_cause");
  const nlohmann::json& walk = c.member(result, "result", "walk_time_s");
  if (!walk.is_null()) c.number(walk, "result.walk_time_s");

  // Geometry.
  const nlohmann::json& g = c.member(doc, "", "geometry");
  c.vector3(c.member(g, "geometry", "gravity_mps2"), "geometry.gravity_mps2");
  const nlohmann::json& ground = c.member(g, "geometry", "ground");
  c.vector3(c.member(ground, "geometry.ground", "point_m"), "geometry.ground.point_m");
  c.vector3(c.member(ground, "geometry.ground", "normal"), "geometry.ground.normal");
  c.number(c.member(ground, "geometry.ground", "slope_deg"), "geometry.ground.slope_deg");
  if (c.number(c.member(g, "geometry", "total_mass_kg"), "geometry.total_mass_kg") <= 0)
    c.fail("geometry.total_mass_kg", "a mass must be positive");
  const nlohmann::json& dofs = c.array(c.member(g, "geometry", "dofs"), "geometry.dofs");
  if (dofs.size() != static_cast<size_t>(kDofCount))
    c.fail("geometry.dofs", "expected " + std::to_string(kDofCount) + " names, found " + std::to_string(dofs.size()));
  for (size_t i = 0; i < dofs.size(); ++i) c.string(dofs[i], at("geometry.dofs", i));
  const nlohmann::json& bodies = c.array(c.member(g, "geometry", "bodies"), "geometry.bodies");
  if (bodies.empty() || bodies.size() > 32) c.fail("geometry.bodies", "expected 1 to 32 bodies");
  const long long n_bodies = static_cast<long long>(bodies.size());
  for (size_t b = 0; b < bodies.size(); ++b) {
    const std::string bp = at("geometry.bodies", b);
    c.string(c.member(bodies[b], bp, "name"), bp + ".name");
    if (c.number(c.member(bodies[b], bp, "mass_kg"), bp + ".mass_kg") <= 0) c.fail(bp + ".mass_kg", "a mass must be positive");
    const nlohmann::json& shapes = c.array(c.member(bodies[b], bp, "shapes"), bp + ".shapes");
    for (size_t s = 0; s < shapes.size(); ++s) {
      const std::string sp = at(bp + ".shapes", s);
      const std::string type = c.string(c.member(shapes[s], sp, "type"), sp + ".type", {"box", "sphere"});
      c.string(c.member(shapes[s], sp, "role"), sp + ".role", {"body", "foot", "sole"});
      if (type == "box") {
        const nlohmann::json& size = c.member(shapes[s], sp, "size_m");
        c.vector3(size, sp + ".size_m");
        for (size_t k = 0; k < 3; ++k)
          if (size[k].get<double>() <= 0) c.fail(at(sp + ".size_m", k), "a box edge must be positive");
      } else if (c.number(c.member(shapes[s], sp, "radius_m"), sp + ".radius_m") <= 0) {
        c.fail(sp + ".radius_m", "must be positive");
      }
      c.vector3(c.member(shapes[s], sp, "offset_m"), sp + ".offset_m");
      const nlohmann::json& q = c.array(c.member(shapes[s], sp, "rotation_wxyz"), sp + ".rotation_wxyz");
      if (q.size() != 4) c.fail(sp + ".rotation_wxyz", "expected 4 numbers");
      for (size_t k = 0; k < 4; ++k) c.number(q[k], at(sp + ".rotation_wxyz", k));
    }
  }
  const nlohmann::json& sensors = c.array(c.member(g, "geometry", "sole_sensors"), "geometry.sole_sensors");
  if (sensors.size() != 8) c.fail("geometry.sole_sensors", "expected 8 sensors, found " + std::to_string(sensors.size()));
  for (size_t k = 0; k < 8; ++k) {
    const std::string sp = at("geometry.sole_sensors", k);
    c.integer(c.member(sensors[k], sp, "body"), sp + ".body", 0, n_bodies - 1);
    c.vector3(c.member(sensors[k], sp, "position_m"), sp + ".position_m");
  }
  const nlohmann::json& feet = c.member(g, "geometry", "feet");
  for (const char* side : {"left", "right"}) {
    const std::string fp = std::string("geometry.feet.") + side;
    c.integer(c.member(c.member(feet, "geometry.feet", side), fp, "body"), fp + ".body", 0, n_bodies - 1);
  }

  // Frames.
  const nlohmann::json& frames = c.member(doc, "", "frames");
  std::set<std::string> known = {"count", "record_dt_s", "support_phase", "bodies_touching"};
  for (const ColumnSpec& col : numeric_columns()) known.insert(col.name);
  c.only_keys(frames, "frames", known);
  const long long count = c.integer(c.member(frames, "frames", "count"), "frames.count", 0, 100000000);
  if (count < 1) c.fail("frames.count", "a recording needs at least one frame");
  if (c.number(c.member(frames, "frames", "record_dt_s"), "frames.record_dt_s") <= 0)
    c.fail("frames.record_dt_s", "must be positive");
  for (const ColumnSpec& col : numeric_columns()) {
    const std::string cp = std::string("frames.") + col.name;
    const nlohmann::json& column = c.member(frames, "frames", col.name);
    c.only_keys(column, cp, {"unit", "scale", "width", "data"});
    c.string(c.member(column, cp, "unit"), cp + ".unit", {col.unit});
    if (c.number(c.member(column, cp, "scale"), cp + ".scale") <= 0) c.fail(cp + ".scale", "must be positive");
    const long long width = col.width * (col.per_body ? n_bodies : 1);
    const long long w = c.integer(c.member(column, cp, "width"), cp + ".width", 0, 1000000);
    if (w != width) c.fail(cp + ".width", "expected " + std::to_string(width) + ", found " + std::to_string(w));
    const nlohmann::json& data = c.array(c.member(column, cp, "data"), cp + ".data");
    if (static_cast<long long>(data.size()) != count * width) {
      std::ostringstream m;
      m << "expected " << count * width << " values (count " << count << " x width " << width << "), found "
        << data.size() << (static_cast<long long>(data.size()) < count * width ? " (truncated?)" : "");
      c.fail(cp + ".data", m.str());
    }
    const double scale = column["scale"].get<double>();
    for (size_t i = 0; i < data.size(); ++i) {
      const nlohmann::json& v = data[i];
      if (v.is_null() && std::string(col.name) != "t_s") continue;  // not finite when recorded
      if (!v.is_number_integer()) c.fail(at(cp + ".data", i), "expected a whole number (fixed point), found " + describe_json_value(v));
    }
    if (std::string(col.name) == "t_s") {
      for (size_t i = 1; i < data.size(); ++i)
        if (data[i].get<long long>() <= data[i - 1].get<long long>()) c.fail(at(cp + ".data", i), "times must increase");
    }
    if (std::string(col.name) == "body_quaternion_wxyz") {
      for (size_t i = 0; i + 3 < data.size(); i += 4) {
        double norm2 = 0.0;
        bool null = false;
        for (size_t k = 0; k < 4; ++k) {
          null = null || data[i + k].is_null();
          if (!null) norm2 += std::pow(data[i + k].get<double>() * scale, 2);
        }
        if (!null && std::abs(std::sqrt(norm2) - 1.0) > 1e-2)
          c.fail(at(cp + ".data", i), "not a unit quaternion (norm " + std::to_string(std::sqrt(norm2)) + ")");
      }
    }
  }
  const nlohmann::json& phase = c.member(frames, "frames", "support_phase");
  const nlohmann::json& phase_data = c.array(c.member(phase, "frames.support_phase", "data"), "frames.support_phase.data");
  if (static_cast<long long>(phase_data.size()) != count)
    c.fail("frames.support_phase.data", "expected " + std::to_string(count) + " values, found " + std::to_string(phase_data.size()));
  for (size_t i = 0; i < phase_data.size(); ++i) c.string(phase_data[i], at("frames.support_phase.data", i), support_phase_names());
  const nlohmann::json& touching = c.array(c.member(c.member(frames, "frames", "bodies_touching"), "frames.bodies_touching", "data"),
                                           "frames.bodies_touching.data");
  if (static_cast<long long>(touching.size()) != count)
    c.fail("frames.bodies_touching.data", "expected " + std::to_string(count) + " lists, found " + std::to_string(touching.size()));
  for (size_t i = 0; i < touching.size(); ++i) {
    c.array(touching[i], at("frames.bodies_touching.data", i));
    for (size_t k = 0; k < touching[i].size(); ++k) c.integer(touching[i][k], at(at("frames.bodies_touching.data", i), k), 0, n_bodies - 1);
  }

  // Events: inside the recorded span (a diverged trial records no frame at its end, so up to
  // one record interval after the last frame), in time order.
  const nlohmann::json& t_data = frames["t_s"]["data"];
  const double t_scale = frames["t_s"]["scale"].get<double>(), record_dt_s = frames["record_dt_s"].get<double>();
  const double t_first_s = t_data.front().get<double>() * t_scale, t_last_s = t_data.back().get<double>() * t_scale;
  const nlohmann::json& events = c.array(c.member(doc, "", "events"), "events");
  double previous_s = -1e300;
  for (size_t i = 0; i < events.size(); ++i) {
    const std::string ep = at("events", i);
    const double t_s = c.number(c.member(events[i], ep, "t_s"), ep + ".t_s");
    if (t_s < t_first_s - record_dt_s - 1e-3 || t_s > t_last_s + record_dt_s + 1e-3) {
      std::ostringstream m;
      m << "t = " << t_s << " s is outside the recorded frames (" << t_first_s << " to " << t_last_s << " s)";
      c.fail(ep + ".t_s", m.str());
    }
    if (t_s < previous_s) c.fail(ep + ".t_s", "events must be in time order");
    previous_s = t_s;
    const std::string kind = c.string(c.member(events[i], ep, "kind"), ep + ".kind", {"landed", "lifted", "fell", "diverged"});
    if (kind == "landed" || kind == "lifted") c.string(c.member(events[i], ep, "foot"), ep + ".foot", {"left", "right"});
    if (kind == "fell" || kind == "diverged") c.string(c.member(events[i], ep, "cause"), ep + ".cause");
    if (kind == "fell") {
      const nlohmann::json& links = c.array(c.member(events[i], ep, "links"), ep + ".links");
      for (size_t k = 0; k < links.size(); ++k) c.string(links[k], at(ep + ".links", k));
    }
  }
}

nlohmann::json read_recording_file(const std::string& path) {
  const nlohmann::json doc = load_json_file(path);
  check_recording(doc, path);
  return doc;
}

}  // namespace walker
