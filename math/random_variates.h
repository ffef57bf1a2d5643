// The distributions a sweep draws from, written here rather than taken from <random>:
// libstdc++'s normal_distribution (and the other distributions) are
// implementation-defined, so a sweep's scenes would change with the standard library.
// Each variate consumes a fixed number of draws of a CounterRng except the integer one,
// whose rejection step repeats with probability below range / 2^64.
#pragma once

#include <cstdint>

#include "math/counter_rng.h"

namespace testbed::math {

// Uniform on [low, high) (low ≤ high; low when equal).
double UniformReal(CounterRng* rng, double low, double high);

// Normal(mean, stddev²) by the Box–Muller transform (two draws, the cosine branch).
double Normal(CounterRng* rng, double mean, double stddev);

// Uniform on the integers low..high, both included (low ≤ high), without modulo bias
// (Lemire's multiply-and-reject).
std::int64_t UniformInteger(CounterRng* rng, std::int64_t low, std::int64_t high);

}  // namespace testbed::math
