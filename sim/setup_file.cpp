#include "sim/setup_file.hpp"

#include "core/config_reader.hpp"
#include "core/usage_error.hpp"

namespace walker {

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
