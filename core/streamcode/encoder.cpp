// The streaming encoder (chapters-5-9 brief section 4.2: per-face classification against the
// stream boundary, START / ADD / JOIN / FILL with the cache and active indices, per-corner
// finalization; section 4.3: predictions by case; section 4.4: the header box's integer grid).
// A StreamSink: it codes each face as it arrives, holding only the active vertices and the
// vertices read but not used yet, so its memory follows the stream's width.

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/common/error.h"
#include "core/common/output.h"
#include "core/geometry/geometry.h"
#include "core/stream/index_map.h"
#include "core/streamcode/block_geometry.h"
#include "core/streamcode/container.h"
#include "core/streamcode/models.h"
#include "core/streamcode/positions.h"
#include "core/streamcode/streamcode.h"

namespace ps {
namespace {

using namespace streamcode;
using geometry::Rule;

// Where the encoder's bytes go.
class Output {
 public:
  virtual ~Output() = default;
  virtual void write(const std::vector<std::uint8_t>& bytes) = 0;
  virtual void commit() = 0;
};

class FileOutput final : public Output {
 public:
  explicit FileOutput(const std::string& path) : file_(path) {}
  void write(const std::vector<std::uint8_t>& bytes) override { file_.write(bytes.data(), bytes.size()); }
  void commit() override { file_.commit(); }

 private:
  AtomicOutputFile file_;
};

class BufferOutput final : public Output {
 public:
  explicit BufferOutput(std::vector<std::uint8_t>& buffer) : buffer_(&buffer) {}
  void write(const std::vector<std::uint8_t>& bytes) override { buffer_->insert(buffer_->end(), bytes.begin(), bytes.end()); }
  void commit() override {}

 private:
  std::vector<std::uint8_t>* buffer_;
};

// An input vertex: read and not used yet (pending, its grid position in the pool), or active.
struct InputVertex {
  std::uint32_t slot = kNone;     // active: its boundary slot
  std::uint32_t pending = kNone;  // pending: its pool entry
};

class Encoder final : public StreamEncoder {
 public:
  Encoder(std::unique_ptr<Output> output, const StreamCodeOptions& options) : output_(std::move(output)), options_(options) {
    if ((options.bits < Quantization::kMinBits && options.bits != 0) || options.bits > Quantization::kMaxBits)
      throw Error("streaming coder: quantization bits must be 8..24 (or 0: lossless float32), not " +
                  std::to_string(options.bits));
    if (options.faces_per_block == 0 || options.faces_per_block > kMaxBlockOps)
      throw Error("streaming coder: faces per block must be 1.." + std::to_string(kMaxBlockOps));
  }

  const StreamCodeStats& stats() const override { return stats_; }

  void begin(const StreamHeader& header) override {
    source_ = header.source;
    FileHeader file;
    file.bits = options_.bits;
    file.floating = !header.bounding_box || options_.floating || options_.bits == 0;
    if (file.floating) {
      positions_ = Positions::floating(options_.bits);
    } else {
      file.box = *header.bounding_box;
      for (int k = 0; k < 3; ++k)
        if (!std::isfinite(file.box.min[k]) || !std::isfinite(file.box.max[k]) || file.box.min[k] > file.box.max[k])
          throw Error(source_, Location::none(), "the stream header's bounding box must be finite with min <= max");
      for (int k = 0; k < 3; ++k)
        if (!std::isfinite(file.box.max[k] - file.box.min[k]))
          throw Error(source_, Location::none(), "the stream header's bounding box's extent must be finite (max - min overflows)");
      positions_ = Positions::quantized(file.box, options_.bits);
      if (options_.block_positions) {  // mode 3: each block's positions at its end
        file.block_positions = true;
        boundary_.block_geometry = true;
        deferred_.emplace(positions_.grid_top(), boundary_);
        deferred_->begin(models_.last_position);
      }
    }
    models_.normal_axis = options_.bits != 0;
    stats_.position_mode = file.floating ? 2 : file.block_positions ? 3 : 1;
    file.vertices = header.vertex_count;
    file.faces = header.face_count;
    file.faces_per_block = options_.faces_per_block;
    file.comments = header.comments;
    const std::vector<std::uint8_t> bytes = header_bytes(file);
    stats_.bytes += bytes.size();
    output_->write(bytes);
  }

