// --shard K/N: parsing, the round-robin slices, the shard checkpoint names.
#include <gtest/gtest.h>

#include <stdexcept>

#include "search/shard.hpp"

using namespace walker;

TEST(Shard, ParsesKOverN) {
  const Shard s = parse_shard("2/8");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 8);
  EXPECT_EQ(s.text(), "2/8");
  for (const char* bad : {"", "0/3", "4/3", "1/0", "a/b", "1/3/2", "1.5/3", "-1/3", "1 /3"})
    EXPECT_THROW(parse_shard(bad), std::invalid_argument) << bad;
}

TEST(Shard, SlicesCoverEveryRowOnce) {
  for (int n = 1; n <= 5; ++n)
    for (std::size_t row = 0; row < 23; ++row) {
      int owners = 0;
      for (int k = 1; k <= n; ++k) owners += in_shard(row, Shard{k, n}) ? 1 : 0;
      EXPECT_EQ(owners, 1) << row << " of " << n;
    }
  EXPECT_TRUE(in_shard(7, Shard{}));  // not sharded: every row
}

TEST(Shard, CheckpointNamesRoundTrip) {
  const std::string p = shard_checkpoint_path("out/reproduce.checkpoint.jsonl", Shard{2, 3});
  EXPECT_EQ(p, "out/reproduce.checkpoint.shard-2-of-3.jsonl");
  EXPECT_EQ(unsharded_checkpoint_name("reproduce.checkpoint.shard-2-of-3.jsonl"), "reproduce.checkpoint.jsonl");
  EXPECT_EQ(unsharded_checkpoint_name("reproduce.checkpoint.jsonl"), "");
}
