// Uniform quantization over the bounding box's longest side (chapters-5-9 brief section 4.4;
// the two conventions, Polystream's and Draco's, are documented in geometry.h).

#include <cmath>
#include <string>

#include "core/common/error.h"
#include "core/geometry/geometry.h"

namespace ps {
namespace {

std::uint32_t max_grid_value(unsigned bits) { return (1u << bits) - 1; }

}  // namespace

Quantization Quantization::fit(std::span<const std::array<double, 3>> positions, unsigned bits,
                               QuantizationConvention convention) {
  if (bits < kMinBits || bits > kMaxBits)
    throw Error("geometry: quantization bits must be 8..24, not " + std::to_string(bits));
  Quantization q;
  q.bits = bits;
  q.convention = convention;
  for (std::size_t v = 0; v < positions.size(); ++v) {
    for (int k = 0; k < 3; ++k) {
      double x = positions[v][k];
      if (!std::isfinite(x) || (convention == QuantizationConvention::draco && !std::isfinite(float(x))))
        throw Error({}, Location::element(v), "geometry: cannot quantize a non-finite coordinate");
      if (convention == QuantizationConvention::draco) x = static_cast<float>(x);
      if (v == 0 || x < q.min[k]) q.min[k] = x;
      if (v == 0 || x > q.max[k]) q.max[k] = x;
    }
  }
  return q;
}

double Quantization::step() const {
  if (convention == QuantizationConvention::draco) {
    float range = 0;
    for (int k = 0; k < 3; ++k) range = std::max(range, static_cast<float>(max[k]) - static_cast<float>(min[k]));
    if (range == 0.f) range = 1.f;
    return range / static_cast<float>(max_grid_value(bits));
  }
  double longest = 0;
  for (int k = 0; k < 3; ++k) longest = std::max(longest, max[k] - min[k]);
  if (longest == 0) longest = 1;
  return longest / max_grid_value(bits);
}

std::uint32_t Quantization::top(int axis) const {
  // The grid value of the box's max, never above 2^B - 1 (rounding could otherwise add one).
  const Quantization& self = *this;
  double t;
  if (convention == QuantizationConvention::draco) {
    float range = 0;
    for (int k = 0; k < 3; ++k) range = std::max(range, static_cast<float>(max[k]) - static_cast<float>(min[k]));
    if (range == 0.f) range = 1.f;
    const float inverse = static_cast<float>(max_grid_value(bits)) / range;
    t = std::floor((static_cast<float>(max[axis]) - static_cast<float>(min[axis])) * inverse + 0.5f);
  } else {
    t = std::floor((max[axis] - min[axis]) / self.step() + 0.5);
  }
  // !(t > 0) also catches NaN: a hostile box so small that its step underflows to 0 gives 0 / 0.
  if (!(t > 0)) return 0;
  return t >= max_grid_value(bits) ? max_grid_value(bits) : static_cast<std::uint32_t>(t);
}

std::uint32_t Quantization::quantize(double x, int axis) const {
  double t;
  if (convention == QuantizationConvention::draco) {
    float range = 0;
    for (int k = 0; k < 3; ++k) range = std::max(range, static_cast<float>(max[k]) - static_cast<float>(min[k]));
    if (range == 0.f) range = 1.f;
    const float inverse = static_cast<float>(max_grid_value(bits)) / range;
    t = std::floor((static_cast<float>(x) - static_cast<float>(min[axis])) * inverse + 0.5f);
  } else {
    t = std::floor((x - min[axis]) / step() + 0.5);
  }
  const std::uint32_t limit = top(axis);
  if (!(t > 0)) return 0;  // NaN as well (see top)
  return t >= limit ? limit : static_cast<std::uint32_t>(t);
}

double Quantization::dequantize(std::uint32_t q, int axis) const { return dequantize(q, axis, step()); }

double Quantization::dequantize(std::uint32_t q, int axis, double step) const {
  if (convention == QuantizationConvention::draco)
    return static_cast<float>(static_cast<float>(q) * static_cast<float>(step)) + static_cast<float>(min[axis]);
  return min[axis] + q * step;
}

}  // namespace ps
