// The analytic scan's inner loops: b2PolygonShape::RayCast, b2EdgeShape::RayCast and
// b2CircleShape::RayCast on each beam of an interval (declared in core/sim/lrf_scan.hpp).
// Four beams at a time in SSE: the same float operations in the same order as the scalar
// loops (and Box2D), so the same fractions bit for bit; the branches become masks, and a lane
// that misses keeps computing but is not written.
#include <box2d/b2_common.h>

#include <cmath>
#include <cstddef>

#include "core/sim/lrf_scan.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sfgm {

#if defined(__SSE2__)
namespace {
// Writes the nearer fractions of the four beams from `b` on: where `hit`, `value` and `kind`
// replace what `fraction` (their old values) and the kinds held.
inline void keep_nearer(float* fractions, HitKind* kinds, std::size_t b, __m128 hit, __m128 value, __m128 fraction,
                        HitKind kind) {
  const int lanes = _mm_movemask_ps(hit);
  if (lanes == 0) return;
  _mm_storeu_ps(fractions + b, _mm_or_ps(_mm_and_ps(hit, value), _mm_andnot_ps(hit, fraction)));
  for (std::size_t lane = 0; lane < 4; ++lane)
    if (lanes & (1 << lane)) kinds[b + lane] = kind;
}
}  // namespace
#endif

void LrfScanner::polygon_beams(const Polygon& p, const std::array<float, 8>& numerator, float occluded, int first,
                               int last) {
  int k = first;
#if defined(__SSE2__)
  const __m128 zero = _mm_setzero_ps(), occluded4 = _mm_set1_ps(occluded);
  for (; k + 3 <= last; k += 4) {
    const auto b = static_cast<std::size_t>(k);
    const __m128 fraction = _mm_loadu_ps(fraction_.data() + b);
    const __m128 dx = _mm_loadu_ps(dx_.data() + b), dy = _mm_loadu_ps(dy_.data() + b);
    __m128 lower = zero, upper = fraction;
    __m128 miss = _mm_cmplt_ps(fraction, occluded4);  // occluded: skipped
    __m128 entered = zero;                            // some face set `lower` (Box2D's index >= 0)
    for (int i = 0; i < p.count; ++i) {
      const __m128 num = _mm_set1_ps(numerator[static_cast<std::size_t>(i)]);
      const __m128 denominator = _mm_add_ps(_mm_mul_ps(_mm_set1_ps(p.nx[static_cast<std::size_t>(i)]), dx),
                                            _mm_mul_ps(_mm_set1_ps(p.ny[static_cast<std::size_t>(i)]), dy));
      // Parallel to the face and outside it: no hit.
      miss = _mm_or_ps(miss, _mm_and_ps(_mm_cmpeq_ps(denominator, zero), _mm_cmplt_ps(num, zero)));
      const __m128 quotient = _mm_div_ps(num, denominator);  // used only where a comparison holds
      const __m128 raise_lower =
          _mm_and_ps(_mm_cmplt_ps(denominator, zero), _mm_cmplt_ps(num, _mm_mul_ps(lower, denominator)));
      const __m128 cut_upper =
          _mm_and_ps(_mm_cmpgt_ps(denominator, zero), _mm_cmplt_ps(num, _mm_mul_ps(upper, denominator)));
      lower = _mm_or_ps(_mm_and_ps(raise_lower, quotient), _mm_andnot_ps(raise_lower, lower));
      upper = _mm_or_ps(_mm_and_ps(cut_upper, quotient), _mm_andnot_ps(cut_upper, upper));
      entered = _mm_or_ps(entered, raise_lower);
      miss = _mm_or_ps(miss, _mm_cmplt_ps(upper, lower));
    }
    const __m128 hit = _mm_and_ps(_mm_andnot_ps(miss, entered), _mm_cmplt_ps(lower, fraction));
    keep_nearer(fraction_.data(), kind_.data(), b, hit, lower, fraction, HitKind::obstacle);
  }
#endif
  for (; k <= last; ++k) {
    const auto b = static_cast<std::size_t>(k);
    if (fraction_[b] < occluded) continue;
    const float dx = dx_[b], dy = dy_[b];
    float lower = 0.0f, upper = fraction_[b];
    int index = -1;
    bool miss = false;
    for (int i = 0; i < p.count; ++i) {
      const auto f = static_cast<std::size_t>(i);
      const float denominator = p.nx[f] * dx + p.ny[f] * dy;
      if (denominator == 0.0f) {
        if (numerator[f] < 0.0f) {
          miss = true;
          break;
        }
      } else if (denominator < 0.0f && numerator[f] < lower * denominator) {
        lower = numerator[f] / denominator;
        index = i;
      } else if (denominator > 0.0f && numerator[f] < upper * denominator) {
        upper = numerator[f] / denominator;
      }
      if (upper < lower) {
        miss = true;
        break;
      }
    }
    if (!miss && index >= 0 && lower < fraction_[b]) {
      fraction_[b] = lower;
      kind_[b] = HitKind::obstacle;
    }
  }
}

