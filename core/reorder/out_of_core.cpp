// Out-of-core spatial reordering (dissertation chapter 9; Isenburg & Lindstrom, "Streaming
// Meshes", Vis 2005, §3.2: an indexed mesh too large for memory is reordered and interleaved
// with external sorts). Memory is bounded by the sort buffers, whatever the mesh size; the data
// flows through temporary files as fixed-size records:
//
//   read      positions (v order), face degrees and corners (f order); corners (v, f, k) sorted
//   centroid  by v, joined with the positions: (f, k, position) sorted by (f, k), summed in
//             corner order per face (as in core): (key, f) sorted by key: the new face rank r
//   ranks     (f, r) sorted by f, joined with the corners: (v, r, k) sorted by (v, r, k)
//   numbering per vertex its first use (r, k) and the first corner of its last face:
//             sorted by first use, that is the stream's vertex numbering n (vertices no face
//             uses follow in old order)
//   stream    (r, k, n, last-use flag) sorted by (r, k) and (n, position) sorted by n, read side
//             by side: each vertex just before its first use, each face, then its finalizations
//
// which is exactly stream_indexed_mesh of the in-core reordered mesh. The layout "before" is the
// same back half with r = f.

#include <array>
#include <chrono>
#include <limits>
#include <tuple>

#include "core/io/io.h"
#include "core/reorder/external_sort.h"
#include "core/reorder/out_of_core_bfs.h"
#include "core/reorder/reorder.h"
#include "core/reorder/space_filling.h"

namespace ps {
namespace {

using namespace reorder_detail;
using Position = std::array<double, 3>;
constexpr std::uint32_t kMaxCount = std::numeric_limits<std::uint32_t>::max() - 1;

// --- records, each with its sort order ------------------------------------------------------
struct CornerOfVertex {  // a corner, found from its vertex
  std::uint32_t v, f, k;
};
struct ByVfk {
  bool operator()(const CornerOfVertex& a, const CornerOfVertex& b) const {
    return std::tie(a.v, a.f, a.k) < std::tie(b.v, b.f, b.k);
  }
};
struct CornerPosition {
  std::uint32_t f, k;
  Position p;
};
struct ByFk {
  bool operator()(const CornerPosition& a, const CornerPosition& b) const { return std::tie(a.f, a.k) < std::tie(b.f, b.k); }
};
struct FaceKeyRecord {
  std::uint64_t key;
  std::uint32_t f, unused;
};
struct ByKeyF {
  bool operator()(const FaceKeyRecord& a, const FaceKeyRecord& b) const { return std::tie(a.key, a.f) < std::tie(b.key, b.f); }
};
struct FaceRank {
  std::uint32_t f, r;
};
struct ByF {
  bool operator()(const FaceRank& a, const FaceRank& b) const { return a.f < b.f; }
};
struct RankedCorner {
  std::uint32_t v, r, k;
};
struct ByVrk {
  bool operator()(const RankedCorner& a, const RankedCorner& b) const {
    return std::tie(a.v, a.r, a.k) < std::tie(b.v, b.r, b.k);
  }
};
struct FirstUse {
  std::uint32_t r, k, v, last_r, last_k;
};
struct ByFirstUse {
  bool operator()(const FirstUse& a, const FirstUse& b) const { return std::tie(a.r, a.k) < std::tie(b.r, b.k); }
};
struct VertexNumber {
  std::uint32_t v, n, last_r, last_k;
};
struct ByVertex {
  bool operator()(const VertexNumber& a, const VertexNumber& b) const { return a.v < b.v; }
};
struct StreamCorner {
  std::uint32_t r, k, n, last;
};
struct ByRk {
  bool operator()(const StreamCorner& a, const StreamCorner& b) const { return std::tie(a.r, a.k) < std::tie(b.r, b.k); }
};
struct StreamVertex {
  std::uint32_t n, unused;
  Position p;
};
struct ByN {
  bool operator()(const StreamVertex& a, const StreamVertex& b) const { return a.n < b.n; }
};

// --- progress and phase times --------------------------------------------------------------
// One phase of the run: counts its elements, tells the options' callback every kTick of them
// and at the end, and records its wall time in the report when it goes.
class Phase {
 public:
  Phase(const OutOfCoreOptions& options, OutOfCoreReport& report, const char* name, std::uint64_t total)
      : callback_(&options.progress), report_(&report), name_(name), total_(total),
        start_(std::chrono::steady_clock::now()) {
    if (*callback_) (*callback_)({name_, 0, total_});
  }
  ~Phase() {
    if (*callback_) (*callback_)({name_, total_ ? total_ : done_, total_ ? total_ : done_});
    report_->phases.push_back({name_, std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count()});
  }
  Phase(const Phase&) = delete;
  Phase& operator=(const Phase&) = delete;

