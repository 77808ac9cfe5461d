#pragma once
// Streaming meshes (dissertation chapter 9; Isenburg & Lindstrom, "Streaming Meshes", Vis 2005):
// vertices and faces interleaved in one sequence, with finalization telling a consumer that a
// vertex will not be referenced again so that it can be forgotten. This header is the whole
// public interface of core/stream:
//
//   1. events: StreamSink (vertex, face, finalize), filters, a validator;
//   2. files: SMA and SMB readers and writers, interchangeable with Isenburg's SM tools;
//   3. conversion: indexed mesh -> compact pre-order stream, and stream -> indexed mesh;
//   4. metrics: width, spans, skips, compactness... in one pass with memory ~ the width;
//   5. layout diagrams: the dissertation's Figure 1.2 as an RGBA raster, and PNG output.
//
// ---------------------------------------------------------------------------------------
// The event model
//
// Vertices are numbered implicitly, 0-based, in the order of their vertex events. A face lists
// 0-based stream indices of any degree. finalize(i) says vertex i is never referenced again.
// A vertex is *alive* from its first appearance (its vertex event, or a face referencing it
// before it was read) until it is finalized. A valid stream:
//   - never references or finalizes a vertex after it was finalized,
//   - finalizes a vertex only after its vertex event (and at most once),
//   - defines every referenced vertex (a vertex event for each index ever referenced).
// Vertices may stay unfinalized until end().
//
// Orders (Isenburg's smdefs.h):
//   - pre-order: every vertex is read before the first face that references it;
//   - post-order: every vertex is read after the last face that references it, and is finalized
//     the moment it is read (readers emit vertex(p) immediately followed by finalize(i));
//   - compact pre-order, the normal form the streaming coders need: each vertex is read just
//     before the first face that uses it, and finalized right after the last face that uses it.
//     A finalize event that directly follows a face and names one of its vertices is that
//     face's "last use" flag; the SMA/SMB writers fold such finalizations into the face
//     (negative indices), exactly as Isenburg's per-corner finalize flags.
//
// Streams carry positions and connectivity only (the SM formats have nothing else): vertex and
// face properties, texture coordinates and groups of an indexed mesh are not part of a stream.
//
// ---------------------------------------------------------------------------------------
// SMA, Isenburg's ASCII streaming mesh (one item per line):
//
//   # nverts N            header (before the first element): vertex count, -1 = unknown
//   # nfaces N            face count, -1 = unknown
//   # bb_min X Y Z        bounding box (both lines or neither)
//   # bb_max X Y Z
//   # positions float32   Polystream's addition, a plain comment for Isenburg's tools: every
//                         coordinate is a float32 value, printed in its shortest round-trip form
//                         and read back as float32 (so float data stays exact and compact)
//   # any other text      a header comment (kept whole)
//   v X Y Z               a vertex; receives the next index
//   f I I I               a triangle
//   f I I I I ...         Polystream's polygon extension: a face with more than 3 indices
//                         (Isenburg's readers take triangles only)
//   x I                   finalize one vertex
//   # text                in the body: a comment (delivered as a comment event)
//
// A positive index is 1-based absolute and does not finalize. A negative index k is relative:
// vertex v_count + k (0-based), v_count being the number of vertices read so far, so -1 is the
// most recent vertex; in an `f` line a negative index also finalizes that vertex (the face is
// its last use). `x` takes either form. The stream is post-order when its first element is an
// `f` line: then every `v` is finalized on arrival and faces reference, with positive indices,
// only vertices not read yet. A trailing `# ...` after an element's fields is a comment and is
// ignored. Header counts, when given, must match the body. A header comment is a field when
// its first word is the field's name (Isenburg's reader looks for the name anywhere in the line).
// Lines with anything else are errors (his reader skips unknown header lines with a warning;
// refusing them keeps a file of another format from reading as an empty stream).
// The writer prints coordinates in the shortest form that reads back to the same value (double,
// or float32 under `# positions float32`), and writes triangles as plain `f I I I` lines.
//
// SMB, Isenburg's binary streaming mesh (little-endian written; big-endian also read):
//
//   u8 version = 0, u8 endianness (0 little, 1 big), u8 0, u8 0 (compression flags: none),
//   i32 C, then C x (i32 L, L bytes) comments, i32 nverts, i32 nfaces (-1 = unknown),
//   u8 bounding-box flag, if 1: 6 x f32 (min xyz, max xyz),
//   then blocks until the end of the file: u32 descriptor, then up to 32 records. Bit i of the
//   descriptor (from the LSB) is 1 when record i is a vertex (3 x f32) and 0 when it is a
//   triangle (3 x i32, indices as in SMA: positive 1-based absolute, negative relative and
//   finalizing). Only the last block holds fewer than 32 records; its unused descriptor bits
//   are 0. The order is post-order when the first record is a triangle.
//
// Polystream's polygon extension of SMB: version byte 0x50 ('P') instead of 0, so that
// Isenburg's readers refuse the file instead of misreading it; everything else is as above,
// plus one more face record: i32 0 (never a valid index), i32 n (n >= 3), then n x i32 indices
// (8 + 4n bytes). The writer uses it only for n >= 4: a triangle is always a plain 12-byte record. The writer starts every file as
// version 0 and switches byte 0 to 0x50 when the first polygon arrives, so a triangle mesh is
// always plain SMB. SMB has no explicit finalization: a finalize event that cannot be folded into
// the face before it is dropped (the vertex stays alive to the end of the file) and reported as
// a writer warning. Positions are float32: other values are rounded, also reported.
//
// Readers are incremental (they parse a mapped file from start to end, without holding it) and
// treat the input as hostile: a reference to a vertex not read yet (pre-order) or already
// finalized, finalizing twice, malformed lines, truncated blocks, counts the file cannot hold
// are ps::Errors naming the file and the line (SMA), the record number (SMB: "element N", 0-based
// over vertex and face records) or, for truncation, the byte offset. Everything before the
// offending item has been delivered to the sink, in order.

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/mesh/mesh.h"

