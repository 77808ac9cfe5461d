// Indexed mesh -> streaming mesh by interleaving (dissertation chapter 9; Isenburg & Lindstrom,
// Vis 2005, "Streaming Meshes", the conversion of indexed meshes; SM library ps2sm writes the
// same "compact and pre-order" form): one pass finds each vertex's last use, a second emits the
// faces in their order with each vertex just before its first use and finalized after its last.
// Only the last use needs storing: a vertex's first use is the first face that meets it while
// it has no stream index yet.

#include <algorithm>
#include <limits>

#include "core/common/error.h"
#include "core/stream/stream.h"

namespace ps {
namespace {

constexpr StreamIndex kNone = std::numeric_limits<StreamIndex>::max();

// The face-index type for last uses: faces are counted in 32 bits, kNone = unreferenced.
std::vector<StreamIndex> last_uses(const IndexedMesh& mesh) {
  const std::size_t vertices = mesh.vertex_count();
  if (vertices >= kNone) throw Error("the mesh has more than 2^32 - 2 vertices");
  if (mesh.face_count() >= kNone) throw Error("the mesh has more than 2^32 - 2 faces");
  std::vector<StreamIndex> last(vertices, kNone);
  for (std::size_t f = 0; f < mesh.face_count(); ++f)
    for (const IndexedMesh::Index v : mesh.face(f)) {
      if (v >= vertices)
        throw Error({}, Location::element(f),
                    "face references vertex " + std::to_string(v) + ", but the mesh has " +
                        std::to_string(vertices) + " vertices");
      last[v] = static_cast<StreamIndex>(f);
    }
  return last;
}

std::optional<BoundingBox> bounding_box(const std::vector<std::array<double, 3>>& positions) {
  if (positions.empty()) return std::nullopt;
  BoundingBox box{positions.front(), positions.front()};
  for (const auto& p : positions)
    for (int i = 0; i < 3; ++i) {
      box.min[i] = std::min(box.min[i], p[i]);
      box.max[i] = std::max(box.max[i], p[i]);
    }
  return box;
}

// Emits one face of the interleaved stream. `last[v]` is the last use of original vertex v, or
// kNone once finalized; `index[v]` its stream index, or kNone before its first use.
class Interleaver {
 public:
  Interleaver(std::vector<StreamIndex>& last, std::vector<StreamIndex>& index, StreamSink& sink,
              std::vector<StreamIndex>* original_of_stream)
      : last_(last), index_(index), sink_(sink), original_(original_of_stream) {}

  template <typename Position>
  void face(std::span<const IndexedMesh::Index> vertices, StreamIndex f, Position&& position_of) {
    corners_.clear();
    for (const IndexedMesh::Index v : vertices) {
      if (index_[v] == kNone) {
        index_[v] = next_++;
        if (original_) original_->push_back(v);
        sink_.vertex(position_of(v));
      }
      corners_.push_back(index_[v]);
    }
    sink_.face(corners_);
    for (const IndexedMesh::Index v : vertices)
      if (last_[v] == f) {
        last_[v] = kNone;  // once, even when the face uses v twice
        sink_.finalize(index_[v]);
      }
  }

  // Vertices no face referenced, in their order, each finalized at once.
  template <typename Position>
  void unreferenced(std::size_t vertices, Position&& position_of) {
    for (std::size_t v = 0; v < vertices; ++v) {
      if (index_[v] != kNone) continue;
      index_[v] = next_;
      if (original_) original_->push_back(static_cast<StreamIndex>(v));
      sink_.vertex(position_of(static_cast<IndexedMesh::Index>(v)));
      sink_.finalize(next_++);
    }
  }

