// The streaming decoder (chapters-5-9 brief sections 4.2-4.4, the inverse of encoder.cpp):
// block by block, each checked by its CRC-32 before its ops are decoded, it emits StreamSink
// events (vertices just before their first face, finalizations right after the face), holding
// only the active vertices. Input is hostile: every decoded symbol is checked against the
// state (cache slots hold a vertex, candidate lists are not empty, positions stay on the grid,
// counts agree) and a violation is a ps::Error at the block's byte offset.

#include <algorithm>
#include <optional>

#include "core/common/error.h"
#include "core/common/input.h"
#include "core/geometry/geometry.h"
#include "core/streamcode/block_geometry.h"
#include "core/streamcode/container.h"
#include "core/streamcode/models.h"
#include "core/streamcode/positions.h"
#include "core/streamcode/streamcode.h"

namespace ps {
namespace {

using namespace streamcode;
using geometry::Rule;

class Decoder {
 public:
  Decoder(BlockReader& reader, StreamSink& sink)
      : reader_(reader),
        sink_(sink),
        positions_(reader.header().floating ? Positions::floating(reader.header().bits)
                                            : Positions::quantized(reader.header().box, reader.header().bits)) {
    boundary_.move_to_front = reader.header().version >= 3;
    models_.wide_contexts = reader.header().version >= 4;
    models_.normal_axis = reader.header().version >= 5 && reader.header().bits != 0;
    if (reader.header().block_positions) {
      boundary_.block_geometry = true;
      deferred_.emplace(positions_.grid_top(), boundary_);
    }
  }

  StreamDecodeResult run() {
    const FileHeader& header = reader_.header();
    StreamHeader out;
    out.source = reader_.source();
    out.vertex_count = header.vertices;
    out.face_count = header.faces;
    if (header.floating) out.position_type = ScalarType::float32;  // decoded positions are floats
    else out.bounding_box = header.box;
    out.comments = header.comments;
    sink_.begin(out);
    Block block;
    while (reader_.next(block)) {
      block_ = &block;
      block_positions_ = 0;
      RangeDecoder decoder(block.stream);
      decoder_ = &decoder;
      if (deferred_) deferred_->begin(models_.last_position);
      for (std::uint32_t op = 0; op < block.ops; ++op) {
        decode_op();
        check_bytes();
      }
      if (deferred_) end_block();
      if (!decoder.consumed_exactly())
        fail("damaged: the block's " + std::to_string(block.ops) + " ops do not use exactly its " +
             std::to_string(block.stream.size()) + " coded bytes");
      decoder_ = nullptr;
    }
    const auto mismatch = [&](const char* what, std::uint64_t declared, std::uint64_t decoded) {
      throw Error(reader_.source(), Location::byte(reader_.offset()),
                  std::string("damaged: ") + what + " is " + std::to_string(declared) + " but the stream held " +
                      std::to_string(decoded));
    };
    if (reader_.end_vertices() != vertices_) mismatch("the end marker's vertex count", reader_.end_vertices(), vertices_);
    if (reader_.end_faces() != faces_) mismatch("the end marker's face count", reader_.end_faces(), faces_);
    if (header.vertices && *header.vertices != vertices_) mismatch("the header's vertex count", *header.vertices, vertices_);
    if (header.faces && *header.faces != faces_) mismatch("the header's face count", *header.faces, faces_);
    sink_.end();
    StreamDecodeResult result{vertices_, faces_, header.bits, header.floating, std::nullopt};
    if (!header.floating) result.bounding_box = header.box;
    return result;
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw Error(reader_.source(), Location::byte(block_->offset), message);
  }
  [[noreturn]] void damaged(const std::string& what) const {
    fail("damaged: " + what + " in the block at byte " + std::to_string(block_->offset));
  }

  // Bytes past a block's end decode as zeros at no cost, so a damaged op count (or degree)
  // would make the decoder invent ops (or corners) for as long as it says. Checked after
  // every op and every polygon corner: the work stops a few symbols past the last real byte.
  void check_bytes() const {
    if (decoder_->overrun())
      damaged("the block's " + std::to_string(block_->ops) + " ops need more than its " +
              std::to_string(block_->stream.size()) + " coded bytes");
  }

