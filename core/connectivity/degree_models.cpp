// Compressing the degree coder's symbols with duality prediction (dissertation section 4.2):
// face degrees predicted by the degrees of the focus vertices, vertex degrees by the degree of
// the face that introduces them, impossible entries disabled, offsets in their known ranges.

#include <algorithm>
#include <array>
#include <stdexcept>
#include <vector>

#include "core/coding/coding.h"
#include "core/connectivity/degree_coder.h"

namespace ps::connectivity::degree {
namespace {

constexpr std::uint32_t kFaceEntries = 4;    // 3, 4, 5, escape
constexpr std::uint32_t kVertexEntries = 9;  // 2 .. 9, escape
constexpr std::uint32_t kHeaderExtension = 15;  // in the most-frequent-vertex-entry field: extensions follow
constexpr std::uint32_t kLargeFace = 6;      // the smallest polygon degree behind the escape
constexpr std::uint32_t kLargeVertex = 10;
constexpr std::uint32_t kLargeDirect = 4;    // large-degree values coded directly (4 learns fastest on the shared meshes)

std::uint32_t face_entry(std::uint32_t degree) { return degree <= 5 ? degree - 3 : 3; }
std::uint32_t vertex_entry(std::uint32_t degree) { return degree <= 9 ? degree - 2 : 8; }

// The vertex entries the header enables, nearest to the most frequent one first (ties: the
// smaller degree first).
std::vector<std::uint32_t> entry_order(std::uint32_t mask, std::uint32_t mode_entry, std::uint32_t entries) {
  std::vector<std::uint32_t> order;
  const int mode = static_cast<int>(mode_entry);
  for (int d = 0; d < int(entries); ++d) {
    for (const int e : {mode - d, mode + d}) {
      if (e < 0 || e >= int(entries) || (d == 0 && e != mode) || !(mask >> e & 1)) continue;
      if (d == 0 && !order.empty()) continue;
      order.push_back(static_cast<std::uint32_t>(e));
    }
  }
  return order;
}
std::vector<std::uint32_t> vertex_order(const Header& header) {
  return entry_order(header.vertex_mask, header.vertex_mode, kVertexEntries);
}

// Revision 1's adaptation of the vertex-degree decisions (FastBitModel): measured on the
// shared meshes, an increment of 4 and a limit of 256 gave the lowest rates on the
// dissertation's polygon meshes (increments 1, 2, 4 and limits 256, 1024, 8192 tried).
constexpr std::uint32_t kFastIncrement = 4, kFastLimit = 256;
FastBitModel fast_bit() { return FastBitModel(kFastIncrement, kFastLimit); }
// Face degrees, add/split/merge and the hole flag are skewed (a few percent of the other
// side): a longer memory (limit 1024) keeps their cost down on large meshes (bun_zipper 1.131 ->
// 1.114, lato270 0.183 -> 0.168 bpv against 256) for 0.001 to 0.02 bpv on the small ones.
constexpr std::uint32_t kSkewedLimit = 1024;
FastBitModel skewed_bit() { return FastBitModel(kFastIncrement, kSkewedLimit); }

}  // namespace

class Models {
 public:
  Models(const Header& header, std::uint64_t corners, std::uint8_t revision)
      : header_(header),
        per_bit_(revision >= 1),
        vertex_order_(vertex_order(header)),
        face_order_(entry_order(header.face_mask, header.face_mode, kFaceEntries)),
        large_faces_(kLargeDirect, bound(corners)),
        large_vertices_(16, bound(2 * corners)) {
    for (SymbolModel& model : faces_) apply(model, header.face_mask, kFaceEntries, 0);
    if (!header.splits) op_.disable(1);
    if (!header.merges) op_.disable(2);
    for (auto& context : fast_vertices_) context.fill(fast_bit());
    for (auto& context : fast_faces_) context.fill(skewed_bit());
    fast_hole_ = fast_op_[0] = fast_op_[1] = skewed_bit();
    fast_near_hole_ = fast_bit();
  }

  // Revision 1: a chain of decisions "is it this entry?" over the entries in `order` that are
  // possible (mask, lowest); the last possible one is implied.
  template <typename Bits>
  void encode_chain(RangeEncoder& encoder, Bits& bits, const std::vector<std::uint32_t>& order, std::uint32_t lowest,
                    std::uint32_t entry) {
    std::size_t left = 0;
    for (const std::uint32_t e : order) left += e >= lowest;
    for (std::size_t i = 0; i < order.size() && left > 1; ++i) {
      if (order[i] < lowest) continue;
      const bool here = order[i] == entry;
      bits[i].encode(encoder, here);
      if (here) return;
      --left;
    }
  }
  template <typename Bits>
  std::uint32_t decode_chain(RangeDecoder& decoder, Bits& bits, const std::vector<std::uint32_t>& order,
                             std::uint32_t lowest) {
    std::size_t left = 0;
    for (const std::uint32_t e : order) left += e >= lowest;
    if (left == 0) throw Inconsistent{"no face degree is possible at this focus"};
    std::uint32_t last = kNoNode;
    for (std::size_t i = 0; i < order.size(); ++i) {
      if (order[i] < lowest) continue;
      last = order[i];
      if (left == 1) return last;
      if (bits[i].decode(decoder)) return last;
      --left;
    }
    return last;
  }

