#pragma once
// MPI beneath parallel_evaluate (optional build: -DWALKER_MPI=ON). Under
// `mpirun -n N walker <command> ...` every rank runs the same command, so every rank
// builds the same job lists in the same order and reaches the same parallel_evaluate
// calls. Each such call is then collective: rank 0 hands out row indices one at a time
// (dynamic scheduling: trials vary from a fall after 1 s to a full walk) to its own threads
// and to the other ranks' threads (--threads on each rank), which send the results back; then rank 0 sends the
// complete results to every rank, so everything after the call stays identical. Only rank 0
// calls on_result (checkpoint lines, progress) and writes files (core/output_rank.hpp).
// Results are those of the local run, bit for bit: each is a pure function of its row, and
// JSON carries doubles exactly.
//
// Without WALKER_MPI, or with one rank, all of this is inactive and parallel_evaluate runs
// the local OpenMP loop as before.
#include <cstddef>
#include <string>
#include <vector>

#include "search/parallel_evaluate.hpp"

namespace walker {

// Starts MPI when built with it (first thing in main); on worker ranks it silences stdout
// and stderr (rank 0 speaks for the run) and turns off file writing.
void distributed_init(int* argc, char*** argv);
void distributed_finalize();
// Ends every rank at once (MPI_Abort) with `code`; without MPI, std::exit(code).
[[noreturn]] void distributed_abort(int code);
// A worker rank that must report an error: its stderr back (see distributed_init).
void distributed_restore_stderr();

int process_rank();   // 0 without MPI
int process_count();  // 1 without MPI
bool distributed_active();  // built with MPI and more than one rank
bool built_with_mpi();

// True while this thread runs a row (on a worker rank): a parallel_evaluate called from
// inside a row runs locally, never as a second collective call.
bool inside_distributed_row();

// The collective parallel_evaluate (see above). `indices` counts on rank 0 only; the others
// pass whatever they have. Throws Interrupted on every rank after a Ctrl-C on rank 0, and
// std::runtime_error when rank 0's callback failed (on rank 0 the callback's exception).
std::vector<Evaluation> distributed_evaluate(const std::vector<ParamRow>& rows, const std::vector<std::size_t>& indices,
                                             const EvaluateFn& fn, const ParallelOptions& options);

// Rank 0's `text` to every rank (a no-op when not distributed).
void share_from_rank0(std::string& text);

}  // namespace walker