namespace ps {

using StreamIndex = std::uint32_t;

enum class StreamOrder : std::uint8_t { none, pre, post };
std::string_view stream_order_name(StreamOrder order);  // "none", "pre", "post"

struct BoundingBox {
  std::array<double, 3> min{};
  std::array<double, 3> max{};
  bool operator==(const BoundingBox&) const = default;
};

// What a stream declares before its elements.
struct StreamHeader {
  std::string source;                         // file name, for messages
  std::optional<std::uint64_t> vertex_count;  // unset = unknown (-1 in the files)
  std::optional<std::uint64_t> face_count;
  std::optional<BoundingBox> bounding_box;
  ScalarType position_type = ScalarType::float64;  // float32: SMB, or SMA with `# positions float32`
  std::vector<std::string> comments;
  bool operator==(const StreamHeader&) const = default;
};

// ---------------------------------------------------------------------------------------
// 1. Events

class StreamSink {
 public:
  virtual ~StreamSink() = default;
  virtual void begin(const StreamHeader& header) { (void)header; }
  virtual void vertex(const std::array<double, 3>& position) = 0;
  virtual void face(std::span<const StreamIndex> vertices) = 0;
  virtual void finalize(StreamIndex vertex) = 0;
  virtual void comment(const std::string& text) { (void)text; }  // a comment inside the body
  virtual void warning(const std::string& message) { (void)message; }
  virtual void end() {}
};

// A sink that passes every event on to the next one; derive and override what the filter changes.
class StreamFilter : public StreamSink {
 public:
  explicit StreamFilter(StreamSink& next) : next_(&next) {}
  void begin(const StreamHeader& header) override { next_->begin(header); }
  void vertex(const std::array<double, 3>& position) override { next_->vertex(position); }
  void face(std::span<const StreamIndex> vertices) override { next_->face(vertices); }
  void finalize(StreamIndex vertex) override { next_->finalize(vertex); }
  void comment(const std::string& text) override { next_->comment(text); }
  void warning(const std::string& message) override { next_->warning(message); }
  void end() override { next_->end(); }

