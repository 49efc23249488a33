#pragma once
// One declaration per setting of a trial: its name (the same in code, CLI, configs, sweeps and
// results), kind, unit, default, range, the section it is written in, the reflex it belongs to,
// and, for a reading of the thesis, the phrase it rests on. Registries (core/reflex_registry.hpp,
// sim/trial_setup.hpp) list them; SettingValues (core/setting_values.hpp) holds their values.
//
// Every value is stored as a double: a number as itself, a flag as 0/1, a choice as the index
// of its value in `choices`. So a sweep row or a search point is a list of (name, double).
#include <string>
#include <utility>
#include <vector>

namespace walker {

enum class SettingKind { number, flag, choice };

struct Setting {
  std::string name;
  SettingKind kind = SettingKind::number;
  std::string section;       // config/result section: condition, reflexes, variants, gains, ...
  std::string owner;         // reflex switch it belongs to: set while that reflex is off = an error
  std::string unit;          // numbers: "rad/N", "s", "1", ...
  double default_value = 0;  // number; flag 0/1; choice: index
  double min_value = 0, max_value = 0;  // numbers, inclusive
  std::vector<std::string> choices;     // choice values, e.g. {"eq15", "eq16", "eq17"}
  std::vector<std::string> choice_help; // one line per choice (optional)
  bool integer = false;      // numbers that must be whole (steps, counts)
  bool log_scale = false;    // spans decades: sweeps and figures use a log axis
  std::string help;          // one line
  std::string thesis;        // the thesis phrase a reading or calibration rests on (may be empty)
  // A preset: choosing choices[i] also sets these other settings, unless they were set
  // explicitly (physics profiles). presets.size() is 0 or choices.size().
  std::vector<std::vector<std::pair<std::string, double>>> presets;
  // Acts only while the choice `only_when_choice` has one of `only_when_values` (e.g. the eq. 15
  // gain B only with ankle_variant eq15); empty = always (given the owner is on).
  std::string only_when_choice;
  std::vector<std::string> only_when_values;

  static Setting number(std::string name, std::string unit, double default_value, double min_value,
                        double max_value, std::string help);
  static Setting flag(std::string name, bool default_value, std::string help);
  static Setting choice(std::string name, std::vector<std::string> choices, std::size_t default_index,
                        std::string help);

  // Chainable refinements for the declarations.
  Setting& in(std::string section_name) { section = std::move(section_name); return *this; }
  Setting& of(std::string reflex) { owner = std::move(reflex); return *this; }
  Setting& log() { log_scale = true; return *this; }
  Setting& whole() { integer = true; return *this; }
  Setting& rests_on(std::string phrase) { thesis = std::move(phrase); return *this; }
  Setting& when(std::string choice_name, std::vector<std::string> values) {
    only_when_choice = std::move(choice_name);
    only_when_values = std::move(values);
    return *this;
  }
  Setting& explain(std::vector<std::string> per_choice) { choice_help = std::move(per_choice); return *this; }

  // The choice index of `value`; -1 if it is not one.
  int choice_index(const std::string& value) const;
  // "eq15|eq16|eq17"
  std::string choice_list() const;
};

using SettingList = std::vector<Setting>;

// The value of `s` as text: the number, "true"/"false", or the choice name.
std::string setting_value_text(const Setting& s, double value);

// "  name  [unit]  default  range  help" lines (choices list their values), for --help.
std::string format_setting_help(const SettingList& settings);

}  // namespace walker
