#pragma once
// A registry of settings (unique names) and a store of their values.
//
// SettingValues starts at every default, validates each value it is given (finite, in range,
// whole where it must be, a known choice) and remembers which were given explicitly, so that
//  - a physics profile (a choice with presets) fills in only what the user left open, and
//  - "inputs that do nothing" can be found: an explicit setting whose reflex is switched off.
// Its JSON form {section: {name: value}} is the one setup schema that every writer writes and
// `walker run --config` reads.
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/config_reader.hpp"
#include "core/setting.hpp"

namespace walker {

class SettingRegistry {
 public:
  // Throws std::logic_error for a duplicate name, a default out of range, a preset naming an
  // unknown setting, or an owner that is not a flag of this registry.
  explicit SettingRegistry(SettingList settings);

  const SettingList& settings() const { return settings_; }
  std::size_t size() const { return settings_.size(); }
  const Setting* find(std::string_view name) const;    // nullptr if unknown
  std::size_t index_of(std::string_view name) const;  // throws std::invalid_argument naming it
  const std::vector<std::string>& sections() const { return sections_; }  // in order of appearance
  // Names of a section, in registry order.
  std::vector<std::string> names_in(const std::string& section) const;

 private:
  SettingList settings_;
  std::unordered_map<std::string, std::size_t> index_;
  std::vector<std::string> sections_;
};

class SettingValues {
 public:
  explicit SettingValues(std::shared_ptr<const SettingRegistry> registry);

  const SettingRegistry& registry() const { return *registry_; }

  // Raw value (number, 0/1, choice index); throws std::invalid_argument for an unknown name.
  double value(std::string_view name) const;
  double number(std::string_view name) const { return value(name); }
  bool flag(std::string_view name) const { return value(name) != 0.0; }
  const std::string& choice(std::string_view name) const;

  // Validated set; marks the name explicit. Throws std::invalid_argument "<name>: <why>".
  void set(std::string_view name, double value);
  // From command-line text: a number, true/false/1/0 for flags, a choice's name.
  void set_text(std::string_view name, const std::string& text);
  // From JSON: a number, a bool (or 0/1) for flags, a string for choices.
  void set_json(std::string_view name, const nlohmann::json& v);

  bool is_explicit(std::string_view name) const;
  // Whether the setting acts on the trial: no owner, or its owner switch is on.
  bool in_effect(std::string_view name) const;
  // Why a setting does not act ("the ankle reflex is off", "it acts only with ankle_variant
  // eq17, not eq15"); empty when it acts.
  std::string why_idle(std::string_view name) const;
  // Explicit settings that act on nothing (their reflex is off), in registry order.
  std::vector<std::string> ineffective_explicit() const;

  // {section: {name: value}} in registry order; numbers as numbers, flags as bools, choices
  // as strings. in_effect_only leaves out the settings of reflexes that are off (they cannot
  // change the trial), so that the result reads back without "does nothing" errors.
  nlohmann::ordered_json to_json(bool in_effect_only = true) const;

  // Reads every registry section present in `cfg` (strict: an unknown key or a key of another
  // section is a ConfigError naming the file and JSON path). Other top-level keys are left for
  // the caller's finish().
  void read(ConfigReader& cfg);

  // Same values (explicitness aside).
  bool operator==(const SettingValues& o) const { return values_ == o.values_; }
  bool operator!=(const SettingValues& o) const { return !(*this == o); }

 private:
  void apply_presets(std::size_t index);
  std::shared_ptr<const SettingRegistry> registry_;
  std::vector<double> values_;
  std::vector<bool> explicit_;
};

}  // namespace walker
