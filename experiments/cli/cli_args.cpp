#include "experiments/cli/cli_args.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/number_format.hpp"

namespace walker {

OptionSpec OptionSpec::flag(std::string name, std::string help) {
  return {std::move(name), Kind::flag, "", "off", 0, 0, std::move(help), false, {}};
}

OptionSpec OptionSpec::text(std::string name, std::string default_text, std::string help) {
  return {std::move(name), Kind::text, "", std::move(default_text), 0, 0, std::move(help), false, {}};
}

OptionSpec OptionSpec::number(const ParamSpec& p) {
  return {p.name, Kind::number, p.unit, shortest_text(p.default_value), p.min_value, p.max_value, p.help, false, {}};
}

OptionSpec OptionSpec::whole(const ParamSpec& p) {
  OptionSpec o = number(p);
  o.integer = true;
  return o;
}

OptionSpec OptionSpec::choice(std::string name, std::vector<std::string> choices, std::string default_text,
                              std::string help) {
  OptionSpec o = text(std::move(name), std::move(default_text), std::move(help));
  o.choices = std::move(choices);
  return o;
}

OptionSpec OptionSpec::setting(const Setting& s) {
  std::string help = s.help;
  if (!s.owner.empty() && s.kind != SettingKind::flag) help += " (needs --" + s.owner + ")";
  switch (s.kind) {
    case SettingKind::flag: return flag(s.name, help);
    case SettingKind::choice:
      return choice(s.name, s.choices, s.choices[static_cast<std::size_t>(s.default_value)], help);
    case SettingKind::number: {
      OptionSpec o = number({s.name, s.unit, s.default_value, s.min_value, s.max_value, help});
      o.integer = s.integer;
      return o;
    }
  }
  return flag(s.name, help);
}

CliArgs::CliArgs(const std::vector<std::string>& args, const std::vector<OptionSpec>& specs) : specs_(specs) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      help_ = true;
      continue;
    }
    if (a.rfind("--", 0) != 0) throw UsageError("unexpected argument '" + a + "'");
    std::string name = a.substr(2), value;
    const auto eq = name.find('=');
    if (eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    const OptionSpec& s = spec(name);
    if (values_.count(name)) throw UsageError("--" + name + " given twice");
    if (s.kind == OptionSpec::Kind::flag) {
      if (eq != std::string::npos) throw UsageError("--" + name + " takes no value");
      values_[name] = "1";
      continue;
    }
    if (eq == std::string::npos) {
      if (i + 1 >= args.size()) throw UsageError("--" + name + " needs a value");
      value = args[++i];
    }
    if (s.kind == OptionSpec::Kind::number) {
      double v = 0.0;
      if (!parse_decimal(value, v)) throw UsageError("--" + name + ": '" + value + "' is not a finite decimal number");
      if (v < s.min_value || v > s.max_value) {
        std::ostringstream m;
        m << "--" << name << ": " << value << " is outside [" << s.min_value << ", " << s.max_value << "]";
        throw UsageError(m.str());
      }
      if (s.integer && std::floor(v) != v) throw UsageError("--" + name + ": " + value + " is not a whole number");
    }
    if (!s.choices.empty() && std::find(s.choices.begin(), s.choices.end(), value) == s.choices.end()) {
      std::string list;
      for (const auto& c : s.choices) list += (list.empty() ? "" : "|") + c;
      throw UsageError("--" + name + ": '" + value + "' is not one of " + list);
    }
    // An empty text ("--record ''") would read as the option left out: say so instead.
    if (s.kind == OptionSpec::Kind::text && value.empty()) throw UsageError("--" + name + ": an empty value");
    values_[name] = value;
  }
}

namespace {

// Edits (insert, delete, replace) between two names.
std::size_t option_edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// The options an unknown name was probably meant to be: those it begins (--slope for
// --slope_deg), else those within two edits (--B_ankel); at most three.
std::vector<std::string> option_suggestions(const std::string& name, const std::vector<OptionSpec>& specs) {
  std::vector<std::string> out;
  if (name.size() >= 2)
    for (const auto& s : specs)
      if (s.name.compare(0, name.size(), name) == 0) out.push_back(s.name);
  if (out.empty())
    for (const auto& s : specs)
      if (option_edit_distance(name, s.name) <= 2) out.push_back(s.name);
  if (out.size() > 3) out.resize(3);
  return out;
}

}  // namespace

const OptionSpec& CliArgs::spec(const std::string& name) const {
  for (const auto& s : specs_)
    if (s.name == name) return s;
  const std::vector<std::string> near = option_suggestions(name, specs_);
  std::string hint;
  for (std::size_t i = 0; i < near.size(); ++i)
    hint += (i == 0 ? "; did you mean --" : i + 1 == near.size() ? " or --" : ", --") + near[i];
  throw UsageError("unknown option --" + name + (near.empty() ? std::string(" (see --help)") : hint + "? (see --help)"));
}

bool CliArgs::flag(const std::string& name) const {
  spec(name);
  return values_.count(name) > 0;
}

bool CliArgs::has(const std::string& name) const {
  spec(name);
  return values_.count(name) > 0;
}

double CliArgs::number(const std::string& name) const {
  const OptionSpec& s = spec(name);
  const auto it = values_.find(name);
  return std::strtod(it != values_.end() ? it->second.c_str() : s.default_text.c_str(), nullptr);
}

int CliArgs::integer(const std::string& name) const {
  const OptionSpec& s = spec(name);
  if (!s.integer) throw std::logic_error("--" + name + " is not a whole-number option");
  return static_cast<int>(number(name));
}

std::string CliArgs::text(const std::string& name) const {
  const OptionSpec& s = spec(name);
  const auto it = values_.find(name);
  return it != values_.end() ? it->second : s.default_text;
}

std::string format_help(const std::string& usage, const std::string& summary,
                        const std::vector<OptionSpec>& specs) {
  std::ostringstream o;
  o << "usage: " << usage << "\n\n" << summary << "\n\noptions (name [unit] default: help):\n";
  for (const auto& s : specs) {
    std::string left = "  --" + s.name;
    if (!s.unit.empty()) left += " [" + s.unit + "]";
    o << std::left << std::setw(34) << left << " " << std::setw(12) << s.default_text << " " << s.help;
    if (s.kind == OptionSpec::Kind::number) o << " (" << s.min_value << " .. " << s.max_value << (s.integer ? ", whole" : "") << ")";
    if (!s.choices.empty()) {
      std::string list;
      for (const auto& c : s.choices) list += (list.empty() ? "" : "|") + c;
      o << " (" << list << ")";
    }
    o << "\n";
  }
  o << "  --help                             show this help\n";
  return o.str();
}

}  // namespace walker
