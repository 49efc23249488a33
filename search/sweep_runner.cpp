#include "search/sweep_runner.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <stdexcept>

#include "search/checkpoint.hpp"
#include "search/distributed.hpp"
#include "search/invocation.hpp"

namespace walker {
namespace {

// Size of the file, or -1 when it does not exist.
long long file_size(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return -1;
  return static_cast<long long>(st.st_size);
}

}  // namespace

std::string run_spec_hash(const nlohmann::json& spec, const std::vector<ParamRow>& rows, const RunIdentity& identity) {
  nlohmann::json rows_json = nlohmann::json::array();
  for (const ParamRow& r : rows) {
    nlohmann::json pairs = nlohmann::json::array();  // array keeps the row's order in the hash
    for (const auto& [name, value] : r.values) pairs.push_back({name, value});
    rows_json.push_back(std::move(pairs));
  }
  nlohmann::json id = nlohmann::json::object();
  for (const auto& [part, value] : identity) id[part] = value;
  if (identity.empty()) return spec_hash({{"spec", spec}, {"rows", rows_json}});
  return spec_hash({{"spec", spec}, {"rows", rows_json}, {"identity", id}});
}

RunResult run_rows(const std::vector<ParamRow>& rows, const EvaluateFn& fn, const RunOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string& path = options.checkpoint_path;
  if (options.resume && path.empty()) throw std::invalid_argument("resume needs a checkpoint path");
  if (options.shard.active() && path.empty()) throw std::invalid_argument("a shard needs a checkpoint path");

  RunResult out;
  out.results.resize(rows.size());
  std::vector<bool> have(rows.size(), false);
  std::unique_ptr<CheckpointWriter> writer;
  // Under MPI only rank 0 keeps the checkpoint; the others get its results at the end.
  const bool worker_rank = distributed_active() && process_rank() > 0;

  if (!path.empty() && !worker_rank) {
    const std::string hash = run_spec_hash(options.spec, rows, options.identity);
    const long long size = file_size(path);
    // For walker merge: how many rows in all, what made them, which slice this is.
    nlohmann::json extra = {{"rows", rows.size()}, {"command", invocation()}};
    if (options.shard.active()) extra["shard"] = options.shard.text();
    if (options.resume && size >= 0) {
      // The lock first: the file must not change under the reader, nor be resumed twice at once.
      writer = CheckpointWriter::lock(path);
      CheckpointContents loaded = load_checkpoint(path, hash, &rows, options.identity, options.check_record);
      out.warnings = std::move(loaded.warnings);
      for (auto& [index, e] : loaded.finished) {
        if (options.redo_errors && is_error(e)) continue;
        out.results[index] = std::move(e);
        have[index] = true;
        ++out.resumed;
      }
      writer->continue_after(loaded.valid_bytes, hash, options.identity, extra);
    } else {
      if (size > 0 && !options.overwrite)
        throw std::runtime_error("checkpoint '" + path +
                                 "' already exists; resume it, allow overwriting, or choose another path");
      writer = CheckpointWriter::create(path, hash, options.identity, extra);
    }
  }

  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (!have[i] && in_shard(i, options.shard)) pending.push_back(i);

  ParallelOptions popt;
  popt.threads = options.threads;
  if (writer || options.progress) {
    // Captured by value: the callback runs after this block has ended.
    const std::size_t resumed = out.resumed;
    popt.on_result = [&, resumed](std::size_t index, const Evaluation& e, std::size_t done, std::size_t) {
      // Serialised by parallel_evaluate. Checkpoint first: a progress callback
      // that throws must not lose a finished row.
      if (writer) writer->append(index, rows[index], e, current_row_wall_s());
      if (options.progress) options.progress(index, e, resumed + done, rows.size());
    };
  }
  std::vector<Evaluation> fresh = parallel_evaluate(rows, pending, fn, popt);
  if (!worker_rank) {
    for (std::size_t k = 0; k < pending.size(); ++k) out.results[pending[k]] = std::move(fresh[k]);
    out.evaluated = pending.size();
  }
  if (distributed_active()) {
    // Rank 0 holds the resumed rows too: every rank continues from the complete results.
    std::string all;
    if (!worker_rank) {
      nlohmann::json j = {{"evaluated", out.evaluated}, {"resumed", out.resumed}, {"results", nlohmann::json::array()}};
      for (const Evaluation& e : out.results) j["results"].push_back(to_json(e));
      all = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    }
    share_from_rank0(all);
    if (worker_rank) {
      const nlohmann::json j = nlohmann::json::parse(all);
      out.evaluated = j.at("evaluated").get<std::size_t>();
      out.resumed = j.at("resumed").get<std::size_t>();
      for (std::size_t i = 0; i < rows.size(); ++i) out.results[i] = evaluation_from_json(j.at("results").at(i));
    }
  }
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (options.shard.active()) {
    ShardDone done;
    done.shard = options.shard;
    done.checkpoint = path;
    done.evaluated = out.evaluated;
    for (std::size_t i = 0; i < rows.size(); ++i) done.slice_rows += in_shard(i, options.shard) ? 1 : 0;
    done.resumed = done.slice_rows - std::min(done.slice_rows, out.evaluated);
    done.all_rows = rows.size();
    throw done;
  }
  return out;
}

}  // namespace walker