  void tick() {
    if ((++done_ & (kTick - 1)) == 0 && *callback_) (*callback_)({name_, done_, total_});
  }
  void set_total(std::uint64_t total) { total_ = total; }

 private:
  static constexpr std::uint64_t kTick = 1 << 16;
  const std::function<void(const OutOfCoreProgress&)>* callback_;
  OutOfCoreReport* report_;
  const char* name_;
  std::uint64_t total_ = 0, done_ = 0;
  std::chrono::steady_clock::time_point start_;
};

// Makes the phases of one run.
struct Phases {
  const OutOfCoreOptions& options;
  OutOfCoreReport& report;
  std::unique_ptr<Phase> start(const char* name, std::uint64_t total) const {
    return std::make_unique<Phase>(options, report, name, total);
  }
};

// --- the reading pass ---------------------------------------------------------------------
// Writes positions, degrees and corners to temporary files and collects what the stream header
// needs; counts what a stream cannot hold.
class Collector final : public MeshSink {
 public:
  Collector(TempDirectory& dir, std::string input, std::size_t sort_memory, Phase& progress)
      : dir_(dir), input_(std::move(input)), sort_memory_(sort_memory), progress_(progress) {
    open_files();
  }

  void begin(const MeshHeader& header) override {
    if (header.vertex_count && header.face_count) progress_.set_total(*header.vertex_count + *header.face_count);
    position_type = header.position_type;
    comments.insert(comments.end(), header.comments.begin(), header.comments.end());
    if (!header.vertex_properties.empty()) vertex_properties = header.vertex_properties.size();
    if (!header.face_properties.empty()) face_properties = header.face_properties.size();
  }
  void vertex(const VertexRecord& record) override {
    if (vertices >= kMaxCount) throw Error(input_, Location::element(vertices), "more than 2^32 - 2 vertices");
    progress_.tick();
    positions_->write(record.position);
    grid.include(record.position);
    // The stream header's bounding box, computed as stream_indexed_mesh does.
    if (!box) {
      box = BoundingBox{record.position, record.position};
    } else {
      for (int i = 0; i < 3; ++i) {
        box->min[i] = std::min(box->min[i], record.position[i]);
        box->max[i] = std::max(box->max[i], record.position[i]);
      }
    }
    ++vertices;
  }
  void face(const FaceRecord& record) override {
    if (faces >= kMaxCount) throw Error(input_, Location::element(faces), "more than 2^32 - 2 faces");
    if (record.vertices.size() < 3)
      throw Error(input_, Location::element(faces),
                  "a face with " + std::to_string(record.vertices.size()) +
                      " vertices: a streaming mesh needs at least 3 per face");
    const auto f = static_cast<std::uint32_t>(faces);
    progress_.tick();
    degrees_->write(static_cast<std::uint32_t>(record.vertices.size()));
    for (std::size_t k = 0; k < record.vertices.size(); ++k) {
      const std::uint32_t v = record.vertices[k];
      corners_->write(v);
      by_vertex_->push({v, f, static_cast<std::uint32_t>(k)});
      highest_vertex = std::max<std::uint64_t>(highest_vertex, v);
    }
    corners += record.vertices.size();
    for (const std::uint32_t t : record.texcoords) dropped_texcoords += t != CornerAttribute::kNoIndex;
    for (const std::uint32_t n : record.normals) dropped_normals += n != CornerAttribute::kNoIndex;
    ++faces;
  }
  void texcoord(std::span<const double>) override { ++texcoord_values; }
  void normal(std::span<const double>) override { ++normal_values; }
  void group(const FaceGroup&) override { groups = true; }
  void comment(const std::string& text) override { comments.push_back(text); }
  void extra_element(const ExtraElement& element) override { extra_elements.push_back(element.name); }
  void warning(const std::string& message) override { sink_warnings.push_back(message); }
  // A reader that reads its input again (0-based OBJ) starts over: new files, nothing counted.
  void restart() override {
    for (const std::string& path : {positions_->path(), degrees_->path(), corners_->path()}) remove_file_quietly(path);
    open_files();
    vertices = faces = corners = highest_vertex = 0;
    position_type = ScalarType::float64;
    comments.clear();
    box.reset();
    grid = SpatialGrid();
    vertex_properties = face_properties = 0;
    texcoord_values = normal_values = dropped_texcoords = dropped_normals = 0;
    groups = false;
    extra_elements.clear();
    // sink_warnings are kept: the reason for the restart is one of them.
  }