 private:
  std::vector<StreamIndex>& last_;
  std::vector<StreamIndex>& index_;
  StreamSink& sink_;
  std::vector<StreamIndex>* original_;
  std::vector<StreamIndex> corners_;
  StreamIndex next_ = 0;
};

StreamHeader header_of(const IndexedMesh& mesh) {
  StreamHeader header;
  header.vertex_count = mesh.vertex_count();
  header.face_count = mesh.face_count();
  header.bounding_box = bounding_box(mesh.positions);
  header.position_type = mesh.position_type;
  header.comments = mesh.comments;
  return header;
}

}  // namespace

void stream_indexed_mesh(const IndexedMesh& mesh, StreamSink& sink, std::vector<StreamIndex>* original_of_stream) {
  std::vector<StreamIndex> last = last_uses(mesh);
  std::vector<StreamIndex> index(mesh.vertex_count(), kNone);
  if (original_of_stream) {
    original_of_stream->clear();
    original_of_stream->reserve(mesh.vertex_count());
  }
  sink.begin(header_of(mesh));
  Interleaver interleaver(last, index, sink, original_of_stream);
  auto position_of = [&](IndexedMesh::Index v) -> const std::array<double, 3>& { return mesh.positions[v]; };
  for (std::size_t f = 0; f < mesh.face_count(); ++f)
    interleaver.face(mesh.face(f), static_cast<StreamIndex>(f), position_of);
  interleaver.unreferenced(mesh.vertex_count(), position_of);
  sink.end();
}

void stream_indexed_mesh_as_stored(const IndexedMesh& mesh, StreamSink& sink) {
  std::vector<StreamIndex> last = last_uses(mesh);
  sink.begin(header_of(mesh));
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    sink.vertex(mesh.positions[v]);
    if (last[v] == kNone) sink.finalize(static_cast<StreamIndex>(v));
  }
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const auto vertices = mesh.face(f);
    sink.face(vertices);
    for (const IndexedMesh::Index v : vertices)
      if (last[v] == f) {
        last[v] = kNone;
        sink.finalize(v);
      }
  }
  sink.end();
}

// ---------------------------------------------------------------------------------------
struct IndexedStreamer::State {
  bool keep_positions;
  StreamHeader header;
  std::vector<std::array<double, 3>> positions;
  std::vector<StreamIndex> last;
  std::vector<StreamIndex> index;
  std::vector<StreamIndex> original_of_stream;
  std::uint64_t vertices = 0;
  std::uint64_t faces = 0;
  std::optional<BoundingBox> box;
  std::vector<std::string> warnings;  // the first pass's, passed on once the stream begins
  // How often the reader restarted in the first pass (OBJ found to be 0-based): the second
  // pass's reader restarts at the same points, and nothing reaches the stream before the last.
  std::uint32_t restarts = 0;

  class FirstPass final : public MeshSink {
   public:
    explicit FirstPass(State& state) : s_(state) {}
    void begin(const MeshHeader& header) override {
      s_.header.source = header.source;
      s_.header.position_type = header.position_type;
      s_.header.comments = header.comments;
      declared_ = std::min<std::uint64_t>(header.vertex_count.value_or(0), kNone - 1);
    }
    void vertex(const VertexRecord& vertex) override {
      if (s_.vertices >= kNone - 1) throw Error(s_.header.source, Location::element(s_.vertices), "more than 2^32 - 2 vertices");
      if (s_.keep_positions) s_.positions.push_back(vertex.position);
      if (s_.last.size() <= s_.vertices) s_.last.push_back(kNone);
      if (!s_.box) {
        s_.box = BoundingBox{vertex.position, vertex.position};
      } else {
        for (int i = 0; i < 3; ++i) {
          s_.box->min[i] = std::min(s_.box->min[i], vertex.position[i]);
          s_.box->max[i] = std::max(s_.box->max[i], vertex.position[i]);
        }
      }
      ++s_.vertices;
    }
    void face(const FaceRecord& face) override {
      if (s_.faces >= kNone - 1) throw Error(s_.header.source, Location::element(s_.faces), "more than 2^32 - 2 faces");
      for (const IndexedMesh::Index v : face.vertices) {
        // A face may precede its vertices only as far as the header declared them (the reader
        // checked that count against the input's size).
        if (v >= s_.last.size()) {
          if (v >= declared_)
            throw Error(s_.header.source, Location::element(s_.faces),
                        "face references vertex " + std::to_string(v) + ", which is not defined before it");
          s_.last.resize(static_cast<std::size_t>(declared_), kNone);
        }
        s_.last[v] = static_cast<StreamIndex>(s_.faces);
      }
      ++s_.faces;
    }
    void comment(const std::string& text) override { s_.header.comments.push_back(text); }
    void warning(const std::string& message) override { s_.warnings.push_back(message); }
    // A reader that starts over (OBJ found to be 0-based) replays everything: forget it all
    // but the warnings (the reason for the restart is one of them).
    void restart() override {
      s_.header = StreamHeader{};
      s_.positions.clear();
      s_.last.clear();
      s_.vertices = 0;
      s_.faces = 0;
      s_.box.reset();
      ++s_.restarts;
      declared_ = 0;
    }
    void end() override {
      if (s_.last.size() > s_.vertices) {
        for (std::size_t v = s_.vertices; v < s_.last.size(); ++v)
          if (s_.last[v] != kNone)
            throw Error(s_.header.source, Location::none(),
                        "a face references vertex " + std::to_string(v) + ", but there are only " +
                            std::to_string(s_.vertices) + " vertices");
      }
      s_.last.resize(static_cast<std::size_t>(s_.vertices), kNone);
      s_.header.vertex_count = s_.vertices;
      s_.header.face_count = s_.faces;
      s_.header.bounding_box = s_.box;
    }