void LrfScanner::edge_beams(const Edge& e, float numerator, float occluded, int first, int last) {
  int k = first;
#if defined(__SSE2__)
  const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f), occluded4 = _mm_set1_ps(occluded);
  const __m128 num = _mm_set1_ps(numerator), nx = _mm_set1_ps(e.nx), ny = _mm_set1_ps(e.ny);
  const __m128 p1x = _mm_set1_ps(p1x_), p1y = _mm_set1_ps(p1y_), v1x = _mm_set1_ps(e.v1x), v1y = _mm_set1_ps(e.v1y);
  const __m128 rx = _mm_set1_ps(e.rx), ry = _mm_set1_ps(e.ry), rr = _mm_set1_ps(e.rr);
  for (; k + 3 <= last; k += 4) {
    const auto b = static_cast<std::size_t>(k);
    const __m128 fraction = _mm_loadu_ps(fraction_.data() + b);
    const __m128 dx = _mm_loadu_ps(dx_.data() + b), dy = _mm_loadu_ps(dy_.data() + b);
    const __m128 denominator = _mm_add_ps(_mm_mul_ps(nx, dx), _mm_mul_ps(ny, dy));
    const __m128 t = _mm_div_ps(num, denominator);
    const __m128 qx = _mm_add_ps(p1x, _mm_mul_ps(t, dx)), qy = _mm_add_ps(p1y, _mm_mul_ps(t, dy));
    const __m128 s =
        _mm_div_ps(_mm_add_ps(_mm_mul_ps(_mm_sub_ps(qx, v1x), rx), _mm_mul_ps(_mm_sub_ps(qy, v1y), ry)), rr);
    // The scalar loop's skips: occluded, parallel, behind, beyond the closest so far, off the
    // segment; and the update when nearer.
    __m128 miss = _mm_or_ps(_mm_cmplt_ps(fraction, occluded4), _mm_cmpeq_ps(denominator, zero));
    miss = _mm_or_ps(miss, _mm_or_ps(_mm_cmplt_ps(t, zero), _mm_cmplt_ps(fraction, t)));
    miss = _mm_or_ps(miss, _mm_or_ps(_mm_cmplt_ps(s, zero), _mm_cmplt_ps(one, s)));
    const __m128 hit = _mm_andnot_ps(miss, _mm_cmplt_ps(t, fraction));
    keep_nearer(fraction_.data(), kind_.data(), b, hit, t, fraction, HitKind::obstacle);
  }
#endif
  for (; k <= last; ++k) {
    const auto b = static_cast<std::size_t>(k);
    if (fraction_[b] < occluded) continue;
    const float dx = dx_[b], dy = dy_[b];
    const float denominator = e.nx * dx + e.ny * dy;
    if (denominator == 0.0f) continue;
    const float t = numerator / denominator;
    if (t < 0.0f || fraction_[b] < t) continue;
    const float qx = p1x_ + t * dx, qy = p1y_ + t * dy;
    const float s = ((qx - e.v1x) * e.rx + (qy - e.v1y) * e.ry) / e.rr;
    if (s < 0.0f || 1.0f < s) continue;
    if (t < fraction_[b]) {
      fraction_[b] = t;
      kind_[b] = HitKind::obstacle;
    }
  }
}

void LrfScanner::circle_beams(const Circle& c, float sx, float sy, float b, float occluded, int first, int last) {
  int k = first;
#if defined(__SSE2__)
  const __m128 zero = _mm_setzero_ps(), occluded4 = _mm_set1_ps(occluded), epsilon = _mm_set1_ps(b2_epsilon);
  const __m128 sx4 = _mm_set1_ps(sx), sy4 = _mm_set1_ps(sy), b4 = _mm_set1_ps(b);
  for (; k + 3 <= last; k += 4) {
    const auto i = static_cast<std::size_t>(k);
    const __m128 fraction = _mm_loadu_ps(fraction_.data() + i);
    const __m128 cc =
        _mm_add_ps(_mm_mul_ps(sx4, _mm_loadu_ps(dx_.data() + i)), _mm_mul_ps(sy4, _mm_loadu_ps(dy_.data() + i)));
    const __m128 rr = _mm_loadu_ps(dd_.data() + i);
    const __m128 sigma = _mm_sub_ps(_mm_mul_ps(cc, cc), _mm_mul_ps(rr, b4));
    const __m128 a = _mm_sub_ps(zero, _mm_add_ps(cc, _mm_sqrt_ps(sigma)));  // -(cc + sqrt(sigma))
    const __m128 t = _mm_div_ps(a, rr);
    // The scalar loop's skips (occluded, no real root, a degenerate beam, behind the start or
    // beyond the closest so far) and its update when nearer.
    __m128 miss = _mm_or_ps(_mm_cmplt_ps(fraction, occluded4), _mm_cmplt_ps(sigma, zero));
    miss = _mm_or_ps(miss, _mm_or_ps(_mm_cmplt_ps(rr, epsilon), _mm_cmpnle_ps(zero, a)));
    miss = _mm_or_ps(miss, _mm_cmpnle_ps(a, _mm_mul_ps(fraction, rr)));
    const __m128 hit = _mm_andnot_ps(miss, _mm_cmplt_ps(t, fraction));
    keep_nearer(fraction_.data(), kind_.data(), i, hit, t, fraction, c.kind);
  }
#endif
  for (; k <= last; ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (fraction_[i] < occluded) continue;
    const float cc = sx * dx_[i] + sy * dy_[i];
    const float rr = dd_[i];
    const float sigma = cc * cc - rr * b;
    if (sigma < 0.0f || rr < b2_epsilon) continue;
    float a = -(cc + std::sqrt(sigma));
    if (0.0f <= a && a <= fraction_[i] * rr) {
      a /= rr;
      if (a < fraction_[i]) {
        fraction_[i] = a;
        kind_[i] = c.kind;
      }
    }
  }
}

}  // namespace sfgm
