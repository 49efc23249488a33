#pragma once
// Strict reading of JSON config files. Every mistake is caught before any work
// starts: an unknown key, a wrong type, a non-finite number, an out-of-range value,
// a duplicate key. Each message names the file and the JSON path of the offending
// key, e.g. "run.json: reflexes.knee.duration_ms: unknown key".
//
// Usage:
//   ConfigReader cfg = ConfigReader::from_file("run.json");
//   double slope_deg = cfg.number(kSlopeSpec);          // default if absent
//   ConfigReader knee = cfg.child("reflexes").child("knee");
//   double gain = knee.number("gain", 1.0, 0.0, 10.0);
//   cfg.finish();                                        // rejects every key nobody read
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/param_spec.hpp"

namespace walker {

// A config mistake. what() is "<file>: <json_path>: <message>" (no path part when
// the problem is the file as a whole).
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, std::string json_path, const std::string& message);
  const std::string& file() const { return file_; }
  const std::string& json_path() const { return json_path_; }

 private:
  std::string file_;
  std::string json_path_;
};

// How deep a document read by the workbench may nest (objects and arrays). Every file it reads
// nests a few levels; the limit keeps a hostile file (100 000 levels) from exhausting the stack
// in the recursive code that walks a document (dump, comparisons, the readers).
inline constexpr int kMaxJsonDepth = 64;

// Parses JSON text; `file` names it in messages. Rejects syntax errors (with line
// and column), numbers that overflow to infinity (1e999), duplicate keys and nesting
// deeper than kMaxJsonDepth, each with the JSON path where it happened.
nlohmann::json parse_json_text(const std::string& text, const std::string& file);

// The same limit for nlohmann's own parser (documents read as ordered_json): pass it as the
// parse callback; it throws std::runtime_error naming `file` at the first level too deep.
nlohmann::ordered_json::parser_callback_t json_depth_limit(const std::string& file);

// A value for messages, never longer than about max_chars whatever the value (a dump of a deep
// or long one would recurse or flood): a scalar as written (a long string cut), an array or
// object by its size ("array of 3 values"). describe_json_value puts the type first ("string
// \"1.5\"", "number -1").
std::string json_excerpt(const nlohmann::json& v, std::size_t max_chars = 40);
std::string describe_json_value(const nlohmann::json& v, std::size_t max_chars = 40);
std::string describe_json_value(const nlohmann::ordered_json& v, std::size_t max_chars = 40);

// Reads and parses a file; a missing or unreadable file is a ConfigError naming it.
nlohmann::json load_json_file(const std::string& path);

// A view of one JSON object in a config document. Copies and children share one
// record of which keys were read, so finish() on the root checks the whole tree.
class ConfigReader {
 public:
  static ConfigReader from_file(const std::string& path);
  // `doc` must be an object; `file` names it in messages.
  ConfigReader(nlohmann::json doc, std::string file);

  bool has(const std::string& key) const;
  // Declares keys that may appear here without reading them now, so that finish() accepts
  // them and lists them among the expected keys of an unknown one.
  void allow(const std::vector<std::string>& keys);
  // Throws "missing required key" unless the key is present.
  void require(const std::string& key) const;

  // A finite number within [min_value, max_value], or the default when absent.
  double number(const std::string& key, double default_value, double min_value, double max_value);
  // Same, with key, default and bounds from the spec.
  double number(const ParamSpec& spec);
  // A whole number (3 or 3.0, not 3.5) within [min_value, max_value].
  int integer(const std::string& key, int default_value, int min_value, int max_value);
  bool boolean(const std::string& key, bool default_value);
  // A string; when `allowed` is not empty it must be one of them.
  std::string string(const std::string& key, const std::string& default_value,
                     const std::vector<std::string>& allowed = {});
  // An array of finite numbers, each within [min_value, max_value].
  std::vector<double> numbers(const std::string& key, const std::vector<double>& default_value,
                              double min_value, double max_value);

  // An array of strings.
  std::vector<std::string> strings(const std::string& key, const std::vector<std::string>& default_value = {});
  // A nested object. When absent, a reader of an empty object, so its defaults apply.
  ConfigReader child(const std::string& key);
  // An array of objects (empty when absent); element i has path "key[i]".
  std::vector<ConfigReader> children(const std::string& key);

  // Throws on the first key, here or in any object read through child()/children(),
  // that no accessor asked for. The message lists the keys that were expected there.
  void finish() const;

  // For checks the accessors cannot express (e.g. "min below max"): throws a
  // ConfigError for `key` under this object.
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

  const nlohmann::json& node() const { return *node_; }  // e.g. for hashing
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }     // "" for the root
  std::string path_of(const std::string& key) const;

 private:
  struct Usage;  // which keys were asked for, per object path
  ConfigReader(std::shared_ptr<const nlohmann::json> doc, const nlohmann::json* node, std::string file,
               std::string path, std::shared_ptr<Usage> usage);
  // Marks `key` as read; returns its value or nullptr when absent.
  const nlohmann::json* take(const std::string& key);
  double checked_number(const nlohmann::json& v, const std::string& path, double min_value,
                        double max_value, const std::string& unit) const;
  void check_all_read(const nlohmann::json& object, const std::string& path) const;

  std::shared_ptr<const nlohmann::json> doc_;  // keeps the document alive for node_
  const nlohmann::json* node_;
  std::string file_;
  std::string path_;
  std::shared_ptr<Usage> usage_;
};

// Values of a flat parameter object, by ParamSpec name, defaults filled in.
using ParamValues = std::map<std::string, double>;

// Reads an object whose every key must be one of `specs` (anything else is an
// unknown key), range-checked by the specs, then finish()es it.
ParamValues read_param_set(ConfigReader reader, const ParamSpecList& specs);

}  // namespace walker
