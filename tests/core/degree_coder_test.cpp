// The degree coder (dissertation chapter 4): exact round trips with every focus strategy on
// fixtures of every kind (closed, holes, handles, components, non-manifold, large faces,
// triangles only, random polygon meshes), the symbol counts of section 4.5, the slot
// invariant (4.3) read back from the trace, trace rebuild and encoder/decoder mirroring,
// damaged input, and golden bytes freezing the bitstream.

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <random>
#include <set>

#include "core/analysis/analysis.h"
#include "core/common/error.h"
#include "core/connectivity/connectivity.h"
#include "core/connectivity/degree_coder.h"
#include "core/generate/generate.h"
#include "core/trace/trace.h"
#include "tests/core/connectivity_fixtures.h"
#include "tests/core/connectivity_test_support.h"
#include "tests/core/mesh_fixtures.h"

namespace ps {
namespace {

using Focus = ConnectivityOptions::Focus;
using Index = IndexedMesh::Index;
namespace degree = connectivity::degree;

constexpr Focus kFoci[] = {Focus::zero_or_one_slot, Focus::zero_slot, Focus::breadth_first, Focus::current};

std::string focus_name(Focus focus) {
  switch (focus) {
    case Focus::current: return "current";
    case Focus::zero_slot: return "zero";
    case Focus::zero_or_one_slot: return "zero-or-one";
    case Focus::breadth_first: return "breadth-first";
  }
  return "?";
}

ConnectivityOptions degree_options(Focus focus, bool keep_order = false, bool seal_holes = false) {
  ConnectivityOptions options;
  options.seal_holes = seal_holes;
  options.coder = ConnectivityCoder::degree;
  options.focus = focus;
  options.keep_order = keep_order;
  options.geometry.lossless = true;  // exact round trips
  return options;
}

// A polygon mesh made from a triangle mesh by merging random neighbouring faces (when the
// union is a simple polygon) and dropping a few faces (holes; some of them touch at a vertex,
// which the cut turns into copies).
IndexedMesh random_polygon_mesh(unsigned seed) {
  std::mt19937 random(seed);
  const IndexedMesh base = seed % 2 ? coding_fixtures::torus(9 + seed % 4, 7, true)
                                    : coding_fixtures::uv_sphere(7 + seed % 3, 9, true);
  std::vector<std::vector<Index>> faces;
  for (std::size_t f = 0; f < base.face_count(); ++f) faces.emplace_back(base.face(f).begin(), base.face(f).end());
  for (int merge = 0; merge < int(faces.size()) / 2; ++merge) {
    const std::size_t f = random() % faces.size();
    const std::size_t i = random() % faces[f].size();
    const Index a = faces[f][i], b = faces[f][(i + 1) % faces[f].size()];
    for (std::size_t g = 0; g < faces.size(); ++g) {
      if (g == f) continue;
      const auto& cycle = faces[g];
      for (std::size_t j = 0; j < cycle.size(); ++j) {
        if (cycle[j] != b || cycle[(j + 1) % cycle.size()] != a) continue;
        std::vector<Index> merged;
        for (std::size_t t = 1; t <= faces[f].size(); ++t) merged.push_back(faces[f][(i + t) % faces[f].size()]);
        for (std::size_t t = 2; t < cycle.size(); ++t) merged.push_back(cycle[(j + t) % cycle.size()]);
        if (std::set<Index>(merged.begin(), merged.end()).size() == merged.size()) {
          faces[f] = merged;
          faces.erase(faces.begin() + std::ptrdiff_t(g));
        }
        g = faces.size();
        break;
      }
    }
  }
  IndexedMesh mesh;
  mesh.positions = base.positions;
  for (const auto& face : faces)
    if (random() % 19 != 0) mesh.add_face(face);
  return mesh;
}

std::vector<std::pair<std::string, IndexedMesh>> all_fixtures() {
  auto all = coding_fixtures::manifold_fixtures();
  all.emplace_back("three faces on an edge", fixtures::three_faces_on_an_edge());
  all.emplace_back("cube with fin", fixtures::cube_with_fin());
  all.emplace_back("bowtie", fixtures::bowtie());
  all.emplace_back("two cones at a vertex", fixtures::two_cones_at_a_vertex());
  all.emplace_back("moebius strip", fixtures::moebius_strip());
  all.emplace_back("voxel double torus", fixtures::voxel_double_torus());
  all.emplace_back("triangle sphere", coding_fixtures::uv_sphere(12, 16, true));
  {
    IndexedMesh mesh = coding_fixtures::grid(3, 2);
    coding_fixtures::add(mesh, {0, 0, 1});     // repeated vertex
    coding_fixtures::add(mesh, {0, 1, 5, 4});  // duplicate of face 0
    mesh.positions.push_back({9, 9, 9});       // unreferenced
    all.emplace_back("degenerate, duplicate and isolated", mesh);
  }
  for (unsigned seed = 1; seed <= 8; ++seed) all.emplace_back("random polygons " + std::to_string(seed), random_polygon_mesh(seed));
  all.emplace_back("empty", IndexedMesh{});
  {
    IndexedMesh mesh;
    mesh.positions = {{1, 2, 3}, {4, 5, 6}};
    all.emplace_back("vertices only", mesh);
  }
  return all;
}

CompareOptions up_to_order() {
  CompareOptions options;
  options.mode = CompareMode::up_to_order;
  return options;
}

TEST(DegreeCoder, EveryFixtureRoundTripsExactlyWithEveryFocus) {
  for (const Focus focus : kFoci) {
    for (const auto& [name, mesh] : all_fixtures()) {
      SCOPED_TRACE(focus_name(focus) + ": " + name);
      const CodedMesh coded = encode_mesh(mesh, degree_options(focus));
      EXPECT_EQ(coded.coder, ConnectivityCoder::degree);
      const CodedMesh reread = read_coded_mesh(write_coded_mesh(coded), "d.pscm");
      ASSERT_EQ(reread, coded);
      const MeshComparison comparison = compare_meshes(mesh, decode_mesh(reread, "d.pscm"), up_to_order());
      EXPECT_TRUE(comparison.equal) << comparison.first_difference;
      const IndexedMesh ordered = decode_mesh(encode_mesh(mesh, degree_options(focus, true)));
      EXPECT_EQ(ordered.positions, mesh.positions);
      EXPECT_EQ(ordered.face_offsets, mesh.face_offsets);
      EXPECT_EQ(ordered.face_vertices, mesh.face_vertices);
    }
  }
}

TEST(DegreeCoder, ReencodingTheDecodedMeshGivesTheSameBytes) {
  for (const auto& [name, mesh] : all_fixtures()) {
    SCOPED_TRACE(name);
    const CodedMesh first = encode_mesh(mesh, degree_options(Focus::zero_or_one_slot));
    EXPECT_EQ(encode_mesh(decode_mesh(first), degree_options(Focus::zero_or_one_slot)), first);
  }
}

TEST(DegreeCoder, DecodedOrderIsTheTraversalOrder) {
  const IndexedMesh mesh = random_polygon_mesh(4);
  TraceRecorder trace;
  const IndexedMesh decoded = decode_mesh(encode_mesh(mesh, degree_options(Focus::zero_or_one_slot), &trace));
  const TraceState end = trace.state_at(trace.step_count());
  ASSERT_EQ(end.processed_faces.size(), mesh.face_count());
  const MeshComparison comparison = compare_meshes(decoded, mesh, up_to_order());
  ASSERT_TRUE(comparison.equal) << comparison.first_difference;
  for (std::size_t f = 0; f < decoded.face_count(); ++f) EXPECT_EQ(comparison.face_map[f], end.processed_faces[f]);
  Index next = 0;
  for (const Index v : decoded.face_vertices) {
    EXPECT_LE(v, next);
    if (v == next) ++next;
  }
}

// --- counts (section 4.5) ----------------------------------------------------------------------

connectivity::SurfaceComplex complex_of(const IndexedMesh& mesh) {
  return connectivity::complex_from_openmesh(coding_fixtures::to_openmesh(mesh));
}

TEST(DegreeCoder, CodesFacesMinusOneMinusSplitsPlusMergesFaceDegreesAndEveryVertexDegree) {
  for (const degree::Focus focus :
       {degree::Focus::zero_or_one, degree::Focus::zero, degree::Focus::breadth_first, degree::Focus::current}) {
    for (const auto& [name, mesh] : coding_fixtures::manifold_fixtures()) {
      SCOPED_TRACE(name + " focus " + std::to_string(int(focus)));
      const connectivity::SurfaceComplex complex = complex_of(mesh);
      const degree::Encoded encoded = degree::encode(complex, focus);
      std::size_t coded_faces = 0, implicit_faces = 0, vertex_degrees = 0, coded_holes = 0;
      for (const degree::Symbol& s : encoded.symbols) {
        if (s.kind == degree::Symbol::Kind::vertex) ++vertex_degrees;
        if (s.kind != degree::Symbol::Kind::face) continue;
        (s.implicit ? implicit_faces : coded_faces)++;
        coded_holes += s.hole;
      }
      long genus = 0;
      const auto components = testing_support::component_counts(complex);
      for (const auto& c : components) genus += c.genus();
      const std::size_t cells = complex.cell_count();
      EXPECT_EQ(encoded.components, components.size());
      EXPECT_EQ(coded_faces, cells - encoded.components - encoded.splits + encoded.merges);
      EXPECT_EQ(implicit_faces, encoded.components + encoded.splits - encoded.merges);
      EXPECT_EQ(vertex_degrees, complex.vertex_count);
      EXPECT_EQ(encoded.merges, std::size_t(genus));
      EXPECT_EQ(encoded.holes, complex.hole_count());
      EXPECT_EQ(encoded.face_order.size(), complex.face_count);
    }
  }
}

TEST(DegreeCoder, StatisticsCountComponentsHolesHandlesAndSplits) {
  ConnectivityStats stats;
  encode_mesh(coding_fixtures::holed_slab(3), degree_options(Focus::zero_or_one_slot), nullptr, &stats);
  EXPECT_EQ(stats.handles, 3u);
  EXPECT_EQ(stats.label_counts["M"], 3u);
  EXPECT_GE(stats.label_counts["S"], 3u);  // every merge follows a split
  EXPECT_EQ(stats.holes, 0u);
  EXPECT_EQ(stats.components, 1u);
  EXPECT_GT(stats.label_bits, 0);
  encode_mesh(coding_fixtures::grid_with_holes(6, 6, {{2, 2}, {4, 4}}), degree_options(Focus::zero_slot), nullptr, &stats);
  EXPECT_EQ(stats.holes, 3u);
  encode_mesh(fixtures::bowtie(), degree_options(Focus::breadth_first), nullptr, &stats);
  EXPECT_EQ(stats.cut_copies, 1u);
  EXPECT_EQ(stats.components, 2u);
  EXPECT_GT(stats.stitch_bits, 0);
}

using TraceElementPair = std::pair<degree::TraceElement, degree::TraceElement>;

TEST(DegreeCoder, ASingleQuadIsTwoDegreesAFaceTwoAddsAndItsHole) {
  TraceRecorder trace;
  encode_mesh(coding_fixtures::grid(1, 1), degree_options(Focus::zero_or_one_slot), &trace);
  std::vector<std::string> labels;
  for (std::size_t k = 0; k < trace.step_count(); ++k) labels.emplace_back(trace.label_at(k));
  EXPECT_EQ(labels, (std::vector<std::string>{"V2", "V2", "F4", "V2", "V2", "h4"}));
  // The face step shows its degree, context, width and widened focus (elements, which the
  // state before it maps to vertices and slot counts).
  const TraceStep face = trace.step_at(2);
  ASSERT_GE(face.values.size(), 5u);
  EXPECT_EQ(face.values[0], 4);
  EXPECT_EQ(face.values[1], 0);  // average focus degree 2 < 3.3
  EXPECT_EQ(face.values[2], 2);
  const std::vector<degree::TraceElement> before = degree::elements_after(trace, 2);
  const TraceElementPair focus{before.at(std::size_t(face.values[3])), before.at(std::size_t(face.values[4]))};
  EXPECT_TRUE(focus.first.alive && focus.second.alive);
  EXPECT_EQ(focus.first.slots, 1u);
  EXPECT_EQ(focus.second.slots, 1u);
  EXPECT_EQ(face.gate_from, focus.first.vertex);
  // After it, both focus vertices have given their slot to the face.
  const std::vector<degree::TraceElement> after = degree::elements_after(trace, 3);
  EXPECT_EQ(after.at(std::size_t(face.values[3])).slots, 0u);
  EXPECT_EQ(after.at(std::size_t(face.values[4])).slots, 0u);
}

TEST(DegreeCoder, TriangleMeshesCodeOnlyVertexDegrees) {
  // Table 4.3's TG column: on triangles the face degrees cost nothing (only degree 3 occurs).
  for (const auto& mesh : {coding_fixtures::uv_sphere(9, 12, true), coding_fixtures::torus(9, 7, true)}) {
    TraceRecorder trace;
    encode_mesh(mesh, degree_options(Focus::zero_or_one_slot), &trace);
    double previous = 0;
    std::size_t faces = 0;
    for (std::size_t k = 0; k < trace.step_count(); ++k) {
      const TraceStep step = trace.step_at(k);
      if (step.label == "F3") {
        EXPECT_EQ(step.bits, previous) << k;
        ++faces;
      }
      previous = step.bits;
    }
    EXPECT_GT(faces, mesh.face_count() / 2);
  }
}

// --- the trace -----------------------------------------------------------------------------

class TruthObserver final : public TraceObserver {
 public:
  void begin(const TraceHeader& header) override { recorder.begin(header); }
  void step(const TraceStep& step) override { recorder.step(step); }
  void end() override { recorder.end(); }
  bool wants_state() const override { return true; }
  void state(const TraceStateView& view) override {
    active.emplace_back(view.active.begin(), view.active.end());
    std::vector<std::vector<std::uint32_t>> loops;
    std::size_t at = 0;
    for (const std::uint32_t size : view.stacked_sizes) {
      loops.emplace_back(view.stacked.begin() + at, view.stacked.begin() + at + size);
      at += size;
    }
    stacked.push_back(std::move(loops));
  }
  TraceRecorder recorder;
  std::vector<std::vector<std::uint32_t>> active;
  std::vector<std::vector<std::vector<std::uint32_t>>> stacked;
};

TEST(DegreeCoder, TheTraceRebuildsTheCoderStateAfterEveryStep) {
  for (const bool seal : {false, true})
  for (const degree::Focus focus : {degree::Focus::zero_or_one, degree::Focus::breadth_first}) {
    for (const auto& [name, mesh] : coding_fixtures::manifold_fixtures()) {
      SCOPED_TRACE(name + (seal ? " (sealed holes)" : ""));
      const connectivity::SurfaceComplex complex = complex_of(mesh);
      TruthObserver truth;
      degree::encode(complex, focus, &truth, {}, seal);
      ASSERT_EQ(truth.active.size(), truth.recorder.step_count());
      for (std::size_t k = 0; k < truth.active.size(); ++k) {
        const TraceState state = truth.recorder.state_at(k + 1);
        ASSERT_EQ(state.active, truth.active[k]) << "after step " << k;
        ASSERT_EQ(state.stacked, truth.stacked[k]) << "after step " << k;
      }
      const TraceState end = truth.recorder.state_at(truth.recorder.step_count());
      EXPECT_TRUE(end.active.empty());
      EXPECT_TRUE(end.stacked.empty());
      EXPECT_EQ(end.processed_faces.size(), complex.face_count);
    }
  }
}

TEST(DegreeCoder, TheDecoderTraceIsTheEncoderTraceStepByStep) {
  for (const bool seal : {false, true})
  for (const Focus focus : kFoci) {
    for (const auto& [name, mesh] : coding_fixtures::manifold_fixtures()) {
      SCOPED_TRACE(focus_name(focus) + ": " + name + (seal ? " (sealed holes)" : ""));
      TraceRecorder encoded, decoded;
      decode_mesh(encode_mesh(mesh, degree_options(focus, true, seal), &encoded), "", &decoded);
      ASSERT_EQ(encoded.step_count(), decoded.step_count());
      EXPECT_EQ(decoded.header().direction, TraceHeader::Direction::decode);
      for (std::size_t k = 0; k < encoded.step_count(); ++k) {
        const TraceStep a = encoded.step_at(k), b = decoded.step_at(k);
        ASSERT_EQ(a.label, b.label) << k;
        ASSERT_EQ(std::vector<std::int64_t>(a.values.begin(), a.values.end()),
                  std::vector<std::int64_t>(b.values.begin(), b.values.end()))
            << k;
        ASSERT_EQ(std::vector<std::uint32_t>(a.faces.begin(), a.faces.end()),
                  std::vector<std::uint32_t>(b.faces.begin(), b.faces.end()))
            << k;
        ASSERT_EQ(a.gate_from, b.gate_from) << k;
        ASSERT_NEAR(a.bits, b.bits, 1e-9) << k;
      }
      for (std::size_t k = 0; k <= encoded.step_count(); k += 1 + encoded.step_count() / 40) {
        const TraceState a = encoded.state_at(k), b = decoded.state_at(k);
        ASSERT_EQ(a.active, b.active) << k;
        ASSERT_EQ(a.stacked, b.stacked) << k;
        ASSERT_EQ(a.gate_element, b.gate_element) << k;
      }
    }
  }
}

// Equation 4.3 between faces, from the trace alone: the unprocessed faces' degrees minus the
// boundary edges equal the unprocessed vertices' degrees plus the boundary slots.
TEST(DegreeCoder, TraceSlotCountsSatisfyTheInvariantsOfSection45) {
  for (const Focus focus : kFoci) {
    for (const IndexedMesh& mesh : {coding_fixtures::cube(), coding_fixtures::torus(8, 6), coding_fixtures::holed_slab(2),
                                    coding_fixtures::uv_sphere(6, 9), coding_fixtures::prism(12),
                                    coding_fixtures::torus(7, 5, true), fixtures::voxel_double_torus()}) {
      SCOPED_TRACE(focus_name(focus));
      TraceRecorder trace;
      encode_mesh(mesh, degree_options(focus), &trace);
      std::vector<std::uint32_t> vertex_degree(mesh.vertex_count(), 0);
      for (std::size_t f = 0; f < mesh.face_count(); ++f)
        for (const Index v : mesh.face(f)) ++vertex_degree[v];  // closed: one edge per corner
      std::int64_t face_degrees = std::int64_t(mesh.corner_count()), vertex_degrees = face_degrees;
      std::map<std::uint32_t, std::uint32_t> live;  // element -> slots
      std::vector<std::uint8_t> seen(mesh.vertex_count(), 0);
      std::size_t checked = 0;
      for (std::size_t k = 0; k < trace.step_count(); ++k) {
        const TraceStep step = trace.step_at(k);
        const char kind = step.label[0];
        if (kind == 'F' || kind == 'f') {
          std::int64_t slots = 0;
          for (const auto& [element, s] : live) slots += s;
          EXPECT_EQ(face_degrees - std::int64_t(live.size()), vertex_degrees + slots) << "before step " << k;
          ++checked;
        }
        for (const BoundaryChange& change : step.changes) {
          if (change.kind == BoundaryChange::Kind::add) {
            live[change.a] = 0;
            if (!seen[change.b]++) vertex_degrees -= vertex_degree[change.b];
          } else if (change.kind == BoundaryChange::Kind::remove) {
            live.erase(change.a);
          }
        }
        for (const auto& [element, s] : degree::step_slots(step).slots) {
          ASSERT_TRUE(live.count(element)) << k;
          live[element] = s;
        }
        for (const std::uint32_t f : step.faces) face_degrees -= std::int64_t(mesh.face(f).size());
      }
      EXPECT_GT(checked, mesh.face_count() / 2);
      EXPECT_TRUE(live.empty());
      EXPECT_EQ(face_degrees, 0);
      // Nothing is left on a boundary at the end.
      for (const degree::TraceElement& e : degree::elements_after(trace, trace.step_count())) EXPECT_FALSE(e.alive);
    }
  }
}

// The focus rule of section 4.4, read back from the trace: whenever the active boundary (the
// only one: checked while the stack is empty) has a 0-slot vertex, the next face's widened
// focus has one inside it (width >= 3); otherwise, when it has a 1-slot vertex, an end of the
// widened focus is one.
TEST(DegreeCoder, TheFocusGoesToA0SlotElseA1SlotVertex) {
  std::size_t zero_checks = 0, one_checks = 0;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    for (const IndexedMesh& mesh : {random_polygon_mesh(seed), coding_fixtures::mixed_polygons(9, 7)}) {
      TraceRecorder trace;
      encode_mesh(mesh, degree_options(Focus::zero_or_one_slot), &trace);
      for (std::size_t k = 1; k < trace.step_count(); ++k) {
        const TraceStep step = trace.step_at(k);
        if (step.label[0] != 'F' && step.label[0] != 'H') continue;
        if (!trace.state_at(k).stacked.empty()) continue;
        const std::vector<degree::TraceElement> before = degree::elements_after(trace, k);
        bool zero = false, one = false;
        for (const degree::TraceElement& e : before) {
          if (!e.alive) continue;
          zero |= e.slots == 0;
          one |= e.slots == 1;
        }
        const std::size_t width = std::size_t(step.values[2]);
        if (zero) {
          EXPECT_GE(width, 3u) << k;
          ++zero_checks;
        } else if (one) {
          const auto start = before.at(std::size_t(step.values[3]));
          const auto end = before.at(std::size_t(step.values[3 + width - 1]));
          EXPECT_TRUE(start.slots == 1 || end.slots == 1) << k;
          ++one_checks;
        }
      }
    }
  }
  EXPECT_GT(zero_checks, 100u);
  EXPECT_GT(one_checks, 20u);
}

// Both kinds of split occur on the fixtures: the face leaving q through a free edge (k >= 2,
// q is copied) and through q's incoming boundary edge (k = 1, the face runs along the boundary).
TEST(DegreeCoder, FixturesExerciseBothKindsOfSplitAndMerges) {
  std::size_t runs = 0, copies = 0, merges = 0;
  for (const Focus focus : kFoci) {
    for (const auto& [name, mesh] : all_fixtures()) {
      TraceRecorder trace;
      encode_mesh(mesh, degree_options(focus), &trace);
      for (std::size_t k = 0; k < trace.step_count(); ++k) {
        const TraceStep step = trace.step_at(k);
        if (step.label == "S") (step.values[2] == 1 ? runs : copies)++;
        if (step.label == "M") ++merges;
      }
    }
  }
  EXPECT_GT(runs, 5u);
  EXPECT_GT(copies, 5u);
  EXPECT_GT(merges, 5u);
}

// --- damaged input ----------------------------------------------------------------------------

std::string error_of(const std::function<void()>& run) {
  try {
    run();
  } catch (const Error& error) {
    return error.what();
  }
  return "no error";
}

TEST(DegreeCoder, DamagedInputEndsInAnErrorNeverACrash) {
  std::mt19937 random(5);
  const IndexedMesh mesh =
      fixtures::disjoint_union(fixtures::disjoint_union(coding_fixtures::holed_slab(2), fixtures::bowtie()),
                               random_polygon_mesh(3));
  for (const bool seal : {false, true})
  for (const std::uint8_t revision : {std::uint8_t{0}, kLatestConnectivityRevision})
  for (const Focus focus : kFoci) {
    SCOPED_TRACE(focus_name(focus) + " revision " + std::to_string(revision) + (seal ? " sealed holes" : ""));
    ConnectivityOptions options = degree_options(focus, false, seal);
    options.revision = revision;
    const CodedMesh coded = encode_mesh(mesh, options);
    std::size_t failed = 0;
    for (std::size_t size = 0; size < coded.connectivity.size(); ++size) {
      CodedMesh damaged = coded;
      damaged.connectivity.resize(size);
      try {
        decode_mesh(damaged, "cut");
      } catch (const Error&) {
        ++failed;
      }
    }
    EXPECT_GE(failed + 2, coded.connectivity.size());
    for (int trial = 0; trial < 300; ++trial) {
      CodedMesh damaged = coded;
      if (trial % 3 == 0) {
        damaged.connectivity[random() % damaged.connectivity.size()] ^= std::uint8_t(1 + random() % 255);
      } else if (trial % 3 == 1) {
        for (int flips = 0; flips < 4; ++flips)
          damaged.connectivity[random() % damaged.connectivity.size()] ^= std::uint8_t(1u << (random() % 8));
      } else {
        damaged.connectivity.resize(1 + random() % (2 * coded.connectivity.size()));
        for (auto& b : damaged.connectivity) b = std::uint8_t(random());
      }
      try {
        const IndexedMesh decoded = decode_mesh(damaged, "noise");
        EXPECT_EQ(decoded.face_count(), mesh.face_count());
      } catch (const Error& error) {
        EXPECT_EQ(std::string(error.what()).substr(0, 5), "noise");
      }
    }
  }
}

TEST(DegreeCoder, ImpossibleStreamsNameTheByteAndWhatWasWrong) {
  CodedMesh coded = encode_mesh(coding_fixtures::cube(), degree_options(Focus::zero_or_one_slot));
  {
    // A header claiming more components than the six faces allow.
    RangeEncoder encoder;
    degree::Header header;
    header.face_mask = 2;
    header.vertex_mask = 2;
    header.components = 1000;
    degree::write_header(encoder, header, kLatestConnectivityRevision);
    CodedMesh bad = coded;
    bad.connectivity = encoder.finish();
    const std::string message = error_of([&] { decode_mesh(bad, "c.pscm"); });
    EXPECT_EQ(message.substr(0, 13), "c.pscm: byte ") << message;
    EXPECT_NE(message.find(": degree coder: more components than the mesh has faces"), std::string::npos) << message;
  }
  {
    // Header extensions: an unknown extension bit, and sealed holes in a mesh without holes.
    const auto header_error = [&](std::uint32_t extensions, bool holes) {
      RangeEncoder encoder;
      encoder.encode_bits(2, 4);   // face mask
      encoder.encode_bits(2, 9);   // vertex mask
      encoder.encode_bits(15, 4);  // the extension escape
      encoder.encode_bits(1, 4);   // the most frequent vertex entry
      encoder.encode_bits(extensions, 4);
      encoder.encode_bits(0, 2);  // face mode (revision 1)
      encoder.encode_bits(holes, 1);
      encoder.encode_bits(0, 1);
      encoder.encode_bits(0, 1);
      encoder.encode_bits(2, 2);
      EscapeIntegerModel components;
      components.encode(encoder, 1);
      CodedMesh bad = coded;
      bad.connectivity = encoder.finish();
      return error_of([&] { decode_mesh(bad, "x.pscm"); });
    };
    EXPECT_NE(header_error(2, true).find(": degree coder: unknown header extensions"), std::string::npos)
        << header_error(2, true);
    EXPECT_NE(header_error(1, false).find(": degree coder: sealed holes without holes"), std::string::npos)
        << header_error(1, false);
    EXPECT_EQ(header_error(2, true).substr(0, 13), "x.pscm: byte ");
  }
  {
    // The cube's stream cut in half.
    CodedMesh bad = coded;
    bad.connectivity.resize(bad.connectivity.size() / 2);
    const std::string message = error_of([&] { decode_mesh(bad, "h.pscm"); });
    EXPECT_EQ(message.substr(0, 13), "h.pscm: byte ") << message;
  }
}

// --- golden files ---------------------------------------------------------------------------

// Quads, triangles, a pentagon, a border, holes, a handle, a non-manifold vertex and a large
// face, spelled out here so that the frozen bytes only change with the format.
IndexedMesh golden_mesh() {
  IndexedMesh mesh = coding_fixtures::holed_slab(1);
  mesh = coding_fixtures::concatenate(mesh, coding_fixtures::mixed_polygons(4, 3), 10);
  mesh = coding_fixtures::concatenate(mesh, coding_fixtures::prism(9), 20);
  mesh = coding_fixtures::concatenate(mesh, coding_fixtures::grid_with_holes(4, 3, {{1, 1}}), 30);
  mesh = coding_fixtures::concatenate(mesh, fixtures::bowtie(), 40);
  return mesh;
}

std::vector<std::uint8_t> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Revision 0 (golden_degree-*.pscm, before the connectivity revision existed) and revision 1
// (golden_r1_degree-*.pscm, decisions learning after every bit).
TEST(DegreeCoder, GoldenFilesDecodeAndReencodeByteForByte) {
  const IndexedMesh mesh = golden_mesh();
  const bool regenerate = std::getenv("POLYSTREAM_REGENERATE_GOLDEN") != nullptr;
  for (const std::uint8_t revision : {std::uint8_t{0}, std::uint8_t{1}})
  for (const Focus focus : kFoci) {
    for (const bool keep_order : {false, true}) {
      const std::string path = std::string(POLYSTREAM_TEST_DATA) + "/connectivity/golden_" +
                               (revision == 0 ? "" : "r1_") + "degree-" +
                               focus_name(focus) + (keep_order ? "_ordered" : "") + ".pscm";
      SCOPED_TRACE(path);
      ConnectivityOptions options = degree_options(focus, keep_order);
      options.revision = revision;
      const std::vector<std::uint8_t> encoded = write_coded_mesh(encode_mesh(mesh, options));
      if (regenerate)
        std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(encoded.data()), std::streamsize(encoded.size()));
      const std::vector<std::uint8_t> golden = read_bytes(path);
      ASSERT_FALSE(golden.empty()) << "missing golden file (POLYSTREAM_REGENERATE_GOLDEN=1 writes it)";
      EXPECT_EQ(encoded, golden) << "the bitstream changed: bump the version or keep decoding the old one";
      const CodedMesh read = read_coded_mesh(golden, path);
      EXPECT_EQ(read.revision, revision);
      const IndexedMesh decoded = decode_mesh(read, path);
      const MeshComparison comparison = compare_meshes(mesh, decoded, keep_order ? CompareOptions{} : up_to_order());
      EXPECT_TRUE(comparison.equal) << comparison.first_difference;
    }
  }
}


