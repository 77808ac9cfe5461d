// Positions no face references (geometry revision 2, NEAR; core/geometry/geometry.h): coded next
// to their nearest referenced position, in the decoded order compression_order reports, exactly
// within the quantization bound; lossless mode unchanged; damaged references rejected.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cfloat>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/analysis/analysis.h"
#include "core/common/error.h"
#include "core/connectivity/connectivity.h"
#include "core/geometry/free_positions.h"
#include "core/geometry/geometry.h"
#include "tests/core/connectivity_fixtures.h"
#include "tests/core/golden_file.h"
#include "tests/core/io_test_support.h"

namespace ps {
namespace {

// A gently curved triangulated sheet and `count` free positions next to it, as a scan leaves
// them: each near a random vertex (a fraction of a cell along the surface, less off it), after
// the sheet's vertices and in no spatial order.
IndexedMesh sheet_with_free_points(int cells, int count, std::uint32_t seed = 7, bool scattered = false) {
  IndexedMesh mesh = coding_fixtures::triangle_grid(cells, cells);
  for (auto& p : mesh.positions) p[2] = 0.05 * (p[0] * p[0] + p[1] * p[1]) / cells;
  std::mt19937 random(seed);
  std::uniform_int_distribution<std::size_t> vertex(0, mesh.vertex_count() - 1);
  std::uniform_real_distribution<double> offset(-0.1, 0.1), anywhere(0, cells);
  const std::size_t surface = mesh.vertex_count();
  for (int i = 0; i < count; ++i) {
    const std::array<double, 3> p = mesh.positions[vertex(random) % surface];
    if (scattered)  // anywhere in the box instead
      mesh.positions.push_back({anywhere(random), anywhere(random), anywhere(random) * 0.05 * 2});
    else
      mesh.positions.push_back({p[0] + offset(random), p[1] + offset(random), p[2] + 0.2 * offset(random)});
  }
  return mesh;
}

ConnectivityOptions quantized(unsigned bits, bool keep_order, ConnectivityCoder coder = ConnectivityCoder::degree) {
  ConnectivityOptions options;
  options.coder = coder;
  options.keep_order = keep_order;
  options.geometry.bits = bits;
  return options;
}

double bound(const CodedMesh& coded) {
  const Quantization& grid = coded.geometry.quantization;
  double magnitude = 0;
  for (int k = 0; k < 3; ++k) magnitude = std::max({magnitude, std::fabs(grid.min[k]), std::fabs(grid.max[k])});
  return grid.step() / 2 + 4 * DBL_EPSILON * magnitude;
}

TEST(GeometryFree, FreePositionsNextToTheSurfaceCostFarLessThanTheirRawSize) {
  constexpr int kFree = 80;
  const IndexedMesh with_free = sheet_with_free_points(24, kFree);
  IndexedMesh without_free = with_free;
  without_free.positions.resize(with_free.vertex_count() - kFree);
  for (const unsigned bits : {12u, 16u}) {
    SCOPED_TRACE(bits);
    ConnectivityStats stats;
    const CodedMesh coded = encode_mesh(with_free, quantized(bits, true), nullptr, &stats);
    EXPECT_GE(coded.geometry.revision, CodedGeometry::kNearRevision);  // 3 where the normal axis pays
    EXPECT_GE(stats.geometry.near, std::uint64_t(kFree * 9 / 10));  // most are coded NEAR
    EXPECT_EQ(stats.geometry.vertices(), with_free.vertex_count());
    // Kept, in input order (keep_order), each within the bound.
    const IndexedMesh decoded = decode_mesh(read_coded_mesh(write_coded_mesh(coded), "f.pscm"), "f.pscm");
    ASSERT_EQ(decoded.vertex_count(), with_free.vertex_count());
    for (std::size_t v = 0; v < with_free.vertex_count(); ++v)
      for (int k = 0; k < 3; ++k)
        ASSERT_LE(std::fabs(decoded.positions[v][k] - with_free.positions[v][k]), bound(coded)) << v;
    // Free positions next to the surface cost far less than the same number scattered through
    // the box (which cost about their raw 3 * bits, as every free position did in revision 1).
    const std::size_t near_bytes = coded.geometry.stream.size();
    const std::size_t scattered_bytes =
        encode_mesh(sheet_with_free_points(24, kFree, 7, true), quantized(bits, true)).geometry.stream.size();
    const std::size_t surface_bytes = encode_mesh(without_free, quantized(bits, true)).geometry.stream.size();
    const double near_each = 8.0 * (double(near_bytes) - double(surface_bytes)) / kFree;
    const double scattered_each = 8.0 * (double(scattered_bytes) - double(surface_bytes)) / kFree;
    std::printf("%u bits: %.1f bits per free position near the surface, %.1f scattered\n", bits, near_each, scattered_each);
    EXPECT_LT(near_each, 0.8 * scattered_each);
    EXPECT_EQ(encode_mesh(without_free, quantized(bits, true)).geometry.revision, 1);  // no free position
  }
}

TEST(GeometryFree, TheDecodedOrderIsTheCompressionOrder) {
  const IndexedMesh mesh = sheet_with_free_points(10, 30);
  for (const ConnectivityCoder coder : {ConnectivityCoder::degree, ConnectivityCoder::face_fixer,
                                        ConnectivityCoder::edgebreaker}) {
    SCOPED_TRACE(std::string(connectivity_coder_name(coder)));
    const ConnectivityOptions options = quantized(12, false, coder);
    const CodedMesh coded = encode_mesh(mesh, options);
    const IndexedMesh decoded = decode_mesh(coded, "o.pscm");
    const CompressionOrder order = compression_order(mesh, options);
    ASSERT_EQ(order.vertices.size(), decoded.vertex_count());
    for (std::size_t j = 0; j < decoded.vertex_count(); ++j)
      for (int k = 0; k < 3; ++k)
        ASSERT_LE(std::fabs(decoded.positions[j][k] - mesh.positions[order.vertices[j]][k]), bound(coded)) << j;
    // The free ones moved among themselves only: the referenced ones come first.
    std::vector<std::uint32_t> tail(order.vertices.end() - 30, order.vertices.end());
    std::sort(tail.begin(), tail.end());
    for (std::uint32_t i = 0; i < 30; ++i) EXPECT_EQ(tail[i], mesh.vertex_count() - 30 + i);
  }
}

TEST(GeometryFree, LosslessModeKeepsRevisionOneAndTheInputOrder) {
  IndexedMesh mesh = sheet_with_free_points(6, 10);
  for (auto& p : mesh.positions)
    for (double& x : p) x = static_cast<float>(x);
  mesh.position_type = ScalarType::float32;
  ConnectivityOptions options;
  options.geometry.lossless = true;
  options.positions = ConnectivityOptions::Positions::float32;
  const CodedMesh coded = encode_mesh(mesh, options);
  EXPECT_EQ(coded.geometry.mode, CodedGeometry::Mode::float32);
  EXPECT_EQ(coded.geometry.revision, 1);
  const CompressionOrder order = compression_order(mesh, options);
  EXPECT_TRUE(std::is_sorted(order.vertices.end() - 10, order.vertices.end()));
  CompareOptions up_to_order;
  up_to_order.mode = CompareMode::up_to_order;
  const MeshComparison comparison = compare_meshes(mesh, decode_mesh(coded), up_to_order);
  EXPECT_TRUE(comparison.equal) << comparison.first_difference;
}

TEST(GeometryFree, AReferenceToAPositionNotDecodedYetIsDamage) {
  // Two positions in no face; the first names the second, which comes after it.
  const std::vector<std::array<double, 3>> positions = {{0, 0, 0}, {1, 1, 1}};
  CodedGeometry coded;
  coded.mode = CodedGeometry::Mode::quantized;
  coded.revision = CodedGeometry::kNearRevision;
  coded.quantization = Quantization::fit(positions, 12, QuantizationConvention::polystream);
  RangeEncoder encoder;
  geometry::ReferenceCoder references;
  references.encode(encoder, 1);
  coded.stream = encoder.finish();
  EXPECT_EQ(testing::error_of([&] { decode_geometry(coded, 2, {}, "r.pscm", 100); }),
            "r.pscm: byte 102: geometry: the reference 1 of free position 0 is not a position decoded before it "
            "(damaged input)");
  // A reference below zero: the difference -1 from the first previous reference, 0.
  RangeEncoder negative;
  BitModel near;
  near.encode(negative, true);
  SymbolModel width(34);
  width.encode(negative, 1);  // zigzag(-1) = 1
  coded.stream = negative.finish();
  EXPECT_EQ(testing::error_of([&] { decode_geometry(coded, 2, {}, "r.pscm", 100); }),
            "r.pscm: byte 102: geometry: the reference -1 of free position 0 is not a position decoded before it "
            "(damaged input)");
}

// Revision 3 codes a NEAR offset with the normal axis of the faces around its reference: the
// free points lie next to the surface, so the offset across it is small.
// The sheet tilted out of the axis planes (rotated 50 degrees about x, then 30 about z), so
// that no coordinate axis is its normal.
IndexedMesh tilted(IndexedMesh mesh) {
  const double a = 50 * M_PI / 180, b = 30 * M_PI / 180;
  for (auto& p : mesh.positions) {
    const double y = p[1] * std::cos(a) - p[2] * std::sin(a), z = p[1] * std::sin(a) + p[2] * std::cos(a);
    p = {p[0] * std::cos(b) - y * std::sin(b), p[0] * std::sin(b) + y * std::cos(b), z};
  }
  return mesh;
}

TEST(GeometryFree, RevisionThreeCodesNearOffsetsInTheirReferencesPlane) {
  constexpr int kFree = 80;
  const IndexedMesh with_free = tilted(sheet_with_free_points(24, kFree));
  IndexedMesh without_free = with_free;
  without_free.positions.resize(with_free.vertex_count() - kFree);
  for (const unsigned bits : {12u, 16u}) {
    SCOPED_TRACE(bits);
    ConnectivityOptions options = quantized(bits, true);
    // The cost of the free positions alone (in encode_mesh's order for them, sorted by their
    // nearest referenced position): the geometry with them less the geometry without.
    const auto free_cost = [&](bool normal_axis) {
      options.geometry.normal_axis = normal_axis;
      const CodedMesh with = encode_mesh(with_free, options), without = encode_mesh(without_free, options);
      EXPECT_EQ(with.geometry.revision, normal_axis ? CodedGeometry::kNormalAxisRevision : CodedGeometry::kNearRevision);
      return 8.0 * (double(with.geometry.stream.size()) - double(without.geometry.stream.size())) / kFree;
    };
    const double plane = free_cost(true), plain = free_cost(false);
    std::printf("%u bits: %.1f bits per free position with the normal axis, %.1f without\n", bits, plane, plain);
    // Measured: 21.9 against 22.4 bits at 12 bits, 42.0 against 43.7 at 16 (80 positions are
    // few for the adaptive switch to learn from; bun_zipper's 1113 gain 1.4-2 bits each).
    EXPECT_LT(plane, plain - 0.3);
    options.geometry.normal_axis = true;
    const CodedMesh coded = encode_mesh(with_free, options);
    const IndexedMesh decoded = decode_mesh(read_coded_mesh(write_coded_mesh(coded), "n.pscm"), "n.pscm");
    ASSERT_EQ(decoded.vertex_count(), with_free.vertex_count());
    for (std::size_t v = 0; v < with_free.vertex_count(); ++v)
      for (int k = 0; k < 3; ++k) ASSERT_LE(std::fabs(decoded.positions[v][k] - with_free.positions[v][k]), bound(coded)) << v;
  }
}

// Revision 2's bytes are frozen on a mesh with free positions (quantized, 12 bits; without the
// normal axis, revision 3, which the next golden freezes).
TEST(GeometryGolden, FreePositionsAt12BitsEncodeByteForByte) {
  const IndexedMesh mesh = sheet_with_free_points(8, 12, 11);
  GeometryOptions revision2;
  revision2.normal_axis = false;
  const std::vector<std::uint8_t> bytes =
      write_geometry_section(encode_geometry(mesh.positions, {mesh.face_offsets, mesh.face_vertices}, revision2));
  ASSERT_EQ(bytes[0] >> 4, CodedGeometry::kNearRevision);
  const std::vector<std::uint8_t> golden = test::golden_file("geometry/golden_free_positions_12.bin", bytes);
  ASSERT_FALSE(golden.empty()) << "missing golden file (POLYSTREAM_REGENERATE_GOLDEN=1 writes it)";
  EXPECT_EQ(bytes, golden) << "the geometry bitstream changed: add a revision or keep decoding the old one";
  const std::vector<std::array<double, 3>> decoded =
      decode_geometry(read_geometry_section(golden, "g", 0), std::uint32_t(mesh.vertex_count()),
                      {mesh.face_offsets, mesh.face_vertices}, "g", 0);
  const CodedGeometry coded = read_geometry_section(golden, "g", 0);
  for (std::size_t v = 0; v < decoded.size(); ++v)
    for (int k = 0; k < 3; ++k)
      ASSERT_LE(std::fabs(decoded[v][k] - mesh.positions[v][k]), coded.quantization.step() / 2 + 1e-12) << v;
}

// Revision 3 with free positions (NEAR offsets in their reference's plane) is frozen too.
TEST(GeometryGolden, FreePositionsWithTheNormalAxisAt12BitsEncodeByteForByte) {
  const IndexedMesh mesh = tilted(sheet_with_free_points(24, 80));
  CodedMesh coded = encode_mesh(mesh, quantized(12, true));
  ASSERT_EQ(coded.geometry.revision, CodedGeometry::kNormalAxisRevision);
  const std::vector<std::uint8_t> bytes = write_geometry_section(coded.geometry);
  const std::vector<std::uint8_t> golden = test::golden_file("geometry/golden_free_positions_normal_axis_12.bin", bytes);
  ASSERT_FALSE(golden.empty()) << "missing golden file (POLYSTREAM_REGENERATE_GOLDEN=1 writes it)";
  EXPECT_EQ(bytes, golden) << "the geometry bitstream changed: add a revision or keep decoding the old one";
  // The stored section decodes (with the mesh's connectivity and stored order) within the bound.
  coded.geometry = read_geometry_section(golden, "g", 0);
  const IndexedMesh decoded = decode_mesh(coded, "g");
  ASSERT_EQ(decoded.vertex_count(), mesh.vertex_count());
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
    for (int k = 0; k < 3; ++k) ASSERT_LE(std::fabs(decoded.positions[v][k] - mesh.positions[v][k]), bound(coded)) << v;
}

}  // namespace
}  // namespace ps
