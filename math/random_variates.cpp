#include "math/random_variates.h"

#include <cmath>
#include <numbers>

namespace testbed::math {
namespace {
__extension__ typedef unsigned __int128 Uint128;  // GCC and clang; -Wpedantic knows no 128-bit type
}  // namespace

double UniformReal(CounterRng* rng, double low, double high) {
  const double u = rng->NextUnit();
  const double x = low + (high - low) * u;
  return x < high ? x : low;  // rounding can reach `high` for u close to 1
}

double Normal(CounterRng* rng, double mean, double stddev) {
  const double u1 = 1.0 - rng->NextUnit();  // (0, 1]: the logarithm stays finite
  const double u2 = rng->NextUnit();
  return mean + stddev * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

std::int64_t UniformInteger(CounterRng* rng, std::int64_t low, std::int64_t high) {
  const std::uint64_t span = static_cast<std::uint64_t>(high) - static_cast<std::uint64_t>(low);
  if (span == UINT64_MAX) return static_cast<std::int64_t>(rng->Next());
  const std::uint64_t n = span + 1;
  const std::uint64_t threshold = (0 - n) % n;  // 2^64 mod n: the biased low products
  for (;;) {
    const Uint128 m = static_cast<Uint128>(rng->Next()) * n;
    if (static_cast<std::uint64_t>(m) >= threshold) {
      return static_cast<std::int64_t>(static_cast<std::uint64_t>(low) + static_cast<std::uint64_t>(m >> 64));
    }
  }
}

}  // namespace testbed::math
