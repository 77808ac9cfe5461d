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

// GCC's and Clang's 128-bit integer (__extension__: not ISO C++, which -Wpedantic reports).
__extension__ using Wide = __int128;

// Whether a . b < 0, exactly: the components reach 2^51, their products 2^102.
bool opposed(const Vector& a, const Vector& b) {
  const Wide dot = static_cast<Wide>(a[0]) * b[0] + static_cast<Wide>(a[1]) * b[1] + static_cast<Wide>(a[2]) * b[2];
  return dot < 0;
}

std::int64_t floor_div(std::int64_t a, std::int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

std::int64_t clamped(std::int64_t x) { return x < -kLimit ? -kLimit : x > kLimit ? kLimit : x; }

std::int32_t width_of(std::int64_t d) {
  return static_cast<std::int32_t>(std::bit_width(static_cast<std::uint64_t>(d < 0 ? -d : d)));
}

// The running sum of a position's triangle normals, each turned to agree with the first
// non-zero one. |p| <= 2^24: differences below 2^25, each normal's components below 2^51, the
// sum of sixteen (kMaxPlaneFaces, free_positions.h) below 2^55.
struct NormalSum {
  Vector sum{}, first{};
  bool any = false;
  template <typename Point>
  void add(const Point& p1, const Point& p2, const Point& p3) {
    const std::int64_t u0 = std::int64_t(p1[0]) - p2[0], u1 = std::int64_t(p1[1]) - p2[1], u2 = std::int64_t(p1[2]) - p2[2];
    const std::int64_t w0 = std::int64_t(p3[0]) - p2[0], w1 = std::int64_t(p3[1]) - p2[1], w2 = std::int64_t(p3[2]) - p2[2];
    const Vector n = {u1 * w2 - u2 * w1, u2 * w0 - u0 * w2, u0 * w1 - u1 * w0};
    if (n[0] == 0 && n[1] == 0 && n[2] == 0) return;
    if (!any) {  // the first agrees with itself: no product to compute
      first = sum = n;
      any = true;
      return;
    }
    const bool flip = opposed(n, first);  // a plane has no side: the candidates' orders differ
    for (int k = 0; k < 3; ++k) sum[k] += flip ? -n[k] : n[k];
  }
};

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

std::array<std::int64_t, 3> NormalAxis::to_coded(const std::array<std::int64_t, 3>& d) {
  std::array<std::int64_t, 3> coded = {d[order[0]], d[order[1]], d[order[2]]};
  if (!has_normal()) return coded;
  in_plane = prediction(coded[0], coded[1]);
  if (predicts) coded[2] -= in_plane;
  return coded;
}

std::array<std::int64_t, 3> NormalAxis::from_coded(const std::array<std::int64_t, 3>& coded) {
  std::array<std::int64_t, 3> d{};
  d[order[0]] = coded[0];
  d[order[1]] = coded[1];
  d[order[2]] = coded[2];
  if (!has_normal()) return d;
  in_plane = prediction(coded[0], coded[1]);
  if (predicts) d[order[2]] += in_plane;
  return d;
}

namespace {

NormalAxis axis_of(const NormalSum& normals, bool predicts) {
  NormalAxis axis;
  const Vector& sum = normals.sum;
  int c = 0;  // the largest component (ties: the lower axis)
  for (int k = 1; k < 3; ++k)
    if (std::llabs(sum[k]) > std::llabs(sum[c])) c = k;
  if (sum[c] == 0) return axis;
  axis.normal = reduced(sum, 22);
  axis.order = c == 0 ? std::array<int, 3>{1, 2, 0} : c == 1 ? std::array<int, 3>{0, 2, 1} : std::array<int, 3>{0, 1, 2};
  axis.predicts = predicts;
  return axis;
}

}  // namespace

NormalAxisChooser::Class NormalAxisChooser::class_of(const PlannedVertex& p) {
  return p.rule == Rule::within ? kWithin : p.count == 1 ? kAcrossOne : kAcrossSeveral;
}

NormalAxis NormalAxisChooser::axis_for(const PlaneTriangle* triangles, int count, Class cls) const {
  NormalSum normals;
  for (int t = 0; t < count; ++t) normals.add(triangles[t].p1, triangles[t].p2, triangles[t].p3);
  return axis_of(normals, predicts(cls));
}

NormalAxis NormalAxisChooser::axis_for(const PlannedVertex& p, const std::vector<std::array<std::uint32_t, 3>>& grid) const {
  if (p.rule != Rule::within && p.rule != Rule::across) return {};
  NormalSum normals;
  for (int c = 0; c < p.count; ++c) normals.add(grid[p.candidates[c].p1], grid[p.candidates[c].p2], grid[p.candidates[c].p3]);
  return axis_of(normals, predicts(class_of(p)));
}

void NormalAxisChooser::learn(Class cls, const NormalAxis& axis, const std::array<std::int64_t, 3>& d) {
  if (!axis.has_normal()) return;
  Widths& widths = widths_[cls];
  const std::int64_t plain = d[axis.order[2]];
  widths.plain16 += (16 * width_of(plain) - widths.plain16) / 16;
  widths.predicted16 += (16 * width_of(plain - axis.in_plane) - widths.predicted16) / 16;
}

}  // namespace ps::geometry