  void vertex(const std::array<double, 3>& position) override {
    close_face();
    const std::uint64_t index = vertices_read_++;
    if (index >= stream_detail::IndexMap<InputVertex>::kEmpty) fail("more vertices than the coder can number");
    if (const char* why = positions_.refuse(position)) fail("vertex " + std::to_string(index) + " " + why);
    std::uint32_t entry;
    if (free_pending_.empty()) {
      entry = static_cast<std::uint32_t>(pending_.size());
      pending_.emplace_back();
    } else {
      entry = free_pending_.back();
      free_pending_.pop_back();
    }
    pending_[entry] = {position, static_cast<StreamIndex>(index)};
    inputs_.insert(static_cast<StreamIndex>(index), InputVertex{kNone, entry});
    ++element_;
  }

  void face(std::span<const StreamIndex> vertices) override {
    close_face();
    const std::size_t n = vertices.size();
    if (n < 3 || n > kMaxDegree)
      fail("a face of " + std::to_string(n) + " corners (the streaming coder codes 3.." + std::to_string(kMaxDegree) + ")");
    known_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const InputVertex* v = inputs_.find(vertices[i]);
      if (!v)
        fail("the face references vertex " + std::to_string(vertices[i]) +
             ", which is not read yet or already finalized (the streaming coder needs pre-order input)");
      known_[i] = v->slot;
    }
    code_face(vertices);
    ++element_;
  }

  void finalize(StreamIndex index) override {
    if (face_open_) {
      // A corner of the open face (its distinct corners carry their slot's place in awaiting_).
      const InputVertex* corner = inputs_.find(index);
      if (corner && corner->slot != kNone && corner->slot < awaiting_at_.size()) {
        const std::uint32_t i = awaiting_at_[corner->slot];
        if (i < awaiting_.size() && awaiting_[i] == corner->slot && !awaiting_final_[i]) {
          awaiting_final_[i] = 1;
          return;
        }
      }
      close_face();
    }
    InputVertex* v = inputs_.find(index);
    if (!v) fail("finalizing vertex " + std::to_string(index) + ", which is not read yet or already finalized");
    if (v->slot == kNone) {
      code_lone(v->pending, true);
    } else {
      begin_op(kFinalize);
      encode_active(v->slot);
      boundary_.finalize(v->slot);
      ++stats_.late_finalizations;
      end_op();
    }
    inputs_.erase(index);
  }

  void end() override {
    close_face();
    std::vector<std::pair<StreamIndex, std::uint32_t>> left;
    inputs_.for_each([&](StreamIndex key, const InputVertex& v) {
      if (v.slot == kNone) left.emplace_back(key, v.pending);
    });
    std::sort(left.begin(), left.end());
    for (const auto& [key, entry] : left) {
      code_lone(entry, false);
      inputs_.erase(key);
    }
    if (ops_in_block_ > 0) close_block();
    std::vector<std::uint8_t> tail;
    append_end(tail, stats_.vertices, stats_.faces);
    stats_.bytes += tail.size();
    output_->write(tail);
    output_->commit();
    stats_.width = boundary_.peak_active();
    // Everything in the coded streams that is not a position is connectivity (ops, degrees,
    // locations, finalization); the container's framing is in neither.
    stats_.geometry_bits = geometry_bits_;
    stats_.connectivity_bits = 8.0 * double(coded_bytes_) - geometry_bits_;
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw Error(source_, Location::element(element_), "streaming coder: " + message);
  }

  // The bits since the last charge go to `field` (only with the breakdown on: a log2 each).
  void charge(double StreamCodeBits::* field) {
    if (!options_.breakdown) return;
    const double now = encoder_.bits_spent();
    stats_.bits.*field += now - mark_;
    mark_ = now;
  }

  void begin_op(Op op) {
    models_.op_model().encode(encoder_, op);
    charge(&StreamCodeBits::op);
    models_.push_op(op);
  }
  void end_op() {
    if (++ops_in_block_ == options_.faces_per_block || (deferred_ && deferred_->corners() > kMaxBlockCorners)) close_block();
  }
  // A block's positions wait for its end: a block of huge polygons is closed early.
  static constexpr std::size_t kMaxBlockCorners = std::size_t(1) << 20;
  void close_block() {
    if (deferred_) {
      const double before = encoder_.bits_spent();
      deferred_->encode(encoder_, models_.block_positions, [&](Rule rule) { charge(position_field(rule)); });
      geometry_bits_ += encoder_.bits_spent() - before;
      models_.last_position = deferred_->last();
    }
    const std::vector<std::uint8_t> stream = encoder_.finish();
    coded_bytes_ += stream.size();
    std::vector<std::uint8_t> block;
    block.reserve(stream.size() + 12);
    append_block(block, ops_in_block_, stream);
    stats_.bytes += block.size();
    ++stats_.blocks;
    output_->write(block);
    encoder_ = RangeEncoder();
    mark_ = encoder_.bits_spent();
    ops_in_block_ = 0;
    if (deferred_) {
      ++boundary_.block;
      deferred_->begin(models_.last_position);
    }
  }

