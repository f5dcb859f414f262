// The scan's range noise: fraction -> range, with Gaussian noise on the beams that hit
// (declared in core/sim/lrf_scan.hpp, lrf_detail).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "core/sim/lrf_scan.hpp"

namespace sfgm::lrf_detail {

template <class Engine>
void finish_ranges(const LrfModel& model, const std::vector<float>& fraction, double noise_stddev_m, Engine* rng,
                   LrfScan& out) {
  std::normal_distribution<double> noise(0.0, noise_stddev_m > 0.0 ? noise_stddev_m : 1.0);
  const std::size_t n = fraction.size();
  out.ranges_m.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    double r_m = fraction[k] * model.max_range_m;
    if (out.hit_kinds[k] != HitKind::none) {
      if (noise_stddev_m > 0.0 && rng) r_m += noise(*rng);
      r_m = std::clamp(r_m, model.min_range_m, model.max_range_m);
    } else {
      r_m = model.max_range_m;
    }
    out.ranges_m[k] = static_cast<float>(r_m);
  }
}

template void finish_ranges(const LrfModel&, const std::vector<float>&, double, Mt19937_64*, LrfScan&);
template void finish_ranges(const LrfModel&, const std::vector<float>&, double, std::mt19937_64*, LrfScan&);

namespace {

// A value below 2^32 as a double, exactly, by placing it in the mantissa of 2^52 (no integer
// conversion instruction, so the compiler can convert several at once).
double exact_from_u32(std::uint64_t value) {
  double d = 0.0;
  const std::uint64_t bits = 0x4330000000000000ULL | value;
  std::memcpy(&d, &bits, sizeof d);
  return d - 0x1p52;
}

// u[i] = generate_canonical of the engine output that words[i] tempers to, for i < count: a
// loop of integer operations and exact conversions the compiler vectorizes, built for AVX2 as
// well where the compiler can clone it (the machine picks the clone when the program loads).
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SFGM_NOISE_NO_CLONES  // an ifunc resolver runs before the sanitizer is set up
#endif
#endif
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__) && !defined(SFGM_NOISE_NO_CLONES) && \
    (!defined(__clang__) || __clang_major__ >= 14)
__attribute__((target_clones("avx2", "default")))
#endif
void uniforms_of_words(const std::uint64_t* words, std::size_t count, double* u) {
  for (std::size_t i = 0; i < count; ++i) u[i] = canonical_from_bits(Mt19937_64::temper(words[i]));
}

// One candidate pair of the polar method from two uniforms; accepted when r2 is in (0, 1].
struct Candidate {
  double x, y, r2;
};
Candidate candidate_of(double u, double v) {
  const double x = 2.0 * u - 1.0;
  const double y = 2.0 * v - 1.0;
  return {x, y, x * x + y * y};
}
bool accepted(const Candidate& c) { return c.r2 <= 1.0 && c.r2 != 0.0; }

// Draws accepted pairs into pairs.x/y/r2 from slot `p` up to `count` from the words `rng` has
// pending (up to its next refresh), consuming exactly the words that drawing one value at a
// time would; returns the next free slot. The uniforms of a block are made in one loop the
// compiler vectorizes; the rejection does not branch (every candidate is written, the slot
// advances only when it is accepted).
std::size_t draw_pending_pairs(Mt19937_64& rng, NoisePairs& pairs, std::size_t p, std::size_t count) {
  const Mt19937_64::Words words = rng.pending();
  const std::size_t needed = count - p;
  // About 4/pi candidates per accepted pair: enough for most blocks, few wasted conversions.
  const std::size_t candidates = std::min(words.count / 2, needed + needed / 2 + 8);
  if (candidates == 0) {  // one word left before the refresh: this pair straddles it
    const double u = canonical_from_bits(rng());
    const Candidate c = candidate_of(u, canonical_from_bits(rng()));
    pairs.x[p] = c.x, pairs.y[p] = c.y, pairs.r2[p] = c.r2;
    return p + static_cast<std::size_t>(accepted(c));
  }
  pairs.uniforms.resize(2 * candidates);
  double* u = pairs.uniforms.data();
  uniforms_of_words(words.data, 2 * candidates, u);
  std::size_t q = 0;
  for (; q < candidates && p < count; ++q) {
    const Candidate c = candidate_of(u[2 * q], u[2 * q + 1]);
    pairs.x[p] = c.x, pairs.y[p] = c.y, pairs.r2[p] = c.r2;
    p += static_cast<std::size_t>(accepted(c));
  }
  rng.skip(2 * q);
  return p;
}

