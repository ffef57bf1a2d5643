#include "math/counter_rng.h"

#include <gtest/gtest.h>

#include <set>

namespace testbed::math {
namespace {

// Known-answer vectors of Random123's kat_vectors for philox4x32 with 10 rounds.
TEST(Philox4x32, MatchesTheReferenceKnownAnswers) {
  EXPECT_EQ(Philox4x32({0, 0, 0, 0}, {0, 0}),
            (std::array<std::uint32_t, 4>{0x6627e8d5u, 0xe169c58du, 0xbc57ac4cu, 0x9b00dbd8u}));
  EXPECT_EQ(Philox4x32({0xffffffffu, 0xffffffffu, 0xffffffffu, 0xffffffffu}, {0xffffffffu, 0xffffffffu}),
            (std::array<std::uint32_t, 4>{0x408f276du, 0x41c83b0eu, 0xa20bc7c6u, 0x6d5451fdu}));
  EXPECT_EQ(Philox4x32({0x243f6a88u, 0x85a308d3u, 0x13198a2eu, 0x03707344u}, {0xa4093822u, 0x299f31d0u}),
            (std::array<std::uint32_t, 4>{0xd16cfe09u, 0x94fdccebu, 0x5001e420u, 0x24126ea1u}));
}

TEST(CounterRng, DrawNIsThePureFunctionOfSeedStreamAndN) {
  CounterRng a(7, 3), b(7, 3);
  for (int i = 0; i < 5; ++i) a.Next();
  std::uint64_t fifth_of_b = 0;
  for (int i = 0; i < 6; ++i) fifth_of_b = b.Next();
  EXPECT_EQ(a.Next(), fifth_of_b);
  EXPECT_EQ(a.draws(), 6u);
}

TEST(CounterRng, StartingAtDrawNGivesTheStreamsDrawsFromN) {
  for (std::uint64_t first : {0u, 1u, 2u, 7u}) {
    CounterRng whole(9, 4), from(9, 4, first);
    for (std::uint64_t i = 0; i < first; ++i) whole.Next();
    for (int i = 0; i < 5; ++i) EXPECT_EQ(from.Next(), whole.Next()) << "first " << first << ", draw " << i;
  }
}

TEST(CounterRng, DrawsAreTheHalvesOfPhiloxBlocks) {
  CounterRng rng(0x0000000200000001ull, 0x0000000400000003ull);
  const auto block = Philox4x32({1, 0, 3, 4}, {1, 2});
  rng.Next();
  rng.Next();
  EXPECT_EQ(rng.Next(), (std::uint64_t{block[1]} << 32) | block[0]);
  EXPECT_EQ(rng.Next(), (std::uint64_t{block[3]} << 32) | block[2]);
}

TEST(CounterRng, SeedsAndStreamsGiveDifferentDraws) {
  std::set<std::uint64_t> first;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    for (std::uint64_t stream = 0; stream < 20; ++stream) first.insert(CounterRng(seed, stream).Next());
  }
  EXPECT_EQ(first.size(), 400u);
}

TEST(CounterRng, UnitDrawsLieInTheHalfOpenInterval) {
  CounterRng rng(1, 1);
  double sum = 0.0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double u = rng.NextUnit();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  // Mean 1/2, standard deviation of the mean sqrt(1/12/n) ≈ 0.0009: 5σ.
  EXPECT_NEAR(sum / n, 0.5, 0.0046);
}

}  // namespace
}  // namespace testbed::math