  static double StreamCodeBits::* position_field(Rule rule) {
    return rule == Rule::none ? &StreamCodeBits::none : rule == Rule::delta ? &StreamCodeBits::delta
           : rule == Rule::across ? &StreamCodeBits::across : &StreamCodeBits::within;
  }

  // The input position at the current state (the float mode's step moves), coded.
  Grid code_position(const std::array<double, 3>& position, const Grid& prediction, Rule rule,
                     const PlaneCorners* corners = nullptr) {
    const double before = encoder_.bits_spent();
    const Grid g = positions_.represent(position);
    const Corrector d = positions_.corrector(g, prediction);
    geometry::NormalAxis axis = models_.axis_for(positions_, corners, rule);
    models_.correctors.encode(encoder_, rule, Models::kOnePrediction, axis.to_coded(d));
    models_.learn_axis(rule, axis, d);
    charge(position_field(rule));
    positions_.learn(g);
    models_.last_position = g;
    geometry_bits_ += encoder_.bits_spent() - before;
    return g;
  }

  void code_lone(std::uint32_t entry, bool finalized) {
    begin_op(kLone);
    if (deferred_) deferred_->add_new(kNone, positions_.represent(pending_[entry].position));
    else code_position(pending_[entry].position, models_.last_position, Rule::none);
    models_.lone_final.encode(encoder_, finalized);
    charge(&StreamCodeBits::final);
    free_pending_.push_back(entry);
    ++stats_.vertices;
    ++stats_.lone;
    end_op();
  }

  // A new corner: its position, then it joins the active set.
  std::uint32_t code_new(StreamIndex input, const Grid& prediction, Rule rule,
                         const PlaneCorners* corners = nullptr) {
    InputVertex* v = inputs_.find(input);
    const std::array<double, 3>& position = pending_[v->pending].position;
    const Grid g = deferred_ ? positions_.represent(position) : code_position(position, prediction, rule, corners);
    free_pending_.push_back(v->pending);
    v->pending = kNone;
    v->slot = boundary_.add_vertex(g, stats_.vertices++);
    if (deferred_) deferred_->add_new(v->slot, g);
    if (slot_input_.size() <= v->slot) slot_input_.resize(v->slot + 1);
    slot_input_[v->slot] = input;
    return v->slot;
  }

  void locate_old(Op op, std::size_t corner, std::uint32_t slot) {
    const int s = boundary_.cache_slot_of(slot);
    SymbolModel& model = models_.cache_model(op, corner);
    if (s >= 0) {
      model.encode(encoder_, static_cast<std::uint32_t>(s));
      charge(&StreamCodeBits::cache);
      ++stats_.cache_hits;
    } else {
      model.encode(encoder_, kCacheMiss);
      charge(&StreamCodeBits::cache);
      encode_active(slot);
      ++stats_.index_codes;
    }
  }

  void encode_active(std::uint32_t slot) {
    encode_active_index(encoder_, models_, boundary_.active_index(slot), boundary_.active_count());
    charge(&StreamCodeBits::index);
  }

  // Which of a list's half-edges `at` is (its position, kept by the boundary: no search).
  void choose(const EdgeList& list, std::uint32_t at) {
    if (list.size() < 2) return;
    encoder_.encode_uniform(at, static_cast<std::uint32_t>(list.size() - 1));
    charge(&StreamCodeBits::candidates);
  }

  bool active_now(StreamIndex input) const { return inputs_.find(input)->slot != kNone; }
  std::uint32_t slot_of(StreamIndex input) const { return inputs_.find(input)->slot; }

  // Edge i (c_i -> c_i+1) runs against an open half-edge, before this face changes anything.
  bool matched_before(std::size_t i) const {
    const std::size_t n = known_.size(), j = (i + 1) % n;
    return known_[i] != kNone && known_[j] != kNone && boundary_.find_edge(known_[j], known_[i]) != kNone;
  }