// normals[2p], normals[2p + 1] = y, x times sqrt(-2 log(r2) / r2) of pair p, as the polar
// method computes them; the logarithms first (calls), then the rest two pairs at a time.
void normals_of_pairs(NoisePairs& pairs, std::size_t count) {
  std::vector<double>& logs = pairs.logs;
  logs.resize(count);
  for (std::size_t p = 0; p < count; ++p) logs[p] = std::log(pairs.r2[p]);
  double* normals = pairs.normals.data();
  const double *x = pairs.x.data(), *y = pairs.y.data(), *r2 = pairs.r2.data(), *lg = logs.data();
  std::size_t p = 0;
#if defined(__SSE2__)
  // The same IEEE operations as the scalar tail, without its errno check on the root.
  const __m128d minus_two = _mm_set1_pd(-2.0);
  for (; p + 2 <= count; p += 2) {
    const __m128d mult = _mm_sqrt_pd(_mm_div_pd(_mm_mul_pd(minus_two, _mm_loadu_pd(lg + p)), _mm_loadu_pd(r2 + p)));
    const __m128d ny = _mm_mul_pd(_mm_loadu_pd(y + p), mult), nx = _mm_mul_pd(_mm_loadu_pd(x + p), mult);
    _mm_storeu_pd(normals + 2 * p, _mm_unpacklo_pd(ny, nx));
    _mm_storeu_pd(normals + 2 * p + 2, _mm_unpackhi_pd(ny, nx));
  }
#endif
  for (; p < count; ++p) {
    const double mult = std::sqrt(-2 * lg[p] / r2[p]);
    normals[2 * p] = y[p] * mult;
    normals[2 * p + 1] = x[p] * mult;
  }
}

}  // namespace

double canonical_from_bits(std::uint64_t bits) {
  // (double)bits as the compiler converts it (round to nearest) but without the branch on the
  // top bit that an unsigned conversion costs (taken half the time: mispredicted): both halves
  // convert exactly and their sum, exactly `bits`, is rounded once.
  const double high = exact_from_u32(bits >> 32) * 4294967296.0;
  const double low = exact_from_u32(bits & 0xffffffffULL);
  // generate_canonical's sum / 2^64 (exact: a power of two), and its "never 1" rule.
  return std::min((high + low) * 0x1p-64, 0x1.fffffffffffffp-1);
}

void finish_ranges_batched(const LrfModel& model, const std::vector<float>& fraction, double noise_stddev_m,
                           Mt19937_64* rng, LrfScan& out, NoisePairs& pairs) {
  const std::size_t n = fraction.size();
  const bool noisy = noise_stddev_m > 0.0 && rng;
  const HitKind* kinds = out.hit_kinds.data();
  // The hit beams, listed without a branch (every beam is written, the list advances on a hit).
  std::vector<int>& hit_beams = pairs.hit_beams;
  hit_beams.resize(n);
  std::size_t hits = 0;
  for (std::size_t k = 0; k < n; ++k) {
    hit_beams[hits] = static_cast<int>(k);
    hits += kinds[k] != HitKind::none;
  }
  // One pair serves two hit beams (the second value is the distribution's saved one); an odd
  // count leaves the last saved value unused, as the distribution discards it.
  const std::size_t count = noisy ? (hits + 1) / 2 : 0;
  pairs.x.resize(count);
  pairs.y.resize(count);
  pairs.r2.resize(count);
  for (std::size_t p = 0; p < count;) p = draw_pending_pairs(*rng, pairs, p, count);
  // The normals in the order they are handed out: y x (the first returned, then the saved
  // one) per pair.
  std::vector<double>& normals = pairs.normals;
  normals.resize(2 * count);
  normals_of_pairs(pairs, count);
  out.ranges_m.resize(n);
  float* ranges = out.ranges_m.data();
  const double max_m = model.max_range_m, min_m = model.min_range_m;
  if (noisy) {
    // Misses read the maximum range; only the hits are computed, the h-th with the h-th normal.
    std::fill(ranges, ranges + n, static_cast<float>(max_m));
    const double* normal = normals.data();
    for (std::size_t h = 0; h < hits; ++h) {
      const std::size_t k = static_cast<std::size_t>(hit_beams[h]);
      const double noisy_m = fraction[k] * max_m + (normal[h] * noise_stddev_m + 0.0);  // ret * stddev + mean
      ranges[k] = static_cast<float>(std::min(std::max(noisy_m, min_m), max_m));
    }
  } else {
    // Each beam's range by selection rather than branches (hits and misses interleave).
    for (std::size_t k = 0; k < n; ++k) {
      const double r_m = fraction[k] * max_m;
      ranges[k] = static_cast<float>(kinds[k] != HitKind::none ? std::min(std::max(r_m, min_m), max_m) : max_m);
    }
  }
}

}  // namespace sfgm::lrf_detail