  // Closes the sequential files; the sorted corners are returned.
  SortedRecords<CornerOfVertex, ByVfk> finish() {
    positions_->close();
    degrees_->close();
    corners_->close();
    grid.finish();
    return by_vertex_->finish();
  }
  const std::string& positions_path() const { return positions_->path(); }
  const std::string& degrees_path() const { return degrees_->path(); }
  const std::string& corners_path() const { return corners_->path(); }

  std::uint64_t vertices = 0, faces = 0, corners = 0, highest_vertex = 0;
  ScalarType position_type = ScalarType::float64;
  std::vector<std::string> comments;
  std::optional<BoundingBox> box;
  SpatialGrid grid;
  std::size_t vertex_properties = 0, face_properties = 0;
  std::uint64_t texcoord_values = 0, normal_values = 0, dropped_texcoords = 0, dropped_normals = 0;
  bool groups = false;
  std::vector<std::string> extra_elements;
  std::vector<std::string> sink_warnings;

 private:
  void open_files() {
    positions_ = std::make_unique<RecordWriter<Position>>(dir_, dir_.new_file("positions"));
    degrees_ = std::make_unique<RecordWriter<std::uint32_t>>(dir_, dir_.new_file("degrees"));
    corners_ = std::make_unique<RecordWriter<std::uint32_t>>(dir_, dir_.new_file("corners"));
    by_vertex_ = std::make_unique<ExternalSorter<CornerOfVertex, ByVfk>>(dir_, "corners-by-vertex", sort_memory_);
  }

  TempDirectory& dir_;
  std::string input_;
  std::size_t sort_memory_;
  Phase& progress_;
  std::unique_ptr<RecordWriter<Position>> positions_;
  std::unique_ptr<RecordWriter<std::uint32_t>> degrees_, corners_;
  std::unique_ptr<ExternalSorter<CornerOfVertex, ByVfk>> by_vertex_;
};

// --- quality while streaming ---------------------------------------------------------------
// meshopt_analyzeVertexCache's FIFO model on the fan triangulation of each face, with only the
// cache's entries in memory (a vertex hits when it is among the last cache_size inserted).
class FifoCacheSink final : public StreamSink {
 public:
  explicit FifoCacheSink(std::uint32_t cache_size) : ring_(cache_size, kEmpty) {}
  void vertex(const std::array<double, 3>&) override {}
  void finalize(StreamIndex) override {}
  void face(std::span<const StreamIndex> vertices) override {
    for (std::size_t i = 1; i + 1 < vertices.size(); ++i) {
      touch(vertices[0]);
      touch(vertices[i]);
      touch(vertices[i + 1]);
      ++triangles;
    }
  }
  std::uint64_t transformed = 0, triangles = 0;
  std::uint64_t used = 0;  // vertices referenced by triangles