  // Mode 3 (version 6): the block's events wait for its positions, decoded after its ops.
  struct Event {
    enum Kind : std::uint8_t { kVertex, kFace, kFinalize } kind;
    std::uint32_t corners;  // a face's: its corners follow the previous face's in event_corners_
    std::uint64_t value;    // a vertex: the block's n-th new one; a finalization: the index
  };
  // A new vertex whose position comes at the block's end (`slot`: kNone for a LONE vertex).
  void defer_vertex(std::uint32_t slot) {
    count_position();
    deferred_->add_new(slot, Grid{});
    events_.push_back({Event::kVertex, 0, deferred_->new_vertices() - 1});
  }
  void emit_face(std::span<const StreamIndex> corners) {
    if (!deferred_) {
      sink_.face(corners);
      return;
    }
    events_.push_back({Event::kFace, static_cast<std::uint32_t>(corners.size()), 0});
    event_corners_.insert(event_corners_.end(), corners.begin(), corners.end());
  }
  void emit_finalize(std::uint64_t index) {
    if (!deferred_) {
      sink_.finalize(static_cast<StreamIndex>(index));
      return;
    }
    events_.push_back({Event::kFinalize, 0, index});
  }
  // The block's positions, then its events in order.
  void end_block() {
    if (!deferred_->decode(*decoder_, models_.block_positions)) damaged("a position off the grid");
    check_bytes();
    deferred_->fill_boundary();
    models_.last_position = deferred_->last();
    std::size_t corner = 0;
    for (const Event& e : events_) {
      if (e.kind == Event::kVertex) {
        sink_.vertex(positions_.value(deferred_->new_position(static_cast<std::uint32_t>(e.value))));
      } else if (e.kind == Event::kFinalize) {
        sink_.finalize(static_cast<StreamIndex>(e.value));
      } else {
        sink_.face(std::span<const StreamIndex>(event_corners_).subspan(corner, e.corners));
        corner += e.corners;
      }
    }
    events_.clear();
    event_corners_.clear();
    ++boundary_.block;
  }
  void decode_op() {
    const auto op = static_cast<Op>(models_.op_model().decode(*decoder_));
    const Op previous = models_.previous_op;
    models_.push_op(op);
    switch (op) {
      case kLone: {
        if (deferred_) defer_vertex(kNone);
        else sink_.vertex(positions_.value(decode_position(models_.last_position, Rule::none)));
        const std::uint64_t index = vertices_++;
        if (models_.lone_final.decode(*decoder_)) emit_finalize(index);
        return;
      }
      case kFinalize: {
        const std::uint32_t slot = decode_active();
        const std::uint64_t output = boundary_.vertex(slot).output;
        boundary_.finalize(slot);
        emit_finalize(output);
        return;
      }
      default:
        decode_face(op, previous);
    }
  }

  Grid decode_position(const Grid& prediction, Rule rule, const PlaneCorners* corners = nullptr) {
    count_position();
    geometry::NormalAxis axis = models_.axis_for(positions_, corners, rule);
    const std::array<std::int64_t, 3> d = axis.from_coded(models_.correctors.decode(*decoder_, rule, Models::kOnePrediction));
    models_.learn_axis(rule, axis, d);
    Grid g;
    if (!positions_.apply(prediction, d, g)) damaged("a position off the grid");
    positions_.learn(g);
    models_.last_position = g;
    return g;
  }

  // Three corrector symbols of 32-symbol models, each keeping at least 1/65536 of the range,
  // cost more than 2e-3 bits: no honest block holds 4096 positions per byte. Checking it
  // bounds what a hostile block can make the decoder allocate.
  void count_position() {
    if (++block_positions_ > 4096 * (block_->stream.size() + 8)) damaged("more positions than its bytes can hold");
  }

  std::uint32_t decode_active() {
    if (boundary_.active_count() == 0) damaged("an active-vertex index with no active vertex");
    const std::uint32_t index = decode_active_index(*decoder_, models_, boundary_.active_count());
    if (index == kNone) damaged("an active-vertex index beyond the active set");
    return boundary_.active_vertex(index);
  }

  std::uint32_t decode_new(const Grid& prediction, Rule rule, const PlaneCorners* corners = nullptr) {
    if (vertices_ >= 0xFFFFFFFFull) damaged("more vertices than a stream can number");
    if (deferred_) {
      const std::uint32_t slot = boundary_.add_vertex(Grid{}, vertices_++);
      defer_vertex(slot);
      return slot;
    }
    const Grid g = decode_position(prediction, rule, corners);
    sink_.vertex(positions_.value(g));
    return boundary_.add_vertex(g, vertices_++);
  }

  std::uint32_t decode_old(Op op, std::size_t corner) {
    const std::uint32_t s = models_.cache_model(op, corner).decode(*decoder_);
    if (s == kCacheMiss) return decode_active();
    const std::uint32_t slot = boundary_.cache()[s];
    if (slot == kNone) damaged("an empty cache slot");
    return slot;
  }

  std::uint32_t choose(const EdgeList& list) {
    if (list.empty()) damaged("a boundary edge where there is none");
    if (list.size() == 1) return list[0];
    return list[decoder_->decode_uniform(static_cast<std::uint32_t>(list.size() - 1))];
  }

