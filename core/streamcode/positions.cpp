// The streaming coder's positions (chapters-5-9 brief section 4.4): the header box's grid, and
// the bounding-box-less float32 coding with a guaranteed precision (positions.h).

#include "core/streamcode/positions.h"

#include <bit>
#include <cfloat>
#include <cmath>
#include <cstring>

namespace ps::streamcode {
namespace {

constexpr std::int64_t kLinear = std::int64_t(1) << 24;  // |j| < 2^24 below T
constexpr int kMinStep = -149, kMaxStep = 104;            // 2^-149: the smallest denormal

std::uint32_t bits_of(float f) { return std::bit_cast<std::uint32_t>(f); }
float float_of(std::int32_t word) { return std::bit_cast<float>(word); }
std::int32_t word_of(float f) { return std::bit_cast<std::int32_t>(f); }

// Float bits to integers in the floats' order (core/geometry's lossless mapping).
std::uint32_t ordered(std::uint32_t bits) { return bits & 0x80000000u ? ~bits : bits | 0x80000000u; }
std::uint32_t from_ordered(std::uint32_t code) { return code & 0x80000000u ? code & 0x7FFFFFFFu : ~code; }

}  // namespace

Positions Positions::quantized(const BoundingBox& box, unsigned bits) {
  Positions p;
  p.mode_ = PositionMode::quantized;
  p.bits_ = bits;
  p.grid_.bits = bits;
  p.grid_.convention = QuantizationConvention::polystream;
  p.grid_.min = box.min;
  p.grid_.max = box.max;
  for (int k = 0; k < 3; ++k) p.top_[k] = static_cast<std::int32_t>(p.grid_.top(k));
  p.step_ = p.grid_.step();
  return p;
}

Positions Positions::floating(unsigned bits) {
  Positions p;
  p.mode_ = PositionMode::floating;
  p.bits_ = bits;
  p.set_step(kMinStep);
  return p;
}

void Positions::set_step(int s) {
  s_ = s;
  if (s + 24 <= 127) {
    threshold_bits_ = bits_of(std::ldexp(1.0f, s + 24));
    max_code_ = kLinear + (std::int64_t(bits_of(FLT_MAX)) - threshold_bits_);
  } else {
    threshold_bits_ = 0;  // every float32 lies below T: FLT_MAX = (2^24 - 1) 2^104
    max_code_ = (kLinear - 1) >> (s - kMaxStep);
  }
}

const char* Positions::refuse(const std::array<double, 3>& position) const {
  for (int k = 0; k < 3; ++k) {
    const double x = position[k];
    if (mode_ == PositionMode::quantized) {
      const double t = std::floor((x - grid_.min[k]) / step_ + 0.5);
      if (!(t >= 0 && t <= top_[k])) return "lies outside the header's bounding box (or is not finite)";
    } else if (bits_ == 0) {
      const double back = static_cast<double>(static_cast<float>(x));
      if (std::memcmp(&back, &x, sizeof x) != 0)
        return "has a coordinate that is not a float32 value (the lossless float coding keeps float32 values "
               "bit-exact)";
    } else if (!(std::abs(x) <= FLT_MAX)) {
      return "has a coordinate that is not finite or beyond float32's range (the bounding-box-less coding stores "
             "float32)";
    }
  }
  return nullptr;
}

float Positions::round_to_step(double x) const {
  if (threshold_bits_ == 0 || std::abs(x) < static_cast<double>(std::bit_cast<float>(threshold_bits_))) {
    double j = std::round(std::ldexp(x, -s_));
    if (j > double(kLinear)) j = double(kLinear);
    if (j < -double(kLinear)) j = -double(kLinear);
    if (j == 0) j = 0;  // -0 too: one code, one value
    return static_cast<float>(std::ldexp(j, s_));  // exact: |j| <= 2^24, s >= -149
  }
  return static_cast<float>(x);  // at or above T: a float32 is a multiple of 2^s already
}

Grid Positions::represent(const std::array<double, 3>& position) const {
  Grid g;
  for (int k = 0; k < 3; ++k) {
    if (mode_ == PositionMode::quantized)
      g[k] = static_cast<std::int32_t>(std::floor((position[k] - grid_.min[k]) / step_ + 0.5));
    else if (bits_ == 0)
      g[k] = word_of(static_cast<float>(position[k]));
    else
      g[k] = word_of(round_to_step(position[k]));
  }
  return g;
}

std::array<double, 3> Positions::value(const Grid& g) const {
  if (mode_ == PositionMode::quantized)
    return {grid_.dequantize(static_cast<std::uint32_t>(g[0]), 0, step_),
            grid_.dequantize(static_cast<std::uint32_t>(g[1]), 1, step_),
            grid_.dequantize(static_cast<std::uint32_t>(g[2]), 2, step_)};
  return {double(float_of(g[0])), double(float_of(g[1])), double(float_of(g[2]))};
}

Grid Positions::float_parallelogram(const Grid& a, const Grid& b, const Grid& c) const {
  Grid g;
  for (int k = 0; k < 3; ++k) {
    double p = double(float_of(a[k])) + double(float_of(b[k])) - double(float_of(c[k]));
    if (!std::isfinite(p)) p = 0;  // lossless input with infinities or NaN
    if (p > FLT_MAX) p = FLT_MAX;
    if (p < -FLT_MAX) p = -FLT_MAX;
    g[k] = word_of(static_cast<float>(p));
  }
  return g;
}

std::int64_t Positions::code(float v) const {
  const float magnitude = std::abs(v);
  if (threshold_bits_ == 0 || bits_of(magnitude) < threshold_bits_)
    return static_cast<std::int64_t>(std::ldexp(double(v), -s_));
  const std::int64_t c = kLinear + (std::int64_t(bits_of(magnitude)) - threshold_bits_);
  return v < 0 ? -c : c;
}

float Positions::from_code(std::int64_t c) const {
  const std::int64_t magnitude = c < 0 ? -c : c;
  if (threshold_bits_ == 0 || magnitude < kLinear) return static_cast<float>(std::ldexp(double(c), s_));
  const float f = std::bit_cast<float>(static_cast<std::uint32_t>(threshold_bits_ + (magnitude - kLinear)));
  return c < 0 ? -f : f;
}

geometry::PlaneTriangle Positions::plane(const PlaneCorners& corners) const {
  const bool grid = mode_ == PositionMode::quantized;
  const auto point = [&](const Grid& g) {
    std::array<std::int64_t, 3> p;
    for (int k = 0; k < 3; ++k) {
      const std::int64_t c = grid ? g[k] : code(float_of(g[k]));
      p[k] = c < -kLinear ? -kLinear : c > kLinear ? kLinear : c;  // grid values are below 2^24
    }
    return p;
  };
  return {point(corners[0]), point(corners[1]), point(corners[2])};
}

Corrector Positions::corrector(const Grid& actual, const Grid& prediction) const {
  Corrector d;
  for (int k = 0; k < 3; ++k) {
    if (mode_ == PositionMode::quantized) {
      const std::int64_t range = std::int64_t(top_[k]) + 1, low = -(range / 2);
      d[k] = std::int64_t(actual[k]) - prediction[k];
      if (d[k] < low) d[k] += range;
      else if (d[k] > low + range - 1) d[k] -= range;
    } else if (bits_ == 0) {
      const std::uint32_t difference = ordered(static_cast<std::uint32_t>(actual[k])) -
                                       ordered(static_cast<std::uint32_t>(prediction[k]));
      d[k] = static_cast<std::int32_t>(difference);
    } else {
      const std::int64_t n = 2 * max_code_ + 1;
      d[k] = code(float_of(actual[k])) - code(round_to_step(float_of(prediction[k])));
      if (d[k] > max_code_) d[k] -= n;
      else if (d[k] < -max_code_) d[k] += n;
    }
  }
  return d;
}

bool Positions::apply(const Grid& prediction, const Corrector& d, Grid& out) const {
  for (int k = 0; k < 3; ++k) {
    if (mode_ == PositionMode::quantized) {
      const std::int64_t range = std::int64_t(top_[k]) + 1;
      std::int64_t x = std::int64_t(prediction[k]) + d[k];
      if (x < 0) x += range;
      else if (x > top_[k]) x -= range;
      if (x < 0 || x > top_[k]) return false;
      out[k] = static_cast<std::int32_t>(x);
    } else if (bits_ == 0) {
      if (d[k] < INT32_MIN || d[k] > INT32_MAX) return false;
      const std::uint32_t c = ordered(static_cast<std::uint32_t>(prediction[k])) + static_cast<std::uint32_t>(d[k]);
      out[k] = static_cast<std::int32_t>(from_ordered(c));
    } else {
      const std::int64_t n = 2 * max_code_ + 1;
      std::int64_t c = code(round_to_step(float_of(prediction[k]))) + d[k];
      if (c > max_code_) c -= n;
      else if (c < -max_code_) c += n;
      if (c > max_code_ || c < -max_code_) return false;
      out[k] = word_of(from_code(c));
    }
  }
  return true;
}

void Positions::learn_float(const Grid& g) {
  double range = 0;
  for (int k = 0; k < 3; ++k) {
    const double x = float_of(g[k]);
    if (!seen_ || x < min_[k]) min_[k] = x;
    if (!seen_ || x > max_[k]) max_[k] = x;
    range = std::max(range, max_[k] - min_[k]);
  }
  seen_ = true;
  if (range == 0) return;
  int s = std::ilogb(range) + 1 - static_cast<int>(bits_);
  s = s < kMinStep ? kMinStep : s > kMaxStep ? kMaxStep : s;
  if (s != s_) set_step(s);
}

}  // namespace ps::streamcode