 protected:
  StreamSink& next() { return *next_; }

 private:
  StreamSink* next_;
};

// Sends every event to several sinks, in the order given (e.g. a writer and the metrics).
class StreamTee final : public StreamSink {
 public:
  explicit StreamTee(std::vector<StreamSink*> sinks) : sinks_(std::move(sinks)) {}
  void begin(const StreamHeader& header) override;
  void vertex(const std::array<double, 3>& position) override;
  void face(std::span<const StreamIndex> vertices) override;
  void finalize(StreamIndex vertex) override;
  void comment(const std::string& text) override;
  void warning(const std::string& message) override;
  void end() override;

 private:
  std::vector<StreamSink*> sinks_;
};

// Checks that events form a valid stream (rules above) and passes them on; throws ps::Error
// naming the header's source and the element (0-based count of vertex and face events) at the
// first violation, before passing the offending event on. With `required` pre or post it also
// enforces that order. Memory: proportional to the number of alive vertices.
class StreamValidator final : public StreamFilter {
 public:
  explicit StreamValidator(StreamSink& next, StreamOrder required = StreamOrder::none);
  ~StreamValidator() override;
  void begin(const StreamHeader& header) override;
  void vertex(const std::array<double, 3>& position) override;
  void face(std::span<const StreamIndex> vertices) override;
  void finalize(StreamIndex vertex) override;
  void end() override;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// ---------------------------------------------------------------------------------------
// 2. Files

enum class StreamFormat : std::uint8_t { sma, smb };
std::string_view stream_format_name(StreamFormat format);  // "sma", "smb"
// ".sma" / ".smb" (any case); nullopt otherwise.
std::optional<StreamFormat> stream_format_from_extension(std::string_view path);
// What a streaming mesh (positions and faces only) cannot hold of `mesh`, one warning each
// ("SMB cannot store vertex property 'confidence': dropped"): the CLI prints them (or refuses
// with --strict), the GUI's Export lists them.
std::vector<std::string> stream_unstorable(const IndexedMesh& mesh, StreamFormat format);
// The same for any stream consumer, named in the warnings (e.g. "the streaming coder").
std::vector<std::string> stream_unstorable(const IndexedMesh& mesh, const std::string& name);

struct StreamReadResult {
  StreamFormat format = StreamFormat::sma;
  StreamOrder order = StreamOrder::pre;  // as the file declares it (its first element)
  std::uint64_t vertices = 0;
  std::uint64_t faces = 0;
  bool polygons = false;  // a face with more than 3 vertices was read (the extension)
};

// Reads a file (format from the content: SMB's version byte, else SMA) incrementally into sink.
StreamReadResult read_stream(const std::string& path, StreamSink& sink);
// Reads bytes already in memory; `name` is used in messages.
StreamReadResult read_stream_bytes(std::string_view bytes, std::string_view name, StreamFormat format,
                                   StreamSink& sink);

// A writer is a sink; the file appears when end() has run (atomically), and nothing is left
// behind when the writer is destroyed before end(). Writers check what the format needs
// (pre-order SMA/SMB: faces reference vertices already written; post-order: vertices not
// written yet; faces have at least 3 vertices) and throw ps::Error otherwise.
class StreamWriter : public StreamSink {
 public:
  // What the format could not store exactly (SMB: rounded positions, dropped finalizations).
  virtual std::vector<std::string> warnings() const = 0;
};
std::unique_ptr<StreamWriter> open_stream_writer(const std::string& path, StreamFormat format);
// Writes into `buffer` instead of a file (complete when end() has run); `buffer` must outlive it.
std::unique_ptr<StreamWriter> open_stream_writer(std::string& buffer, StreamFormat format);

// ---------------------------------------------------------------------------------------
// 3. Conversion

// An indexed mesh as a compact pre-order stream, keeping the face order: before each face, the
// vertices it uses for the first time (in corner order); after it, finalize events for the
// vertices it uses for the last time (in corner order, once each). Vertices are renumbered in
// order of first use. Unreferenced vertices are not dropped: they follow the last face, in their
// original order, each finalized at once. If `original_of_stream` is given it receives, for each
// stream vertex, its index in the mesh. The header has the counts, the bounding box of all
// positions, the mesh's position type and comments. Memory: 8 bytes per vertex (last use and new
// index), never a copy of the mesh. Throws ps::Error if a face references a missing vertex.
void stream_indexed_mesh(const IndexedMesh& mesh, StreamSink& sink,
                         std::vector<StreamIndex>* original_of_stream = nullptr);

// An indexed mesh as it is stored, as a (non-compact) pre-order stream: all vertices first in
// their order (an unreferenced one finalized at once), then the faces, each followed by the
// finalization of the vertices it uses for the last time. Its layout diagram is the
// dissertation's Figure 1.2 and its metrics are those of the file's own vertex order.
void stream_indexed_mesh_as_stored(const IndexedMesh& mesh, StreamSink& sink);

// The interleaving of stream_indexed_mesh over element events of an indexed file, in two passes
// (each pass replays the same events: e.g. read_mesh twice). The first pass keeps the vertex
// positions (unless keep_positions is false: then all positions are zero, enough for metrics
// and layouts) and the last use of each vertex; the second emits the stream.
class IndexedStreamer {
 public:
  explicit IndexedStreamer(bool keep_positions = true);
  ~IndexedStreamer();
  IndexedStreamer(const IndexedStreamer&) = delete;
  IndexedStreamer& operator=(const IndexedStreamer&) = delete;

