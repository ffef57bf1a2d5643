// A counter-based random generator (Philox4x32-10, Salmon et al., "Parallel random
// numbers: as easy as 1, 2, 3", SC 2011): block k of stream (key, stream) is a pure
// function of the three, so draw j of a sweep's run i never depends on call order,
// thread count or sharding. No state but the counter; no I/O.
#pragma once

#include <array>
#include <cstdint>

namespace testbed::math {

// Philox4x32 with 10 rounds: 128 bits out of a 128-bit counter and a 64-bit key.
std::array<std::uint32_t, 4> Philox4x32(std::array<std::uint32_t, 4> counter, std::array<std::uint32_t, 2> key);

// One stream of 64-bit draws: key = seed, counter = (block, stream). Draw n is the half
// n % 2 of block n / 2.
class CounterRng {
 public:
  CounterRng(std::uint64_t seed, std::uint64_t stream) : seed_(seed), stream_(stream) {}
  // The same stream from draw `first` on (draw n of the stream is the same either way).
  CounterRng(std::uint64_t seed, std::uint64_t stream, std::uint64_t first)
      : seed_(seed), stream_(stream), next_(first) {
    if (first % 2 == 1) block_ = Block(first / 2);
  }

  std::uint64_t Next();  // the next 64 random bits
  double NextUnit();     // uniform on [0, 1), 53 random bits
  std::uint64_t draws() const { return next_; }

 private:
  std::array<std::uint32_t, 4> Block(std::uint64_t block) const;

  std::uint64_t seed_;
  std::uint64_t stream_;
  std::uint64_t next_ = 0;  // index of the next 64-bit draw
  std::array<std::uint32_t, 4> block_{};
};

}  // namespace testbed::math
