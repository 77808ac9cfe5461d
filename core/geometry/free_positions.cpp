// Free positions (see free_positions.h): the encoder's nearest-neighbour search (nanoflann's
// k-d tree) and the reference coding.

#include "core/geometry/free_positions.h"

#include <nanoflann.hpp>

#include <bit>

#include "core/geometry/prediction.h"

namespace ps::geometry {
namespace {

// nanoflann's dataset interface over the referenced positions (grid values as doubles: exact,
// and squared distances below 2^50 are exact too).
struct ReferencedCloud {
  std::span<const std::array<std::uint32_t, 3>> q;
  std::vector<std::uint32_t> members;  // indices into q
  std::size_t kdtree_get_point_count() const { return members.size(); }
  double kdtree_get_pt(std::uint32_t i, std::size_t axis) const { return double(q[members[i]][axis]); }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};
using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, ReferencedCloud, double>,
                                                 ReferencedCloud, 3, std::uint32_t>;

}  // namespace

std::vector<std::uint32_t> nearest_referenced(std::span<const std::array<std::uint32_t, 3>> q,
                                              std::span<const std::uint8_t> referenced) {
  std::vector<std::uint32_t> nearest(q.size(), kNoVertex);
  ReferencedCloud cloud{q, {}};
  bool any_free = false;
  for (std::uint32_t v = 0; v < q.size(); ++v) {
    if (referenced[v]) cloud.members.push_back(v);
    else any_free = true;
  }
  if (!any_free || cloud.members.empty()) return nearest;
  const Tree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  for (std::uint32_t v = 0; v < q.size(); ++v) {
    if (referenced[v]) continue;
    const double query[3] = {double(q[v][0]), double(q[v][1]), double(q[v][2])};
    std::uint32_t found = 0;
    double distance = 0;
    if (tree.knnSearch(query, 1, &found, &distance) == 1) nearest[v] = cloud.members[found];
  }
  return nearest;
}

void ReferenceCoder::encode(RangeEncoder& encoder, std::uint32_t reference) {
  near_.encode(encoder, reference != kNoVertex);
  if (reference == kNoVertex) return;
  const std::uint64_t z = zigzag(std::int64_t(reference) - previous_);
  const unsigned w = static_cast<unsigned>(std::bit_width(z));
  width_.encode(encoder, w);
  if (w >= 2) encoder.encode_bits(static_cast<std::uint32_t>(z - (std::uint64_t(1) << (w - 1))), w - 1);
  previous_ = reference;
}

std::optional<std::int64_t> ReferenceCoder::decode(RangeDecoder& decoder) {
  if (!near_.decode(decoder)) return std::nullopt;
  const unsigned w = width_.decode(decoder);
  std::uint64_t z = w;  // 0 or 1
  if (w >= 2) z = (std::uint64_t(1) << (w - 1)) + decoder.decode_bits(w - 1);
  const std::int64_t difference = z & 1u ? -std::int64_t(z >> 1) - 1 : std::int64_t(z >> 1);
  previous_ += difference;
  return previous_;
}

unsigned ReferenceCoder::estimate(std::uint32_t reference) const {
  return 1 + static_cast<unsigned>(std::bit_width(zigzag(std::int64_t(reference) - previous_)));
}

int triangles_around(const CornerIndex& index, std::uint32_t r, std::span<const std::array<std::uint32_t, 3>> q,
                     PlaneTriangle (&out)[kMaxPlaneFaces]) {
  const auto point = [&](std::uint32_t v) { return std::array<std::int64_t, 3>{q[v][0], q[v][1], q[v][2]}; };
  int count = 0;
  for (std::uint32_t e = index.start[r]; e < index.start[r + 1] && count < kMaxPlaneFaces; ++e) {
    const CornerEntry& corner = index.entries[e];
    if (corner.degree >= 3) out[count++] = {point(corner.prev), point(r), point(corner.next)};
  }
  return count;
}

}  // namespace ps::geometry