// --- sealed holes (section 4.9 hindsight) ---------------------------------------------------

IndexedMesh generated_holes(std::uint64_t faces, std::uint32_t holes, std::uint64_t seed) {
  MeshBuilder builder;
  GenerateOptions options;
  options.faces = faces;
  options.holes = holes;
  options.seed = seed;
  generate(Shape::holes, options, builder);
  return builder.take();
}

std::vector<std::pair<std::string, IndexedMesh>> holed_fixtures() {
  auto all = all_fixtures();
  all.emplace_back("golden mesh", golden_mesh());
  all.emplace_back("grid with touching holes", coding_fixtures::grid_with_holes(7, 6, {{1, 1}, {2, 2}, {4, 1}, {5, 4}}));
  for (std::uint64_t seed = 0; seed < 3; ++seed)
    all.emplace_back("generated holes " + std::to_string(seed), generated_holes(600, 2 + std::uint32_t(seed) * 3, seed));
  return all;
}

TEST(DegreeCoder, SealedHolesRoundTripExactlyWithEveryFocus) {
  for (const Focus focus : kFoci) {
    for (const auto& [name, mesh] : holed_fixtures()) {
      SCOPED_TRACE(focus_name(focus) + ": " + name);
      const CodedMesh coded = encode_mesh(mesh, degree_options(focus, false, true));
      const CodedMesh reread = read_coded_mesh(write_coded_mesh(coded), "s.pscm");
      ASSERT_EQ(reread, coded);
      const MeshComparison comparison = compare_meshes(mesh, decode_mesh(reread, "s.pscm"), up_to_order());
      EXPECT_TRUE(comparison.equal) << comparison.first_difference;
      const IndexedMesh ordered = decode_mesh(encode_mesh(mesh, degree_options(focus, true, true)));
      EXPECT_EQ(ordered.positions, mesh.positions);
      EXPECT_EQ(ordered.face_offsets, mesh.face_offsets);
      EXPECT_EQ(ordered.face_vertices, mesh.face_vertices);
    }
  }
}

