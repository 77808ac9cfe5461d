#pragma once
// The normal axis (internal header; geometry revision 3, documented in geometry.h). A
// parallelogram's error lies mostly in the plane of the triangles it was made from, so
//  - the axis nearest that plane's normal is coded last, in the models of the third axis (its
//    correctors are the small ones: they stop sharing models with the large in-plane ones);
//  - where it has paid so far, its corrector is also predicted from the other two (the offset
//    lying in the plane): on planar polygons (CAD, quads) that removes most of it; on curved
//    scanned surfaces the in-plane errors are larger than the bend, and the prediction would
//    add their noise, so a running comparison per rule class switches it off there.
// Integers only, so both sides compute the same prediction on every platform.

#include <array>
#include <cstdint>
#include <vector>

#include "core/geometry/prediction.h"

namespace ps::geometry {

struct NormalAxis {
  // The axes in coding order: the two others in increasing order, then the normal axis; a
  // vertex without a normal keeps x y z.
  std::array<int, 3> order{0, 1, 2};
  std::array<std::int64_t, 3> normal{};  // each component below 2^22; all 0: no normal
  bool predicts = false;                  // whether the normal axis' corrector is predicted
  // The in-plane prediction of the last to_coded / from_coded (with a normal), for learning.
  std::int64_t in_plane = 0;

  bool has_normal() const { return normal[order[2]] != 0; }
  // The normal axis corrector's prediction from the two others: the offset (d_a, d_b, t) in
  // the plane, t = round(-(n_a d_a + n_b d_b) / n_c), inputs and result clamped to +-2^24.
  std::int64_t prediction(std::int64_t d_a, std::int64_t d_b) const;
  // d (x y z) as coded: in `order`, the last less its prediction when `predicts`; and back.
  std::array<std::int64_t, 3> to_coded(const std::array<std::int64_t, 3>& d);
  std::array<std::int64_t, 3> from_coded(const std::array<std::int64_t, 3>& coded);
};

// A triangle whose plane a prediction was made in: the normal is (p1 - p2) x (p3 - p2). Grid
// integers, |p| <= 2^24.
struct PlaneTriangle {
  std::array<std::int64_t, 3> p1, p2, p3;
};

// Whether predicting the normal axis' corrector has paid, per class of position: running
// averages of the corrector's bit width with and without the prediction, both known to both
// sides after each position.
class NormalAxisChooser {
 public:
  // WITHIN; ACROSS from one parallelogram (the streaming coder's ADD too); from several; a
  // free position's NEAR offset (the faces around its reference).
  enum Class : int { kWithin = 0, kAcrossOne = 1, kAcrossSeveral = 2, kNear = 3 };
  static constexpr int kClasses = 4;

  // The plane of `triangles` (the sum of their normals, each turned to agree with the first,
  // then reduced below 2^22) and whether to predict; degenerate triangles give no normal.
  NormalAxis axis_for(const PlaneTriangle* triangles, int count, Class c) const;
  // The same for a WITHIN or ACROSS position of the plan (its candidates' triangles); other
  // rules give no normal.
  NormalAxis axis_for(const PlannedVertex& p, const std::vector<std::array<std::uint32_t, 3>>& grid) const;
  static Class class_of(const PlannedVertex& p);
  // After coding the position's correctors d (x y z) through `axis`.
  void learn(Class c, const NormalAxis& axis, const std::array<std::int64_t, 3>& d);

 private:
  struct Widths {
    std::int32_t plain16 = 0, predicted16 = 0;  // running average bit widths, in 1/16 bits
  };
  Widths widths_[kClasses];
  // Whether the prediction has paid in this class so far.
  bool predicts(Class c) const { return widths_[c].predicted16 < widths_[c].plain16; }
};

}  // namespace ps::geometry