 private:
  static constexpr StreamIndex kEmpty = std::numeric_limits<StreamIndex>::max();
  void touch(StreamIndex v) {
    // Vertices are numbered by first use, so a new vertex is one above the highest so far.
    if (used == 0 || v >= used) used = static_cast<std::uint64_t>(v) + 1;
    for (const StreamIndex cached : ring_)
      if (cached == v) return;
    ring_[next_] = v;
    next_ = (next_ + 1) % ring_.size();
    ++transformed;
  }
  std::vector<StreamIndex> ring_;
  std::size_t next_ = 0;
};

// Counts what a stream holds (when the full metrics are not computed).
class CountingSink final : public StreamSink {
 public:
  void vertex(const std::array<double, 3>&) override { ++metrics.vertices; }
  void face(std::span<const StreamIndex> vertices) override {
    ++metrics.faces;
    metrics.corners += vertices.size();
  }
  void finalize(StreamIndex) override {}
  StreamMetrics metrics;
};

// The sinks that measure a stream.
struct Measurement {
  Measurement(bool full, std::uint32_t cache_size) : cache(cache_size) {
    if (full) metrics.emplace();
  }
  std::vector<StreamSink*> sinks() {
    return {metrics ? static_cast<StreamSink*>(&*metrics) : &counts, &cache};
  }
  LayoutQuality quality(std::uint32_t cache_size) const {
    LayoutQuality q;
    q.stream = metrics ? metrics->metrics() : counts.metrics;
    q.cache_size = cache_size;
    // As meshoptimizer computes them (in float).
    if (cache.triangles > 0) q.acmr = static_cast<float>(cache.transformed) / static_cast<float>(cache.triangles);
    if (cache.used > 0) q.atvr = static_cast<float>(cache.transformed) / static_cast<float>(cache.used);
    return q;
  }
  std::optional<StreamMetricsSink> metrics;
  CountingSink counts;
  FifoCacheSink cache;
};

// --- the back half: from face ranks to the stream --------------------------------------------
class Pipeline {
 public:
  Pipeline(TempDirectory& dir, const Collector& input, std::size_t sort_memory, Phases phases)
      : dir_(dir), in_(input), memory_(sort_memory), phases_(phases) {}

  // Ranks by spatial key: (key, f) sorted; the result maps f -> r, sorted by f.
  SortedRecords<FaceRank, ByF> spatial_ranks(const SortedRecords<CornerOfVertex, ByVfk>& by_vertex, SpatialCurve curve,
                                             SortAxis axis) {
    const int axis_index = resolve_axis(in_.grid, axis);
    ExternalSorter<FaceKeyRecord, ByKeyF> keys(dir_, "face-keys", memory_);
    {
      const auto progress = phases_.start("centroids", in_.vertices + in_.faces);
      // Corners with their positions, in (f, k) order.
      ExternalSorter<CornerPosition, ByFk> corner_positions(dir_, "corner-positions", memory_);
      RecordReader<Position> positions(in_.positions_path());
      auto corners = by_vertex.open();
      CornerOfVertex corner{};
      bool more = corners.next(corner);
      Position p{};
      for (std::uint64_t v = 0; v < in_.vertices; ++v) {
        positions.next(p);
        for (; more && corner.v == v; more = corners.next(corner)) corner_positions.push({corner.f, corner.k, p});
        progress->tick();
      }
      const auto sorted = corner_positions.finish();
      auto reader = sorted.open();
      CornerPosition cp{};
      bool have = reader.next(cp);
      for (std::uint64_t f = 0; f < in_.faces; ++f) {
        CentroidSum sum;
        for (; have && cp.f == f; have = reader.next(cp)) sum.add(cp.p);
        keys.push({spatial_key(in_.grid, curve, axis_index, sum.centroid()), static_cast<std::uint32_t>(f), 0});
        progress->tick();
      }
    }
    const auto progress = phases_.start("sorting faces", in_.faces);
    ExternalSorter<FaceRank, ByF> ranks(dir_, "face-ranks", memory_);
    const auto sorted = keys.finish();
    auto reader = sorted.open();
    FaceKeyRecord record{};
    for (std::uint32_t r = 0; reader.next(record); ++r) {
      ranks.push({record.f, r});
      progress->tick();
    }
    return ranks.finish();
  }

