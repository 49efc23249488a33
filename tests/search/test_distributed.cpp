// Outside mpirun (and in the default build) the MPI layer is inactive: one rank, rank 0,
// parallel_evaluate runs locally. The mpirun runs are tests/experiments/cli/test_mpi_run.cpp.
#include <gtest/gtest.h>

#include "search/distributed.hpp"

using namespace walker;

TEST(Distributed, InactiveWithoutMpirun) {
  EXPECT_EQ(process_rank(), 0);
  EXPECT_EQ(process_count(), 1);
  EXPECT_FALSE(distributed_active());
  EXPECT_FALSE(inside_distributed_row());
  std::vector<ParamRow> rows(5);
  const EvaluateFn fn = [](const ParamRow&, std::size_t k) {
    Evaluation e;
    e.score = static_cast<double>(k);
    return e;
  };
  const auto results = parallel_evaluate(rows, fn, ParallelOptions{2, nullptr});
  for (std::size_t k = 0; k < rows.size(); ++k) EXPECT_EQ(results[k].score, static_cast<double>(k));
  std::string text = "unchanged";
  share_from_rank0(text);
  EXPECT_EQ(text, "unchanged");
#ifndef WALKER_MPI
  EXPECT_FALSE(built_with_mpi());
  EXPECT_THROW(distributed_evaluate(rows, {0}, fn, {}), std::logic_error);
#endif
}