  // Revision 1's add / split / merge: "add?", then "split?" (merge possible only with a stack).
  void encode_op(RangeEncoder& encoder, std::uint32_t stack_size, std::uint8_t op) {
    const bool split = header_.splits, merge = header_.merges && stack_size > 0;
    if (!split && !merge) return;
    fast_op_[0].encode(encoder, op != 0);
    if (op != 0 && split && merge) fast_op_[1].encode(encoder, op == 2);
  }
  std::uint8_t decode_op(RangeDecoder& decoder, std::uint32_t stack_size) {
    const bool split = header_.splits, merge = header_.merges && stack_size > 0;
    if (!split && !merge) return 0;
    if (!fast_op_[0].decode(decoder)) return 0;
    if (split && merge) return fast_op_[1].decode(decoder) ? 2 : 1;
    return split ? 1 : 2;
  }

  // Enables exactly the entries in `mask` at or above `lowest`; false when none would be.
  static bool apply(SymbolModel& model, std::uint32_t mask, std::uint32_t entries, std::uint32_t lowest) {
    bool any = false;
    for (std::uint32_t e = 0; e < entries; ++e)
      if ((mask >> e & 1) && e >= lowest) {
        model.enable(e);
        any = true;
      }
    if (!any) return false;
    for (std::uint32_t e = 0; e < entries; ++e)
      if (!((mask >> e & 1) && e >= lowest)) model.disable(e);
    return true;
  }

  // The lowest possible face entry for a focus of this width (entries below the width are
  // impossible; the escape is always possible when degrees of 6 or more occur).
  static std::uint32_t lowest_entry(std::uint32_t width) { return width <= 3 ? 0 : std::min<std::uint32_t>(width - 3, 3); }

  SymbolModel& face_model(int context, std::uint32_t width) {
    SymbolModel& model = faces_[context];
    if (!apply(model, header_.face_mask, kFaceEntries, lowest_entry(width)))
      throw Inconsistent{"no face degree is possible at this focus"};
    return model;
  }
  void restore_face_model(int context, std::uint32_t width) {
    if (width > 3) apply(faces_[context], header_.face_mask, kFaceEntries, 0);
  }

  SymbolModel& op_model(std::uint32_t stack_size) {
    if (header_.merges) {
      if (stack_size == 0) op_.disable(2);
      else op_.enable(2);
    }
    return op_;
  }

