// Geometry coding (core/geometry): quantized round trips within half a grid step with every
// connectivity coder, lossless bit-exact round trips, the prediction rules counted on a quad
// grid whose answer is known, the section header's validation and damaged streams.

#include <gtest/gtest.h>

#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <random>

#include "core/analysis/analysis.h"
#include "core/common/error.h"
#include "core/connectivity/connectivity.h"
#include "core/generate/generate.h"
#include "core/geometry/geometry.h"
#include "tests/core/connectivity_fixtures.h"
#include "tests/core/golden_file.h"

namespace ps {
namespace {

constexpr ConnectivityCoder kAllCoders[] = {ConnectivityCoder::degree, ConnectivityCoder::face_fixer,
                                            ConnectivityCoder::face_fixer_decoder_order, ConnectivityCoder::edgebreaker,
                                            ConnectivityCoder::face_fixer_quad_grids};

IndexedMesh generated(Shape shape, std::uint64_t faces, std::uint64_t seed = 3) {
  return coding_fixtures::generated(shape, faces, seed);
}

std::vector<std::pair<std::string, IndexedMesh>> generated_meshes() {
  return {{"grid", generated(Shape::grid, 150)},
          {"torus", generated(Shape::torus, 200)},
          {"holes", generated(Shape::holes, 300)},
          {"random-poly", generated(Shape::random_poly, 120)},
          {"nonmanifold", generated(Shape::nonmanifold, 10)}};
}

std::string error_of(const std::function<void()>& run) {
  try {
    run();
  } catch (const Error& error) {
    return error.what();
  }
  return "no error";
}

ConnectivityOptions options_for(ConnectivityCoder coder, unsigned bits, bool lossless, bool keep_order = true) {
  ConnectivityOptions options;
  options.coder = coder;
  options.keep_order = keep_order;
  options.geometry.bits = bits;
  options.geometry.lossless = lossless;
  return options;
}

IndexedMesh through_file(const IndexedMesh& mesh, const ConnectivityOptions& options, CodedMesh* out = nullptr) {
  const CodedMesh coded = encode_mesh(mesh, options);
  const CodedMesh reread = read_coded_mesh(write_coded_mesh(coded), "g.pscm");
  EXPECT_EQ(reread, coded);
  if (out) *out = coded;
  return decode_mesh(reread, "g.pscm");
}

// The largest |decoded - input| over all coordinates, computed exactly (the difference of two
// doubles in long double is exact when they are this close).
long double max_error(const IndexedMesh& a, const IndexedMesh& b) {
  long double worst = 0;
  for (std::size_t v = 0; v < a.vertex_count(); ++v)
    for (int k = 0; k < 3; ++k)
      worst = std::max(worst, std::fabs(static_cast<long double>(a.positions[v][k]) - b.positions[v][k]));
  return worst;
}

// Half a step plus the rounding of the decoded expression: a few units in the last place of
// the box's largest coordinate (double for Polystream's grid, float for Draco's).
long double error_bound(const Quantization& grid) {
  double magnitude = 0;
  for (int k = 0; k < 3; ++k) magnitude = std::max({magnitude, std::fabs(grid.min[k]), std::fabs(grid.max[k])});
  const double unit = grid.convention == QuantizationConvention::draco ? FLT_EPSILON : DBL_EPSILON;
  return static_cast<long double>(grid.step()) / 2 + 4.0L * unit * magnitude;
}

TEST(GeometryCoding, EveryCoderAndPrecisionRoundTripsWithinHalfAStep) {
  for (const auto& [name, mesh] : generated_meshes()) {
    for (const ConnectivityCoder coder : kAllCoders) {
      for (const unsigned bits : {8u, 12u, 16u, 24u}) {
        SCOPED_TRACE(name + " " + std::string(connectivity_coder_name(coder)) + " " + std::to_string(bits));
        CodedMesh coded;
        const IndexedMesh decoded = through_file(mesh, options_for(coder, bits, false), &coded);
        ASSERT_EQ(coded.geometry.mode, CodedGeometry::Mode::quantized);
        EXPECT_EQ(coded.geometry.quantization.bits, bits);
        ASSERT_EQ(decoded.vertex_count(), mesh.vertex_count());
        EXPECT_EQ(decoded.face_vertices, mesh.face_vertices);
        const long double error = max_error(mesh, decoded);
        EXPECT_LE(error, error_bound(coded.geometry.quantization));
        // Not a looser grid than asked: the error is above a quarter step somewhere.
        EXPECT_GT(error, static_cast<long double>(coded.geometry.quantization.step()) / 8);
      }
    }
  }
}

TEST(GeometryCoding, LosslessIsBitExactWithEveryCoder) {
  for (const auto& [name, mesh] : generated_meshes()) {
    for (const ConnectivityCoder coder : kAllCoders) {
      SCOPED_TRACE(name + " " + std::string(connectivity_coder_name(coder)));
      CodedMesh coded;
      const IndexedMesh decoded = through_file(mesh, options_for(coder, 12, true), &coded);
      EXPECT_EQ(coded.geometry.mode, CodedGeometry::Mode::float32);  // generated positions are floats
      ASSERT_EQ(decoded.vertex_count(), mesh.vertex_count());
      for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
        for (int k = 0; k < 3; ++k)
          ASSERT_EQ(std::bit_cast<std::uint64_t>(decoded.positions[v][k]), std::bit_cast<std::uint64_t>(mesh.positions[v][k]))
              << v << " " << k;
    }
  }
}

// `--positions float32` on double input: every coordinate rounded to float, then coded
// losslessly as floats (GCC 12 at -O3 once left two of three unrounded: see CMakeLists.txt).
TEST(GeometryCoding, ForcedFloat32RoundsDoubleInput) {
  IndexedMesh mesh = coding_fixtures::triangle_grid(3, 2);
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
    mesh.positions[v] = {0.1 * double(v) + 1.0 / 3, 0.2 * double(v) + 1.0 / 7, 0.3 * double(v) + 1.0 / 11};
  ConnectivityOptions options = options_for(ConnectivityCoder::degree, 12, true);
  options.positions = ConnectivityOptions::Positions::float32;
  CodedMesh coded;
  const IndexedMesh decoded = through_file(mesh, options, &coded);
  EXPECT_EQ(coded.geometry.mode, CodedGeometry::Mode::float32);
  ASSERT_EQ(decoded.vertex_count(), mesh.vertex_count());
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(decoded.positions[v][k], double(static_cast<float>(mesh.positions[v][k]))) << v << " " << k;
}

TEST(GeometryCoding, LosslessKeepsSpecialFloatsAndDoubles) {
  IndexedMesh mesh = coding_fixtures::grid(3, 2);
  const double tiny = std::numeric_limits<float>::denorm_min(), huge = std::numeric_limits<float>::max();
  mesh.positions[0] = {-0.0, std::numeric_limits<double>::infinity(), tiny};
  mesh.positions[5] = {std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::infinity(), huge};
  mesh.positions[7] = {-double(1.5e-40f), 0.0, -huge};
  CodedMesh coded;
  IndexedMesh decoded = through_file(mesh, options_for(ConnectivityCoder::degree, 12, true), &coded);
  EXPECT_EQ(coded.geometry.mode, CodedGeometry::Mode::float32);
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(std::bit_cast<std::uint64_t>(double(float(decoded.positions[v][k]))),
                std::bit_cast<std::uint64_t>(double(float(mesh.positions[v][k]))));
  // Doubles that are not floats stay exact (raw float64 fallback).
  IndexedMesh doubles = coding_fixtures::torus(6, 5);
  decoded = through_file(doubles, options_for(ConnectivityCoder::edgebreaker, 12, true), &coded);
  EXPECT_EQ(coded.geometry.mode, CodedGeometry::Mode::float64);
  EXPECT_EQ(decoded.positions, doubles.positions);
}

TEST(GeometryCoding, QuantizationRejectsNonFiniteCoordinates) {
  IndexedMesh mesh = coding_fixtures::grid(2, 2);
  mesh.positions[4][1] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(error_of([&] { encode_mesh(mesh); }), "element 4: geometry: cannot quantize a non-finite coordinate");
  ConnectivityOptions draco;
  draco.geometry.convention = QuantizationConvention::draco;
  mesh.positions[4][1] = 1e300;  // finite, but not as a float
  EXPECT_EQ(error_of([&] { encode_mesh(mesh, draco); }), "element 4: geometry: cannot quantize a non-finite coordinate");
  GeometryOptions bad;
  bad.bits = 25;
  EXPECT_EQ(error_of([&] { encode_geometry(mesh.positions, {}, bad); }),
            "geometry: quantization bits must be 8..24, not 25");
}

TEST(GeometryCoding, WithoutKeepOrderTheMeshComesBackUpToOrderWithinTheTolerance) {
  const IndexedMesh mesh = generated(Shape::random_poly, 200);
  for (const ConnectivityCoder coder : kAllCoders) {
    CodedMesh coded;
    const IndexedMesh decoded = through_file(mesh, options_for(coder, 14, false, false), &coded);
    CompareOptions compare;
    compare.mode = CompareMode::up_to_order;
    compare.tolerance = static_cast<double>(error_bound(coded.geometry.quantization));
    const MeshComparison comparison = compare_meshes(mesh, decoded, compare);
    EXPECT_TRUE(comparison.equal) << connectivity_coder_name(coder) << ": " << comparison.first_difference;
  }
}

TEST(GeometryQuantization, TheGridHasTwoToTheBMinusOneStepsOverTheLongestSide) {
  const std::vector<std::array<double, 3>> box = {{-1, 2, 10}, {3, 2.5, 11}};
  const Quantization grid = Quantization::fit(box, 10, QuantizationConvention::polystream);
  EXPECT_EQ(grid.step(), 4.0 / 1023);
  EXPECT_EQ(grid.top(0), 1023u);
  EXPECT_EQ(grid.top(1), 128u);  // 0.5 / (4 / 1023) = 127.9
  EXPECT_EQ(grid.top(2), 256u);  // 1 / (4 / 1023) = 255.75
  EXPECT_EQ(grid.quantize(-1, 0), 0u);
  EXPECT_EQ(grid.quantize(3, 0), 1023u);
  EXPECT_EQ(grid.dequantize(0, 2), 10.0);
  EXPECT_EQ(grid.quantize(-1 + 4.0 / 1023 * 0.49, 0), 0u);
  EXPECT_EQ(grid.quantize(-1 + 4.0 / 1023 * 0.51, 0), 1u);
  // Draco's float arithmetic: the same grid, float values.
  const Quantization draco = Quantization::fit(box, 10, QuantizationConvention::draco);
  EXPECT_EQ(draco.step(), double(4.0f / 1023.0f));
  EXPECT_EQ(draco.top(1), 128u);
  EXPECT_EQ(draco.dequantize(1023, 0), double(float(1023.0f * (4.0f / 1023.0f)) + -1.0f));
  // A single point: the longest side counts as 1.
  const std::vector<std::array<double, 3>> point = {{5, 5, 5}};
  EXPECT_EQ(Quantization::fit(point, 8, QuantizationConvention::polystream).step(), 1.0 / 255);
}

// A box read from a hostile file can be so small that its step underflows to 0: an empty axis
// then gives 0 / 0. The grid values stay defined (0) instead of converting NaN to an integer.
TEST(GeometryQuantization, ABoxWhoseStepUnderflowsGivesGridValueZero) {
  const std::vector<std::array<double, 3>> box = {{0, 0, 0}, {1e-320, 0, 0}};
  const Quantization grid = Quantization::fit(box, 16, QuantizationConvention::polystream);
  EXPECT_EQ(grid.step(), 0.0);
  EXPECT_EQ(grid.top(1), 0u);
  EXPECT_EQ(grid.quantize(0, 1), 0u);
}

TEST(GeometryQuantization, DracoConventionRoundTripsWithinHalfAStepPlusFloatRounding) {
  const IndexedMesh mesh = generated(Shape::holes, 400, 5);
  for (const unsigned bits : {8u, 11u, 16u}) {
    ConnectivityOptions options = options_for(ConnectivityCoder::degree, bits, false);
    options.geometry.convention = QuantizationConvention::draco;
    CodedMesh coded;
    const IndexedMesh decoded = through_file(mesh, options, &coded);
    EXPECT_EQ(decoded.position_type, ScalarType::float32);
    for (const auto& p : decoded.positions)
      for (const double x : p) EXPECT_EQ(double(float(x)), x);
    EXPECT_LE(max_error(mesh, decoded), error_bound(coded.geometry.quantization));
  }
}

// --- prediction rules on a quad grid -----------------------------------------------------------

// An m x n quad grid in row-major order (coding_fixtures::grid): the first face codes its first
// corner with NONE, the next two by DELTA and the fourth WITHIN; every other face of the first
// row and column first codes one corner ACROSS its shared edge, then the last WITHIN; every
// inner face has three decoded corners and codes its fourth WITHIN. So within = m n (one per
// face), across = m + n - 2, delta = 2, none = 1. On the exact grid every within and across
// prediction is exact.
TEST(GeometryPrediction, QuadGridCountsOneWithinPerFace) {
  for (const auto& [m, n] : std::vector<std::pair<int, int>>{{1, 1}, {5, 1}, {5, 3}, {7, 9}}) {
    SCOPED_TRACE(std::to_string(m) + " x " + std::to_string(n));
    const IndexedMesh grid = coding_fixtures::grid(m, n);
    GeometryStats stats;
    GeometryOptions options;
    options.bits = 8;
    const CodedGeometry coded = encode_geometry(grid.positions, {grid.face_offsets, grid.face_vertices}, options, &stats);
    EXPECT_EQ(stats.within, std::uint64_t(m * n));
    EXPECT_EQ(stats.across, std::uint64_t(m + n - 2));
    EXPECT_EQ(stats.delta, 2u);
    EXPECT_EQ(stats.none, 1u);
    EXPECT_DOUBLE_EQ(stats.within_share(), double(m * n) / double((m + 1) * (n + 1)));
    GeometryStats decoded_stats;
    const auto decoded = decode_geometry(coded, std::uint32_t(grid.vertex_count()),
                                         {grid.face_offsets, grid.face_vertices}, "grid", 0, &decoded_stats);
    EXPECT_EQ(decoded_stats.within, stats.within);
    EXPECT_EQ(decoded_stats.across, stats.across);
  }
  // The same rules in lossless mode: exact predictions cost almost nothing.
  const IndexedMesh big = coding_fixtures::grid(40, 40);
  GeometryOptions lossless;
  lossless.lossless = true;
  GeometryStats stats;
  encode_geometry(big.positions, {big.face_offsets, big.face_vertices}, lossless, &stats);
  EXPECT_EQ(stats.within, 1600u);
  EXPECT_LT(stats.bits / double(big.vertex_count()), 1.1);
}

TEST(GeometryPrediction, AHugeFaceIsCodedInCycleOrderInLinearTime) {
  // One face of 200000 corners on a circle: NONE, DELTA, DELTA, then WITHIN for the rest (a
  // quadratic search would take minutes here).
  constexpr std::uint32_t n = 200000;
  IndexedMesh mesh;
  std::vector<IndexedMesh::Index> face(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const double angle = 2 * 3.141592653589793 * i / n;
    mesh.positions.push_back({double(float(std::cos(angle))), double(float(std::sin(angle))), 0.0});
    face[i] = i;
  }
  mesh.add_face(face);
  GeometryStats stats;
  const CodedGeometry coded = encode_geometry(mesh.positions, {mesh.face_offsets, mesh.face_vertices}, {}, &stats);
  EXPECT_EQ(stats.none, 1u);
  EXPECT_EQ(stats.delta, 2u);
  EXPECT_EQ(stats.within, n - 3);
  const auto decoded = decode_geometry(coded, n, {mesh.face_offsets, mesh.face_vertices});
  EXPECT_LE(std::fabs(decoded[n / 3][0] - mesh.positions[n / 3][0]), coded.quantization.step());
}

TEST(GeometryPrediction, TrianglesPredictAcrossAndIsolatedVerticesFromTheLastOne) {
  const IndexedMesh triangles = coding_fixtures::triangle_grid(4, 3);
  GeometryStats stats;
  encode_geometry(triangles.positions, {triangles.face_offsets, triangles.face_vertices}, {}, &stats);
  EXPECT_EQ(stats.within, 0u);  // triangles have no within rule
  EXPECT_EQ(stats.none, 1u);
  EXPECT_EQ(stats.across + stats.delta + stats.none, triangles.vertex_count());
  EXPECT_GT(stats.across, stats.delta);
  // Positions in no face: NONE each.
  const std::vector<std::array<double, 3>> cloud = {{0, 0, 0}, {1, 0, 0}, {2, 1, 0}};
  encode_geometry(cloud, {}, {}, &stats);
  EXPECT_EQ(stats.none, 3u);
}

// A triangulated sheet folded by 90 degrees along x = 0 (a crease), each cell's diagonal chosen
// at random: parallelograms across the crease and across skewed diagonals disagree.
IndexedMesh folded_sheet(int cells) {
  IndexedMesh mesh;
  for (int j = 0; j <= cells; ++j)
    for (int i = 0; i <= cells; ++i) {
      const double x = i - cells / 2;
      mesh.positions.push_back({x <= 0 ? x : 0.0, double(j), x <= 0 ? 0.0 : x});
    }
  std::uint32_t state = 12345;
  const auto id = [&](int i, int j) { return std::uint32_t(j * (cells + 1) + i); };
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i) {
      state = state * 1664525u + 1013904223u;
      const std::uint32_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (state >> 31) {
        coding_fixtures::add(mesh, {a, b, c});
        coding_fixtures::add(mesh, {a, c, d});
      } else {
        coding_fixtures::add(mesh, {a, b, d});
        coding_fixtures::add(mesh, {b, c, d});
      }
    }
  return mesh;
}

TEST(GeometryPrediction, DisagreeingParallelogramsAreSelectedAndDecodeExactly) {
  const IndexedMesh sheet = folded_sheet(24);
  for (const unsigned bits : {8u, 12u, 16u}) {
    SCOPED_TRACE(bits);
    GeometryOptions options;
    options.bits = bits;
    GeometryStats encoded, decoded;
    const GeometryFaces faces{sheet.face_offsets, sheet.face_vertices};
    const CodedGeometry coded = encode_geometry(sheet.positions, faces, options, &encoded);
    // The crease is 8 grid steps or more away from some parallelograms' predictions: chosen.
    EXPECT_GT(encoded.selections, 0u);
    EXPECT_GT(encoded.subsets, 0u);
    EXPECT_LE(encoded.subsets, encoded.selections);
    const auto positions = decode_geometry(read_geometry_section(write_geometry_section(coded), "s", 0),
                                           std::uint32_t(sheet.vertex_count()), faces, "s", 0, &decoded);
    EXPECT_EQ(decoded.selections, encoded.selections);
    EXPECT_EQ(decoded.subsets, encoded.subsets);
    for (std::size_t v = 0; v < positions.size(); ++v)
      for (int k = 0; k < 3; ++k)
        ASSERT_LE(std::fabs(positions[v][k] - sheet.positions[v][k]), coded.quantization.step() / 2 + 1e-12) << v;
  }
  // A plane: every parallelogram agrees, nothing to select.
  const IndexedMesh flat = coding_fixtures::triangle_grid(12, 12);
  GeometryStats stats;
  encode_geometry(flat.positions, {flat.face_offsets, flat.face_vertices}, {}, &stats);
  EXPECT_EQ(stats.selections, 0u);
}

// The quantized section's bytes are frozen (revision 1: spreads and selections).
TEST(GeometryGolden, AFoldedSheetAt12BitsEncodesByteForByte) {
  const IndexedMesh sheet = folded_sheet(16);
  const std::vector<std::uint8_t> bytes =
      write_geometry_section(encode_geometry(sheet.positions, {sheet.face_offsets, sheet.face_vertices}, {}));
  const std::vector<std::uint8_t> golden = test::golden_file("geometry/golden_folded_sheet_12.bin", bytes);
  ASSERT_FALSE(golden.empty()) << "missing golden file (POLYSTREAM_REGENERATE_GOLDEN=1 writes it)";
  EXPECT_EQ(bytes, golden) << "the geometry bitstream changed: add a revision or keep decoding the old one";
}

// --- the section header and damaged streams ------------------------------------------------------

TEST(GeometrySection, HeaderErrorsNameTheByteAndWhatWasExpected) {
  const IndexedMesh mesh = coding_fixtures::grid(3, 3);
  const CodedMesh coded = encode_mesh(mesh);
  const std::vector<std::uint8_t> bytes = write_coded_mesh(coded);
  const std::size_t section = coded_mesh_geometry_offset(coded);
  const std::string at = "q.pscm: byte ";
  std::vector<std::uint8_t> bad = bytes;
  bad[section] = 9;
  EXPECT_EQ(error_of([&] { read_coded_mesh(bad, "q.pscm"); }),
            at + std::to_string(section) + ": unknown geometry mode 9 (expected 1 quantized, 2 float32, 3 float64)");
  bad = bytes;
  bad[section] = 0x41;  // mode 1, corrector contexts revision 4
  EXPECT_EQ(error_of([&] { read_coded_mesh(bad, "q.pscm"); }),
            at + std::to_string(section) +
                ": unknown corrector contexts revision 4 for geometry mode 1 (expected 0 to 3 quantized, 0 or 1 "
                "float32, 0 float64)");
  bad[section] = 0x22;  // mode 2 (float32), revision 2: NEAR is quantized only
  EXPECT_EQ(error_of([&] { read_coded_mesh(bad, "q.pscm"); }),
            at + std::to_string(section) +
                ": unknown corrector contexts revision 2 for geometry mode 2 (expected 0 to 3 quantized, 0 or 1 "
                "float32, 0 float64)");
  bad = bytes;
  bad[section + 1] = 25;
  EXPECT_EQ(error_of([&] { read_coded_mesh(bad, "q.pscm"); }),
            at + std::to_string(section + 1) + ": quantization bits 25 (expected 8..24)");
  bad = bytes;
  bad[section + 2] = 0;
  EXPECT_EQ(error_of([&] { read_coded_mesh(bad, "q.pscm"); }),
            at + std::to_string(section + 2) + ": unknown quantization convention 0 (expected 1 polystream, 2 draco)");
  bad = bytes;
  const double inverted = 1e9;  // min x above max x
  std::memcpy(bad.data() + section + 3, &inverted, 8);
  EXPECT_EQ(error_of([&] { read_coded_mesh(bad, "q.pscm"); }),
            at + std::to_string(section + 3) +
                ": the bounding box must be finite with min <= max on every axis (floats for draco)");
}

TEST(GeometrySection, EveryTruncatedStreamIsRejectedWithItsByteOffset) {
  const IndexedMesh mesh = generated(Shape::random_poly, 40);
  for (const bool lossless : {false, true}) {
    const CodedMesh coded = encode_mesh(mesh, options_for(ConnectivityCoder::degree, 12, lossless, false));
    ASSERT_GT(coded.geometry.stream.size(), 20u);
    const std::uint64_t stream_at =
        coded_mesh_geometry_offset(coded) + geometry_header_size(coded.geometry.mode);
    for (std::size_t size = 0; size < coded.geometry.stream.size(); ++size) {
      CodedMesh damaged = coded;
      damaged.geometry.stream.resize(size);
      const std::string message = error_of([&] { decode_mesh(damaged, "t.pscm"); });
      SCOPED_TRACE(message);
      ASSERT_EQ(message.substr(0, 13), "t.pscm: byte ") << size;
      const std::uint64_t offset = std::stoull(message.substr(13));
      EXPECT_GE(offset, stream_at);
      EXPECT_LE(offset, stream_at + size);
      EXPECT_NE(message.find("geometry"), std::string::npos);
    }
    // And through the container: every truncation of the whole file fails.
    const std::vector<std::uint8_t> bytes = write_coded_mesh(coded);
    for (std::size_t size = 0; size < bytes.size(); ++size)
      EXPECT_THROW(decode_mesh(read_coded_mesh(std::span(bytes.data(), size), "cut")), Error) << size;
  }
}

TEST(GeometrySection, FlippedBytesNeverCrash) {
  std::mt19937 random(5);
  const IndexedMesh mesh = generated(Shape::holes, 200);
  for (const bool lossless : {false, true}) {
    const CodedMesh coded = encode_mesh(mesh, options_for(ConnectivityCoder::degree, 10, lossless, false));
    std::size_t rejected = 0;
    for (int trial = 0; trial < 300; ++trial) {
      CodedMesh damaged = coded;
      damaged.geometry.stream[random() % damaged.geometry.stream.size()] ^= std::uint8_t(1 + random() % 255);
      try {
        const IndexedMesh decoded = decode_mesh(damaged, "flip");
        EXPECT_EQ(decoded.vertex_count(), mesh.vertex_count());
      } catch (const Error& error) {
        EXPECT_EQ(std::string(error.what()).substr(0, 11), "flip: byte ");
        ++rejected;
      }
    }
    EXPECT_GT(rejected, 0u);  // most flips change the stream's length needs
  }
}

TEST(GeometrySection, AVertexCountTheStreamCannotHoldIsRejectedBeforeDecoding) {
  CodedMesh coded = encode_mesh(coding_fixtures::cube());
  coded.vertex_count = 4096 * std::uint32_t(coded.geometry.stream.size()) + 1;
  const std::string message = error_of([&] { decode_mesh(coded, "big.pscm"); });
  const std::uint64_t stream_at = coded_mesh_geometry_offset(coded) + geometry_header_size(coded.geometry.mode);
  EXPECT_EQ(message, "big.pscm: byte " + std::to_string(stream_at) + ": geometry: a stream of " +
                         std::to_string(coded.geometry.stream.size()) + " bytes cannot hold " +
                         std::to_string(coded.vertex_count) + " positions");
}

}  // namespace
}  // namespace ps
