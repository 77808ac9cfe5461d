#pragma once
// The streaming coder's two position representations (chapters-5-9 brief section 4.4): the
// header box's integer grid (mode 1), and the bounding-box-less float32 coding (mode 2) that
// needs no box in advance. Both keep a position as three 32-bit words (grid integers, or the
// bits of float32 values), predict with a + b - c or a copy, and turn actual - prediction into
// integer correctors for core/geometry's CorrectorCoder, so the op coding never sees the mode.
//
// FLOAT MODE, k bits (k = 8..24). Both sides keep the running bounding box of the positions
// decoded so far; R is its longest side and E = floor(log2 R) + 1 (so 2^(E-1) <= R < 2^E).
// The next position is coded at the step 2^s, s = E - k clamped to [-149, 104] (s = -149 while
// R = 0): the representable values V_s are the float32 values that are multiples of 2^s,
// i.e. a float whose mantissa bits below 2^s are dropped (values below 2^s/2 collapse to 0).
// Below T = 2^(s+24) they form the uniform grid j 2^s, |j| < 2^24; from T on every float32 is
// a multiple of 2^s already (its own precision is coarser than the step: nothing is dropped).
// A value's code is j below T and sign * (2^24 + float bits(|v|) - float bits(T)) from T on, so
// actual - prediction counts the representable values between them (a small integer for a good
// prediction, across zero and across binades alike); it is wrapped into [-C, C], C the largest
// code. Positions are quantized to the nearest value of V_s; predictions are computed in double
// from the decoded floats, rounded to float32 (clamped to +-FLT_MAX), then to V_s.
//   GUARANTEE: every decoded coordinate x' of an input coordinate x satisfies
//     |x' - x| <= max(2^(floor(log2 L) - k), |float32(x) - x|),
//   L the longest side of the decoded positions' bounding box (the step only coarsens as the
//   box grows, and never beyond its final value). The second term is 0 for float32 input (SMB,
//   PLY float, STL, SMA with `# positions float32`). In terms of the input box's longest side
//   L_in: 2^(floor(log2 L) - k) <= L / 2^k <= L_in / (2^k - 2). Decoded positions are float32.
// LOSSLESS (k = 0): every coordinate must be a float32 value; its bits map to integers in the
// floats' order (core/geometry's lossless mapping) and actual - prediction wraps modulo 2^32:
// bit-exact, negative zero, denormals, infinities and NaN payloads included. A prediction that
// is not finite is replaced by +0 (NaN bits would differ between platforms).

#include <array>
#include <cstdint>
#include <optional>

#include "core/geometry/geometry.h"
#include "core/geometry/grid_coder.h"
#include "core/geometry/normal_axis.h"
#include "core/stream/stream.h"
#include "core/streamcode/boundary.h"

namespace ps::streamcode {

enum class PositionMode : std::uint8_t { quantized = 1, floating = 2 };
using Corrector = std::array<std::int64_t, 3>;
// The three corners whose triangle a parallelogram was made in (p1, p2, p3: the normal is
// (p1 - p2) x (p3 - p2)), for the normal axis.
using PlaneCorners = std::array<Grid, 3>;

class Positions {
 public:
  // Mode 1 over `box` at `bits`, or mode 2 at `bits` (0: lossless).
  static Positions quantized(const BoundingBox& box, unsigned bits);
  static Positions floating(unsigned bits);

  PositionMode mode() const { return mode_; }
  // Mode 1: per axis the largest grid value.
  geometry::GridTop grid_top() const {
    return {static_cast<std::uint32_t>(top_[0]), static_cast<std::uint32_t>(top_[1]), static_cast<std::uint32_t>(top_[2])};
  }
  unsigned bits() const { return bits_; }

  // Why the input coordinate cannot be coded, or nullptr (checked when the vertex is read).
  const char* refuse(const std::array<double, 3>& position) const;
  // The coded value of an input position at the current state (the encoder's side).
  Grid represent(const std::array<double, 3>& position) const;
  // The position a coded value stands for (the decoder's output).
  std::array<double, 3> value(const Grid& g) const;

  // a + b - c.
  Grid parallelogram(const Grid& a, const Grid& b, const Grid& c) const {
    if (mode_ == PositionMode::quantized) [[likely]] {
      Grid g;
      for (int k = 0; k < 3; ++k) {
        const std::int64_t p = std::int64_t(a[k]) + b[k] - c[k];
        g[k] = static_cast<std::int32_t>(p < 0 ? 0 : p > top_[k] ? top_[k] : p);
      }
      return g;
    }
    return float_parallelogram(a, b, c);
  }
  // A coded value as a point of the linear grid the correctors count in, for the normal axis
  // (version 5): mode 1 the grid integers; mode 2 lossy the codes at the current step, clamped
  // to +-2^24 (beyond T codes count floats, not steps: a rough point is still a valid plane).
  geometry::PlaneTriangle plane(const PlaneCorners& corners) const;
  // actual - prediction, wrapped.
  Corrector corrector(const Grid& actual, const Grid& prediction) const;
  // prediction + d; false when the result is not a coded value (damaged input).
  bool apply(const Grid& prediction, const Corrector& d, Grid& out) const;
  // Every coded position passes here after it is coded (the float mode's running box).
  void learn(const Grid& g) {
    if (mode_ == PositionMode::floating && bits_ > 0) learn_float(g);
  }

 private:
  Grid float_parallelogram(const Grid& a, const Grid& b, const Grid& c) const;
  void learn_float(const Grid& g);
  // Float mode, lossy: the code of a representable value, and back.
  std::int64_t code(float v) const;
  float from_code(std::int64_t c) const;
  float round_to_step(double x) const;  // nearest representable value

  PositionMode mode_ = PositionMode::quantized;
  unsigned bits_ = 16;
  // Quantized.
  Quantization grid_;
  std::array<std::int32_t, 3> top_{};
  double step_ = 1;
  // Float, lossy: the running box and the step's exponent with what follows from it.
  bool seen_ = false;
  std::array<double, 3> min_{}, max_{};
  int s_ = -149;
  std::uint32_t threshold_bits_ = 0;  // float bits of T = 2^(s+24); 0 when T is beyond float32
  std::int64_t max_code_ = 0;         // C
  void set_step(int s);
};

}  // namespace ps::streamcode