  const Header& header_;
  bool per_bit_;  // revision 1
  std::array<std::array<FastBitModel, kVertexEntries>, 4> fast_vertices_;
  std::array<std::array<FastBitModel, kFaceEntries>, 4> fast_faces_;
  FastBitModel fast_hole_;
  FastBitModel fast_near_hole_;  // sealed streams: the flag next to a sealed edge
  std::array<FastBitModel, 2> fast_op_;
  std::array<SymbolModel, 4> faces_{SymbolModel(kFaceEntries), SymbolModel(kFaceEntries), SymbolModel(kFaceEntries),
                                    SymbolModel(kFaceEntries)};
  // Vertex entries: per context a chain of adaptive yes/no decisions "is it this entry?" in
  // vertex_order_, the last possible entry implied.
  std::vector<std::uint32_t> vertex_order_;
  std::vector<std::uint32_t> face_order_;
  std::array<std::array<BitModel, kVertexEntries>, 4> vertices_;
  static std::uint32_t bound(std::uint64_t value) {
    return static_cast<std::uint32_t>(std::min<std::uint64_t>(value, 0xFFFFFFFFu));
  }
  // Values above the bound never occur: a face has at most `corners` corners, a vertex at
  // most 2 corners half-edges (faces' and holes').
  EscapeIntegerModel large_faces_;     // polygons of degree >= 6 and holes
  EscapeIntegerModel large_vertices_;  // vertices of degree >= 10
  BitModel hole_;                      // polygon or hole
  BitModel near_hole_;                 // sealed streams: the same next to a sealed edge
  SymbolModel op_{3};                  // add, split, merge
};

Header Header::of(std::span<const Symbol> symbols, Focus focus, std::uint32_t components, bool seal_holes) {
  Header header;
  header.focus = focus;
  header.components = components;
  std::array<std::uint32_t, kVertexEntries> counts{};
  std::array<std::uint32_t, kFaceEntries> face_counts{};
  for (const Symbol& s : symbols) {
    switch (s.kind) {
      case Symbol::Kind::vertex:
        header.vertex_mask |= 1u << vertex_entry(s.value);
        ++counts[vertex_entry(s.value)];
        break;
      case Symbol::Kind::face:
        if (s.hole) header.holes = true;
        else if (!s.implicit) {
          header.face_mask |= 1u << face_entry(s.value);
          ++face_counts[face_entry(s.value)];
        }
        break;
      case Symbol::Kind::op: break;
      case Symbol::Kind::split: header.splits = true; break;
      case Symbol::Kind::merge: header.merges = true; break;
    }
  }
  for (std::uint32_t e = 0; e < kVertexEntries; ++e)
    if (counts[e] > counts[header.vertex_mode]) header.vertex_mode = e;
  for (std::uint32_t e = 0; e < kFaceEntries; ++e)
    if (face_counts[e] > face_counts[header.face_mode]) header.face_mode = e;
  header.seal_holes = seal_holes && header.holes;
  return header;
}

// 4 face bits, 9 vertex bits, the most frequent vertex entry (4 bits), revision 1: the most
// frequent face entry (2 bits), holes, splits, merges, 2 bits of focus strategy; then the
// component count.
void write_header(RangeEncoder& encoder, const Header& header, std::uint8_t revision) {
  encoder.encode_bits(header.face_mask, 4);
  encoder.encode_bits(header.vertex_mask, 9);
  if (header.seal_holes) {
    // The extension escape: a most frequent vertex entry no mesh can have, then the entry
    // and 4 extension bits (bit 0: holes stop boundary growth). Without extensions the
    // header is what it always was.
    encoder.encode_bits(kHeaderExtension, 4);
    encoder.encode_bits(header.vertex_mode, 4);
    encoder.encode_bits(1, 4);
  } else {
    encoder.encode_bits(header.vertex_mode, 4);
  }
  if (revision >= 1) encoder.encode_bits(header.face_mode, 2);
  encoder.encode_bits(header.holes, 1);
  encoder.encode_bits(header.splits, 1);
  encoder.encode_bits(header.merges, 1);
  encoder.encode_bits(static_cast<std::uint32_t>(header.focus), 2);
  EscapeIntegerModel components;
  components.encode(encoder, header.components);
}

Header read_header(RangeDecoder& decoder, std::uint8_t revision) {
  Header header;
  header.face_mask = decoder.decode_bits(4);
  header.vertex_mask = decoder.decode_bits(9);
  header.vertex_mode = decoder.decode_bits(4);
  if (header.vertex_mode == kHeaderExtension) {
    header.vertex_mode = decoder.decode_bits(4);
    const std::uint32_t extensions = decoder.decode_bits(4);
    if (extensions != 1) throw Inconsistent{"unknown header extensions"};
    header.seal_holes = true;
  }
  if (header.vertex_mode >= kVertexEntries) throw Inconsistent{"most frequent vertex degree out of range"};
  if (revision >= 1) header.face_mode = decoder.decode_bits(2);
  header.holes = decoder.decode_bits(1) != 0;
  header.splits = decoder.decode_bits(1) != 0;
  header.merges = decoder.decode_bits(1) != 0;
  header.focus = static_cast<Focus>(decoder.decode_bits(2));
  EscapeIntegerModel components;
  header.components = components.decode(decoder);
  if (header.seal_holes && !header.holes) throw Inconsistent{"sealed holes without holes"};
  if (header.components > 0 && header.vertex_mask == 0) throw Inconsistent{"components without vertex degrees"};
  return header;
}

SymbolCoder::SymbolCoder(const Header& header, std::uint64_t corners, std::uint8_t revision)
    : header_(header), models_(new Models(header_, corners, revision)) {}
SymbolCoder::~SymbolCoder() { delete models_; }

void SymbolCoder::encode(RangeEncoder& encoder, const Symbol& s) {
  Models& m = *models_;
  switch (s.kind) {
    case Symbol::Kind::vertex: {
      const std::uint32_t entry = vertex_entry(s.value);
      const auto& order = m.vertex_order_;
      if (m.per_bit_) {
        m.encode_chain(encoder, m.fast_vertices_[s.context], order, 0, entry);
        if (entry == kVertexEntries - 1) m.large_vertices_.encode(encoder, s.value - kLargeVertex);
        return;
      }
      for (std::size_t i = 0; i + 1 < order.size(); ++i) {
        const bool here = order[i] == entry;
        m.vertices_[s.context][i].encode(encoder, here);
        if (here) break;
      }
      if (entry == kVertexEntries - 1) m.large_vertices_.encode(encoder, s.value - kLargeVertex);
      return;
    }
    case Symbol::Kind::face: {
      if (header_.holes) {
        const bool near = header_.seal_holes && s.near_hole;
        if (m.per_bit_) (near ? m.fast_near_hole_ : m.fast_hole_).encode(encoder, s.hole);
        else (near ? m.near_hole_ : m.hole_).encode(encoder, s.hole);
      }
      if (s.implicit) return;
      if (s.hole) {
        m.large_faces_.encode(encoder, s.value - std::max<std::uint32_t>(3, s.width));
        return;
      }
      const std::uint32_t entry = face_entry(s.value);
      if (m.per_bit_) {
        m.encode_chain(encoder, m.fast_faces_[s.context], m.face_order_, Models::lowest_entry(s.width), entry);
        if (entry == kFaceEntries - 1) m.large_faces_.encode(encoder, s.value - std::max(kLargeFace, s.width));
        return;
      }
      SymbolModel& model = m.face_model(s.context, s.width);
      model.encode(encoder, entry);
      m.restore_face_model(s.context, s.width);
      if (entry == kFaceEntries - 1) m.large_faces_.encode(encoder, s.value - std::max(kLargeFace, s.width));
      return;
    }
    case Symbol::Kind::op:
      if (m.per_bit_) m.encode_op(encoder, s.stack, s.op);
      else m.op_model(s.stack).encode(encoder, s.op);
      return;
    case Symbol::Kind::split: encoder.encode_uniform(s.value, s.range - 1); return;
    case Symbol::Kind::merge:
      encoder.encode_uniform(s.index, s.stack - 1);
      encoder.encode_uniform(s.value, s.range - 1);
      return;
  }
}

std::uint32_t SymbolCoder::decode_vertex(RangeDecoder& decoder, int context) {
  Models& m = *models_;
  const auto& order = m.vertex_order_;
  if (order.empty()) throw Inconsistent{"a vertex degree without any possible degree"};
  std::uint32_t entry = order.back();
  if (m.per_bit_) {
    entry = m.decode_chain(decoder, m.fast_vertices_[context], order, 0);
  } else {
    for (std::size_t i = 0; i + 1 < order.size(); ++i)
      if (m.vertices_[context][i].decode(decoder)) {
        entry = order[i];
        break;
      }
  }
  if (entry < kVertexEntries - 1) return entry + 2;
  const std::uint32_t rest = m.large_vertices_.decode(decoder);
  if (rest > 0xFFFFFFFFu - kLargeVertex) throw Inconsistent{"vertex degree beyond 32 bits"};
  return rest + kLargeVertex;
}

bool SymbolCoder::decode_hole(RangeDecoder& decoder, bool near_hole) {
  if (!header_.holes) return false;
  Models& m = *models_;
  const bool near = header_.seal_holes && near_hole;
  return m.per_bit_ ? (near ? m.fast_near_hole_ : m.fast_hole_).decode(decoder)
                    : (near ? m.near_hole_ : m.hole_).decode(decoder);
}

std::uint32_t SymbolCoder::decode_face(RangeDecoder& decoder, int context, std::uint32_t width, bool hole) {
  Models& m = *models_;
  const auto large = [&](std::uint32_t lowest) {
    const std::uint32_t rest = m.large_faces_.decode(decoder);
    if (rest > 0xFFFFFFFFu - lowest) throw Inconsistent{"face degree beyond 32 bits"};
    return rest + lowest;
  };
  if (hole) return large(std::max<std::uint32_t>(3, width));
  if (m.per_bit_) {
    const std::uint32_t entry = m.decode_chain(decoder, m.fast_faces_[context], m.face_order_, Models::lowest_entry(width));
    if (entry < kFaceEntries - 1) return entry + 3;
    return large(std::max(kLargeFace, width));
  }
  SymbolModel& model = m.face_model(context, width);
  const std::uint32_t entry = model.decode(decoder);
  m.restore_face_model(context, width);
  if (entry < kFaceEntries - 1) return entry + 3;
  return large(std::max(kLargeFace, width));
}

std::uint8_t SymbolCoder::decode_op(RangeDecoder& decoder, std::uint32_t stack_size) {
  if (models_->per_bit_) return models_->decode_op(decoder, stack_size);
  return static_cast<std::uint8_t>(models_->op_model(stack_size).decode(decoder));
}

}  // namespace ps::connectivity::degree
