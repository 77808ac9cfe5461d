#pragma once
// Reordering an indexed mesh into a good layout (dissertation chapter 9; Isenburg & Lindstrom,
// "Streaming Meshes", Vis 2005: "converting and reordering meshes into good streams"; see
// docs/chapters-5-9.md §3). A reordering is a permutation of the faces and one of the vertices;
// the mesh stays exactly the same up to order: every polygon keeps its vertex cycle (same first
// corner, same orientation), every position, property value, per-corner attribute and group
// moves with its element. This header is the whole public interface of core/reorder:
//
//   1. orders and applying them (MeshOrder, apply_order), the two compatibility rules that turn
//      an order of one element kind into an order of the other;
//   2. the methods: spatial (axis, Morton, Hilbert), topological (breadth- and depth-first over
//      face adjacency), spectral sequencing (Fiedler vector, multilevel for large meshes), the GPU
//      pipeline of meshoptimizer, a seeded shuffle, and order_from_faces for orders computed
//      elsewhere; the connectivity coders' compression orders;
//   3. layout quality: the stream metrics of core/stream and meshoptimizer's vertex-cache and
//      vertex-fetch statistics, before and after;
//   4. out of core: spatial and breadth-first reordering of an indexed file larger than memory
//      with external sorting in temporary files, written as a streaming mesh (SMA/SMB).
//
// Conventions. `MeshOrder::faces[i]` is the old index of the new face i and
// `MeshOrder::vertices[j]` the old index of the new vertex j (a "gather" permutation). Unless a
// method says otherwise, vertices are ordered by first use in the new face order, corners in
// order (compaction: the stream of the result is then vertex-compact without renumbering), and
// vertices no face uses follow, in their old order. Every order is deterministic: ties are
// broken by old index; random orders come from a seed through a fixed generator (the same
// order on every platform).
//
// Note on the metrics: measure_indexed_layout (core/stream) measures a mesh's compact pre-order
// stream, which renumbers vertices by first use; its numbers therefore depend on the face order
// only. The vertex order shows in the layout as stored (layout diagrams, `stored_*` below) and in
// meshoptimizer's vertex-fetch statistics.

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/stream/stream.h"

