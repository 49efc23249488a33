#include "experiments/setup_options.hpp"

#include <algorithm>

#include "core/config_reader.hpp"

namespace walker {

namespace {

bool wanted(const std::vector<std::string>& sections, const std::string& section) {
  return sections.empty() || std::find(sections.begin(), sections.end(), section) != sections.end();
}

}  // namespace

std::vector<OptionSpec> setup_options(const std::vector<std::string>& sections) {
  std::vector<OptionSpec> out;
  for (const Setting& s : trial_registry()->settings())
    if (wanted(sections, s.section)) out.push_back(OptionSpec::setting(s));
  return out;
}

const std::vector<std::string>& model_sections() {
  static const std::vector<std::string> sections = {"readings", "scales", "controller", "physics"};
  return sections;
}

void apply_setup_options(const CliArgs& args, TrialSetup& setup, const std::vector<std::string>& sections) {
  // Choices with presets first (physics profiles), so that explicit values beside them win.
  std::vector<const Setting*> order;
  for (const Setting& s : trial_registry()->settings())
    if (wanted(sections, s.section) && args.has(s.name)) order.push_back(&s);
  std::stable_sort(order.begin(), order.end(),
                   [](const Setting* a, const Setting* b) { return !a->presets.empty() && b->presets.empty(); });
  for (const Setting* s : order) {
    try {
      if (s->kind == SettingKind::flag) setup.set(s->name, 1.0);
      else setup.set_text(s->name, args.text(s->name));
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--") + e.what());
    }
  }
}

PhysicsSettings physics_from_args(const CliArgs& args) {
  TrialSetup s;
  apply_setup_options(args, s, {"physics"});
  return s.physics();
}

std::string why_ineffective(const TrialSetup& setup, const std::string& name) {
  std::string why = setup.why_idle(name);
  const Setting& s = *setup.registry().find(name);
  if (!why.empty() && !s.owner.empty() && !setup.flag(s.owner)) why += " (switch it on with --" + s.owner + ")";
  return why;
}

void require_effective(const TrialSetup& setup, const std::string& prefix) {
  for (const std::string& name : setup.ineffective_explicit())
    throw UsageError(prefix + name + " does nothing: " + why_ineffective(setup, name));
}

TrialSetup read_setup_file(const std::string& reference, TrialSetup base) {
  const auto hash = reference.find('#');
  const std::string path = reference.substr(0, hash);
  nlohmann::json doc = load_json_file(path);
  std::string where = path;
  if (hash != std::string::npos) {
    const std::string pointer = reference.substr(hash + 1);
    try {
      doc = doc.at(nlohmann::json::json_pointer(pointer));
    } catch (const nlohmann::json::exception&) {
      throw ConfigError(path, pointer, "no such JSON pointer in the file");
    }
    where = path + "#" + pointer;
  }
  ConfigReader cfg(doc, where);
  base.read(cfg);
  cfg.finish();
  for (const std::string& name : base.ineffective_explicit()) {
    const Setting& s = *base.registry().find(name);
    throw ConfigError(where, s.section + "." + name, "does nothing: " + why_ineffective(base, name));
  }
  return base;
}

}  // namespace walker