  MeshSink& first_pass();
  // Throws ps::Error if the second pass's events differ in count from the first's.
  MeshSink& second_pass(StreamSink& out);
  // For each stream vertex its index in the indexed input (after the second pass).
  const std::vector<StreamIndex>& original_of_stream() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};
// Runs both passes: `replay` must push the same events into its argument each time it is called.
void stream_indexed_events(const std::function<void(MeshSink&)>& replay, StreamSink& sink,
                           std::vector<StreamIndex>* original_of_stream = nullptr);

// A stream as element events of an indexed mesh: vertex i of the mesh is stream vertex i, faces
// in stream order; finalization is dropped. Works for any order (faces of a post-order stream
// reference vertices that come later, as in any indexed file).
class StreamToMesh final : public StreamSink {
 public:
  explicit StreamToMesh(MeshSink& out) : out_(&out) {}
  void begin(const StreamHeader& header) override;
  void vertex(const std::array<double, 3>& position) override;
  void face(std::span<const StreamIndex> vertices) override;
  void finalize(StreamIndex) override {}
  void comment(const std::string& text) override;
  void warning(const std::string& message) override;
  void end() override;

 private:
  MeshSink* out_;
};
// In-core convenience: a stream file as an indexed mesh.
IndexedMesh load_stream_mesh(const std::string& path);

// ---------------------------------------------------------------------------------------
// 4. Metrics (sm_info's measures; the paper's exact wording is unavailable, so every
// definition is stated here and tested on hand-made streams).
//
// Faces are numbered t = 0.. in stream order, vertices by stream index v. A face *references*
// its vertices; a vertex's first / last use is the first / last face referencing it; its
// *rank* is its position in the order of first use. "Alive" is defined at the top.
//
//   width              max over time of the number of alive vertices (+1 when a vertex appears,
//                      -1 when it is finalized): Isenburg's "width". width_avg: the mean, over
//                      faces, of the alive count when the face arrives (after the vertices
//                      before it, before the finalizations after it).
//   front_span         max over time of (largest alive index - smallest alive index + 1);
//                      front_span_avg: mean over faces, measured as width_avg.
//   vertex_span        per referenced vertex: last use - first use + 1 (in faces); max and mean.
//   triangle_span      per face: largest - smallest of its vertex indices + 1; max and mean.
//   triangle_width     sm_info's (19 Apr 2005): max over cuts between vertex indices c, c+1 of
//                      the number of faces whose smallest index is <= c and largest index > c.
//   skips              sm_info's tskip: a face that introduces no vertex (all already used) is a
//                      skip when its newest vertex (highest rank) was not introduced by the most
//                      recent face that introduced vertices. Its length: the number of vertices
//                      introduced after that newest vertex. skip_overlap_max: the most skips
//                      covering one rank, a skip covering the ranks introduced after its newest
//                      vertex up to the skip.
//   lifetime           per vertex: the faces that arrive while it is alive (from its appearance
//                      to its finalization or the end); max, mean and a histogram: bucket 0
//                      counts lifetime 0, bucket k >= 1 counts lifetimes in [2^(k-1), 2^k).
//   order              pre when no face references a vertex before its vertex event, else post
//                      when no face references a vertex after its vertex event, else none
//                      (pre wins when both hold, e.g. without faces).
//   vertex_compact     every vertex is referenced by the first face after its vertex event, or,
//                      when unreferenced, finalized before that face.
//   finalize_compact   every vertex is finalized before the next face after its last use (an
//                      unreferenced one: before the next face after its vertex event).
//   post_compact       every vertex is read before the next face after its last use and
//                      finalized before the next face after it was read.
//   compact            pre: vertex_compact and finalize_compact (Isenburg's compact pre-order);
//                      post: post_compact; none: false.
//
// Memory: proportional to the width, plus, for triangle width and skip overlap, entries for
// finalized vertices above the smallest alive index (rank), i.e. at most the front span.
// Throws ps::Error (element number as in StreamValidator) on an invalid stream.

struct WidthSample {
  std::uint64_t first_face = 0;  // the faces [first_face, first_face + faces) of the stream
  std::uint64_t faces = 0;
  std::uint64_t width_max = 0;   // max alive count at these faces
  std::uint64_t front_span_max = 0;
  bool operator==(const WidthSample&) const = default;
};

struct StreamMetrics {
  std::uint64_t vertices = 0;
  std::uint64_t faces = 0;
  std::uint64_t corners = 0;
  std::uint64_t unreferenced_vertices = 0;
  std::uint64_t unfinalized_vertices = 0;  // alive at the end
  StreamOrder order = StreamOrder::pre;
  bool compact = false;
  bool vertex_compact = false;
  bool finalize_compact = false;
  bool post_compact = false;

