#include "experiments/studies/shard_merge.hpp"

#include <filesystem>
#include <map>
#include <set>

#include "core/config_reader.hpp"
#include "core/output_folder.hpp"
#include "core/usage_error.hpp"
#include "experiments/studies/run_identity.hpp"
#include "search/checkpoint.hpp"
#include "search/shard.hpp"

namespace walker {
namespace fs = std::filesystem;

namespace {

// Whether args[i] is option `name` ("--name" or "--name=v"), and whether its value is the next word.
bool is_option(const std::string& a, const std::string& name, bool* value_follows) {
  const std::string o = "--" + name;
  if (a == o) {
    *value_follows = true;
    return true;
  }
  *value_follows = false;
  return a.rfind(o + "=", 0) == 0;
}

// The command without the options that may differ between shards (where to, how many
// threads, which slice, resume or not): what the shards must agree on.
std::vector<std::string> settings_of(const std::vector<std::string>& command) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < command.size(); ++i) {
    bool value = false;
    if (is_option(command[i], "shard", &value) || is_option(command[i], "out", &value) ||
        is_option(command[i], "threads", &value)) {
      if (value) ++i;
      continue;
    }
    if (command[i] == "--resume" || command[i] == "--force") continue;
    out.push_back(command[i]);
  }
  return out;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& a : v) s += (s.empty() ? "" : " ") + a;
  return s;
}

std::string some_indices(const std::vector<std::size_t>& v) {
  std::string s;
  for (std::size_t k = 0; k < v.size() && k < 10; ++k) s += (k ? ", " : "") + std::to_string(v[k]);
  if (v.size() > 10) s += ", ... (" + std::to_string(v.size()) + " in all)";
  return s;
}

struct ShardFile {
  std::string path;
  Shard shard;
  nlohmann::json header;
  RunIdentity identity;
};

}  // namespace

std::vector<std::string> finishing_command(const std::vector<std::string>& shard_command, const std::string& out_dir) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < shard_command.size(); ++i) {
    bool value = false;
    if (is_option(shard_command[i], "shard", &value) || is_option(shard_command[i], "out", &value)) {
      if (value) ++i;
      continue;
    }
    if (shard_command[i] == "--resume" || shard_command[i] == "--force") continue;
    out.push_back(shard_command[i]);
  }
  out.insert(out.end(), {"--out", out_dir, "--resume"});
  return out;
}

void discard_merge_outputs(const MergePlan& plan) {
  std::error_code ec;
  fs::remove(plan.checkpoint, ec);
  fs::remove(plan.checkpoint + ".fragile", ec);
  if (plan.created_out) fs::remove(fs::path(plan.checkpoint).parent_path(), ec);  // only when empty again
}

