#include "core/setting_values.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/number_format.hpp"

namespace walker {

namespace {

std::invalid_argument bad(std::string_view name, const std::string& why) {
  return std::invalid_argument(std::string(name) + ": " + why);
}

}  // namespace

SettingRegistry::SettingRegistry(SettingList settings) : settings_(std::move(settings)) {
  for (std::size_t i = 0; i < settings_.size(); ++i) {
    const Setting& s = settings_[i];
    if (!index_.emplace(s.name, i).second) throw std::logic_error("setting '" + s.name + "' declared twice");
    if (std::find(sections_.begin(), sections_.end(), s.section) == sections_.end()) sections_.push_back(s.section);
    if (s.default_value < s.min_value || s.default_value > s.max_value)
      throw std::logic_error("setting '" + s.name + "': default out of its range");
    if (!s.presets.empty() && s.presets.size() != s.choices.size())
      throw std::logic_error("setting '" + s.name + "': one preset per choice");
  }
  for (const Setting& s : settings_) {
    for (const auto& preset : s.presets)
      for (const auto& [name, v] : preset)
        if (!find(name)) throw std::logic_error("setting '" + s.name + "': preset names unknown '" + name + "'");
    if (!s.owner.empty() && (!find(s.owner) || find(s.owner)->kind != SettingKind::flag))
      throw std::logic_error("setting '" + s.name + "': owner '" + s.owner + "' is not a switch");
    if (!s.only_when_choice.empty()) {
      const Setting* c = find(s.only_when_choice);
      if (!c || c->kind != SettingKind::choice)
        throw std::logic_error("setting '" + s.name + "': '" + s.only_when_choice + "' is not a choice");
      for (const auto& v : s.only_when_values)
        if (c->choice_index(v) < 0) throw std::logic_error("setting '" + s.name + "': '" + v + "' is not a choice of '" + c->name + "'");
    }
  }
}

const Setting* SettingRegistry::find(std::string_view name) const {
  const auto it = index_.find(std::string(name));
  return it == index_.end() ? nullptr : &settings_[it->second];
}

std::size_t SettingRegistry::index_of(std::string_view name) const {
  const auto it = index_.find(std::string(name));
  if (it == index_.end()) throw std::invalid_argument("unknown setting '" + std::string(name) + "'");
  return it->second;
}

std::vector<std::string> SettingRegistry::names_in(const std::string& section) const {
  std::vector<std::string> out;
  for (const Setting& s : settings_)
    if (s.section == section) out.push_back(s.name);
  return out;
}

SettingValues::SettingValues(std::shared_ptr<const SettingRegistry> registry) : registry_(std::move(registry)) {
  const SettingList& list = registry_->settings();
  values_.resize(list.size());
  explicit_.assign(list.size(), false);
  for (std::size_t i = 0; i < list.size(); ++i) values_[i] = list[i].default_value;
  for (std::size_t i = 0; i < list.size(); ++i) apply_presets(i);
}

double SettingValues::value(std::string_view name) const { return values_[registry_->index_of(name)]; }

const std::string& SettingValues::choice(std::string_view name) const {
  const std::size_t i = registry_->index_of(name);
  const Setting& s = registry_->settings()[i];
  if (s.kind != SettingKind::choice) throw bad(name, "is not a choice");
  return s.choices[static_cast<std::size_t>(values_[i])];
}

void SettingValues::apply_presets(std::size_t i) {
  const Setting& s = registry_->settings()[i];
  if (s.presets.empty()) return;
  for (const auto& [name, v] : s.presets[static_cast<std::size_t>(values_[i])]) {
    const std::size_t j = registry_->index_of(name);
    if (!explicit_[j]) values_[j] = v;
  }
}

void SettingValues::set(std::string_view name, double v) {
  const std::size_t i = registry_->index_of(name);
  const Setting& s = registry_->settings()[i];
  if (!std::isfinite(v)) throw bad(name, "value is not finite");
  switch (s.kind) {
    case SettingKind::number:
      if (v < s.min_value || v > s.max_value)
        throw bad(name, "value " + shortest_text(v) + " is out of range [" + shortest_text(s.min_value) +
                            ", " + shortest_text(s.max_value) + "] " + s.unit);
      if (s.integer && std::floor(v) != v) throw bad(name, "expected a whole number, got " + shortest_text(v));
      break;
    case SettingKind::flag:
      if (v != 0.0 && v != 1.0) throw bad(name, "a switch is 0 or 1, got " + shortest_text(v));
      break;
    case SettingKind::choice:
      if (std::floor(v) != v || v < 0 || v > s.max_value)
        throw bad(name, "choice index " + shortest_text(v) + " is not one of 0.." +
                            shortest_text(s.max_value) + " (" + s.choice_list() + ")");
      break;
  }
  values_[i] = v;
  explicit_[i] = true;
  apply_presets(i);
}

void SettingValues::set_text(std::string_view name, const std::string& text) {
  const Setting& s = registry_->settings()[registry_->index_of(name)];
  if (s.kind == SettingKind::choice) {
    const int k = s.choice_index(text);
    if (k < 0) throw bad(name, "'" + text + "' is not one of " + s.choice_list());
    set(name, k);
    return;
  }
  if (s.kind == SettingKind::flag) {
    if (text == "true" || text == "1") return set(name, 1.0);
    if (text == "false" || text == "0") return set(name, 0.0);
    throw bad(name, "expected true or false, got '" + text + "'");
  }
  double v = 0;
  if (!parse_decimal(text, v)) throw bad(name, "expected a finite decimal number, got '" + text + "'");
  set(name, v);
}

void SettingValues::set_json(std::string_view name, const nlohmann::json& v) {
  const Setting& s = registry_->settings()[registry_->index_of(name)];
  switch (s.kind) {
    case SettingKind::number:
      if (!v.is_number()) throw bad(name, "expected a number, got " + describe_json_value(v));
      return set(name, v.get<double>());
    case SettingKind::flag:
      if (v.is_boolean()) return set(name, v.get<bool>() ? 1.0 : 0.0);
      if (v.is_number()) return set(name, v.get<double>());
      throw bad(name, "expected true or false, got " + describe_json_value(v));
    case SettingKind::choice:
      if (!v.is_string()) throw bad(name, "expected one of " + s.choice_list() + ", got " + describe_json_value(v));
      return set_text(name, v.get<std::string>());
  }
}

bool SettingValues::is_explicit(std::string_view name) const { return explicit_[registry_->index_of(name)]; }

bool SettingValues::in_effect(std::string_view name) const {
  const Setting& s = registry_->settings()[registry_->index_of(name)];
  if (!s.owner.empty() && !flag(s.owner)) return false;
  if (s.only_when_choice.empty()) return true;
  const std::string& now = choice(s.only_when_choice);
  return std::find(s.only_when_values.begin(), s.only_when_values.end(), now) != s.only_when_values.end();
}

std::string SettingValues::why_idle(std::string_view name) const {
  if (in_effect(name)) return "";
  const Setting& s = registry_->settings()[registry_->index_of(name)];
  if (!s.owner.empty() && !flag(s.owner)) return "the " + s.owner + " reflex is off";
  std::string values;
  for (const auto& v : s.only_when_values) values += (values.empty() ? "" : " or ") + v;
  return "it acts only with " + s.only_when_choice + " " + values + ", not " + choice(s.only_when_choice);
}

std::vector<std::string> SettingValues::ineffective_explicit() const {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < values_.size(); ++i) {
    const Setting& s = registry_->settings()[i];
    if (explicit_[i] && !in_effect(s.name)) out.push_back(s.name);
  }
  return out;
}