  std::uint64_t width = 0;
  double width_avg = 0;
  std::uint64_t front_span = 0;
  double front_span_avg = 0;
  std::uint64_t vertex_span_max = 0;
  double vertex_span_avg = 0;
  std::uint64_t triangle_span_max = 0;
  double triangle_span_avg = 0;
  std::uint64_t triangle_width = 0;
  std::uint64_t skips = 0;
  double skip_length_avg = 0;
  std::uint64_t skip_length_max = 0;
  std::uint64_t skip_overlap_max = 0;
  std::uint64_t lifetime_max = 0;
  double lifetime_avg = 0;
  std::vector<std::uint64_t> lifetime_histogram;

  // The alive count along the stream, downsampled: consecutive groups of samples_face_step
  // faces (the last group may be shorter), at most the sink's max_samples of them.
  std::vector<WidthSample> width_series;
  std::uint64_t samples_face_step = 1;
};

class StreamMetricsSink final : public StreamSink {
 public:
  explicit StreamMetricsSink(std::size_t max_samples = 1024);  // max_samples >= 2
  ~StreamMetricsSink() override;
  void begin(const StreamHeader& header) override;
  void vertex(const std::array<double, 3>& position) override;
  void face(std::span<const StreamIndex> vertices) override;
  void finalize(StreamIndex vertex) override;
  void end() override;
  // Complete after end().
  const StreamMetrics& metrics() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// The metrics of a stream file (one pass).
StreamMetrics measure_stream(const std::string& path);
// The metrics of an indexed mesh's layout, i.e. of its compact pre-order stream
// (stream_indexed_mesh): 8 bytes per vertex beside the mesh, no copy of it.
StreamMetrics measure_indexed_layout(const IndexedMesh& mesh);

// ---------------------------------------------------------------------------------------
// 5. Layout diagrams (Figure 1.2): faces along x in stream order, vertices along y in stream
// order (vertex 0 in the top row unless vertex_zero_at_bottom). Each referenced vertex draws a
// horizontal (green) segment in its row from its first to its last use; each face a vertical
// (grey) segment in its column from its smallest to its largest vertex index. Element e of a
// range [b, b + n) drawn over P pixels falls in pixel floor((e - b + 1/2) * P / n) (its centre),
// so several elements share a pixel when n > P and a single element lands in one pixel when
// n < P. A segment covers every pixel between its two ends, both included, clipped to the range.
//
// One streaming pass accumulates, per pixel, how many vertex segments and how many face segments
// cross it (memory: two 32-bit counts per pixel plus the alive vertices' first uses). The image
// then maps the counts to colours: a segment count c over a pixel that covers k elements of its
// kind (vertices per row for green, faces per column for grey; at least 1) has coverage
// min(1, c / k) and opacity min_opacity + (1 - min_opacity) * coverage (0 when c = 0); the
// background is blended with grey first, then green on top.

struct LayoutOptions {
  std::uint32_t width = 512;   // pixels, 1 to 65536, at most 2^24 pixels in all
  std::uint32_t height = 512;
  // The drawn sub-range (zoom): faces [face_begin, face_end), vertices [vertex_begin, vertex_end).
  // An unset end is the header's count (ps::Error if the header has none).
  std::uint64_t face_begin = 0;
  std::optional<std::uint64_t> face_end;
  std::uint64_t vertex_begin = 0;
  std::optional<std::uint64_t> vertex_end;
  bool vertex_zero_at_bottom = false;
};

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  bool operator==(const Rgba&) const = default;
};

struct LayoutColours {
  Rgba background{255, 255, 255, 255};
  Rgba vertex_segment{0, 160, 0, 255};    // green
  Rgba face_segment{140, 140, 140, 255};  // grey
  double min_opacity = 0.25;
};

// An RGBA8 image, rows top to bottom, 4 bytes per pixel.
struct RgbaImage {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<std::uint8_t> pixels;
  Rgba at(std::uint32_t x, std::uint32_t y) const;
};

class LayoutRaster final : public StreamSink {
 public:
  explicit LayoutRaster(LayoutOptions options = {});
  ~LayoutRaster() override;
  void begin(const StreamHeader& header) override;
  void vertex(const std::array<double, 3>& position) override;
  void face(std::span<const StreamIndex> vertices) override;
  void finalize(StreamIndex vertex) override;
  void end() override;

  // After end(): per pixel (row-major, rows top to bottom as in the image), the number of
  // vertex segments and of face segments crossing it.
  const std::vector<std::uint32_t>& vertex_counts() const;
  const std::vector<std::uint32_t>& face_counts() const;
  RgbaImage image(const LayoutColours& colours = {}) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// PNG (8-bit RGBA, via libpng): encoded into memory, or written to a file atomically.
std::string encode_png(const RgbaImage& image);
void write_png(const RgbaImage& image, const std::string& path);

}  // namespace ps
