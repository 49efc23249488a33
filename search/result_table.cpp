#include "search/result_table.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/build_info.hpp"
#include "core/config_reader.hpp"

namespace walker {
namespace {

using nlohmann::ordered_json;
namespace fs = std::filesystem;

[[noreturn]] void fail_write(const std::string& path, const std::string& what) {
  throw std::runtime_error("cannot write " + path + ": " + what);
}

std::string errno_text() { return std::strerror(errno); }

// Throws on the first NaN/inf, naming its JSON path ("rows[3].walk_time_s").
void check_finite(const ordered_json& v, const std::string& path) {
  if (v.is_number_float() && !std::isfinite(v.get<double>())) {
    throw std::invalid_argument("non-finite number at " + (path.empty() ? std::string("top level") : path) +
                                ": JSON cannot hold it; write it with put_number()");
  }
  if (v.is_object())
    for (const auto& [key, child] : v.items()) check_finite(child, path.empty() ? key : path + "." + key);
  if (v.is_array())
    for (std::size_t i = 0; i < v.size(); ++i) check_finite(v[i], path + "[" + std::to_string(i) + "]");
}

template <typename Json>
void put_number_into(Json& row, const std::string& key, double v) {
  if (const char* status = nonfinite_status(v)) {
    row[key] = nullptr;
    row[key + "_status"] = status;
  } else {
    row[key] = v;
  }
}

}  // namespace

// --- context

RunContext make_run_context(const nlohmann::json& config, const nlohmann::json& physics, std::uint64_t seed,
                            int threads) {
  RunContext c;
  c.version = build_info::version;
  c.git_commit = build_info::git_commit;
  c.build_type = build_info::build_type;
  c.compiler = build_info::compiler;
  c.date_utc = utc_now_iso8601();
  c.threads = threads;
  c.physics = physics;
  c.seed = seed;
  c.config_hash = config_hash(config);
  return c;
}

ordered_json make_context(const RunContext& c) {
  ordered_json j;
  j["program"] = c.program;
  j["version"] = c.version;
  j["git_commit"] = c.git_commit;
  j["build_type"] = c.build_type;
  j["compiler"] = c.compiler;
  j["date_utc"] = c.date_utc;
  j["threads"] = c.threads;
  j["physics"] = c.physics;
  j["seed"] = c.seed;
  j["config_hash"] = c.config_hash;
  if (!c.identity.empty()) {
    ordered_json id;
    for (const auto& [part, value] : c.identity) id[part] = value;
    j["identity"] = id;
  }
  return j;
}

ordered_json new_result_table(const RunContext& context) {
  ordered_json table;
  table["context"] = make_context(context);
  return table;
}

std::string config_hash(const nlohmann::json& config) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a_64(config.dump())));
  return hex;
}

std::string utc_now_iso8601() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buf;
}

// --- non-finite numbers

const char* nonfinite_status(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return nullptr;
}

ordered_json number_or_null(double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr); }

void put_number(ordered_json& row, const std::string& key, double v) { put_number_into(row, key, v); }
void put_number(nlohmann::json& row, const std::string& key, double v) { put_number_into(row, key, v); }

template <typename Json>
double get_number_from(const Json& row, const std::string& key) {
  const auto it = row.find(key);
  if (it == row.end()) throw std::runtime_error("no key \"" + key + "\"");
  if (it->is_number()) return it->template get<double>();
  if (!it->is_null()) throw std::runtime_error("\"" + key + "\" is not a number");
  const auto status = row.find(key + "_status");
  if (status == row.end() || !status->is_string())
    throw std::runtime_error("\"" + key + "\" is null without a \"" + key + "_status\"");
  const std::string s = status->template get<std::string>();
  if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  throw std::runtime_error("\"" + key + "_status\" is \"" + s + "\", not nan, inf or -inf");
}

double get_number(const ordered_json& row, const std::string& key) { return get_number_from(row, key); }
double get_number(const nlohmann::json& row, const std::string& key) { return get_number_from(row, key); }

// --- files

void write_json_atomic(const std::string& path, const ordered_json& doc) {
  check_finite(doc, "");
  std::string text;
  try {
    text = doc.dump(2) + "\n";
  } catch (const nlohmann::json::exception& e) {  // e.g. a string that is not UTF-8
    fail_write(path, e.what());
  }
  write_text_atomic(path, text);
}

void write_result_table(const std::string& path, const ordered_json& table) {
  if (!table.is_object() || table.empty() || table.begin().key() != "context")
    throw std::invalid_argument("result table for " + path + " must be an object whose first key is \"context\"");
  write_json_atomic(path, table);
}

ordered_json read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path + ": " + errno_text());
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return ordered_json::parse(text.str(), json_depth_limit(path));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}


}  // namespace walker
