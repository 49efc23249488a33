#include "experiments/cli/setup_options.hpp"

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

}  // namespace walker
