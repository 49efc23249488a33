#pragma once
// Job arrays: `--shard K/N` runs the K-th of N deterministic slices of a job list into a
// checkpoint of its own; `walker merge` joins the slices' checkpoints and finishes the run.
// The slices are round robin (row i belongs to shard i mod N + 1): the job lists are in spec
// order, so each slice gets a mix of long and short tables, not one table's rows.
#include <cstddef>
#include <string>

namespace walker {

struct Shard {
  int index = 0;  // 1..count
  int count = 0;  // 0 = not sharded
  bool active() const { return count > 0; }
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

// "K/N" with 1 <= K <= N <= 100000; throws std::invalid_argument saying what is wrong.
Shard parse_shard(const std::string& text);

bool in_shard(std::size_t row_index, const Shard& shard);

// "<dir>/reproduce.checkpoint.jsonl" -> "<dir>/reproduce.checkpoint.shard-2-of-3.jsonl"
std::string shard_checkpoint_path(const std::string& path, const Shard& shard);
// The inverse: the file name of the whole run's checkpoint ("" when `name` is not a shard's).
std::string unsharded_checkpoint_name(const std::string& name);

// Thrown by run_rows once a shard's slice is in its checkpoint: the command stops there
// (its tables need every slice) and main() says how to merge. Not a std::exception, so
// nothing on the way turns it into an error.
struct ShardDone {
  Shard shard;
  std::string checkpoint;
  std::size_t evaluated = 0, resumed = 0, slice_rows = 0, all_rows = 0;
};

}  // namespace walker
