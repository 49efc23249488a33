#pragma once
// A JSON Lines checkpoint, so a killed sweep can resume without redoing rows.
//
//   {"checkpoint":"walker-search","version":3,"spec_hash":"9f3c...",
//    "identity":{"build":"0.1.0+4bfafcc","gait":"1f2e...","jobs":"77aa...",...},
//    "rows":156,"command":["reproduce","--quick"],"shard":"2/3","check":"5a1e..."}   <- header
// ("command" and "shard" are informative, for walker merge; "rows" must be this run's row count)
//   {"row_index":0,"params":{"B_ankle":0.5},"result":{"detail":..,"score":..,"status":"ok"},"wall_s":0.8,"check":"c0de..."}
//   ...one line per finished row, in completion order
//
// Every line ends with its integrity check, "check": 16 hex digits of FNV-1a 64 over the line's
// text before it (the same object without "check") - for a record, keyed by the run: the hash of
// "<spec hash>\n<text>", and the spec hash covers the run identity. A line edited by hand
// (a walk time, a status) or copied from another run's checkpoint fails its check and is refused,
// naming the file and line; it is not a signature (anyone can recompute it), it catches edits
// and mix-ups, not forgery.
//
// Each line is written with a single write() and no user-space buffering, so a
// killed process leaves at most a truncated final line; the loader ignores that
// line with a warning and the row is redone. (write() reaches the kernel, which
// survives a kill -9; a power cut may still lose the last lines - also harmless,
// they are redone.) "result" is to_json(Evaluation) (evaluator.hpp): a
// non-finite score is null plus "score_status".
// Doubles round-trip exactly (shortest round-trip formatting), so resumed
// results are bit-identical to the original ones.
// One process per checkpoint file: the writer holds an exclusive lock (flock) on it from before
// it is read or truncated until the run ends; a second process is refused, naming the file.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "search/evaluator.hpp"

namespace walker {

// 16 hex digits (FNV-1a 64) of spec.dump(). nlohmann::json sorts object keys, so
// equal specs give equal hashes whatever order their keys were set in.
std::string spec_hash(const nlohmann::json& spec);

// What a run's results depend on, by part (build, gait, model, jobs, ...): each a hash or a
// version string. A checkpoint remembers it, and a resume with a different one is refused,
// naming the parts that differ.
using RunIdentity = std::map<std::string, std::string>;

// A caller's check of one loaded record (e.g. that the detail has every field its rows need);
// throws std::runtime_error saying what is wrong, and load_checkpoint adds the file and line.
using RecordCheck = std::function<void(std::size_t row_index, const Evaluation& result)>;

struct CheckpointContents {
  std::map<std::size_t, Evaluation> finished;  // by row index
  std::map<std::size_t, std::string> lines;    // each finished row's line as read, '\n' included
  std::vector<std::string> warnings;           // e.g. the truncated last line
  std::uint64_t valid_bytes = 0;               // length of the complete lines; appends go after it
};

// Reads `path`. Throws ConfigError (core/config_reader.hpp: an input error, exit 2) when
//  - the header fails its integrity check, or its "rows" is not rows->size(), or
//  - the header's identity differs from `identity` (the message names each differing part), or
//  - the header's spec hash differs from `expected_hash` (a different spec), or
//  - a complete line is not a valid record (corruption, not a kill): a field missing, a
//    row_index that is not a whole number >= 0, or a record `check` refuses, or
//  - `rows` is given and a record's params differ from rows[row_index], or
//  - a record fails its integrity check (edited, or another run's line).
// Each of these messages names the file (and the line). An unreadable file is a
// std::runtime_error.
// A file without any complete line (e.g. killed while writing the header) loads
// as empty. If a row index appears twice, the first record wins (with a warning).
CheckpointContents load_checkpoint(const std::string& path, const std::string& expected_hash,
                                   const std::vector<ParamRow>* rows = nullptr, const RunIdentity& identity = {},
                                   const RecordCheck& check = {});

// The header line of `path` as JSON (throws std::runtime_error when it has none or is not one).
nlohmann::json read_checkpoint_header(const std::string& path);

class CheckpointWriter {
 public:
  // Opens the checkpoint at `path` (creating an empty file when absent) and takes its lock,
  // writing nothing: call it before load_checkpoint, so that no other process writes the file
  // while it is read. Throws ConfigError (exit 2) naming the file when another process holds the
  // lock, or when the path is not a regular file (a link, a FIFO, a device: never opened for
  // writing); std::runtime_error for other I/O errors.
  static std::unique_ptr<CheckpointWriter> lock(const std::string& path);
  // A new checkpoint at `path` (replacing the file there once locked), header written; `extra`
  // (an object) adds header fields after the identity.
  static std::unique_ptr<CheckpointWriter> create(const std::string& path, const std::string& spec_hash,
                                                  const RunIdentity& identity = {},
                                                  const nlohmann::json& extra = nlohmann::json::object());
  // Continue the checkpoint at `path`: cut it to `valid_bytes` (from
  // load_checkpoint; drops a truncated final line so the next record starts on a
  // fresh line) and append after it. Writes the header if valid_bytes == 0.
  static std::unique_ptr<CheckpointWriter> resume(const std::string& path, const std::string& spec_hash,
                                                  std::uint64_t valid_bytes, const RunIdentity& identity = {},
                                                  const nlohmann::json& extra = nlohmann::json::object());
  // The same on a writer from lock(): start over (truncate, header), or continue after valid_bytes.
  void start_new(const std::string& spec_hash, const RunIdentity& identity = {},
                 const nlohmann::json& extra = nlohmann::json::object());
  void continue_after(std::uint64_t valid_bytes, const std::string& spec_hash, const RunIdentity& identity = {},
                      const nlohmann::json& extra = nlohmann::json::object());
  // Appends a record line made elsewhere (walker merge copies the shards' lines, whose checks
  // are keyed by the same spec hash); `line` includes the '\n'.
  void append_line(const std::string& line);
  ~CheckpointWriter();
  CheckpointWriter(const CheckpointWriter&) = delete;
  CheckpointWriter& operator=(const CheckpointWriter&) = delete;

  // Appends one record line. Thread-safe. Throws std::runtime_error on I/O errors.
  // wall_s: how long the evaluation took (informative, for scheduling studies; < 0 = not
  // written). It is no part of the result, which stays a pure function of the row.
  void append(std::size_t row_index, const ParamRow& params, const Evaluation& result, double wall_s = -1.0);

 private:
  CheckpointWriter(std::string path, int fd) : path_(std::move(path)), fd_(fd) {}
  void write_line(const std::string& line);  // line includes the '\n'

  std::string path_;
  int fd_;
  std::string spec_hash_;  // keys the records' checks
  std::mutex mutex_;
};

// One record line, '\n' included (what append() writes, its check keyed by spec_hash); exposed
// for tests and tools.
std::string checkpoint_record_line(std::size_t row_index, const ParamRow& params, const Evaluation& result,
                                   const std::string& spec_hash, double wall_s = -1.0);

}  // namespace walker