  // The rotation and op (section 4.2): a matched edge first, after an unmatched one when
  // possible, preferring a cached corner; START: an old corner first, after a new one.
  std::pair<std::size_t, Op> classify() {
    const std::size_t n = known_.size();
    matched_.resize(n);
    bool any = false;
    for (std::size_t i = 0; i < n; ++i) any |= (matched_[i] = matched_before(i));
    if (!any) {
      for (std::size_t i = 0; i < n; ++i)
        if (known_[i] != kNone && known_[(i + n - 1) % n] == kNone) return {i, kStart};
      return {0, kStart};
    }
    std::size_t best = n;
    int best_score = -1;
    for (int pass = 0; pass < 2 && best == n; ++pass) {
      for (std::size_t i = 0; i < n; ++i) {
        if (!matched_[i] || (pass == 0 && matched_[(i + n - 1) % n])) continue;
        const int score = boundary_.cache_slot_of(known_[i]) >= 0 ? 2 : boundary_.cache_slot_of(known_[(i + 1) % n]) >= 0 ? 1 : 0;
        if (score > best_score) best = i, best_score = score;
      }
    }
    const std::size_t c2 = (best + 2) % n;
    if (known_[c2] == kNone) return {best, kAdd};
    return {best, matched_[(best + 1) % n] ? kFill : kJoin};
  }

  void code_face(std::span<const StreamIndex> input) {
    const std::size_t n = input.size();
    const auto [r, op] = classify();
    const Op previous = models_.previous_op;
    begin_op(op);
    models_.degree_model().encode(encoder_, static_cast<std::uint32_t>(n - 3));
    charge(&StreamCodeBits::degree);
    models_.previous_degree = degree_class(static_cast<std::uint32_t>(n));
    rotated_.resize(n);
    for (std::size_t j = 0; j < n; ++j) rotated_[j] = input[(r + j) % n];
    named_.assign(n, kNone);
    const auto position = [&](std::size_t j) { return boundary_.vertex(named_[j]).position; };
    std::size_t first = 0;
    if (op == kStart) {
      int previous_flag = 2;
      for (std::size_t j = 0; j < n; ++j) {
        const bool old = active_now(rotated_[j]);
        models_.old_flag[corner_class(j)][previous_flag].encode(encoder_, old);
        charge(&StreamCodeBits::old_flag);
        previous_flag = old ? 1 : 0;
        if (old) {
          named_[j] = slot_of(rotated_[j]);
          locate_old(kStart, j, named_[j]);
        } else {
          named_[j] = j == 0 ? code_new(rotated_[j], models_.last_position, Rule::none)
                             : code_new(rotated_[j], position(j - 1), Rule::delta);
        }
      }
      ++stats_.start;
      first = n;
    } else {
      const std::uint32_t s0 = slot_of(rotated_[0]), s1 = slot_of(rotated_[1]);
      const std::uint32_t he = boundary_.find_edge(s1, s0);
      const int cached0 = boundary_.cache_slot_of(s0), cached1 = boundary_.cache_slot_of(s1);
      const std::uint32_t symbol = cached0 >= 0 && (cached1 < 0 || cached0 <= cached1) ? static_cast<std::uint32_t>(cached0)
                                   : cached1 >= 0 ? static_cast<std::uint32_t>(kCacheSlots + cached1)
                                                  : kEdgeMiss;
      models_.edge_model(previous, op).encode(encoder_, symbol);
      charge(&StreamCodeBits::edge);
      models_.previous_edge = edge_class(symbol);
      if (symbol < kCacheSlots) {
        choose(boundary_.vertex(s0).incoming, boundary_.edge(he).at_to);
        ++stats_.cache_hits;
      } else if (symbol < kEdgeMiss) {
        choose(boundary_.vertex(s1).outgoing, boundary_.edge(he).at_from);
        ++stats_.cache_hits;
      } else {
        encode_active(s0);
        choose(boundary_.vertex(s0).incoming, boundary_.edge(he).at_to);
        ++stats_.index_codes;
      }
      named_[0] = s0;
      named_[1] = s1;
      if (op == kAdd) {
        const Grid& across = boundary_.edge(he).across;
        const Grid prediction = n == 3 ? positions_.parallelogram(position(0), position(1), across)
                                       : positions_.parallelogram(position(1), position(1), across);
        const PlaneCorners corners{position(0), across, position(1)};
        named_[2] = code_new(rotated_[2], prediction, Rule::across, &corners);
        ++stats_.add;
      } else if (op == kJoin) {
        named_[2] = slot_of(rotated_[2]);
        locate_old(kJoin, 2, named_[2]);
        ++stats_.join;
      } else {
        named_[2] = slot_of(rotated_[2]);
        choose(boundary_.vertex(s1).incoming, boundary_.edge(boundary_.find_edge(named_[2], s1)).at_to);
        ++stats_.fill;
      }
      first = 3;
    }
    for (std::size_t j = first; j < n; ++j) {
      SymbolModel& model = models_.next_model(op, j + 1 == n);
      if (!active_now(rotated_[j])) {
        model.encode(encoder_, kNew);
        charge(&StreamCodeBits::next);
        const PlaneCorners corners{position(j - 1), position(j - 2), position(j - 3)};
        named_[j] = code_new(rotated_[j], positions_.parallelogram(position(j - 1), position(j - 3), position(j - 2)),
                             Rule::within, &corners);
        continue;
      }
      named_[j] = slot_of(rotated_[j]);
      const std::uint32_t along = boundary_.find_edge(named_[j], named_[j - 1]);
      if (along != kNone) {
        model.encode(encoder_, kAlong);
        charge(&StreamCodeBits::next);
        choose(boundary_.vertex(named_[j - 1]).incoming, boundary_.edge(along).at_to);
      } else {
        model.encode(encoder_, kOld);
        charge(&StreamCodeBits::next);
        locate_old(op, j, named_[j]);
      }
    }
    boundary_.add_face(named_);
    if (deferred_) deferred_->add_face(named_);
    ++stats_.faces;
    stats_.corners += n;
    // The face's distinct corners wait for their finalization flags.
    awaiting_ = boundary_.distinct();
    awaiting_final_.assign(awaiting_.size(), 0);
    for (std::uint32_t i = 0; i < awaiting_.size(); ++i) {
      if (awaiting_at_.size() <= awaiting_[i]) awaiting_at_.resize(awaiting_[i] + 1, kNone);
      awaiting_at_[awaiting_[i]] = i;
    }
    face_open_ = true;
  }

