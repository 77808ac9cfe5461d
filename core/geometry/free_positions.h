#pragma once
// Positions no face references ("free" positions; internal header, the format is in
// geometry.h). Scanned meshes carry such points (bun_zipper: 1113 of 35947, scattered through
// the file but lying next to the surface). Geometry revision 2 codes each one as an offset from
// a position coded before it, named by its difference from the previous free position's
// reference: a few bits when the free positions are sorted by their nearest referenced
// position (free_position_order), instead of a delta from the previously coded position, which
// costs about their raw size.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/coding/coding.h"
#include "core/geometry/geometry.h"
#include "core/geometry/normal_axis.h"
#include "core/geometry/prediction.h"

namespace ps::geometry {

// Per position (grid values), the nearest position with `referenced` set (squared distance;
// ties: whichever the k-d tree finds first, deterministic for the same input), for those with it
// clear; kNoVertex for the referenced ones and when no position is referenced.
std::vector<std::uint32_t> nearest_referenced(std::span<const std::array<std::uint32_t, 3>> q,
                                              std::span<const std::uint8_t> referenced);

// A free position's reference: a flag (coded near a reference, or as before from the previous
// position), then zigzag(reference - previous reference) as its bit width (adaptive) and the
// bits below its leading one (raw).
class ReferenceCoder {
 public:
  void encode(RangeEncoder& encoder, std::uint32_t reference);  // kNoVertex: not near
  // nullopt for "not near"; otherwise the reference, which the caller validates (damaged
  // input can give any value, negative ones too).
  std::optional<std::int64_t> decode(RangeDecoder& decoder);
  // The bits encode() would spend, roughly (its widths): for the encoder's choice.
  unsigned estimate(std::uint32_t reference) const;

 private:
  static std::uint64_t zigzag(std::int64_t value) {
    return value < 0 ? (std::uint64_t(-(value + 1)) << 1) | 1u : std::uint64_t(value) << 1;
  }
  BitModel near_;
  SymbolModel width_{34};  // zigzag of a difference of two 32-bit indices: widths 0 .. 33
  std::int64_t previous_ = 0;
};

// The surface around a referenced position r, for a NEAR offset's normal axis (revision 3):
// the free points of a scan lie on the surface next to their reference, so their offset is
// nearly in its tangent plane. The triangles (previous corner, r, next corner) of r's first
// kMaxPlaneFaces corners in faces of three or more (the planner's corner index, in face
// order); returns how many.
inline constexpr int kMaxPlaneFaces = 16;
int triangles_around(const CornerIndex& index, std::uint32_t r, std::span<const std::array<std::uint32_t, 3>> q,
                     PlaneTriangle (&out)[kMaxPlaneFaces]);

}  // namespace ps::geometry
