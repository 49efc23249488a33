#pragma once
// Evaluate many rows on all cores (OpenMP), with results stored by row index so
// their order never depends on thread timing.
#include <cstddef>
#include <functional>
#include <vector>

#include "search/evaluator.hpp"

namespace walker {

// Called once per finished row with (row_index, result, done, total), where done
// counts the rows finished so far in this call (1..total).
// Thread-safety: it runs on the worker thread that finished the row, but calls
// are serialised (never two at once), so it need not be thread-safe itself.
// Calls come in completion order, which varies between runs: use it for progress
// bars and checkpoint lines, never for results. It blocks that worker while it
// runs, so keep it short. If it throws, the remaining rows are skipped and the
// exception is rethrown from parallel_evaluate once the workers have stopped.
using ResultCallback =
    std::function<void(std::size_t row_index, const Evaluation& result, std::size_t done, std::size_t total)>;

struct ParallelOptions {
  int threads = 0;            // 1..N; 0 = OpenMP default (OMP_NUM_THREADS or the core count)
  ResultCallback on_result;   // optional
};

// The status of a row a Ctrl-C left unfinished (search/interrupt.hpp); never checkpointed.
inline constexpr const char* kInterruptedStatus = "interrupted";

// After SIGINT/SIGTERM (search/interrupt.hpp) no further row starts; the rows in
// progress finish (and reach on_result), then Interrupted is thrown.
// results[k] is the evaluation of rows[k] (called as fn(rows[k], k)).
// An exception thrown by fn becomes {score NaN, status "error: <what>"} for that
// row; the other rows are unaffected.
std::vector<Evaluation> parallel_evaluate(const std::vector<ParamRow>& rows, const EvaluateFn& fn,
                                          const ParallelOptions& options = {});

// Only the rows named by `indices` (each < rows.size()); results[k] is the
// evaluation of rows[indices[k]], called as fn(rows[indices[k]], indices[k]).
std::vector<Evaluation> parallel_evaluate(const std::vector<ParamRow>& rows, const std::vector<std::size_t>& indices,
                                          const EvaluateFn& fn, const ParallelOptions& options = {});

// Inside an on_result call: the wall time of that row's evaluation in seconds (measured
// where it ran). Informative only (checkpoint lines, scheduling studies), never a result.
double current_row_wall_s();
void set_current_row_wall_s(double wall_s);  // for the MPI layer, before it calls on_result

// fn(row, row_index), with any exception turned into an "error: ..." Evaluation.
Evaluation evaluate_guarded(const EvaluateFn& fn, const ParamRow& row, std::size_t row_index) noexcept;

// The thread count to use for `threads` (0 = OpenMP default); throws
// std::invalid_argument when negative.
int resolve_thread_count(int threads);

}  // namespace walker