// The option only changes streams of meshes with holes; with holes every hole ends as the
// implied last face of the boundary around it, none is included through its vertices.
TEST(DegreeCoder, SealedHolesChangeOnlyMeshesWithHolesAndCloseEveryHoleLast) {
  auto manifold = coding_fixtures::manifold_fixtures();
  for (std::uint64_t seed = 0; seed < 3; ++seed)
    manifold.emplace_back("generated holes " + std::to_string(seed), generated_holes(600, 2 + std::uint32_t(seed) * 3, seed));
  for (const auto& [name, mesh] : manifold) {
    SCOPED_TRACE(name);
    const connectivity::SurfaceComplex complex = complex_of(mesh);
    const degree::Encoded marked = degree::encode(complex, degree::Focus::zero_or_one);
    const degree::Encoded sealed = degree::encode(complex, degree::Focus::zero_or_one, nullptr, {}, true);
    EXPECT_EQ(sealed.holes, complex.hole_count());
    const auto bytes = [&](bool seal) { return write_coded_mesh(encode_mesh(mesh, degree_options(Focus::zero_or_one_slot, false, seal))); };
    if (complex.hole_count() == 0) {
      EXPECT_EQ(bytes(true), bytes(false));
      continue;
    }
    EXPECT_NE(bytes(true), bytes(false));
    std::size_t included = 0, sealed_flags = 0;
    for (const degree::Symbol& s : sealed.symbols) {
      if (s.kind != degree::Symbol::Kind::face || !s.hole) continue;
      included += !s.implicit;
      sealed_flags += s.implicit;
    }
    std::size_t marked_included = 0;
    for (const degree::Symbol& s : marked.symbols)
      marked_included += s.kind == degree::Symbol::Kind::face && s.hole && !s.implicit;
    EXPECT_LE(included, marked_included);
    EXPECT_GE(sealed_flags, complex.hole_count() - included);
  }
  // A sphere with holes: every hole is sealed, none is included as a face.
  const connectivity::SurfaceComplex complex = complex_of(generated_holes(2000, 5, 1));
  std::size_t included = 0;
  for (const degree::Symbol& s : degree::encode(complex, degree::Focus::zero_or_one, nullptr, {}, true).symbols)
    included += s.kind == degree::Symbol::Kind::face && s.hole && !s.implicit;
  EXPECT_EQ(complex.hole_count(), 5u);
  EXPECT_EQ(included, 0u);
}