  // Ranks in breadth-first order (out_of_core_bfs.cpp), sorted by f.
  SortedRecords<FaceRank, ByF> breadth_first_ranks(TraversalSeed seed, std::optional<std::uint32_t> seed_face,
                                                   std::size_t memory_bytes) {
    const auto progress = phases_.start("breadth-first", in_.faces);
    ExternalSorter<FaceRank, ByF> ranks(dir_, "face-ranks", memory_);
    const OutOfCoreMesh mesh{in_.degrees_path(), in_.corners_path(), in_.vertices, in_.faces, in_.corners};
    std::uint32_t r = 0;
    breadth_first_out_of_core(dir_, mesh, seed, seed_face, memory_bytes, [&](std::uint32_t f) {
      ranks.push({f, r++});
      progress->tick();
    });
    return ranks.finish();
  }

  // The compact pre-order stream for these ranks (nullptr: r = f) into `sink`. `what` prefixes
  // the phase names ("" for the output, "input order: " for the layout before).
  void stream(const SortedRecords<FaceRank, ByF>* ranks, StreamSink& sink, const std::string& what = "") {
    const std::string ranking = what + "ranking corners", numbering = what + "numbering vertices",
                      joining = what + "joining positions", writing = what + "writing";
    // Corners with their ranks, sorted by vertex.
    ExternalSorter<RankedCorner, ByVrk> ranked(dir_, "ranked-corners", memory_);
    {
      const auto progress = phases_.start(ranking.c_str(), in_.faces);
      RecordReader<std::uint32_t> degrees(in_.degrees_path()), corners(in_.corners_path());
      std::optional<typename SortedRecords<FaceRank, ByF>::Reader> rank_reader;
      if (ranks) rank_reader.emplace(ranks->open());
      for (std::uint64_t f = 0; f < in_.faces; ++f) {
        std::uint32_t degree = 0, r = static_cast<std::uint32_t>(f);
        degrees.next(degree);
        if (rank_reader) {
          FaceRank fr{};
          rank_reader->next(fr);
          r = fr.r;
        }
        for (std::uint32_t k = 0; k < degree; ++k) {
          std::uint32_t v = 0;
          corners.next(v);
          ranked.push({v, r, k});
        }
        progress->tick();
      }
    }
    const auto by_vertex = ranked.finish();

    // First use and last face's first corner per vertex; numbering by first use.
    std::uint64_t referenced = 0;
    ExternalSorter<VertexNumber, ByVertex> numbers(dir_, "vertex-numbers", memory_);
    {
      const auto progress = phases_.start(numbering.c_str(), in_.corners);
      ExternalSorter<FirstUse, ByFirstUse> first_uses(dir_, "first-uses", memory_);
      auto reader = by_vertex.open();
      RankedCorner c{};
      bool have = reader.next(c);
      while (have) {
        FirstUse use{c.r, c.k, c.v, c.r, c.k};
        const std::uint32_t v = c.v;
        for (; have && c.v == v; have = reader.next(c), progress->tick())
          if (c.r != use.last_r) {
            use.last_r = c.r;  // the first corner of a later face
            use.last_k = c.k;
          }
        first_uses.push(use);
        ++referenced;
      }
      const auto sorted = first_uses.finish();
      auto uses = sorted.open();
      FirstUse use{};
      for (std::uint32_t n = 0; uses.next(use); ++n) numbers.push({use.v, n, use.last_r, use.last_k});
    }
    const auto numbered = numbers.finish();

    // Stream corners and stream vertices.
    ExternalSorter<StreamCorner, ByRk> stream_corners(dir_, "stream-corners", memory_);
    ExternalSorter<StreamVertex, ByN> stream_vertices(dir_, "stream-vertices", memory_);
    {
      const auto progress = phases_.start(joining.c_str(), in_.vertices);
      RecordReader<Position> positions(in_.positions_path());
      auto number_reader = numbered.open();
      auto corner_reader = by_vertex.open();
      VertexNumber number{};
      bool have_number = number_reader.next(number);
      RankedCorner c{};
      bool have_corner = corner_reader.next(c);
      auto unreferenced = static_cast<std::uint32_t>(referenced);
      Position p{};
      for (std::uint64_t v = 0; v < in_.vertices; ++v) {
        positions.next(p);
        if (have_number && number.v == v) {
          for (; have_corner && c.v == v; have_corner = corner_reader.next(c))
            stream_corners.push({c.r, c.k, number.n, c.r == number.last_r && c.k == number.last_k ? 1u : 0u});
          stream_vertices.push({number.n, 0, p});
          have_number = number_reader.next(number);
        } else {
          stream_vertices.push({unreferenced++, 0, p});
        }
        progress->tick();
      }
    }
    const auto corners_sorted = stream_corners.finish();
    const auto vertices_sorted = stream_vertices.finish();

    // The stream.
    const auto progress = phases_.start(writing.c_str(), in_.faces);
    StreamHeader header;
    header.vertex_count = in_.vertices;
    header.face_count = in_.faces;
    header.bounding_box = in_.box;
    header.position_type = in_.position_type;
    header.comments = in_.comments;
    sink.begin(header);
    auto corner_reader = corners_sorted.open();
    auto vertex_reader = vertices_sorted.open();
    StreamCorner corner{};
    bool have = corner_reader.next(corner);
    StreamVertex next_vertex{};
    std::uint32_t emitted = 0;
    std::vector<StreamIndex> face;
    std::vector<StreamIndex> finalized;
    for (std::uint64_t r = 0; r < in_.faces; ++r) {
      face.clear();
      finalized.clear();
      for (; have && corner.r == r; have = corner_reader.next(corner)) {
        if (corner.n == emitted) {  // first use: numbers were given in this order
          vertex_reader.next(next_vertex);
          sink.vertex(next_vertex.p);
          ++emitted;
        }
        face.push_back(corner.n);
        if (corner.last) finalized.push_back(corner.n);
      }
      sink.face(face);
      for (const StreamIndex v : finalized) sink.finalize(v);
      progress->tick();
    }
    while (vertex_reader.next(next_vertex)) {
      sink.vertex(next_vertex.p);
      sink.finalize(emitted++);
    }
    sink.end();
  }