MergePlan merge_shard_checkpoints(const std::vector<std::string>& paths, const std::string& out_dir, bool force) {
  if (paths.empty()) throw UsageError("no shard checkpoints given (walker merge CHECKPOINTS... --out DIR)");
  std::vector<ShardFile> files;
  for (const auto& p : paths) {
    ShardFile f;
    f.path = p;
    try {
      f.header = read_checkpoint_header(p);
    } catch (const std::exception& e) {
      throw ConfigError(p, "", e.what());
    }
    if (!f.header.contains("shard") || !f.header["shard"].is_string())
      throw ConfigError(p, "shard", "not a shard's checkpoint (made without --shard K/N)");
    try {
      f.shard = parse_shard(f.header["shard"].get<std::string>());
    } catch (const std::invalid_argument& e) {
      throw ConfigError(p, "shard", e.what());
    }
    if (!f.header.contains("command") || !f.header["command"].is_array() || f.header["command"].empty() ||
        !f.header.contains("rows"))
      throw ConfigError(p, "command", "the header lacks the command or row count (a checkpoint of an older walker)");
    const nlohmann::json identity = f.header.value("identity", nlohmann::json::object());  // outlives the loop
    for (const auto& [part, v] : identity.items())
      f.identity[part] = v.is_string() ? v.get<std::string>() : v.dump();
    files.push_back(std::move(f));
  }

  // Every shard of one run: same spec, identity, settings, slice count; this build.
  const ShardFile& first = files.front();
  const std::vector<std::string> command = first.header["command"].get<std::vector<std::string>>();
  const std::string build = build_identity();
  if (first.identity.count("build") && first.identity.at("build") != build)
    throw ConfigError(first.path, "identity.build",
                      "made by walker " + first.identity.at("build") + ", this is walker " + build +
                          "; merge with the binary that ran the shards");
  std::map<int, const ShardFile*> by_index;
  for (const ShardFile& f : files) {
    const std::string what = "shard " + f.shard.text() + " and shard " + first.shard.text() + " ('" + first.path + "') ";
    if (f.shard.count != first.shard.count)
      throw ConfigError(f.path, "shard", what + "cut the run into different numbers of slices");
    std::string differs;
    for (const auto& [part, v] : first.identity) {
      auto it = f.identity.find(part);
      if (it == f.identity.end() || it->second != v) differs += (differs.empty() ? "" : ", ") + part;
    }
    for (const auto& [part, v] : f.identity)
      if (!first.identity.count(part)) differs += (differs.empty() ? "" : ", ") + part;
    if (!differs.empty()) throw ConfigError(f.path, "identity", what + "come from different runs: their " + differs + " differ");
    if (f.header.value("spec_hash", std::string()) != first.header.value("spec_hash", std::string()) ||
        f.header["rows"] != first.header["rows"])
      throw ConfigError(f.path, "spec_hash", what + "come from different specs or job lists");
    const auto a = settings_of(f.header["command"].get<std::vector<std::string>>()), b = settings_of(command);
    if (a != b)
      throw ConfigError(f.path, "command", what + "were run with different settings ('" + joined(a) + "' vs '" + joined(b) + "')");
    if (!by_index.emplace(f.shard.index, &f).second)
      throw UsageError("shard " + f.shard.text() + " given twice ('" + by_index[f.shard.index]->path + "' and '" + f.path + "')");
  }

  // Every trial of every slice, each where its slice says.
  const std::size_t rows = first.header["rows"].get<std::size_t>();
  const std::string hash = first.header.value("spec_hash", std::string());
  std::map<std::size_t, Evaluation> finished;
  std::map<std::size_t, std::string> lines;  // verbatim, in row order: their checks hold under the same hash
  std::string missing;
  for (int k = 1; k <= first.shard.count; ++k) {
    Shard s{k, first.shard.count};
    std::vector<std::size_t> lacking;
    auto it = by_index.find(k);
    std::map<std::size_t, Evaluation> got;
    if (it != by_index.end()) {
      CheckpointContents c;
      try {
        c = load_checkpoint(it->second->path, hash, nullptr, first.identity);
      } catch (const std::exception& e) {
        throw ConfigError(it->second->path, "", e.what());
      }
      for (auto& [i, e] : c.finished) {
        if (i >= rows || !in_shard(i, s))
          throw ConfigError(it->second->path, "row_index", "trial " + std::to_string(i) + " does not belong to shard " + s.text());
        got.emplace(i, std::move(e));
        lines.emplace(i, c.lines.at(i));
      }
    }
    for (std::size_t i = static_cast<std::size_t>(k - 1); i < rows; i += static_cast<std::size_t>(first.shard.count))
      if (!got.count(i)) lacking.push_back(i);
    if (it == by_index.end())
      missing += "\n  shard " + s.text() + " is missing (trials " + some_indices(lacking) + ")";
    else if (!lacking.empty())
      missing += "\n  shard " + s.text() + " ('" + it->second->path + "') lacks trials " + some_indices(lacking) +
                 ": finish it with its command and --resume";
    for (auto& [i, e] : got) finished.emplace(i, std::move(e));
  }
  if (!missing.empty()) throw UsageError("cannot merge: not every trial has run" + missing);

  const std::string name = unsharded_checkpoint_name(fs::path(first.path).filename().string());
  if (name.empty()) throw ConfigError(first.path, "", "not named like a shard's checkpoint (<name>.shard-K-of-N.jsonl)");
  MergePlan plan;
  plan.checkpoint = out_dir + "/" + name;
  require_out_folder(out_dir, "--out");
  std::error_code ec;
  plan.created_out = !fs::exists(out_dir, ec);
  if (!plan.created_out) {
    require_output_file(plan.checkpoint, "--out");
    require_output_file(plan.checkpoint + ".fragile", "--out");
    for (const std::string& ck : {plan.checkpoint, plan.checkpoint + ".fragile"})
      if (fs::exists(ck, ec) && fs::file_size(ck, ec) > 0)
        throw UsageError("--out: '" + ck + "' exists (a run in progress there?); remove it or merge into another folder");
    // The finishing run resumes the merged checkpoint, which skips its own check for earlier
    // results: the merge makes it, on every result file already in the folder.
    if (!force)
      for (const fs::directory_entry& e : fs::directory_iterator(out_dir, ec)) {
        const std::string ext = e.path().extension().string();
        if (ext == ".json" || ext == ".md")
          throw UsageError("--out: '" + e.path().string() + "' holds a result of an earlier run, which the merged run would "
                           "replace; add --force to replace it, or merge into another folder");
      }
  }
  make_out_folder(out_dir, "--out");
  nlohmann::json extra = {{"rows", rows}, {"command", command}, {"merged_from", paths}};
  try {
    auto writer = CheckpointWriter::create(plan.checkpoint, hash, first.identity, extra);
    for (const auto& [i, line] : lines) writer->append_line(line);
  } catch (...) {
    discard_merge_outputs(plan);
    throw;
  }
  plan.command = finishing_command(command, out_dir);
  plan.shards = first.shard.count;
  plan.trials = finished.size();
  return plan;
}

}  // namespace walker
