// Whole-mesh connectivity coding with every coder: exact round trips on manifold and
// non-manifold fixtures, the documented decoded order, keep_order, re-encoding stability,
// statistics, traces in the user's numbering, the byte container and damaged input.

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <functional>
#include <fstream>
#include <iterator>
#include <random>

#include "core/analysis/analysis.h"
#include "core/common/crc32.h"
#include "core/common/error.h"
#include "core/connectivity/connectivity.h"
#include "core/trace/trace.h"
#include "tests/core/connectivity_fixtures.h"
#include "tests/core/mesh_fixtures.h"

namespace ps {
namespace {

constexpr ConnectivityCoder kCoders[] = {ConnectivityCoder::face_fixer, ConnectivityCoder::face_fixer_decoder_order,
                                         ConnectivityCoder::edgebreaker, ConnectivityCoder::face_fixer_quad_grids};

// Manifold fixtures plus non-manifold, degenerate and odd ones.
std::vector<std::pair<std::string, IndexedMesh>> all_fixtures() {
  auto all = coding_fixtures::manifold_fixtures();
  all.emplace_back("three faces on an edge", fixtures::three_faces_on_an_edge());
  all.emplace_back("cube with fin", fixtures::cube_with_fin());
  all.emplace_back("bowtie", fixtures::bowtie());
  all.emplace_back("two cones at a vertex", fixtures::two_cones_at_a_vertex());
  all.emplace_back("moebius strip", fixtures::moebius_strip());
  all.emplace_back("voxel double torus", fixtures::voxel_double_torus());
  {
    IndexedMesh mesh = coding_fixtures::grid(3, 2);
    coding_fixtures::add(mesh, {0, 0, 1});       // repeated vertex
    coding_fixtures::add(mesh, {2, 3});          // two corners
    coding_fixtures::add(mesh, {0, 1, 5, 4});    // duplicate of face 0
    coding_fixtures::add(mesh, {4, 5, 1, 0});    // reversed duplicate
    mesh.positions.push_back({9, 9, 9});         // unreferenced
    mesh.positions.push_back({8, 8, 8});         // only a degenerate face uses it
    coding_fixtures::add(mesh, {13});
    all.emplace_back("degenerate, duplicate and isolated", mesh);
  }
  {
    IndexedMesh mesh = coding_fixtures::cube();
    for (auto& p : mesh.positions) p = {p[0] * 0.1, p[1] + 1e-300, -p[2]};  // not floats: kept as float64
    all.emplace_back("cube with float64 positions", mesh);
  }
  all.emplace_back("empty", IndexedMesh{});
  {
    IndexedMesh mesh;
    mesh.positions = {{1, 2, 3}, {4, 5, 6}};
    all.emplace_back("vertices only", mesh);
  }
  return all;
}

CompareOptions up_to_order(std::optional<double> tolerance = std::nullopt) {
  CompareOptions options;
  options.mode = CompareMode::up_to_order;
  options.tolerance = tolerance;
  return options;
}

// Lossless geometry: these tests check exact round trips (tests/core/geometry_test.cpp checks
// quantization).
ConnectivityOptions with(ConnectivityCoder coder, bool keep_order = false) {
  ConnectivityOptions options;
  options.coder = coder;
  options.keep_order = keep_order;
  options.geometry.lossless = true;
  return options;
}

ConnectivityOptions lossless() {
  ConnectivityOptions options;
  options.geometry.lossless = true;
  return options;
}

IndexedMesh round_trip(const IndexedMesh& mesh, const ConnectivityOptions& options) {
  const CodedMesh coded = encode_mesh(mesh, options);
  const CodedMesh reread = read_coded_mesh(write_coded_mesh(coded), "test.pscm");
  EXPECT_EQ(reread, coded);
  return decode_mesh(reread, "test.pscm");
}

TEST(ConnectivityCoding, EveryFixtureRoundTripsUpToOrderWithEveryCoder) {
  for (const auto coder : kCoders) {
    for (const auto& [name, mesh] : all_fixtures()) {
      SCOPED_TRACE(std::string(connectivity_coder_name(coder)) + ": " + name);
      const IndexedMesh decoded = round_trip(mesh, with(coder));
      const MeshComparison comparison = compare_meshes(mesh, decoded, up_to_order());
      EXPECT_TRUE(comparison.equal) << comparison.first_difference;
    }
  }
}

TEST(ConnectivityCoding, KeepOrderRestoresVerticesFacesAndCyclesExactly) {
  for (const auto coder : kCoders) {
    for (const auto& [name, mesh] : all_fixtures()) {
      SCOPED_TRACE(std::string(connectivity_coder_name(coder)) + ": " + name);
      const IndexedMesh decoded = round_trip(mesh, with(coder, true));
      EXPECT_EQ(decoded.positions, mesh.positions);
      EXPECT_EQ(decoded.face_offsets, mesh.face_offsets);
      EXPECT_EQ(decoded.face_vertices, mesh.face_vertices);
    }
  }
}

TEST(ConnectivityCoding, DecodedOrderIsTraversalOrderWithVerticesByFirstReference) {
  const IndexedMesh mesh = coding_fixtures::mixed_polygons(7, 5);
  for (const auto coder : kCoders) {
    SCOPED_TRACE(connectivity_coder_name(coder));
    TraceRecorder trace;
    const IndexedMesh decoded = decode_mesh(encode_mesh(mesh, with(coder), &trace));
    // Faces in the order the encoder's steps included them.
    const TraceState final_state = trace.state_at(trace.step_count());
    ASSERT_EQ(final_state.processed_faces.size(), mesh.face_count());
    const MeshComparison comparison = compare_meshes(decoded, mesh, up_to_order());
    ASSERT_TRUE(comparison.equal) << comparison.first_difference;
    for (std::size_t f = 0; f < decoded.face_count(); ++f) EXPECT_EQ(comparison.face_map[f], final_state.processed_faces[f]);
    // Vertices numbered by first reference.
    IndexedMesh::Index next = 0;
    for (const IndexedMesh::Index v : decoded.face_vertices) {
      EXPECT_LE(v, next);
      if (v == next) ++next;
    }
  }
}

TEST(ConnectivityCoding, PositionPrecisionFollowsTheValues) {
  const IndexedMesh floats = coding_fixtures::grid(2, 2);
  EXPECT_EQ(encode_mesh(floats, lossless()).position_type, ScalarType::float32);
  EXPECT_EQ(encode_mesh(floats, lossless()).geometry.mode, CodedGeometry::Mode::float32);
  // Decoding reports the type the input declared (kept in the attribute section), not the
  // storage precision.
  EXPECT_EQ(decode_mesh(encode_mesh(floats, lossless())).position_type, floats.position_type);
  const IndexedMesh doubles = coding_fixtures::torus(5, 4);
  EXPECT_EQ(encode_mesh(doubles, lossless()).position_type, ScalarType::float64);
  EXPECT_EQ(encode_mesh(doubles, lossless()).geometry.mode, CodedGeometry::Mode::float64);
  EXPECT_EQ(encode_mesh(doubles, lossless()).geometry.stream.size(), doubles.vertex_count() * 24);
  // Quantized: the Polystream grid stores doubles, Draco's floats; the decoded mesh declares
  // the input's position type either way (the attribute section records it).
  EXPECT_EQ(encode_mesh(floats).position_type, ScalarType::float64);
  ConnectivityOptions draco;
  draco.geometry.convention = QuantizationConvention::draco;
  EXPECT_EQ(encode_mesh(doubles, draco).position_type, ScalarType::float32);
  EXPECT_EQ(decode_mesh(encode_mesh(doubles, draco)).position_type, doubles.position_type);
  ConnectivityOptions narrow = lossless();
  narrow.positions = ConnectivityOptions::Positions::float32;
  const CodedMesh coded = encode_mesh(doubles, narrow);
  EXPECT_EQ(coded.geometry.mode, CodedGeometry::Mode::float32);
  EXPECT_EQ(coded.position_type, ScalarType::float32);
  const MeshComparison comparison = compare_meshes(doubles, decode_mesh(coded), up_to_order(1e-6));
  EXPECT_TRUE(comparison.equal) << comparison.first_difference;
}

TEST(ConnectivityCoding, ReencodingTheDecodedMeshGivesTheSameBytes) {
  for (const auto& [name, mesh] : all_fixtures()) {
    // (Not with quad grids: the greedy search depends on the face order it is given.)
    for (const auto coder : {ConnectivityCoder::face_fixer, ConnectivityCoder::face_fixer_decoder_order}) {
      SCOPED_TRACE(std::string(connectivity_coder_name(coder)) + ": " + name);
      const CodedMesh first = encode_mesh(mesh, with(coder));
      const CodedMesh second = encode_mesh(decode_mesh(first), with(coder));
      EXPECT_EQ(second, first);
    }
    // With the order kept, every coder is stable.
    const CodedMesh first = encode_mesh(mesh, with(ConnectivityCoder::edgebreaker, true));
    EXPECT_EQ(encode_mesh(decode_mesh(first), with(ConnectivityCoder::edgebreaker, true)), first) << name;
  }
}

TEST(ConnectivityCoding, StatisticsCountLabelsHolesHandlesAndCopies) {
  ConnectivityStats stats;
  encode_mesh(coding_fixtures::holed_slab(3), with(ConnectivityCoder::face_fixer), nullptr, &stats);
  EXPECT_EQ(stats.handles, 3u);
  EXPECT_EQ(stats.holes, 0u);
  EXPECT_EQ(stats.components, 1u);
  EXPECT_EQ(stats.label_counts["M"], 3u);
  EXPECT_EQ(stats.labels, stats.corners / 2 + 1);  // e + 1 labels
  EXPECT_GT(stats.label_bits, 0);
  EXPECT_EQ(stats.polygon_bits, 0);

  encode_mesh(coding_fixtures::grid_with_holes(6, 6, {{2, 2}, {4, 4}}), with(ConnectivityCoder::edgebreaker), nullptr, &stats);
  EXPECT_EQ(stats.holes, 3u);
  EXPECT_GT(stats.polygon_bits, 0);  // the quads' diagonals
  EXPECT_EQ(stats.labels, 2 * 34u + 2 * 6 + 2 * 6 + 4 + 4);  // fan triangles plus dummy fans

  encode_mesh(fixtures::bowtie(), with(ConnectivityCoder::face_fixer), nullptr, &stats);
  EXPECT_EQ(stats.cut_copies, 1u);
  EXPECT_EQ(stats.components, 2u);
  EXPECT_GT(stats.stitch_bits, 0);
}

TEST(ConnectivityCoding, QuadGridsReplaceManyLabelsByOne) {
  // A 30 x 20 grid is one QG; a torus, a UV sphere's quad band and a grid with holes hold
  // grids too.
  ConnectivityStats plain, grids;
  const IndexedMesh grid = coding_fixtures::grid(30, 20);
  encode_mesh(grid, with(ConnectivityCoder::face_fixer), nullptr, &plain);
  const CodedMesh coded = encode_mesh(grid, with(ConnectivityCoder::face_fixer_quad_grids), nullptr, &grids);
  EXPECT_EQ(grids.quad_grids, 1u);
  EXPECT_EQ(grids.label_counts["QG"], 1u);
  // QG from the initial edge, H for the 100-edge border, then 99 fixes: 101 labels, not 1251.
  EXPECT_EQ(grids.labels, 101u);
  EXPECT_EQ(plain.labels, 30u * 21 + 31u * 20 + 1);
  EXPECT_LT(grids.label_bits, plain.label_bits / 3);
  const MeshComparison comparison = compare_meshes(grid, decode_mesh(coded), up_to_order());
  EXPECT_TRUE(comparison.equal) << comparison.first_difference;
  for (const IndexedMesh& mesh : {coding_fixtures::torus(12, 10), coding_fixtures::uv_sphere(8, 12),
                                  coding_fixtures::grid_with_holes(14, 11, {{3, 3}, {9, 7}})}) {
    encode_mesh(mesh, with(ConnectivityCoder::face_fixer_quad_grids), nullptr, &grids);
    EXPECT_GE(grids.quad_grids, 1u);
    const MeshComparison again =
        compare_meshes(mesh, decode_mesh(encode_mesh(mesh, with(ConnectivityCoder::face_fixer_quad_grids))), up_to_order());
    EXPECT_TRUE(again.equal) << again.first_difference;
  }
}

TEST(ConnectivityCoding, EncoderTraceUsesTheInputNumberingAndPatchesBits) {
  const IndexedMesh mesh = coding_fixtures::torus(6, 5);
  TraceRecorder trace;
  ConnectivityStats stats;
  encode_mesh(mesh, with(ConnectivityCoder::face_fixer), &trace, &stats);
  EXPECT_EQ(trace.header().direction, TraceHeader::Direction::encode);
  EXPECT_EQ(trace.header().coder, "facefixer");
  EXPECT_EQ(trace.header().vertex_count, mesh.vertex_count());
  ASSERT_EQ(trace.step_count(), stats.labels);
  double previous = 0;
  for (std::size_t k = 0; k < trace.step_count(); ++k) {
    const TraceStep step = trace.step_at(k);
    EXPECT_GE(step.bits, previous);
    previous = step.bits;
    EXPECT_LT(step.gate_from, mesh.vertex_count());
    EXPECT_LT(step.gate_to, mesh.vertex_count());
  }
  // The steps carry the labels' bits; the section also holds the component sizes (two
  // escape-coded integers here).
  EXPECT_LE(previous, stats.label_bits);
  EXPECT_GT(previous, stats.label_bits - 32);
}

TEST(ConnectivityCoding, DecoderTraceMirrorsTheEncoderTraceInTheInputNumbering) {
  // With keep_order the decoded numbering is the input's, so the two traces compare directly.
  for (const auto coder : {ConnectivityCoder::face_fixer, ConnectivityCoder::face_fixer_decoder_order,
                           ConnectivityCoder::face_fixer_quad_grids}) {
    for (const auto& [name, mesh] : coding_fixtures::manifold_fixtures()) {
      SCOPED_TRACE(std::string(connectivity_coder_name(coder)) + ": " + name);
      TraceRecorder encoded, decoded;
      decode_mesh(encode_mesh(mesh, with(coder, true), &encoded), "", &decoded);
      const std::size_t n = encoded.step_count();
      ASSERT_EQ(decoded.step_count(), n);
      for (std::size_t j = 0; j <= n; j += 1 + n / 50) {
        const TraceState a = decoded.state_at(j), b = encoded.state_at(n - j);
        ASSERT_EQ(a.active, b.active) << j;
        ASSERT_EQ(a.stacked, b.stacked) << j;
        ASSERT_EQ(a.gate_from, b.gate_from) << j;
      }
      // The decoder's bits add up to the encoder's.
      EXPECT_NEAR(decoded.step_at(n - 1).bits, encoded.step_at(n - 1).bits, 1e-6);
    }
  }
}

TEST(ConnectivityCoding, EdgebreakerTracesReportPolygonsOnce) {
  const IndexedMesh mesh = coding_fixtures::mixed_polygons(6, 4);
  TraceRecorder encoded, decoded;
  decode_mesh(encode_mesh(mesh, with(ConnectivityCoder::edgebreaker, true), &encoded), "", &decoded);
  EXPECT_EQ(encoded.state_at(encoded.step_count()).processed_faces.size(), mesh.face_count());
  EXPECT_EQ(decoded.state_at(decoded.step_count()).processed_faces.size(), mesh.face_count());
  EXPECT_EQ(decoded.step_count(), encoded.step_count());
}

// --- the container and damaged input ---------------------------------------------------------

std::string error_of(const std::function<void()>& run) {
  try {
    run();
  } catch (const Error& error) {
    return error.what();
  }
  return "no error";
}

TEST(ConnectivityContainer, HeaderErrorsNameTheByte) {
  const std::vector<std::uint8_t> bytes = write_coded_mesh(encode_mesh(coding_fixtures::cube()));
  std::vector<std::uint8_t> bad = bytes;
  bad[0] = 'X';
  EXPECT_EQ(error_of([&] { read_coded_mesh(bad, "a.pscm"); }), "a.pscm: byte 0: not a Polystream coded mesh (expected PSCM)");
  bad = bytes;
  bad[4] = 7;
  EXPECT_EQ(error_of([&] { read_coded_mesh(bad, "a.pscm"); }),
            "a.pscm: byte 4: unsupported coded mesh version 7 (expected 2 or 3)");
  bad = bytes;
  bad[6] = 9;
  EXPECT_EQ(error_of([&] { read_coded_mesh(bad, "a.pscm"); }), "a.pscm: byte 6: unknown connectivity coder 9");
  bad = bytes;
  bad.push_back(0);
  EXPECT_EQ(error_of([&] { read_coded_mesh(bad, "a.pscm"); }), "a.pscm: byte " + std::to_string(bytes.size()) +
                                                                 ": 1 bytes after the last block");
  bad = bytes;
  bad.resize(bytes.size() - 1);
  EXPECT_EQ(error_of([&] { read_coded_mesh(bad, "a.pscm"); }).substr(0, 31), "a.pscm: byte 24: truncated: the");
  // A changed vertex count: the header's CRC-32 (after its 48 bytes of fields) catches it ...
  bad = bytes;
  bad[11] = 0xFF;
  EXPECT_EQ(error_of([&] { read_coded_mesh(bad, "a.pscm"); }).substr(0, 53),
            "a.pscm: byte 48: damaged: the CRC-32 of the header is");
  // ... and with the CRC-32 made to match, the geometry section cannot hold that many.
  const std::uint32_t resealed = crc32(std::span<const std::uint8_t>(bad.data(), 48));
  std::memcpy(bad.data() + 48, &resealed, 4);
  EXPECT_EQ(error_of([&] { read_coded_mesh(bad, "a.pscm"); }).substr(0, 39), "a.pscm: byte 32: a geometry section of ");
}

TEST(ConnectivityContainer, EveryTruncationFails) {
  const std::vector<std::uint8_t> bytes = write_coded_mesh(encode_mesh(coding_fixtures::holed_slab(2)));
  for (std::size_t size = 0; size < bytes.size(); ++size)
    EXPECT_THROW(read_coded_mesh(std::span<const std::uint8_t>(bytes.data(), size), "cut.pscm"), Error) << size;
}

TEST(ConnectivityContainer, DamagedConnectivityNeverCrashes) {
  std::mt19937 random(11);
  const IndexedMesh mesh = fixtures::disjoint_union(coding_fixtures::holed_slab(2), fixtures::bowtie());
  for (const auto coder : kCoders) {
    for (const bool keep_order : {false, true}) {
      SCOPED_TRACE(std::string(connectivity_coder_name(coder)) + (keep_order ? " ordered" : ""));
      const CodedMesh coded = encode_mesh(mesh, with(coder, keep_order));
      std::size_t failed = 0, trials = 0;
      for (std::size_t size = 0; size < coded.connectivity.size(); ++size, ++trials) {
        CodedMesh damaged = coded;
        damaged.connectivity.resize(size);
        try {
          decode_mesh(damaged, "cut");
        } catch (const Error&) {
          ++failed;
        }
      }
      EXPECT_GE(failed + 2, trials);
      for (int trial = 0; trial < 400; ++trial) {
        CodedMesh damaged = coded;
        if (trial % 2) {
          damaged.connectivity[random() % damaged.connectivity.size()] ^= std::uint8_t(1 + random() % 255);
        } else {
          damaged.connectivity.resize(1 + random() % (2 * coded.connectivity.size()));
          for (auto& b : damaged.connectivity) b = std::uint8_t(random());
        }
        try {
          const IndexedMesh decoded = decode_mesh(damaged, "noise");
          EXPECT_EQ(decoded.face_count(), mesh.face_count());  // when it decodes, the counts hold
        } catch (const Error&) {
        }
      }
    }
  }
}

TEST(ConnectivityContainer, DecodeErrorsNameTheSourceAndByte) {
  CodedMesh coded = encode_mesh(coding_fixtures::cube());
  coded.connectivity.resize(coded.connectivity.size() / 2);
  const std::string message = error_of([&] { decode_mesh(coded, "half.pscm"); });
  EXPECT_EQ(message.substr(0, 15), "half.pscm: byte") << message;
  coded = encode_mesh(coding_fixtures::cube(), lossless());
  coded.geometry.mode = CodedGeometry::Mode::float64;
  EXPECT_EQ(error_of([&] { decode_mesh(coded, "p.pscm"); }),
            "p.pscm: byte " + std::to_string(coded_mesh_geometry_offset(coded) + 1) +
                ": geometry: a stream of " + std::to_string(coded.geometry.stream.size()) + " bytes cannot hold 8 positions");
}

}  // namespace
}  // namespace ps