 private:
  TempDirectory& dir_;
  const Collector& in_;
  std::size_t memory_;
  Phases phases_;
};

// The spatial curve of a method; nullopt for breadth-first.
std::optional<SpatialCurve> curve_for(ReorderMethod method) {
  switch (method) {
    case ReorderMethod::axis: return SpatialCurve::axis;
    case ReorderMethod::morton: return SpatialCurve::morton;
    case ReorderMethod::hilbert: return SpatialCurve::hilbert;
    case ReorderMethod::breadth_first: return std::nullopt;
    default: break;
  }
  throw Error("out-of-core reordering supports the methods axis, morton, hilbert and bfs, not " +
              std::string(reorder_method_name(method)));
}

void add_drop_warnings(const Collector& in, const std::string& name, std::vector<std::string>& warnings) {
  if (in.vertex_properties) warnings.push_back(name + " cannot store vertex properties: dropped " +
                                               std::to_string(in.vertex_properties) + " of them");
  if (in.face_properties) warnings.push_back(name + " cannot store face properties: dropped " +
                                             std::to_string(in.face_properties) + " of them");
  if (in.texcoord_values || in.dropped_texcoords)
    warnings.push_back(name + " cannot store per-corner texture coordinates: dropped " +
                       std::to_string(in.texcoord_values) + " values");
  if (in.normal_values || in.dropped_normals)
    warnings.push_back(name + " cannot store per-corner normals: dropped " + std::to_string(in.normal_values) +
                       " values");
  if (in.groups) warnings.push_back(name + " cannot store face groups: dropped");
  for (const std::string& element : in.extra_elements)
    warnings.push_back(name + " cannot store extra element '" + element + "': dropped");
}

void check_options(const OutOfCoreOptions& options) {
  if (options.memory_bytes < (std::size_t(1) << 20))
    throw Error("out-of-core reordering needs at least 1 MiB of memory, not " + std::to_string(options.memory_bytes) +
                " bytes");
  if (options.cache_size < 3)
    throw Error("the vertex cache must hold at least 3 vertices, not " + std::to_string(options.cache_size));
}

}  // namespace

OutOfCoreReport reorder_out_of_core(const std::string& input, const std::string& output,
                                    const OutOfCoreOptions& options) {
  curve_for(options.method);  // refuses other methods before anything is written
  const auto format = stream_format_from_extension(output);
  if (!format)
    throw Error(output, Location::none(), "out-of-core reordering writes a streaming mesh: expected .smb or .sma");
  check_options(options);
  const std::unique_ptr<StreamWriter> writer = open_stream_writer(output, *format);
  OutOfCoreReport report = reorder_out_of_core(input, *writer, *format == StreamFormat::smb ? "SMB" : "SMA", options);
  const std::vector<std::string> writer_warnings = writer->warnings();
  report.warnings.insert(report.warnings.end(), writer_warnings.begin(), writer_warnings.end());
  return report;
}

OutOfCoreReport reorder_out_of_core(const std::string& input, StreamSink& output, const std::string& output_name,
                                    const OutOfCoreOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const std::optional<SpatialCurve> curve = curve_for(options.method);
  check_options(options);
  // At most three sorters fill at once (and their readers merge within the same budget).
  const std::size_t sort_memory = options.memory_bytes / 4;

  OutOfCoreReport report;
  report.method = options.method;
  const Phases phases{options, report};
  TempDirectory dir(options.temp_dir);
  std::unique_ptr<Phase> reading = phases.start("reading", 0);
  Collector collector(dir, input, sort_memory, *reading);
  if (stream_format_from_extension(input)) {
    StreamToMesh adapter(collector);
    read_stream(input, adapter);
    report.warnings = collector.sink_warnings;
  } else {
    report.warnings = read_mesh(input, collector).warnings;
  }
  auto by_vertex = collector.finish();
  reading.reset();
  if (collector.faces > 0 && collector.highest_vertex >= collector.vertices)
    throw Error(input, Location::none(),
                "a face references vertex " + std::to_string(collector.highest_vertex) + ", but the file has " +
                    std::to_string(collector.vertices) + " vertices");
  add_drop_warnings(collector, output_name, report.warnings);
  report.vertices = collector.vertices;
  report.faces = collector.faces;

  Pipeline pipeline(dir, collector, sort_memory, phases);
  SortedRecords<FaceRank, ByF> ranks;
  if (options.keep_order) {
    by_vertex = {};
  } else if (curve) {
    ranks = pipeline.spatial_ranks(by_vertex, *curve, options.axis);
    by_vertex = {};  // its memory and files are not needed any more
  } else {
    by_vertex = {};
    ranks = pipeline.breadth_first_ranks(options.seed, options.seed_face, options.memory_bytes);
  }
  if (options.measure_before && !options.keep_order) {
    Measurement before(options.stream_metrics, options.cache_size);
    StreamTee tee(before.sinks());
    pipeline.stream(nullptr, tee, "input order: ");
    report.before = before.quality(options.cache_size);
  }
  Measurement after(options.stream_metrics, options.cache_size);
  std::vector<StreamSink*> sinks = after.sinks();
  sinks.insert(sinks.begin(), &output);
  StreamTee tee(std::move(sinks));
  pipeline.stream(options.keep_order ? nullptr : &ranks, tee);
  report.after = after.quality(options.cache_size);
  report.temp_bytes_written = dir.bytes_written;
  report.sort_runs = dir.runs;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace ps
