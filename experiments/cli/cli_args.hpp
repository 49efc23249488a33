#pragma once
// Strict command-line options: `--name value` or `--name` for flags. The option
// names are the parameter names used in configs and result tables. A number option
// rejects text, non-finite values, values out of range and (whole options) fractions;
// a choice option rejects anything else than its choices; an option given twice is an
// error; each message names the option.
#include <map>
#include <string>
#include <vector>

#include "core/param_spec.hpp"
#include "core/usage_error.hpp"
#include "core/setting.hpp"

namespace walker {

struct OptionSpec {
  enum class Kind { flag, number, text };
  std::string name;
  Kind kind;
  std::string unit;          // numbers
  std::string default_text;  // shown in --help
  double min_value = 0.0;
  double max_value = 0.0;
  std::string help;
  bool integer = false;               // numbers: whole values only
  std::vector<std::string> choices;   // texts: one of these (empty = any)

  static OptionSpec flag(std::string name, std::string help);
  static OptionSpec text(std::string name, std::string default_text, std::string help);
  static OptionSpec number(const ParamSpec& p);
  static OptionSpec whole(const ParamSpec& p);  // a number that must be whole (counts, threads)
  static OptionSpec choice(std::string name, std::vector<std::string> choices, std::string default_text,
                           std::string help);
  // The option of a trial setting (core/setting.hpp): a number, a flag (switches) or a choice.
  static OptionSpec setting(const Setting& s);
};

class CliArgs {
 public:
  // Throws UsageError for an unknown option, a missing value, or a number that does
  // not parse, is not finite or is out of range; each message names the option.
  CliArgs(const std::vector<std::string>& args, const std::vector<OptionSpec>& specs);
  bool help() const { return help_; }
  bool flag(const std::string& name) const;
  bool has(const std::string& name) const;
  double number(const std::string& name) const;  // the spec's default when absent
  int integer(const std::string& name) const;    // a whole-number option
  std::string text(const std::string& name) const;

 private:
  const OptionSpec& spec(const std::string& name) const;
  std::vector<OptionSpec> specs_;
  std::map<std::string, std::string> values_;
  bool help_ = false;
};

std::string format_help(const std::string& usage, const std::string& summary,
                        const std::vector<OptionSpec>& specs);

}  // namespace walker
