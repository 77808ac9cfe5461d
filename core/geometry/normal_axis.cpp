// Geometry revision 3's normal axis (normal_axis.h; format in geometry.h).

#include "core/geometry/normal_axis.h"

#include <bit>
#include <cstdlib>  // llabs

namespace ps::geometry {
namespace {

using Vector = std::array<std::int64_t, 3>;

constexpr std::int64_t kLimit = std::int64_t(1) << 24;

// Shifts every component right (magnitudes, so the same on both sides) until all are below
// 2^bits, keeping the direction up to rounding.
Vector reduced(Vector v, int bits) {
  std::uint64_t largest = 0;
  for (const std::int64_t x : v) largest |= static_cast<std::uint64_t>(x < 0 ? -x : x);
  const int shift = std::bit_width(largest) - bits;
  if (shift > 0)
    for (std::int64_t& x : v) x = x < 0 ? -(-x >> shift) : x >> shift;
  return v;
}

std::int64_t dot(const Vector& a, const Vector& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

std::int64_t floor_div(std::int64_t a, std::int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

std::int64_t clamped(std::int64_t x) { return x < -kLimit ? -kLimit : x > kLimit ? kLimit : x; }

std::int32_t width_of(std::int64_t d) {
  return static_cast<std::int32_t>(std::bit_width(static_cast<std::uint64_t>(d < 0 ? -d : d)));
}

}  // namespace

std::int64_t NormalAxis::prediction(std::int64_t d_a, std::int64_t d_b) const {
  // Correctors reach 2^32 on damaged input; clamped, each product stays below 2^47.
  std::int64_t numerator = -(normal[order[0]] * clamped(d_a) + normal[order[1]] * clamped(d_b));
  std::int64_t n_c = normal[order[2]];
  if (n_c < 0) {
    numerator = -numerator;
    n_c = -n_c;
  }
  return clamped(floor_div(2 * numerator + n_c, 2 * n_c));
}

std::array<std::int64_t, 3> NormalAxis::to_coded(const std::array<std::int64_t, 3>& d) const {
  std::array<std::int64_t, 3> coded = {d[order[0]], d[order[1]], d[order[2]]};
  if (predicts) coded[2] -= prediction(coded[0], coded[1]);
  return coded;
}

std::array<std::int64_t, 3> NormalAxis::from_coded(const std::array<std::int64_t, 3>& coded) const {
  std::array<std::int64_t, 3> d{};
  d[order[0]] = coded[0];
  d[order[1]] = coded[1];
  d[order[2]] = coded[2] + (predicts ? prediction(coded[0], coded[1]) : 0);
  return d;
}

NormalAxisChooser::Class NormalAxisChooser::class_of(const PlannedVertex& p) {
  return p.rule == Rule::within ? kWithin : p.count == 1 ? kAcrossOne : kAcrossSeveral;
}

NormalAxis NormalAxisChooser::axis_for(const PlaneTriangle* triangles, int count, Class cls) const {
  NormalAxis axis;
  Vector sum{}, first{};
  for (int t = 0; t < count; ++t) {
    const PlaneTriangle& triangle = triangles[t];
    Vector u, w;  // p1 - p2 and p3 - p2, below 2^24 in magnitude: the cross product below 2^49
    for (int k = 0; k < 3; ++k) {
      u[k] = triangle.p1[k] - triangle.p2[k];
      w[k] = triangle.p3[k] - triangle.p2[k];
    }
    const Vector n = reduced({u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]}, 20);
    if (n == Vector{}) continue;
    if (first == Vector{}) first = n;
    const bool flip = dot(n, first) < 0;  // a plane has no side: the candidates' orders differ
    for (int k = 0; k < 3; ++k) sum[k] += flip ? -n[k] : n[k];
  }
  int c = 0;  // the largest component (ties: the lower axis)
  for (int k = 1; k < 3; ++k)
    if (std::llabs(sum[k]) > std::llabs(sum[c])) c = k;
  if (sum[c] == 0) return axis;
  axis.normal = sum;
  axis.order = c == 0 ? std::array<int, 3>{1, 2, 0} : c == 1 ? std::array<int, 3>{0, 2, 1} : std::array<int, 3>{0, 1, 2};
  const Widths& widths = widths_[cls];
  axis.predicts = widths.predicted16 < widths.plain16;
  return axis;
}

NormalAxis NormalAxisChooser::axis_for(const PlannedVertex& p, const std::vector<std::array<std::uint32_t, 3>>& grid) const {
  if (p.rule != Rule::within && p.rule != Rule::across) return {};
  PlaneTriangle triangles[kMaxCandidates];
  const auto point = [&](std::uint32_t v) {
    return std::array<std::int64_t, 3>{grid[v][0], grid[v][1], grid[v][2]};
  };
  for (int c = 0; c < p.count; ++c)
    triangles[c] = {point(p.candidates[c].p1), point(p.candidates[c].p2), point(p.candidates[c].p3)};
  return axis_for(triangles, p.count, class_of(p));
}

void NormalAxisChooser::learn(Class cls, const NormalAxis& axis, const std::array<std::int64_t, 3>& d) {
  if (!axis.has_normal()) return;
  Widths& widths = widths_[cls];
  const std::int64_t plain = d[axis.order[2]];
  const std::int64_t predicted = plain - axis.prediction(d[axis.order[0]], d[axis.order[1]]);
  widths.plain16 += (16 * width_of(plain) - widths.plain16) / 16;
  widths.predicted16 += (16 * width_of(predicted) - widths.predicted16) / 16;
}

}  // namespace ps::geometry