nlohmann::ordered_json SettingValues::to_json(bool in_effect_only) const {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const std::string& section : registry_->sections()) {
    nlohmann::ordered_json part = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < values_.size(); ++i) {
      const Setting& s = registry_->settings()[i];
      if (s.section != section || (in_effect_only && !in_effect(s.name))) continue;
      switch (s.kind) {
        case SettingKind::number: part[s.name] = values_[i]; break;
        case SettingKind::flag: part[s.name] = values_[i] != 0.0; break;
        case SettingKind::choice: part[s.name] = s.choices[static_cast<std::size_t>(values_[i])]; break;
      }
    }
    out[section] = std::move(part);
  }
  return out;
}

void SettingValues::read(ConfigReader& cfg) {
  cfg.allow(registry_->sections());
  for (const std::string& section : registry_->sections()) {
    if (!cfg.has(section)) continue;
    ConfigReader part = cfg.child(section);
    part.allow(registry_->names_in(section));
    // Choices with presets first, so that explicit values beside them win whatever the key order.
    std::vector<std::string> keys;
    for (const auto& [key, value] : part.node().items()) keys.push_back(key);
    std::stable_sort(keys.begin(), keys.end(), [&](const std::string& a, const std::string& b) {
      const Setting* sa = registry_->find(a);
      const Setting* sb = registry_->find(b);
      return (sa && !sa->presets.empty()) > (sb && !sb->presets.empty());
    });
    for (const std::string& key : keys) {
      const Setting* s = registry_->find(key);
      if (!s) {
        std::string expected;
        for (const auto& n : registry_->names_in(section)) expected += (expected.empty() ? "" : ", ") + n;
        part.fail(key, "unknown setting in '" + section + "' (expected one of: " + expected + ")");
      }
      if (s->section != section) part.fail(key, "belongs in section '" + s->section + "'");
      double v = 0;
      switch (s->kind) {
        case SettingKind::number:
          v = s->integer ? part.integer(key, 0, static_cast<int>(s->min_value), static_cast<int>(s->max_value))
                         : part.number(key, 0.0, s->min_value, s->max_value);
          break;
        case SettingKind::flag: v = part.boolean(key, false) ? 1.0 : 0.0; break;
        case SettingKind::choice: v = s->choice_index(part.string(key, "", s->choices)); break;
      }
      try {
        set(key, v);
      } catch (const std::invalid_argument& e) {
        part.fail(key, e.what());
      }
    }
  }
}

}  // namespace walker
