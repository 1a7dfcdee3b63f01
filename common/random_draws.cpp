// random_draws.cpp: the project's own draws (see the header for why they are not std::'s).
#include "common/random_draws.h"

#include <cassert>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace vbrl {

// A double has a 53-bit significand, so every k 2^-53 with 0 <= k < 2^53 is exact. Taking
// k = the top 53 bits of a 64-bit output (x >> 11) gives each of those 2^53 values with
// probability 2^-53: a uniform grid on [0, 1) whose largest value is 1 - 2^-53 < 1. The
// product by 2^-53 is exact (a power of two), so no rounding enters.
double unit_draw(std::mt19937_64& rng) {
  static_assert(std::mt19937_64::min() == 0 && std::mt19937_64::max() == UINT64_MAX);
  constexpr double kTwoToMinus53 = 1.0 / 9007199254740992.0;  // 2^-53, exact
  return double(rng() >> 11) * kTwoToMinus53;
}

// lo + (hi - lo) u with u in [0, 1). Both operations round, and for u close to 1 the sum can
// round up to hi itself (e.g. when hi - lo is small next to |lo|); such a value is moved to
// the largest double below hi, so the interval stays half-open as promised.
double uniform_draw(std::mt19937_64& rng, double lo, double hi) {
  assert(lo <= hi);
  if (lo == hi) return lo;
  const double x = lo + (hi - lo) * unit_draw(rng);
  return x < hi ? x : std::nextafter(hi, lo);
}

namespace {

// x n = high 2^64 + low, the 128-bit product of a 64-bit x and an n below 2^32 (index_draw's n
// is an int). With x = x1 2^32 + x0 (x1, x0 < 2^32): x n = x1 n 2^32 + x0 n, and with
// x0 n = p1 2^32 + p0 (p0 < 2^32): x n = (x1 n + p1) 2^32 + p0. q = x1 n + p1 < 2^64 fits in
// 64 bits, and since p0 < 2^32, high = floor(x n / 2^64) = floor(q / 2^32). The low word is
// x n mod 2^64, which is unsigned 64-bit multiplication.
struct WideProduct {
  std::uint64_t high, low;
};
WideProduct wide_product(std::uint64_t x, std::uint64_t n) {
  assert(n < (std::uint64_t(1) << 32));
  const std::uint64_t q = (x >> 32) * n + (((x & 0xffffffffu) * n) >> 32);
  return {q >> 32, x * n};
}

}  // namespace

// Lemire, "Fast random integer generation in an interval" (ACM TOMACS 2019), derived here.
// With x uniform on [0, 2^64), write the 128-bit product x n = h 2^64 + l (h the high word, l
// the low word). Then h = floor(x n / 2^64) lies in [0, n), and it is the answer provided each
// h is equally likely. For a fixed h, the x with that high word are those with
// h 2^64 <= x n < (h + 1) 2^64; their low words l = x n - h 2^64 step by n, so they are all the
// integers in [0, 2^64) congruent to (-h 2^64) mod n. Let t = 2^64 mod n and keep x only when
// l >= t: the interval [t, 2^64) has length 2^64 - t = n floor(2^64 / n), a multiple of n, so
// it holds exactly floor(2^64 / n) integers of every residue class. Hence every h keeps the
// same number of x, and an accepted h is exactly uniform. Rejected x are redrawn.
// Since t < n, l >= n already implies l >= t: the modulo is computed only when l < n, which
// happens with probability n / 2^64. t = 2^64 mod n is computed in 64 bits as (2^64 - n) mod n,
// which is what unsigned negation -n gives.
int index_draw(std::mt19937_64& rng, int n) {
  assert(n >= 1);
  const std::uint64_t range = std::uint64_t(n);
  WideProduct p = wide_product(rng(), range);
  if (p.low < range) {
    const std::uint64_t threshold = (0 - range) % range;  // 2^64 mod n
    while (p.low < threshold) p = wide_product(rng(), range);
  }
  return int(p.high);
}

// Box-Muller: for u1 uniform on (0, 1] and u2 uniform on [0, 1), independent, the point
// (r cos 2 pi u2, r sin 2 pi u2) with r = sqrt(-2 ln u1) is a pair of independent standard
// normals. (Its radius squared R = r^2 has P(R > s) = P(u1 < e^(-s/2)) = e^(-s/2), the
// chi-square law with 2 degrees of freedom of z1^2 + z2^2, and its angle is uniform and
// independent of R, as for two independent standard normals.) u1 = 1 - unit_draw lies in
// (0, 1], so the logarithm is finite. Only the cosine value is returned, so a draw needs no
// state besides the engine; the callers draw few normals, so the second value is not worth
// keeping. std::sqrt is correctly rounded (IEEE 754); std::log and std::cos come from libm.
double normal_draw(std::mt19937_64& rng, double mean, double sigma) {
  assert(sigma >= 0.0);
  const double u1 = 1.0 - unit_draw(rng);
  const double u2 = unit_draw(rng);
  const double radius = std::sqrt(-2.0 * std::log(u1));
  return mean + sigma * radius * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace vbrl