TEST(DegreeCoder, SealedHolesGoldenFilesDecodeAndReencodeByteForByte) {
  const IndexedMesh mesh = golden_mesh();
  const bool regenerate = std::getenv("POLYSTREAM_REGENERATE_GOLDEN") != nullptr;
  for (const Focus focus : {Focus::zero_or_one_slot, Focus::breadth_first}) {
    const std::string path =
        std::string(POLYSTREAM_TEST_DATA) + "/connectivity/golden_r1_degree-" + focus_name(focus) + "_sealed.pscm";
    SCOPED_TRACE(path);
    ConnectivityOptions options = degree_options(focus, false, true);
    options.revision = 1;  // the degree coder's stream is the same in revision 2
    const std::vector<std::uint8_t> encoded = write_coded_mesh(encode_mesh(mesh, options));
    if (regenerate)
      std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(encoded.data()), std::streamsize(encoded.size()));
    const std::vector<std::uint8_t> golden = read_bytes(path);
    ASSERT_FALSE(golden.empty()) << "missing golden file (POLYSTREAM_REGENERATE_GOLDEN=1 writes it)";
    EXPECT_EQ(encoded, golden) << "the bitstream changed: bump the version or keep decoding the old one";
    const MeshComparison comparison = compare_meshes(mesh, decode_mesh(read_coded_mesh(golden, path), path), up_to_order());
    EXPECT_TRUE(comparison.equal) << comparison.first_difference;
  }
}

}  // namespace
}  // namespace ps