   private:
    State& s_;
    std::uint64_t declared_ = 0;
  };

  class SecondPass final : public MeshSink {
   public:
    SecondPass(State& state, StreamSink& out)
        : s_(state), out_(out), interleaver_(s_.last, s_.index, out, &s_.original_of_stream), muted_(state.restarts > 0) {}
    void begin(const MeshHeader&) override {
      // Before the first pass's last restart the reader delivers what the first pass forgot.
      muted_ = restarts_ < s_.restarts;
      vertices_ = faces_ = 0;
      if (muted_) return;
      s_.index.assign(s_.last.size(), kNone);
      s_.original_of_stream.clear();
      s_.original_of_stream.reserve(s_.last.size());
      out_.begin(s_.header);
      for (const std::string& message : s_.warnings) out_.warning(message);
    }
    void vertex(const VertexRecord&) override {
      if (!muted_) ++vertices_;
    }
    void face(const FaceRecord& face) override {
      if (muted_) return;
      if (faces_ >= s_.faces) mismatch();
      for (const IndexedMesh::Index v : face.vertices)
        if (v >= s_.last.size()) mismatch();
      interleaver_.face(face.vertices, static_cast<StreamIndex>(faces_++), position_of());
    }
    void restart() override {
      if (!muted_ || ++restarts_ > s_.restarts) mismatch();
    }
    void end() override {
      if (muted_ || vertices_ != s_.vertices || faces_ != s_.faces) mismatch();
      interleaver_.unreferenced(s_.last.size(), position_of());
      out_.end();
    }

   private:
    struct PositionOf {
      const State& s;
      std::array<double, 3> operator()(IndexedMesh::Index v) const {
        return s.keep_positions ? s.positions[v] : std::array<double, 3>{};
      }
    };
    PositionOf position_of() const { return PositionOf{s_}; }
    [[noreturn]] void mismatch() const {
      throw Error(s_.header.source, Location::none(), "the input changed between the two passes of the interleaving");
    }

    State& s_;
    StreamSink& out_;
    Interleaver interleaver_;
    std::uint64_t vertices_ = 0;
    std::uint64_t faces_ = 0;
    std::uint32_t restarts_ = 0;
    bool muted_ = false;
  };

  std::unique_ptr<FirstPass> first;
  std::unique_ptr<SecondPass> second;
};

IndexedStreamer::IndexedStreamer(bool keep_positions) : state_(std::make_unique<State>()) {
  state_->keep_positions = keep_positions;
}

IndexedStreamer::~IndexedStreamer() = default;

MeshSink& IndexedStreamer::first_pass() {
  state_->first = std::make_unique<State::FirstPass>(*state_);
  return *state_->first;
}

MeshSink& IndexedStreamer::second_pass(StreamSink& out) {
  state_->second = std::make_unique<State::SecondPass>(*state_, out);
  return *state_->second;
}

const std::vector<StreamIndex>& IndexedStreamer::original_of_stream() const { return state_->original_of_stream; }

void stream_indexed_events(const std::function<void(MeshSink&)>& replay, StreamSink& sink,
                           std::vector<StreamIndex>* original_of_stream) {
  IndexedStreamer streamer;
  replay(streamer.first_pass());
  replay(streamer.second_pass(sink));
  if (original_of_stream) *original_of_stream = streamer.original_of_stream();
}

}  // namespace ps
