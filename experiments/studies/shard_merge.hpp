#pragma once
// walker merge: the checkpoints of a job array's shards (--shard K/N) joined into the one
// checkpoint a local run would have made, then that run resumed from it, so it writes the
// same tables and report (byte for byte in the rows) without running a trial again.
#include <string>
#include <vector>

namespace walker {

struct MergePlan {
  std::vector<std::string> command;  // "reproduce", "--quick", ..., "--out", DIR, "--resume"
  std::string checkpoint;            // the merged checkpoint, in DIR
  bool created_out = false;          // DIR was made by the merge
  int shards = 0;
  std::size_t trials = 0;
};

// Checks that `paths` are the shards 1..N of one run (same spec hash, identity, settings,
// this build) with every trial of every slice present, writes the merged checkpoint into
// out_dir (created when its parent exists) and returns the command that finishes the run.
// An out_dir that holds a result already (*.json, *.md) is refused unless `force`: the
// finishing run would replace it. Throws ConfigError naming the file (a shard of another run, a
// foreign, corrupt or edited file) or UsageError (missing shards or trials, a shard given twice,
// a bad --out): exit 2, with nothing written.
MergePlan merge_shard_checkpoints(const std::vector<std::string>& paths, const std::string& out_dir, bool force = false);

// Removes what a merge wrote (the merged checkpoint, the fragile rows' one, DIR when the merge
// made it and it is empty again): after the finishing run failed, so that the retry starts clean.
void discard_merge_outputs(const MergePlan& plan);

// The shard's command with --shard dropped, --out set to out_dir, --force dropped and
// --resume added (once).
std::vector<std::string> finishing_command(const std::vector<std::string>& shard_command, const std::string& out_dir);

}  // namespace walker
