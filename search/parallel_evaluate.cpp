#include "search/parallel_evaluate.hpp"

#include <omp.h>

#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <numeric>
#include <stdexcept>
#include <string>

#include "search/distributed.hpp"
#include "search/interrupt.hpp"

namespace walker {
namespace {
// Set just before each on_result call (calls are serialised, on the reporting thread).
thread_local double t_row_wall_s = -1.0;
}  // namespace

double current_row_wall_s() { return t_row_wall_s; }
void set_current_row_wall_s(double wall_s) { t_row_wall_s = wall_s; }

Evaluation evaluate_guarded(const EvaluateFn& fn, const ParamRow& row, std::size_t row_index) noexcept {
  // Building the error row may itself throw (bad_alloc); then there is nothing
  // sensible left to report, and terminate() is the honest outcome.
  try {
    return fn(row, row_index);
  } catch (const Interrupted&) {
    // A nested loop stopped: this row is unfinished, not failed (never checkpointed).
    Evaluation stopped;
    stopped.status = kInterruptedStatus;
    return stopped;
  } catch (const std::exception& e) {
    Evaluation err;
    err.status = std::string("error: ") + e.what();
    return err;
  } catch (...) {
    Evaluation err;
    err.status = "error: unknown exception";
    return err;
  }
}

int resolve_thread_count(int threads) {
  if (threads < 0) throw std::invalid_argument("thread count must be >= 0 (0 = OpenMP default), got " +
                                               std::to_string(threads));
  return threads == 0 ? omp_get_max_threads() : threads;
}

std::vector<Evaluation> parallel_evaluate(const std::vector<ParamRow>& rows, const std::vector<std::size_t>& indices,
                                          const EvaluateFn& fn, const ParallelOptions& options) {
  if (!fn) throw std::invalid_argument("parallel_evaluate: no evaluation function given");
  for (std::size_t i : indices)
    if (i >= rows.size())
      throw std::out_of_range("row index " + std::to_string(i) + " >= row count " + std::to_string(rows.size()));
  const int threads = resolve_thread_count(options.threads);
  // Under mpirun: the same call on every rank, spread over all of them (search/distributed.hpp),
  // unless we are inside a row already (a nested call) or inside an OpenMP loop of the caller's.
  if (distributed_active() && !inside_distributed_row() && !omp_in_parallel())
    return distributed_evaluate(rows, indices, fn, options);

  std::vector<Evaluation> results(indices.size());
  std::mutex callback_mutex;
  std::size_t done = 0;                   // guarded by callback_mutex
  std::exception_ptr callback_failure;    // guarded by callback_mutex
  std::atomic<bool> cancelled{false};
  const auto n = static_cast<std::ptrdiff_t>(indices.size());

  // dynamic,1: evaluation times vary a lot (a fall ends a trial early), so hand
  // out one row at a time. Each iteration writes only its own results[k].
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    if (cancelled.load()) continue;
    if (interrupt_requested()) {
      // Ctrl-C: hand out no more rows; the ones in progress finish and are reported.
      announce_interrupt();
      continue;
    }
    const std::size_t row_index = indices[static_cast<std::size_t>(k)];
    const auto started = std::chrono::steady_clock::now();
    results[static_cast<std::size_t>(k)] = evaluate_guarded(fn, rows[row_index], row_index);
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (!options.on_result || results[static_cast<std::size_t>(k)].status == kInterruptedStatus) continue;
    std::lock_guard<std::mutex> lock(callback_mutex);
    if (cancelled.load()) continue;
    try {
      t_row_wall_s = wall_s;
      options.on_result(row_index, results[static_cast<std::size_t>(k)], ++done, indices.size());
    } catch (...) {
      // An exception must not leave an OpenMP region; stop and rethrow below.
      callback_failure = std::current_exception();
      cancelled.store(true);
    }
  }
  if (callback_failure) std::rethrow_exception(callback_failure);
  if (interrupt_requested()) throw Interrupted{};
  return results;
}

std::vector<Evaluation> parallel_evaluate(const std::vector<ParamRow>& rows, const EvaluateFn& fn,
                                          const ParallelOptions& options) {
  std::vector<std::size_t> all(rows.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  return parallel_evaluate(rows, all, fn, options);
}

}  // namespace walker