  void decode_face(Op op, Op previous) {
    const std::uint32_t n = models_.degree_model().decode(*decoder_) + 3;
    models_.previous_degree = degree_class(n);
    named_.resize(n);  // every corner is named in order below, c0 first
    const auto position = [&](std::size_t j) { return boundary_.vertex(named_[j]).position; };
    std::size_t first = 0;
    if (op == kStart) {
      int previous_flag = 2;
      for (std::size_t j = 0; j < n; ++j) {
        const bool old = models_.old_flag[corner_class(j)][previous_flag].decode(*decoder_);
        previous_flag = old ? 1 : 0;
        if (old) named_[j] = decode_old(kStart, j);
        else named_[j] = j == 0 ? decode_new(models_.last_position, Rule::none) : decode_new(position(j - 1), Rule::delta);
        check_bytes();
      }
      first = n;
    } else {
      const std::uint32_t symbol = models_.edge_model(previous, op).decode(*decoder_);
      models_.previous_edge = edge_class(symbol);
      std::uint32_t he;
      if (symbol < kCacheSlots) {
        const std::uint32_t s0 = boundary_.cache()[symbol];
        if (s0 == kNone) damaged("an empty cache slot");
        he = choose(boundary_.vertex(s0).incoming);
      } else if (symbol < kEdgeMiss) {
        const std::uint32_t s1 = boundary_.cache()[symbol - kCacheSlots];
        if (s1 == kNone) damaged("an empty cache slot");
        he = choose(boundary_.vertex(s1).outgoing);
      } else {
        he = choose(boundary_.vertex(decode_active()).incoming);
      }
      named_[0] = boundary_.edge(he).to;
      named_[1] = boundary_.edge(he).from;
      if (op == kAdd) {
        const Grid across = boundary_.edge(he).across;
        const Grid prediction = n == 3 ? positions_.parallelogram(position(0), position(1), across)
                                       : positions_.parallelogram(position(1), position(1), across);
        const PlaneCorners corners{position(0), across, position(1)};
        named_[2] = decode_new(prediction, Rule::across, &corners);
      } else if (op == kJoin) {
        named_[2] = decode_old(kJoin, 2);
      } else {
        named_[2] = boundary_.edge(choose(boundary_.vertex(named_[1]).incoming)).from;
      }
      first = 3;
    }
    for (std::size_t j = first; j < n; ++j) {
      const std::uint32_t next = models_.next_model(op, j + 1 == n).decode(*decoder_);
      if (next == kNew) {
        const PlaneCorners corners{position(j - 1), position(j - 2), position(j - 3)};
        named_[j] = decode_new(positions_.parallelogram(position(j - 1), position(j - 3), position(j - 2)),
                               Rule::within, &corners);
      } else if (next == kAlong) {
        named_[j] = boundary_.edge(choose(boundary_.vertex(named_[j - 1]).incoming)).from;
      } else {
        named_[j] = decode_old(op, j);
      }
      check_bytes();
    }
    boundary_.add_face(named_);
    if (deferred_) deferred_->add_face(named_);
    output_.resize(n);
    for (std::size_t j = 0; j < n; ++j) output_[j] = static_cast<StreamIndex>(boundary_.vertex(named_[j]).output);
    emit_face(output_);
    ++faces_;
    // Finalization flags, per distinct corner in cycle order.
    for (const std::uint32_t slot : boundary_.distinct()) {
      if (!models_.final_model(boundary_.vertex(slot), boundary_.open_edges(slot)).decode(*decoder_)) continue;
      const std::uint64_t output = boundary_.vertex(slot).output;
      boundary_.finalize(slot);
      emit_finalize(output);
    }
  }

  BlockReader& reader_;
  StreamSink& sink_;
  Positions positions_;
  Models models_;
  Boundary boundary_;
  std::optional<BlockGeometry> deferred_;  // mode 3 (version 6): positions at each block's end
  std::vector<Event> events_;
  std::vector<StreamIndex> event_corners_;
  RangeDecoder* decoder_ = nullptr;
  const Block* block_ = nullptr;
  std::uint64_t vertices_ = 0, faces_ = 0, block_positions_ = 0;
  std::vector<std::uint32_t> named_;
  std::vector<StreamIndex> output_;
};

}  // namespace

bool is_stream_code(std::span<const std::uint8_t> bytes) {
  return bytes.size() >= 4 && bytes[0] == 'P' && bytes[1] == 'S' && bytes[2] == 'S' && bytes[3] == 'C';
}

StreamDecodeResult decode_stream_code(std::span<const std::uint8_t> bytes, const std::string& source, StreamSink& sink) {
  BlockReader reader(bytes, source);
  Decoder decoder(reader, sink);
  return decoder.run();
}

StreamDecodeResult decode_stream_code_file(const std::string& path, StreamSink& sink) {
  const InputBytes input = InputBytes::open_file(path);
  const auto* data = reinterpret_cast<const std::uint8_t*>(input.bytes().data());
  return decode_stream_code({data, input.bytes().size()}, path, sink);
}

}  // namespace ps
