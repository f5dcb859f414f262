// The scan's range noise: fraction -> range, with Gaussian noise on the beams that hit
// (declared in core/sim/lrf_scan.hpp, lrf_detail).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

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

double canonical_from_bits(std::uint64_t bits) {
  // (double)bits as the compiler converts it (round to nearest) but without the branch on the
  // top bit that an unsigned conversion costs (taken half the time: mispredicted): both halves
  // convert exactly and their sum, exactly `bits`, is rounded once.
  const double high = static_cast<double>(static_cast<std::int64_t>(bits >> 32)) * 4294967296.0;
  const double low = static_cast<double>(static_cast<std::int64_t>(bits & 0xffffffffULL));
  // generate_canonical's sum / 2^64 (exact: a power of two), and its "never 1" rule.
  return std::min((high + low) * 0x1p-64, 0x1.fffffffffffffp-1);
}

void finish_ranges_batched(const LrfModel& model, const std::vector<float>& fraction, double noise_stddev_m,
                           Mt19937_64* rng, LrfScan& out, NoisePairs& pairs) {
  const std::size_t n = fraction.size();
  const bool noisy = noise_stddev_m > 0.0 && rng;
  const HitKind* kinds = out.hit_kinds.data();
  std::size_t hits = 0;
  for (std::size_t k = 0; k < n; ++k) hits += kinds[k] != HitKind::none;
  // One pair serves two hit beams (the second value is the distribution's saved one); an odd
  // count leaves the last saved value unused, as the distribution discards it.
  const std::size_t count = noisy ? (hits + 1) / 2 : 0;
  pairs.x.resize(count);
  pairs.y.resize(count);
  pairs.r2.resize(count);
  // The polar method's rejection without a branch on it: every candidate pair is written, and
  // the slot advances only when it is accepted (r2 in (0, 1]).
  for (std::size_t p = 0; p < count;) {
    const double x = 2.0 * canonical_from_bits((*rng)()) - 1.0;
    const double y = 2.0 * canonical_from_bits((*rng)()) - 1.0;
    const double r2 = x * x + y * y;
    pairs.x[p] = x, pairs.y[p] = y, pairs.r2[p] = r2;
    p += static_cast<std::size_t>(r2 <= 1.0 && r2 != 0.0);
  }
  // The normals in the order they are handed out: y x (the first returned, then the saved
  // one) per pair, and a zero past the end so the beam loop below may read one slot ahead.
  std::vector<double>& normals = pairs.normals;
  normals.resize(2 * count + 1);
  for (std::size_t p = 0; p < count; ++p) {
    const double mult = std::sqrt(-2 * std::log(pairs.r2[p]) / pairs.r2[p]);
    normals[2 * p] = pairs.y[p] * mult;
    normals[2 * p + 1] = pairs.x[p] * mult;
  }
  normals[2 * count] = 0.0;
  out.ranges_m.resize(n);
  float* ranges = out.ranges_m.data();
  const double max_m = model.max_range_m, min_m = model.min_range_m;
  // Each beam's range by selection rather than branches (hits and misses interleave).
  if (noisy) {
    std::size_t hit = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const bool is_hit = kinds[k] != HitKind::none;
      const double noisy_m = fraction[k] * max_m + (normals[hit] * noise_stddev_m + 0.0);  // ret * stddev + mean
      ranges[k] = static_cast<float>(is_hit ? std::min(std::max(noisy_m, min_m), max_m) : max_m);
      hit += static_cast<std::size_t>(is_hit);
    }
  } else {
    for (std::size_t k = 0; k < n; ++k) {
      const double r_m = fraction[k] * max_m;
      ranges[k] = static_cast<float>(kinds[k] != HitKind::none ? std::min(std::max(r_m, min_m), max_m) : max_m);
    }
  }
}

}  // namespace sfgm::lrf_detail
