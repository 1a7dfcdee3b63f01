// random_draws.h: the project's own draws from a std::mt19937_64 (a uniform real, a uniform
// index, a normal), used by the seeded draws of the product code (start sampler, vision
// noise, exploration, mission replay, emulator faults, benches) and of the tests. (The policy
// search picks its candidates as an engine output modulo n: also fixed by the standard.)
//
// Why not std::uniform_real_distribution and its kin: the C++ standard fixes the output of the
// engines (std::mt19937_64's 10000th output is 9981545732273789042, [rand.predef]) but leaves the
// algorithm of every distribution to the library, so libstdc++, libc++ and MSVC's library turn
// the same engine stream into different numbers, and the pinned learning hashes
// (tests/test_determinism.cpp) would hold with one library only. The functions here are
// written out, so a seed gives the same draws with any standard library; what is left to the
// platform is the floating-point maths around them (see normal_draw and test_determinism.cpp).
//
// Each function consumes a fixed number of engine outputs, except index_draw, whose rejection
// loop redraws with probability below n / 2^64 (never, in practice, for the n used here).
#pragma once

#include <random>

namespace vbrl {

// Uniform in [0, 1): the top 53 bits of one engine output, times 2^-53. One output.
double unit_draw(std::mt19937_64& rng);

// Uniform in [lo, hi) for lo < hi (lo itself when lo == hi). One output.
double uniform_draw(std::mt19937_64& rng, double lo, double hi);

// Uniform integer in [0, n) for n >= 1, exactly uniform (Lemire's multiply-and-reject method).
// One output, rarely more.
int index_draw(std::mt19937_64& rng, int n);

// Normal with the given mean and standard deviation sigma >= 0 (Box-Muller, one value of the
// pair). Two outputs. Uses std::log and std::cos, so its last bits follow the C library's libm.
double normal_draw(std::mt19937_64& rng, double mean, double sigma);

}  // namespace vbrl
