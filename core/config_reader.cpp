#include "core/config_reader.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "core/number_format.hpp"

namespace walker {
namespace {

using nlohmann::json;

std::string join_path(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

std::string index_path(const std::string& prefix, std::size_t i) {
  return prefix + "[" + std::to_string(i) + "]";
}

// "string \"nan\"", "boolean true", "array of 3 values": what was found instead, kept short.
// Containers are described by their size, never dumped: a dump recurses as deep as the value.
template <class Json>
std::string excerpt_bounded(const Json& v, std::size_t max_chars) {
  if (v.is_array()) return "array of " + std::to_string(v.size()) + (v.size() == 1 ? " value" : " values");
  if (v.is_object()) return "object of " + std::to_string(v.size()) + (v.size() == 1 ? " key" : " keys");
  std::string text;
  if (v.is_string()) {
    const std::string& s = v.template get_ref<const std::string&>();
    text = Json(s.size() > max_chars ? s.substr(0, max_chars) : s).dump(-1, ' ', false, json::error_handler_t::replace);
  } else {
    text = v.dump(-1, ' ', false, json::error_handler_t::replace);
  }
  if (text.size() > max_chars) text = text.substr(0, max_chars > 3 ? max_chars - 3 : 0) + "...";
  return text;
}

template <class Json>
std::string describe_bounded(const Json& v, std::size_t max_chars) {
  if (v.is_structured()) return excerpt_bounded(v, max_chars);
  return std::string(v.type_name()) + " " + excerpt_bounded(v, max_chars);
}

std::string describe(const json& v) { return describe_bounded(v, 40); }

// Builds the document like nlohmann's own parser, but knows the JSON path at every
// event, so errors (syntax, 1e999 overflow, duplicate key) can say where they are.
class PathTrackingBuilder : public nlohmann::json_sax<json> {
 public:
  PathTrackingBuilder(const std::string& text, const std::string& file) : text_(text), file_(file) {}
  json result;

  bool null() override { return place(nullptr); }
  bool boolean(bool v) override { return place(v); }
  bool number_integer(number_integer_t v) override { return place(v); }
  bool number_unsigned(number_unsigned_t v) override { return place(v); }
  bool number_float(number_float_t v, const string_t&) override { return place(v); }
  bool string(string_t& v) override { return place(v); }
  bool binary(binary_t&) override { return fail_here("binary values are not JSON"); }

  bool start_object(std::size_t) override { return open(json::object()); }
  bool start_array(std::size_t) override { return open(json::array()); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }

  bool key(string_t& k) override {
    if (stack_.back().node->contains(k))
      throw ConfigError(file_, join_path(stack_.back().path, k), "duplicate key");
    pending_key_ = k;
    return true;
  }

  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception& ex) override {
    // nlohmann's messages start with a tag, "[json.exception.parse_error.101] ".
    std::string what = ex.what();
    const auto tag_end = what.find("] ");
    if (tag_end != std::string::npos) what = what.substr(tag_end + 2);
    if (ex.id != 406)  // a syntax error; the message already says "at line L, column C"
      throw ConfigError(file_, current_path(), "JSON " + what);
    // 406: a number that overflows to infinity (1e999). `position` counts the
    // characters read up to the end of the number; locate where it starts.
    const std::size_t start = position >= last_token.size() ? position - last_token.size() : 0;
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < start && i < text_.size(); ++i) {
      if (text_[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    throw ConfigError(file_, current_path(),
                      "non-finite number " + last_token + " at line " + std::to_string(line) + ", column " +
                          std::to_string(column));
  }

 private:
  struct Frame {
    json* node;
    std::string path;
  };

  std::string current_path() const {
    if (stack_.empty()) return "";
    const Frame& top = stack_.back();
    if (top.node->is_array()) return index_path(top.path, top.node->size());
    return join_path(top.path, pending_key_);
  }

  // Puts a value where the parser is; returns where it went. Pointers to open
  // containers stay valid: only the innermost open container is ever modified.
  json* insert(json&& v) {
    if (stack_.empty()) {
      result = std::move(v);
      return &result;
    }
    json& parent = *stack_.back().node;
    if (parent.is_array()) {
      parent.push_back(std::move(v));
      return &parent.back();
    }
    return &(parent[pending_key_] = std::move(v));
  }

  bool place(json v) {
    insert(std::move(v));
    return true;
  }

  bool open(json container) {
    const std::string path = current_path();
    if (stack_.size() >= static_cast<std::size_t>(kMaxJsonDepth))
      throw ConfigError(file_, path, "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels (arrays and objects)");
    stack_.push_back({insert(std::move(container)), path});
    return true;
  }

  bool close() {
    stack_.pop_back();
    return true;
  }

  bool fail_here(const std::string& message) { throw ConfigError(file_, current_path(), message); }

  const std::string& text_;
  const std::string& file_;
  std::vector<Frame> stack_;
  std::string pending_key_;
};

const json& empty_object() {
  static const json kEmpty = json::object();
  return kEmpty;
}

}  // namespace

ConfigError::ConfigError(std::string file, std::string json_path, const std::string& message)
    : std::runtime_error(file + ": " + (json_path.empty() ? "" : json_path + ": ") + message),
      file_(std::move(file)),
      json_path_(std::move(json_path)) {}

json parse_json_text(const std::string& text, const std::string& file) {
  PathTrackingBuilder builder(text, file);
  json::sax_parse(text, &builder);
  return std::move(builder.result);
}

nlohmann::ordered_json::parser_callback_t json_depth_limit(const std::string& file) {
  return [file](int depth, nlohmann::ordered_json::parse_event_t event, nlohmann::ordered_json&) {
    if (depth >= kMaxJsonDepth && (event == nlohmann::ordered_json::parse_event_t::object_start ||
                                   event == nlohmann::ordered_json::parse_event_t::array_start))
      throw std::runtime_error(file + ": nested deeper than " + std::to_string(kMaxJsonDepth) + " levels (arrays and objects)");
    return true;
  };
}

std::string json_excerpt(const nlohmann::json& v, std::size_t max_chars) { return excerpt_bounded(v, max_chars); }
std::string describe_json_value(const nlohmann::json& v, std::size_t max_chars) { return describe_bounded(v, max_chars); }
std::string describe_json_value(const nlohmann::ordered_json& v, std::size_t max_chars) {
  return describe_bounded(v, max_chars);
}

json load_json_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw ConfigError(path, "", "no such file");
  if (std::filesystem::is_directory(path, ec)) throw ConfigError(path, "", "is a directory, not a JSON file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, "", "cannot open file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError(path, "", "read error");
  return parse_json_text(text.str(), path);
}

// --- ConfigReader

struct ConfigReader::Usage {
  std::map<std::string, std::set<std::string>> asked;  // object path -> keys asked for there
  std::set<std::string> descended;                     // paths read as objects or object arrays
};

ConfigReader ConfigReader::from_file(const std::string& path) { return ConfigReader(load_json_file(path), path); }

ConfigReader::ConfigReader(json doc, std::string file) {
  if (!doc.is_object()) throw ConfigError(file, "", "expected a JSON object at the top level, got " + describe(doc));
  doc_ = std::make_shared<const json>(std::move(doc));
  node_ = doc_.get();
  file_ = std::move(file);
  usage_ = std::make_shared<Usage>();
}

ConfigReader::ConfigReader(std::shared_ptr<const json> doc, const json* node, std::string file, std::string path,
                           std::shared_ptr<Usage> usage)
    : doc_(std::move(doc)), node_(node), file_(std::move(file)), path_(std::move(path)), usage_(std::move(usage)) {}

std::string ConfigReader::path_of(const std::string& key) const { return join_path(path_, key); }

void ConfigReader::fail(const std::string& key, const std::string& message) const {
  throw ConfigError(file_, path_of(key), message);
}

bool ConfigReader::has(const std::string& key) const { return node_->contains(key); }

void ConfigReader::allow(const std::vector<std::string>& keys) {
  for (const auto& k : keys) usage_->asked[path_].insert(k);
}

void ConfigReader::require(const std::string& key) const {
  if (!has(key)) fail(key, "missing required key");
}

const json* ConfigReader::take(const std::string& key) {
  usage_->asked[path_].insert(key);
  const auto it = node_->find(key);
  return it == node_->end() ? nullptr : &*it;
}

double ConfigReader::checked_number(const json& v, const std::string& path, double min_value, double max_value,
                                    const std::string& unit) const {
  if (!v.is_number()) throw ConfigError(file_, path, "expected a number, got " + describe(v));
  const double x = v.get<double>();
  // A parsed file cannot hold NaN or inf (the parser rejects 1e999), but a document
  // built in code can.
  if (!std::isfinite(x)) throw ConfigError(file_, path, "non-finite number " + shortest_text(x));
  if (x < min_value || x > max_value) {
    throw ConfigError(file_, path,
                      "value " + shortest_text(x) + " is out of range [" + shortest_text(min_value) + ", " +
                          shortest_text(max_value) + "]" + (unit.empty() ? "" : " " + unit));
  }
  return x;
}

double ConfigReader::number(const std::string& key, double default_value, double min_value, double max_value) {
  const json* v = take(key);
  return v ? checked_number(*v, path_of(key), min_value, max_value, "") : default_value;
}

double ConfigReader::number(const ParamSpec& spec) {
  const json* v = take(spec.name);
  return v ? checked_number(*v, path_of(spec.name), spec.min_value, spec.max_value, spec.unit) : spec.default_value;
}

int ConfigReader::integer(const std::string& key, int default_value, int min_value, int max_value) {
  const json* v = take(key);
  if (!v) return default_value;
  const double x = checked_number(*v, path_of(key), min_value, max_value, "");
  if (std::floor(x) != x) fail(key, "expected a whole number, got " + shortest_text(x));
  return static_cast<int>(x);
}

bool ConfigReader::boolean(const std::string& key, bool default_value) {
  const json* v = take(key);
  if (!v) return default_value;
  if (!v->is_boolean()) fail(key, "expected true or false, got " + describe(*v));
  return v->get<bool>();
}

std::string ConfigReader::string(const std::string& key, const std::string& default_value,
                                 const std::vector<std::string>& allowed) {
  const json* v = take(key);
  if (!v) return default_value;
  if (!v->is_string()) fail(key, "expected a string, got " + describe(*v));
  std::string s = v->get<std::string>();
  if (allowed.empty()) return s;
  for (const auto& a : allowed)
    if (a == s) return s;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  fail(key, "\"" + s + "\" is not one of: " + list);
}

std::vector<double> ConfigReader::numbers(const std::string& key, const std::vector<double>& default_value,
                                          double min_value, double max_value) {
  const json* v = take(key);
  if (!v) return default_value;
  if (!v->is_array()) fail(key, "expected an array of numbers, got " + describe(*v));
  std::vector<double> out;
  for (std::size_t i = 0; i < v->size(); ++i)
    out.push_back(checked_number((*v)[i], index_path(path_of(key), i), min_value, max_value, ""));
  return out;
}

std::vector<std::string> ConfigReader::strings(const std::string& key, const std::vector<std::string>& default_value) {
  const json* v = take(key);
  if (!v) return default_value;
  if (!v->is_array()) fail(key, "expected an array of strings, got " + describe(*v));
  std::vector<std::string> out;
  for (std::size_t i = 0; i < v->size(); ++i) {
    if (!(*v)[i].is_string())
      throw ConfigError(file_, index_path(path_of(key), i), "expected a string, got " + describe((*v)[i]));
    out.push_back((*v)[i].get<std::string>());
  }
  return out;
}

ConfigReader ConfigReader::child(const std::string& key) {
  const json* v = take(key);
  const std::string path = path_of(key);
  usage_->descended.insert(path);
  if (v && !v->is_object()) fail(key, "expected an object, got " + describe(*v));
  return ConfigReader(doc_, v ? v : &empty_object(), file_, path, usage_);
}

std::vector<ConfigReader> ConfigReader::children(const std::string& key) {
  const json* v = take(key);
  const std::string path = path_of(key);
  usage_->descended.insert(path);
  std::vector<ConfigReader> out;
  if (!v) return out;
  if (!v->is_array()) fail(key, "expected an array of objects, got " + describe(*v));
  for (std::size_t i = 0; i < v->size(); ++i) {
    const json& element = (*v)[i];
    const std::string element_path = index_path(path, i);
    if (!element.is_object()) throw ConfigError(file_, element_path, "expected an object, got " + describe(element));
    out.push_back(ConfigReader(doc_, &element, file_, element_path, usage_));
  }
  return out;
}

void ConfigReader::finish() const { check_all_read(*node_, path_); }

void ConfigReader::check_all_read(const json& object, const std::string& path) const {
  static const std::set<std::string> kNone;
  const auto asked_it = usage_->asked.find(path);
  const std::set<std::string>& asked = asked_it == usage_->asked.end() ? kNone : asked_it->second;
  for (const auto& [key, value] : object.items()) {
    const std::string full = join_path(path, key);
    if (!asked.count(key)) {
      std::string expected;
      for (const auto& k : asked) expected += (expected.empty() ? "" : ", ") + k;
      throw ConfigError(file_, full,
                        "unknown key" + (expected.empty() ? std::string(" (no keys are read here)")
                                                          : " (expected one of: " + expected + ")"));
    }
    // Only recurse where a child reader was handed out; values read as numbers,
    // strings or number arrays were checked whole.
    if (!usage_->descended.count(full)) continue;
    if (value.is_object()) check_all_read(value, full);
    if (value.is_array())
      for (std::size_t i = 0; i < value.size(); ++i)
        if (value[i].is_object()) check_all_read(value[i], index_path(full, i));
  }
}

ParamValues read_param_set(ConfigReader reader, const ParamSpecList& specs) {
  ParamValues values;
  for (const auto& spec : specs) values[spec.name] = reader.number(spec);
  reader.finish();
  return values;
}

}  // namespace walker