// --- golden files: bitstream version 3 frozen (container version 3: attribute block, CRC-32s) ---

namespace ps {
namespace {

// A small mesh with a bit of everything: quads, triangles, a pentagon, a border, a handle, a
// non-manifold vertex, a fin on an edge, a degenerate face and an unreferenced vertex.
// Spelled out here (not taken from shared fixtures) so that the frozen bytes only change
// when the format does.
IndexedMesh golden_mesh() {
  IndexedMesh mesh = coding_fixtures::cube();  // vertices 0-7
  mesh.positions.push_back({0.5, -1, -1});     // 8: a fin on the cube's edge 0-1
  coding_fixtures::add(mesh, {0, 1, 8});
  for (const auto& p : std::vector<std::array<double, 3>>{{3, 0, 0}, {4, -1, 0}, {4, 1, 0}, {2, 1, 0}, {2, -1, 0}})
    mesh.positions.push_back(p);               // 9-13: a bowtie at 9
  coding_fixtures::add(mesh, {9, 10, 11});
  coding_fixtures::add(mesh, {9, 12, 13});
  mesh = coding_fixtures::concatenate(mesh, coding_fixtures::holed_slab(1), 10);   // a handle
  mesh = coding_fixtures::concatenate(mesh, coding_fixtures::mixed_polygons(3, 2), 20);  // a border
  mesh = coding_fixtures::concatenate(mesh, coding_fixtures::grid(8, 6), 30);            // a quad grid
  coding_fixtures::add(mesh, {0, 0, 1});         // degenerate
  mesh.positions.push_back({0.25, 0.5, 0.75});  // unreferenced
  return mesh;
}

std::vector<std::uint8_t> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The error a damaged file under tests/data ends in ("no error" when it decodes).
std::string decoding_error(const std::string& path) {
  return error_of([&] { decode_mesh(read_coded_mesh(read_bytes(path), path), path); });
}

// The same with the header's corner count lowered to what its coded bytes may declare
// (kMaxCornersPerByte), so that the damage inside the stream is what stops the decoder.
std::string decoding_error_within_the_corner_bound(const std::string& path) {
  CodedMesh coded = read_coded_mesh(read_bytes(path), path);
  const std::uint64_t bytes = coded.connectivity.size() + coded.geometry.stream.size() + coded.attributes.size();
  coded.corner_count = std::min<std::uint64_t>(coded.corner_count, kMaxCornersPerByte * (bytes + 1));
  return error_of([&] { decode_mesh(coded, path); });
}

// Revision 0 files (golden_<coder>.pscm, written before the connectivity revision existed),
// revision 1 and revision 2 files (golden_r1_<coder>.pscm, golden_r2_...): all decode, and
// every revision still encodes byte for byte.
TEST(ConnectivityGolden, Version3FilesDecodeAndReencodeByteForByte) {
  const IndexedMesh mesh = golden_mesh();
  const bool regenerate = std::getenv("POLYSTREAM_REGENERATE_GOLDEN") != nullptr;
  for (const std::uint8_t revision : {std::uint8_t{0}, std::uint8_t{1}, std::uint8_t{2}})
  for (const auto coder : kCoders) {
    for (const bool keep_order : {false, true}) {
      const std::string path = std::string(POLYSTREAM_TEST_DATA) + "/connectivity/golden_" +
                               (revision == 0 ? "" : "r" + std::to_string(revision) + "_") +
                               std::string(connectivity_coder_name(coder)) + (keep_order ? "_ordered" : "") + ".pscm";
      SCOPED_TRACE(path);
      ConnectivityStats stats;
      ConnectivityOptions options = with(coder, keep_order);
      options.revision = revision;
      const std::vector<std::uint8_t> encoded = write_coded_mesh(encode_mesh(mesh, options, nullptr, &stats));
      EXPECT_EQ(stats.handles, 1u);
      EXPECT_EQ(stats.cut_copies, 3u);  // the bowtie's centre and the fin edge's two ends
      EXPECT_EQ(stats.quad_grids, coder == ConnectivityCoder::face_fixer_quad_grids ? 1u : 0u);
      if (regenerate) {
        std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(encoded.data()), std::streamsize(encoded.size()));
      }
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

TEST(ConnectivityGolden, UnknownRevisionsAreRefused) {
  std::vector<std::uint8_t> bytes = write_coded_mesh(encode_mesh(golden_mesh(), with(ConnectivityCoder::face_fixer)));
  bytes[6] = static_cast<std::uint8_t>((bytes[6] & 0x0F) | (kLatestConnectivityRevision + 1) << 4);
  try {
    read_coded_mesh(bytes, "r.pscm");
    ADD_FAILURE() << "an unknown revision was read";
  } catch (const Error& error) {
    EXPECT_EQ(std::string(error.what()), "r.pscm: byte 6: unknown connectivity revision " +
                                             std::to_string(kLatestConnectivityRevision + 1) + " (expected at most " +
                                             std::to_string(kLatestConnectivityRevision) + ")");
  }
}

TEST(ConnectivityGolden, Revision0GeometryStillDecodes) {
  // Written by container version 3 before the corrector contexts had spreads (revision 0).
  const std::string path = std::string(POLYSTREAM_TEST_DATA) + "/connectivity/golden_v3_revision0_facefixer.pscm";
  const CodedMesh coded = read_coded_mesh(read_bytes(path), path);
  EXPECT_EQ(coded.geometry.revision, 0);
  const CodedMesh now = encode_mesh(golden_mesh(), with(ConnectivityCoder::face_fixer, false));
  EXPECT_EQ(now.geometry.revision, 1);  // 2 (NEAR) is written only when a position is in no face
  EXPECT_NE(now.geometry.stream, coded.geometry.stream);
  const MeshComparison comparison = compare_meshes(decode_mesh(now, "now"), decode_mesh(coded, path));
  EXPECT_TRUE(comparison.equal) << comparison.first_difference;
}

// Found by fuzz_pscm: a version-2 file (no CRC-32s) whose set-aside face declares a degree of
// tens of millions. The overrun is caught within the face, two bytes past the end, instead of
// after decoding (and storing) 66 million invented corners (8 s and 264 MB for 427 bytes).
TEST(ConnectivityHostile, HugeSetAsideDegreeStopsAtTheOverrun) {
  const std::string path = std::string(POLYSTREAM_TEST_DATA) + "/connectivity/damaged_v2_set_aside_degree.pscm";
  // Its header already declares more corners than its 386 bytes may (since December 24).
  EXPECT_EQ(decoding_error(path), path + ": the header declares 94 faces with 1526727032 corners, more than 386 coded "
                                         "bytes can hold (at most 16384 corners per byte, a face at least one)");
  EXPECT_EQ(decoding_error_within_the_corner_bound(path), path + ": byte 74: more corners than the mesh declares");
}

// Found by fuzz_pscm: 1373 bytes (CRCs valid) whose header declares 218 million corners and
// whose 10 connectivity bytes start a face of millions of corners. Its vertices were added past
// the stream's end until the corner limit: 52 s and 17 GB before the error. Now the overrun is
// caught inside the face.
TEST(ConnectivityHostile, AHugeFaceStopsAtTheOverrun) {
  const std::string path = std::string(POLYSTREAM_TEST_DATA) + "/connectivity/damaged_degree_huge_face.pscm";
  EXPECT_EQ(decoding_error(path), path + ": the header declares 4 faces with 218103828 corners, more than 1308 coded "
                                         "bytes can hold (at most 16384 corners per byte, a face at least one)");
  EXPECT_EQ(decoding_error_within_the_corner_bound(path), path + ": byte 10: degree coder: the stream ends inside a face");
}

// Found by fuzz_pscm (any CRC accepted): 284 bytes whose header declares tens of millions of
// corners and whose degree-coded symbols, nearly free once the models have adapted, added 33M
// vertices (31 s and 2.4 GB under ASan) before the error. A header may declare at most
// kMaxCornersPerByte corners per coded byte; honest files are far below it.
TEST(ConnectivityHostile, MoreCornersThanTheBytesCanHoldAreRefusedBeforeDecoding) {
  // An honest extreme decodes: a regular quad grid (160,000 quads), as regular as meshes get.
  const IndexedMesh grid = coding_fixtures::grid(400, 400);
  const CodedMesh coded = encode_mesh(grid);
  const std::uint64_t bytes = coded.connectivity.size() + coded.geometry.stream.size() + coded.attributes.size();
  EXPECT_LT(coded.corner_count * 16, kMaxCornersPerByte * bytes);  // more than 16 times below the bound
  EXPECT_EQ(decode_mesh(coded).face_count(), grid.face_count());
  // The same header declaring one corner more than its bytes may.
  CodedMesh bomb = coded;
  bomb.corner_count = kMaxCornersPerByte * (bytes + 1) + 1;
  EXPECT_EQ(error_of([&] { decode_mesh(bomb, "bomb.pscm"); }),
            "bomb.pscm: the header declares " + std::to_string(bomb.face_count) + " faces with " +
                std::to_string(bomb.corner_count) + " corners, more than " + std::to_string(bytes) +
                " coded bytes can hold (at most 16384 corners per byte, a face at least one)");
  bomb = coded;
  bomb.face_count = static_cast<std::uint32_t>(coded.corner_count + 1);
  EXPECT_NE(error_of([&] { decode_mesh(bomb, "bomb.pscm"); }).find("a face at least one"), std::string::npos);
}

TEST(ConnectivityGolden, Version2FilesStillDecode) {
  // Written by container version 2 (no attribute block, no CRC-32s) before version 3 existed.
  const std::string path = std::string(POLYSTREAM_TEST_DATA) + "/connectivity/golden_v2_facefixer.pscm";
  const std::vector<std::uint8_t> old = read_bytes(path);
  ASSERT_EQ(old.size() > 6 ? old[4] : 0, 2);
  const CodedMesh coded = read_coded_mesh(old, path);
  EXPECT_TRUE(coded.attributes.empty());
  EXPECT_EQ(coded.revision, 0);
  ConnectivityOptions revision0 = with(ConnectivityCoder::face_fixer);
  revision0.revision = 0;
  const CodedMesh now = encode_mesh(golden_mesh(), revision0);
  EXPECT_EQ(now.connectivity, coded.connectivity);
  // Its geometry uses the corrector contexts of revision 0 (no spreads) and decodes to exactly
  // what today's encoding decodes to.
  EXPECT_EQ(coded.geometry.revision, 0);
  EXPECT_EQ(now.geometry.revision, 1);  // 2 (NEAR) is written only when a position is in no face
  const MeshComparison comparison = compare_meshes(decode_mesh(now, "now"), decode_mesh(coded, path));
  EXPECT_TRUE(comparison.equal) << comparison.first_difference;
  // Today's revision codes the same mesh in fewer bytes and decodes to the same mesh.
  const CodedMesh latest = encode_mesh(golden_mesh(), with(ConnectivityCoder::face_fixer));
  EXPECT_EQ(latest.revision, kLatestConnectivityRevision);
  EXPECT_NE(latest.connectivity, coded.connectivity);
  EXPECT_TRUE(compare_meshes(decode_mesh(latest, "latest"), decode_mesh(coded, path)).equal);
}

}  // namespace
}  // namespace ps
