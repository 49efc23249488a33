#include "search/distributed.hpp"

#include <fcntl.h>
#include <sched.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "core/output_rank.hpp"
#include "search/interrupt.hpp"
#include "core/json_text.hpp"

#ifdef WALKER_MPI
#include <mpi.h>
#include <omp.h>
#endif

namespace walker {
namespace {
thread_local bool t_in_row = false;
int g_saved_stderr = -1;
}  // namespace

bool inside_distributed_row() { return t_in_row; }
void distributed_restore_stderr() {
  if (g_saved_stderr >= 0) ::dup2(g_saved_stderr, STDERR_FILENO);
}

#ifndef WALKER_MPI

void distributed_init(int*, char***) {}
void distributed_finalize() {}
void distributed_abort(int code) { std::exit(code); }
int process_rank() { return 0; }
int process_count() { return 1; }
bool distributed_active() { return false; }
bool built_with_mpi() { return false; }
std::vector<Evaluation> distributed_evaluate(const std::vector<ParamRow>&, const std::vector<std::size_t>&,
                                             const EvaluateFn&, const ParallelOptions&) {
  throw std::logic_error("distributed_evaluate: this walker is built without MPI (-DWALKER_MPI=ON)");
}
void share_from_rank0(std::string&) {}

#else

namespace {

int g_rank = 0, g_size = 1;
bool g_started = false;

// Tags of the protocol of one collective call.
constexpr int kHello = 1;    // worker -> 0: {threads, row count, CPUs it may run on}
constexpr int kRequest = 2;  // worker thread -> 0: {position or -1, wall_s, result JSON}
constexpr int kJob = 3;      // 0 -> worker thread: {position, row index} or {-1, -1} = stop
constexpr int kDone = 4;     // 0 -> worker: status byte + the results as JSON
constexpr int kShare = 5;    // 0 -> worker: share_from_rank0

constexpr char kStatusOk = 'k', kStatusInterrupted = 'i', kStatusFailed = 'f';

// Waits for a message without spinning a core (MPI_Recv busy-polls, which would steal a
// core from the trials on a node with ranks sharing cores); returns its source.
int wait_for(int source, int tag, MPI_Status* status) {
  int flag = 0;
  for (;;) {
    MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, status);
    if (flag) return status->MPI_SOURCE;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
}

std::string receive_text(int source, int tag, int* from = nullptr) {
  MPI_Status st;
  const int src = wait_for(source, tag, &st);
  int count = 0;
  MPI_Get_count(&st, MPI_CHAR, &count);
  std::string text(static_cast<std::size_t>(count), '\0');
  MPI_Recv(text.data(), count, MPI_CHAR, src, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  if (from) *from = src;
  return text;
}

void send_text(const std::string& text, int dest, int tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, dest, tag, MPI_COMM_WORLD);
}


// {position, wall_s} then the result's JSON.
std::string encode_result(std::int64_t position, double wall_s, const std::string& json) {
  std::string m(sizeof position + sizeof wall_s, '\0');
  std::memcpy(m.data(), &position, sizeof position);
  std::memcpy(m.data() + sizeof position, &wall_s, sizeof wall_s);
  return m + json;
}

// The CPUs this process may run on (its affinity mask); 0 when unknown. mpirun binds each
// rank to one core by default, and then a rank's OpenMP threads share that core.
std::int64_t affinity_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  return ::sched_getaffinity(0, sizeof set, &set) == 0 ? CPU_COUNT(&set) : 0;
}

// Once per run, on rank 0: the ranks whose threads outnumber their CPUs.
void warn_if_threads_share_cores(const std::string& crowded) {
  static bool warned = false;
  if (crowded.empty() || warned) return;
  warned = true;
  std::fprintf(stderr,
               "walker: warning: %s: their threads share cores (mpirun binds each rank to one core by default); "
               "run mpirun --bind-to none, or --map-by slot:PE=<threads>, to give each thread a core\n",
               crowded.c_str());
}

std::string crowding(int rank, std::int64_t threads, std::int64_t cpus) {
  if (cpus <= 0 || threads <= cpus) return "";
  return "rank " + std::to_string(rank) + " runs " + std::to_string(threads) + " threads on " + std::to_string(cpus) +
         (cpus == 1 ? " CPU" : " CPUs");
}

// Rank 0: hands out rows to the workers' threads and runs rows on its own threads too (its
// main thread only dispatches, asleep between messages, so it costs no core).
std::vector<Evaluation> master(const std::vector<ParamRow>& rows, const std::vector<std::size_t>& indices,
                               const EvaluateFn& fn, const ParallelOptions& options) {
  const std::size_t n = indices.size();
  std::vector<Evaluation> results(n);
  std::mutex mutex;  // guards next, done, failure, results, and serialises on_result
  std::size_t next = 0, done = 0;
  std::exception_ptr failure;
  auto take = [&]() -> std::int64_t {
    std::lock_guard<std::mutex> lock(mutex);
    if (interrupt_requested()) announce_interrupt(true);  // mpirun may kill us soon: say it now
    if (failure || interrupt_requested() || next >= n) return -1;
    return static_cast<std::int64_t>(next++);
  };
  auto report = [&](std::size_t position, Evaluation e, double wall_s) {
    std::lock_guard<std::mutex> lock(mutex);
    results[position] = std::move(e);
    if (!options.on_result || failure || results[position].status == kInterruptedStatus) return;
    try {
      set_current_row_wall_s(wall_s);
      options.on_result(indices[position], results[position], ++done, n);
    } catch (...) {
      failure = std::current_exception();  // stop handing out; rethrown once all are back
    }
  };
  std::vector<std::thread> local;
  for (int t = 0; t < resolve_thread_count(options.threads); ++t)
    local.emplace_back([&] {
      for (std::int64_t p; (p = take()) >= 0;) {
        const std::size_t row_index = indices[static_cast<std::size_t>(p)];
        const auto t0 = std::chrono::steady_clock::now();
        t_in_row = true;
        Evaluation e = evaluate_guarded(fn, rows[row_index], row_index);
        t_in_row = false;
        report(static_cast<std::size_t>(p), std::move(e),
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      }
    });

  int threads = 0;
  std::string mismatch;
  std::string crowded = crowding(0, resolve_thread_count(options.threads), affinity_cpus());
  for (int r = 1; r < g_size; ++r) {
    std::int64_t hello[3];
    MPI_Status st;
    const int src = wait_for(MPI_ANY_SOURCE, kHello, &st);
    MPI_Recv(hello, 3, MPI_INT64_T, src, kHello, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    const std::string c = crowding(src, hello[0], hello[2]);
    if (!c.empty()) crowded += (crowded.empty() ? "" : ", ") + c;
    if (hello[1] != static_cast<std::int64_t>(rows.size()))
      mismatch = "rank " + std::to_string(src) + " built " + std::to_string(hello[1]) + " jobs where rank 0 has " +
                 std::to_string(rows.size()) + ": the ranks do not run the same command on the same inputs";
    threads += static_cast<int>(hello[0]);
  }
  if (!mismatch.empty()) {
    std::lock_guard<std::mutex> lock(mutex);
    failure = std::make_exception_ptr(std::runtime_error(mismatch));
  }
  warn_if_threads_share_cores(crowded);
  int stopped = 0;
  while (stopped < threads) {
    int src = 0;
    const std::string m = receive_text(MPI_ANY_SOURCE, kRequest, &src);
    std::int64_t position;
    double wall_s;
    std::memcpy(&position, m.data(), sizeof position);
    std::memcpy(&wall_s, m.data() + sizeof position, sizeof wall_s);
    if (position >= 0)
      report(static_cast<std::size_t>(position),
             evaluation_from_json(nlohmann::json::parse(m.substr(sizeof position + sizeof wall_s))), wall_s);
    std::int64_t job[2] = {take(), -1};
    if (job[0] >= 0)
      job[1] = static_cast<std::int64_t>(indices[static_cast<std::size_t>(job[0])]);
    else
      ++stopped;
    MPI_Send(job, 2, MPI_INT64_T, src, kJob, MPI_COMM_WORLD);
  }
  for (auto& t : local) t.join();
  const char status = failure ? kStatusFailed : interrupt_requested() ? kStatusInterrupted : kStatusOk;
  std::string payload(1, status);
  if (status == kStatusOk) {
    nlohmann::json all = nlohmann::json::array();
    for (const Evaluation& e : results) all.push_back(to_json(e));
    payload += dump_lenient(all);
  }
  for (int r = 1; r < g_size; ++r) send_text(payload, r, kDone);
  if (failure) std::rethrow_exception(failure);
  if (status == kStatusInterrupted) throw Interrupted{};
  return results;
}

std::vector<Evaluation> worker(const std::vector<ParamRow>& rows, const EvaluateFn& fn, const ParallelOptions& options) {
  const int threads = resolve_thread_count(options.threads);
  std::int64_t hello[3] = {threads, static_cast<std::int64_t>(rows.size()), affinity_cpus()};
  MPI_Send(hello, 3, MPI_INT64_T, 0, kHello, MPI_COMM_WORLD);
  std::mutex mpi;  // MPI_THREAD_SERIALIZED: one thread in MPI at a time; a request and its reply together
#pragma omp parallel num_threads(threads)
  {
    std::string message = encode_result(-1, 0.0, "");
    for (;;) {
      std::int64_t job[2];
      {
        std::lock_guard<std::mutex> lock(mpi);
        send_text(message, 0, kRequest);
        MPI_Status st;
        wait_for(0, kJob, &st);
        MPI_Recv(job, 2, MPI_INT64_T, 0, kJob, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      }
      if (job[0] < 0) break;
      const std::size_t row_index = static_cast<std::size_t>(job[1]);
      const auto t0 = std::chrono::steady_clock::now();
      t_in_row = true;
      const Evaluation e = row_index < rows.size() ? evaluate_guarded(fn, rows[row_index], row_index)
                                                   : Evaluation{std::nan(""), {}, "error: row index beyond this rank's jobs"};
      t_in_row = false;
      const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      message = encode_result(job[0], wall_s, dump_lenient(to_json(e)));
    }
  }
  const std::string done = receive_text(0, kDone);
  if (done.empty() || done[0] == kStatusFailed) throw std::runtime_error("rank 0 stopped the run (see its message)");
  if (done[0] == kStatusInterrupted) throw Interrupted{};
  const nlohmann::json all = nlohmann::json::parse(done.substr(1));
  std::vector<Evaluation> results;
  results.reserve(all.size());
  for (const auto& j : all) results.push_back(evaluation_from_json(j));
  return results;
}

}  // namespace

void distributed_init(int* argc, char*** argv) {
  int launched = 0;
  MPI_Initialized(&launched);
  if (launched) return;
  int provided = 0;
  // SERIALIZED: a worker's OpenMP threads each ask rank 0 for rows, one at a time (a mutex).
  MPI_Init_thread(argc, argv, MPI_THREAD_SERIALIZED, &provided);
  g_started = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
  if (g_size > 1 && provided < MPI_THREAD_SERIALIZED) {
    if (g_rank == 0) std::fprintf(stderr, "walker: this MPI library offers no MPI_THREAD_SERIALIZED; cannot run threaded ranks\n");
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  // --threads 0 means "all cores", which may differ between nodes; a thread count decides
  // whether a call is collective (inside an OpenMP team it is not), so all ranks use rank 0's.
  int default_threads = omp_get_max_threads();
  MPI_Bcast(&default_threads, 1, MPI_INT, 0, MPI_COMM_WORLD);
  omp_set_num_threads(default_threads);
  if (g_rank > 0) {
    set_this_process_writes(false);
    // Rank 0 speaks for the run; a worker's own error gets its stderr back (main.cpp).
    g_saved_stderr = ::dup(STDERR_FILENO);
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (null >= 0) {
      ::dup2(null, STDOUT_FILENO);
      ::dup2(null, STDERR_FILENO);
      ::close(null);
    }
  }
}

void distributed_finalize() {
  if (!g_started) return;
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

void distributed_abort(int code) {
  if (g_started && g_size > 1) MPI_Abort(MPI_COMM_WORLD, code);
  distributed_finalize();
  std::exit(code);
}

int process_rank() { return g_rank; }
int process_count() { return g_size; }
bool distributed_active() { return g_started && g_size > 1; }
bool built_with_mpi() { return true; }

std::vector<Evaluation> distributed_evaluate(const std::vector<ParamRow>& rows, const std::vector<std::size_t>& indices,
                                             const EvaluateFn& fn, const ParallelOptions& options) {
  return g_rank == 0 ? master(rows, indices, fn, options) : worker(rows, fn, options);
}

void share_from_rank0(std::string& text) {
  if (!distributed_active()) return;
  if (g_rank == 0) {
    for (int r = 1; r < g_size; ++r) send_text(text, r, kShare);
  } else {
    text = receive_text(0, kShare);
  }
}

#endif

}  // namespace walker
