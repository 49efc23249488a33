#pragma once
// Result tables: JSON files that say how they were made and that a killed run can
// never leave half-written.
//
// A table is an nlohmann::ordered_json object whose first key is "context":
//   ordered_json table = new_result_table(make_run_context(config, to_json(physics), seed, threads));
//   table["rows"].push_back(row);
//   write_result_table("results/sweep.json", table);
//
// Non-finite numbers. JSON has no NaN or infinity (nlohmann would silently write
// null). Convention: a non-finite value is written as null, and a sibling key
// "<key>_status" says which it was: "nan", "inf" or "-inf". A finite value has no
// sibling. put_number() writes this form and get_number() reads it back:
//   {"walk_time_s": null, "walk_time_s_status": "nan", "distance_m": 1.25}
// write_json_atomic() refuses a document holding a raw NaN/inf, so the convention
// cannot be skipped by accident.
//
// Doubles round-trip: nlohmann writes the shortest text that parses back to the
// same double (tested in tests/search/test_result_table.cpp).
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "core/atomic_file.hpp"
#include "core/fingerprint.hpp"

namespace walker {

// What made a result table; it becomes the table's leading "context" block.
struct RunContext {
  std::string program = "walker";
  std::string version;      // build_info::version
  std::string git_commit;   // build_info::git_commit (12 hex digits, or "unknown")
  std::string build_type;   // "Release", "Debug", ...
  std::string compiler;     // e.g. "GNU 12.2.0"
  std::string date_utc;     // ISO-8601 UTC, "2024-05-01T12:34:56Z"
  int threads = 1;          // worker threads the run used
  nlohmann::json physics;   // physics settings as the simulator describes them
  std::uint64_t seed = 0;
  std::string config_hash;  // config_hash(config)
  // What the results depend on, by part (build, gait, model, jobs...: experiments/studies/run_identity.hpp);
  // the same parts a checkpoint is keyed on. Empty for tables that depend on nothing else.
  std::map<std::string, std::string> identity;
};

// Build facts from build_info, the date now, and the hash of `config`.
RunContext make_run_context(const nlohmann::json& config, const nlohmann::json& physics, std::uint64_t seed,
                            int threads);

// The context block, keys in the order of RunContext's fields.
nlohmann::ordered_json make_context(const RunContext& context);

// {"context": {...}}: an empty table with the context first; add rows after it.
nlohmann::ordered_json new_result_table(const RunContext& context);


// The config's fingerprint: fnv1a_64(config.dump()) as 16 lowercase hex digits.
// nlohmann::json keeps object keys sorted and dump() has no whitespace, so key
// order, indentation and number spelling in the file (1.0 vs 1.00) do not change
// it; any change of a value does. Stable for a given nlohmann version (3.11.x).
std::string config_hash(const nlohmann::json& config);

// "2024-05-01T12:34:56Z" for now.
std::string utc_now_iso8601();

// The value itself, or null when not finite (see the convention above).
nlohmann::ordered_json number_or_null(double v);
// "nan", "inf" or "-inf"; nullptr for a finite value.
const char* nonfinite_status(double v);
// row[key] = v, plus row[key + "_status"] when v is not finite.
void put_number(nlohmann::ordered_json& row, const std::string& key, double v);
void put_number(nlohmann::json& row, const std::string& key, double v);
// Reads what put_number wrote: the number, or NaN/±inf from the status.
// Throws std::runtime_error when the key is missing, not a number, or null
// without a status.
double get_number(const nlohmann::ordered_json& row, const std::string& key);
double get_number(const nlohmann::json& row, const std::string& key);

// doc.dump(2) written atomically (write_text_atomic, core/atomic_file.hpp). Throws std::invalid_argument, naming the JSON
// path, if the document holds a NaN or infinity (use put_number).
void write_json_atomic(const std::string& path, const nlohmann::ordered_json& doc);

// write_json_atomic, after checking that `table` is an object whose first key is
// "context" (throws std::invalid_argument otherwise).
void write_result_table(const std::string& path, const nlohmann::ordered_json& table);

// Parses a JSON file, keeping key order; throws std::runtime_error naming the path
// when it is missing, not valid JSON or nested deeper than kMaxJsonDepth.
nlohmann::ordered_json read_json_file(const std::string& path);

}  // namespace walker