  // The open face's finalization flags (section 4.2 step 5), then its op is complete.
  void close_face() {
    if (!face_open_) return;
    face_open_ = false;
    for (std::size_t i = 0; i < awaiting_.size(); ++i) {
      const std::uint32_t slot = awaiting_[i];
      const bool final = awaiting_final_[i] != 0;
      models_.final_model(boundary_.vertex(slot), boundary_.open_edges(slot)).encode(encoder_, final);
      charge(&StreamCodeBits::final);
      if (final) {
        boundary_.finalize(slot);
        inputs_.erase(slot_input_[slot]);
      }
    }
    end_op();
  }

  std::unique_ptr<Output> output_;
  StreamCodeOptions options_;
  StreamCodeStats stats_;
  std::string source_;
  Positions positions_ = Positions::floating(0);
  std::uint64_t vertices_read_ = 0, element_ = 0;

  struct Pending {
    std::array<double, 3> position{};  // the input's, represented when coded
    StreamIndex input = 0;
  };
  std::vector<Pending> pending_;
  std::vector<std::uint32_t> free_pending_;
  stream_detail::IndexMap<InputVertex> inputs_;
  std::vector<StreamIndex> slot_input_;

  Boundary boundary_;
  std::optional<BlockGeometry> deferred_;  // mode 3 (version 6): positions at each block's end
  Models models_;
  RangeEncoder encoder_;
  std::uint32_t ops_in_block_ = 0;
  double geometry_bits_ = 0, mark_ = 0;
  std::uint64_t coded_bytes_ = 0;

  std::vector<std::uint32_t> known_, named_;
  std::vector<StreamIndex> rotated_;
  std::vector<std::uint8_t> matched_;
  bool face_open_ = false;
  std::vector<std::uint32_t> awaiting_;
  std::vector<std::uint32_t> awaiting_at_;  // per boundary slot: its place in awaiting_ (checked)
  std::vector<std::uint8_t> awaiting_final_;
};

}  // namespace

std::unique_ptr<StreamEncoder> open_stream_encoder(const std::string& path, const StreamCodeOptions& options) {
  return std::make_unique<Encoder>(std::make_unique<FileOutput>(path), options);
}

std::unique_ptr<StreamEncoder> open_stream_encoder(std::vector<std::uint8_t>& buffer, const StreamCodeOptions& options) {
  return std::make_unique<Encoder>(std::make_unique<BufferOutput>(buffer), options);
}

}  // namespace ps