namespace ps {

// ---------------------------------------------------------------------------------------
// 1. Orders

struct MeshOrder {
  std::vector<std::uint32_t> faces;     // new face i is old face faces[i]
  std::vector<std::uint32_t> vertices;  // new vertex j is old vertex vertices[j]
  bool operator==(const MeshOrder&) const = default;
};

// Throws ps::Error unless `order` holds a permutation of the mesh's faces and one of its
// vertices, and every face references an existing vertex.
void check_order(const IndexedMesh& mesh, const MeshOrder& order);

// The mesh in the new order. Moves with its vertex: position, every vertex property (list
// properties too). Moves with its face: the vertex cycle (renumbered, same first corner), every
// face property, its group, its per-corner texture-coordinate and normal indices. Unchanged:
// attribute value arrays (texcoords.values, corner_normals.values), the group table, extra
// elements, comments, material libraries, position type. Throws ps::Error (check_order, and a
// property column whose size does not match its element count).
IndexedMesh apply_order(const IndexedMesh& mesh, const MeshOrder& order);

// Vertices in order of first use for this face order (corners in cycle order), then the
// vertices no face uses in their old order. Throws ps::Error on a bad vertex index.
std::vector<std::uint32_t> vertices_by_first_use(const IndexedMesh& mesh, std::span<const std::uint32_t> face_order);

// Faces for a given vertex order: sorted by the rank (position in `vertex_order`) of their
// highest-ranked vertex (pre-order: each face as soon as all its vertices have arrived), or of
// their lowest-ranked one; ties by the other extreme (lowest rank for `highest`, highest for
// `lowest`), then by old index. A face without vertices has rank 0.
enum class FaceKey : std::uint8_t { highest, lowest };
std::vector<std::uint32_t> faces_by_vertex_order(const IndexedMesh& mesh, std::span<const std::uint32_t> vertex_order,
                                                 FaceKey key = FaceKey::highest);

// The extension point for orders computed elsewhere (a connectivity coder's compression order,
// a user's file): checks that face_order is a permutation and adds vertices by first use.
MeshOrder order_from_faces(const IndexedMesh& mesh, std::vector<std::uint32_t> face_order);
// The converse: checks that vertex_order is a permutation and sorts the faces by it.
MeshOrder order_from_vertices(const IndexedMesh& mesh, std::vector<std::uint32_t> vertex_order,
                              FaceKey key = FaceKey::highest);

// ---------------------------------------------------------------------------------------
// 2. Methods

enum class ReorderMethod : std::uint8_t {
  compact,        // faces kept, vertices by first use (the compaction filter of the SM tools)
  sort_faces,     // vertices kept, faces by faces_by_vertex_order
  random,         // faces shuffled (seeded), vertices shuffled independently
  axis,           // faces by centroid along an axis (the bounding box's longest by default)
  morton,         // faces by centroid along the Morton (Z-order) curve
  hilbert,        // faces by centroid along the Hilbert curve
  breadth_first,  // breadth-first over face adjacency
  depth_first,    // depth-first over face adjacency
  spectral,       // vertices by the Fiedler vector, faces by faces_by_vertex_order
  meshopt,        // meshoptimizer: vertex-cache optimisation, then vertex-fetch optimisation
  // Compression orders (compression_mesh_order): the order a connectivity coder decodes in.
  degree,          // degree coder, focus on the nearest 0-slot, else 1-slot vertex (its default)
  degree_current,  // degree coder, focus stays where it is (Touma-Gotsman)
  degree_zero,     // degree coder, focus on the nearest 0-slot vertex
  degree_breadth,  // degree coder, breadth-first focus (oldest 0-slot, else oldest boundary vertex)
  face_fixer,      // Face Fixer (encoder order)
  edgebreaker,     // Edgebreaker (CLERS on the fan triangulation)
};
// "compact", "sort-faces", "random", "axis", "morton", "hilbert", "bfs", "dfs", "spectral", "meshopt",
// "degree", "degree-current", "degree-zero", "degree-breadth", "facefixer", "edgebreaker".
std::string_view reorder_method_name(ReorderMethod method);
// Accepts the names above, plus "breadth-first" and "depth-first".
std::optional<ReorderMethod> reorder_method_from_name(std::string_view name);
// Every method, in the order above.
std::span<const ReorderMethod> all_reorder_methods();

enum class SortAxis : std::uint8_t { longest, x, y, z };
// What a spatial method does with the vertices: order them by first use in the new face order
// (default: the layout is then compact), or sort them by their own position with the same key
// as the faces (the vertex order then follows space, not the faces).
enum class SpatialVertices : std::uint8_t { first_use, position };

// Where a traversal starts in each component of the face-adjacency graph. Components are
// traversed one after the other; a seed_face's component comes first and starts at that face.
// After a component, the traversal continues with one that shares a vertex with the faces placed
// so far (bowties, non-manifold vertices), starting at the face found first at the vertices of the
// earliest-placed face that has one; only when no component touches does it jump to the
// component of the lowest unplaced face, started by the rule:
//   automatic:   a pseudo-peripheral face (repeated breadth-first search from the component's
//                lowest face, each time from the last face reached, while the depth grows, at most
//                5 times): a far end, from where fronts stay narrow;
//   lowest_face: the component's lowest-index face.
enum class TraversalSeed : std::uint8_t { automatic, lowest_face };

struct SpectralOptions {
  // Components of the vertex graph with up to this many vertices are solved directly (Spectra,
  // shift-invert Lanczos on a sparse LDLT factorisation); larger ones by the multilevel scheme.
  std::size_t direct_limit = 20000;
  // Multilevel: coarsen (heavy-edge matching) until at most this many vertices remain.
  std::size_t coarse_size = 2000;
  // Multilevel: smoothing iterations on each finer level after interpolation.
  int smoothing_iterations = 60;
};

struct ReorderOptions {
  ReorderMethod method = ReorderMethod::breadth_first;
  SortAxis axis = SortAxis::longest;                                 // axis
  SpatialVertices spatial_vertices = SpatialVertices::first_use;     // axis, morton, hilbert
  FaceKey face_key = FaceKey::highest;                               // sort_faces, spectral
  TraversalSeed seed = TraversalSeed::automatic;                     // breadth_first, depth_first
  std::optional<std::uint32_t> seed_face;                            // breadth_first, depth_first
  std::uint64_t random_seed = 1;                                     // random
  SpectralOptions spectral;                                          // spectral
};

// The order a method gives for this mesh. Throws ps::Error on a bad vertex index or seed face.
MeshOrder compute_order(const IndexedMesh& mesh, const ReorderOptions& options);

// The methods one by one (compute_order dispatches to these).
//
// A seeded Fisher-Yates shuffle of 0..count-1 (splitmix64 generator, unbiased bounded draws).
std::vector<std::uint32_t> shuffled_order(std::size_t count, std::uint64_t seed);

// Spatial keys. Positions are quantised to 21 bits per axis in the bounding box of all finite
// positions, scaled uniformly by its longest side (the grid's cells are cubes); coordinates
// outside it (infinities) clamp to its ends and NaN counts as its minimum. Axis keys are the coordinate itself (IEEE total order). A face's centroid is the
// mean of its corners' positions (summed in corner order; 0 for a face without corners).
enum class SpatialCurve : std::uint8_t { axis, morton, hilbert };
std::vector<std::uint32_t> spatial_face_order(const IndexedMesh& mesh, SpatialCurve curve,
                                              SortAxis axis = SortAxis::longest);
std::vector<std::uint32_t> spatial_vertex_order(const IndexedMesh& mesh, SpatialCurve curve,
                                                SortAxis axis = SortAxis::longest);

// Breadth-first (queue) or depth-first (stack, preorder) traversal of the faces (components and
// seeds as TraversalSeed says). Two faces are adjacent when they share an edge (two consecutive corners, in either direction; a side whose
// ends are the same vertex is no edge). A face's neighbours are visited in the order of its
// sides, and along one side in increasing face index. A non-manifold edge with k faces joins
// every pair when k <= 16 and otherwise chains them in face-index order (so a pathological edge
// cannot cost k^2). Faces meeting only at a vertex are in different components.
enum class Traversal : std::uint8_t { breadth_first, depth_first };
std::vector<std::uint32_t> traversal_face_order(const IndexedMesh& mesh, Traversal traversal,
                                                TraversalSeed seed = TraversalSeed::automatic,
                                                std::optional<std::uint32_t> seed_face = std::nullopt);

// Spectral sequencing: vertices sorted by their value in the Fiedler vector of the vertex
// graph's Laplacian (graph: the polygons' edges, unit weights; the eigenvector of the
// second-smallest eigenvalue minimises the 2-sum layout cost). Connected components are solved
// separately and follow each other in order of their lowest vertex index; in each, the vector
// is negated when the component's lowest-index vertex has a positive value (so the order starts
// at that vertex's end); ties by old index. Vertices no edge touches follow in their old order. Large components use the multilevel scheme: heavy-edge
// matching down to coarse_size vertices (clusters carry their vertex count as mass and the
// summed edge weights), the generalised problem L x = lambda M x solved there, then on each
// finer level the cluster's value copied to its vertices and smoothed by power iteration with
// I - M^-1 L / sigma (sigma a Gershgorin bound), deflating the constant vector.
std::vector<std::uint32_t> spectral_vertex_order(const IndexedMesh& mesh, const SpectralOptions& options = {});

// meshoptimizer's pipeline: the polygons are fan-triangulated in a copy (corner 0 with each
// later side); meshopt_optimizeVertexCache orders the triangles; each polygon is placed by its
// first triangle in that order (a polygon without triangles, fewer than 3 corners, follows the
// polygon before it in the old order); meshopt_optimizeVertexFetchRemap then orders the vertices
// by first use in the new triangle list (which, for fans, is first use in the new polygon order);
// vertices no triangle uses follow in their old order. (meshopt_optimizeOverdraw is not run: it
// trades cache efficiency for a view-dependent gain the stream does not have.)
MeshOrder meshopt_order(const IndexedMesh& mesh);

// A connectivity coder's compression order (core/connectivity compression_order): faces in the
// order decode_mesh returns them (traversed faces in traversal order, then the faces the
// non-manifold cut set aside), vertices in the decoder's order (first reference along the
// decoded cycles, which start where the coder entered each face, then the unreferenced ones).
// Unlike decoding, each face keeps its first corner, so the result equals decode_mesh's output
// up to the rotation of each cycle. Depth-first coders (Edgebreaker, Face Fixer, the degree
// coder with a current focus) give long thin advances; the degree coder's slot-based and
// breadth-first foci keep the boundary short. Throws ps::Error unless `method` is one of the
// compression orders, and on a bad vertex index.
MeshOrder compression_mesh_order(const IndexedMesh& mesh, ReorderMethod method);

// ---------------------------------------------------------------------------------------
// 3. Layout quality

struct LayoutQuality {
  // The stream metrics of the mesh's compact pre-order stream (measure_indexed_layout).
  StreamMetrics stream;
  // The layout as stored (stream_indexed_mesh_as_stored): vertex indices as the mesh has them.
  std::uint64_t stored_triangle_span_max = 0;
  double stored_triangle_span_avg = 0;
  std::uint64_t stored_triangle_width = 0;
  // meshoptimizer on the fan triangulation in face order: meshopt_analyzeVertexCache with a
  // FIFO of `cache_size` entries, no warp or primitive-group limits (warp_size 0,
  // primgroup_size 0): ACMR = transformed vertices per triangle (0.5 .. 3), ATVR = transformed
  // vertices per vertex used (1 .. 6); meshopt_analyzeVertexFetch with 12-byte vertices (float3
  // positions): overfetch = bytes fetched / vertex buffer size (best 1). All 0 without triangles.
  std::uint32_t cache_size = 16;
  double acmr = 0;
  double atvr = 0;
  double overfetch = 0;
};
constexpr std::uint32_t kDefaultCacheSize = 16;

// Throws ps::Error on a bad vertex index. cache_size >= 3.
LayoutQuality measure_layout_quality(const IndexedMesh& mesh, std::uint32_t cache_size = kDefaultCacheSize);

struct ReorderReport {
  ReorderMethod method = ReorderMethod::compact;
  LayoutQuality before;
  LayoutQuality after;
  double seconds = 0;  // compute_order + apply_order, wall clock
};

// Reorders `mesh` in place and measures it before and after.
ReorderReport reorder_mesh(IndexedMesh& mesh, const ReorderOptions& options,
                           std::uint32_t cache_size = kDefaultCacheSize);

// ---------------------------------------------------------------------------------------
// 4. Out of core
//
// Spatial (axis, morton, hilbert) and breadth-first (bfs) reordering, vertices by first use, of
// an indexed mesh file of any size, in memory bounded by about `memory_bytes` (each external sort gets a quarter of it;
// measured: 50-55 MiB of anonymous memory for 64 MiB, for 10 and for 40 million triangles; plus
// the input reader's own needs: the input file is mapped, so its pages count in the resident set
// as they are read, and the kernel may drop them again), written as
// a compact pre-order streaming mesh (.smb or .sma by the output's extension). The result is
// the file the in-core path writes for the same method (stream_indexed_mesh of apply_order of
// compute_order), byte for byte.
//
// How: one reading pass writes positions, face degrees and corners to temporary files; then a
// chain of external merge sorts of fixed-size records (runs sorted in memory, merged k-way)
// joins corners with positions (face centroids), sorts faces by key, renumbers vertices by first
// use and finds last uses, and a final sequential pass writes the stream. Temporary files live
// in a fresh directory under `temp_dir` (default: the system's temporary directory) and are
// removed when the call returns or throws. Streams carry positions and connectivity only:
// properties, per-corner attributes and groups are dropped, each reported in `warnings`. A
// face with fewer than 3 vertices is an error (streams need polygons).
//
// Quality is measured while streaming: ACMR/ATVR by simulating the FIFO cache with only its
// `cache_size` entries in memory (it counts exactly as meshopt_analyzeVertexCache does), and,
// when `stream_metrics`, the stream metrics (StreamMetricsSink). The metrics need memory
// proportional to the measured stream's front span (core/stream: width, plus the front span for
// triangle width and skips), which for a bad layout is most of the mesh: leave them off for
// strictly bounded memory. Overfetch and stored_* are not measured out of core (they stay 0).
// The quality before, when `measure_before`, comes from running the same passes on the input
// order (about a third more time).
//
// Breadth-first (out_of_core_bfs.cpp): the face adjacency is built with two more external sorts
// (sides by edge; neighbours by corner) into files read through block caches; the traversal's
// queue is the output order itself, in an append-only file; which faces are placed (and, for the
// pseudo-peripheral seed searches, reached) are bitmaps of one bit per face: 25 MB at 100
// million faces, the one part of the memory that grows with the mesh. The seed rules, component
// order and neighbour order are traversal_face_order's, so the result is the in-core bfs file.
// Also in memory: the faces of the edge being processed (one non-manifold edge shared by k
// faces holds k records of 24 bytes).

// Where a long run is: `phase` names the pass ("reading", "centroids", ..., "writing"), `done`
// of `total` its elements (total 0: not known, e.g. an OBJ being read). Called from the passes'
// loops every few ten thousand elements and once at each phase's end (done == total), so a
// reporter must rate-limit what it prints.
struct OutOfCoreProgress {
  const char* phase = "";
  std::uint64_t done = 0, total = 0;
};

struct OutOfCoreOptions {
  ReorderMethod method = ReorderMethod::hilbert;  // axis, morton, hilbert or breadth_first
  SortAxis axis = SortAxis::longest;
  TraversalSeed seed = TraversalSeed::automatic;  // breadth_first
  std::optional<std::uint32_t> seed_face;         // breadth_first
  std::size_t memory_bytes = std::size_t(256) << 20;  // at least 1 MiB
  std::string temp_dir;                               // empty: the system's temporary directory
  bool measure_before = true;
  bool stream_metrics = true;
  std::uint32_t cache_size = kDefaultCacheSize;
  std::function<void(const OutOfCoreProgress&)> progress;  // may be empty
  // Keep the input's face order (`method` is then ignored, `before` not measured): the compact
  // pre-order stream of the file as it is, as stream_indexed_mesh writes it, out of core.
  bool keep_order = false;
};

// One phase's wall time, in the order they ran.
struct OutOfCorePhase {
  std::string name;
  double seconds = 0;
};

struct OutOfCoreReport {
  ReorderMethod method = ReorderMethod::hilbert;
  std::uint64_t vertices = 0;
  std::uint64_t faces = 0;
  std::optional<LayoutQuality> before;
  LayoutQuality after;
  std::uint64_t temp_bytes_written = 0;  // all temporary files together
  std::uint64_t sort_runs = 0;           // runs written by all external sorts
  std::vector<std::string> warnings;     // reader warnings, dropped data, writer warnings
  std::vector<OutOfCorePhase> phases;    // where the time went
  double seconds = 0;
};

OutOfCoreReport reorder_out_of_core(const std::string& input, const std::string& output,
                                    const OutOfCoreOptions& options = {});

// The same reordered compact pre-order stream into any sink (begin ... end), e.g. the streaming
// coder's encoder (core/streamcode), so that no intermediate stream file is written. The header
// has the counts and the bounding box of all positions. `output_name` names the sink in the
// warnings about what it cannot store ("SMB cannot store face groups: dropped").
OutOfCoreReport reorder_out_of_core(const std::string& input, StreamSink& output, const std::string& output_name,
                                    const OutOfCoreOptions& options = {});

}  // namespace ps
