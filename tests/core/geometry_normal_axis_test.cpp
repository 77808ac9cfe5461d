// Geometry revision 3, the normal axis (core/geometry/geometry.h, normal_axis.h): the axis
// nearest the prediction triangles' normal coded last and, where it has paid, predicted from
// the other two. Planar polygons choose it and shrink; the encoder never writes a larger stream
// than revisions 1 and 2; the prediction inverts exactly for any corrector a damaged stream
// can hold; the bytes are frozen.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/connectivity/connectivity.h"
#include "core/generate/generate.h"
#include "core/mesh/mesh.h"
#include "core/geometry/geometry.h"
#include "core/geometry/normal_axis.h"
#include "tests/core/connectivity_fixtures.h"
#include "tests/core/golden_file.h"

namespace ps {
namespace {

GeometryOptions at_bits(unsigned bits, bool normal_axis = true) {
  GeometryOptions options;
  options.bits = bits;
  options.normal_axis = normal_axis;
  return options;
}

GeometryFaces faces_of(const IndexedMesh& mesh) { return {mesh.face_offsets, mesh.face_vertices}; }

// Every position within half a grid step (and a little double rounding) of the input.
void expect_within_half_a_step(const IndexedMesh& mesh, const CodedGeometry& coded) {
  const std::vector<std::array<double, 3>> decoded =
      decode_geometry(read_geometry_section(write_geometry_section(coded), "n.bin", 0),
                      std::uint32_t(mesh.vertex_count()), faces_of(mesh), "n.bin", 0);
  ASSERT_EQ(decoded.size(), mesh.vertex_count());
  const double bound = coded.quantization.step() / 2 * (1 + 1e-9) + 1e-12;
  for (std::size_t v = 0; v < decoded.size(); ++v)
    for (int k = 0; k < 3; ++k) ASSERT_LE(std::fabs(decoded[v][k] - mesh.positions[v][k]), bound) << v << " " << k;
}

// CAD-like planar patches: two quad grids jittered within their planes, then tilted two ways.
// The within prediction's error lies in the quad's plane, so the normal axis' corrector is
// predicted to almost nothing.
IndexedMesh tilted_patch(int cells, double yaw, double pitch, std::uint32_t seed, bool polygons = false) {
  IndexedMesh mesh = polygons ? coding_fixtures::mixed_polygons(cells, cells) : coding_fixtures::grid(cells, cells);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  for (auto& p : mesh.positions) {
    const double x = p[0] + jitter(random), y = p[1] + jitter(random);
    // Pitch about the x axis, then yaw about z.
    const double y1 = y * std::cos(pitch), z1 = y * std::sin(pitch);
    p = {x * std::cos(yaw) - y1 * std::sin(yaw), x * std::sin(yaw) + y1 * std::cos(yaw), z1};
  }
  return mesh;
}

IndexedMesh planar_patches() {
  return coding_fixtures::concatenate(tilted_patch(20, 0.4, 0.9, 1), tilted_patch(20, 2.1, -0.7, 2), 30);
}

TEST(GeometryNormalAxis, PlanarPolygonsChooseItAndCostLess) {
  const IndexedMesh patches = planar_patches();
  for (const unsigned bits : {10u, 12u, 16u}) {
    SCOPED_TRACE(bits);
    GeometryStats with_stats, without_stats;
    const CodedGeometry with = encode_geometry(patches.positions, faces_of(patches), at_bits(bits), &with_stats);
    const CodedGeometry without = encode_geometry(patches.positions, faces_of(patches), at_bits(bits, false), &without_stats);
    EXPECT_EQ(with.revision, CodedGeometry::kNormalAxisRevision);
    EXPECT_EQ(without.revision, 1);
    // Measured: 14 / 20 / 25 % smaller at 10 / 12 / 16 bits; at least 5 % is asked.
    EXPECT_LT(with.stream.size() * 100, without.stream.size() * 95)
        << with.stream.size() << " against " << without.stream.size();
    EXPECT_EQ(with_stats.within, without_stats.within);  // the same plan, coded differently
    expect_within_half_a_step(patches, with);
  }
}

// Where revision 3 would not pay (here: meshes whose predictions are exact or tiny) the encoder
// keeps revision 1 or 2 byte for byte; wherever it writes 3, the stream is smaller.
TEST(GeometryNormalAxis, NeverLargerThanTheOlderRevisions) {
  std::vector<std::pair<std::string, IndexedMesh>> meshes = {
      {"grid", coding_fixtures::grid(12, 9)},
      {"triangle torus", coding_fixtures::torus(20, 12, true)},
      {"uv sphere", coding_fixtures::uv_sphere(10, 16)},
      {"mixed polygons", coding_fixtures::mixed_polygons(9, 7)},
  };
  for (const Shape shape : {Shape::random_poly, Shape::sphere, Shape::nonmanifold})
    meshes.emplace_back(std::string(shape_name(shape)), coding_fixtures::generated(shape, 600, 5));
  for (const auto& [name, mesh] : meshes) {
    for (const unsigned bits : {8u, 12u, 16u}) {
      SCOPED_TRACE(name + " at " + std::to_string(bits) + " bits");
      const CodedGeometry with = encode_geometry(mesh.positions, faces_of(mesh), at_bits(bits));
      const CodedGeometry without = encode_geometry(mesh.positions, faces_of(mesh), at_bits(bits, false));
      EXPECT_LT(without.revision, CodedGeometry::kNormalAxisRevision);
      if (with.revision == CodedGeometry::kNormalAxisRevision) {
        EXPECT_LT(with.stream.size(), without.stream.size());
      } else {
        EXPECT_EQ(with, without);
      }
      expect_within_half_a_step(mesh, with);
    }
  }
}

// The prediction is undone exactly for every corrector the coder can return, including those
// of a damaged stream (up to 2^32 + 16), whatever the normal's signs.
TEST(GeometryNormalAxis, CodedCorrectorsInvertExactly) {
  std::mt19937_64 random(11);
  std::uniform_int_distribution<std::int64_t> component(-(1 << 21), 1 << 21);
  std::uniform_int_distribution<int> scale(0, 33);
  for (int trial = 0; trial < 20000; ++trial) {
    geometry::NormalAxis axis;
    axis.normal = {component(random), component(random), component(random)};
    const int c = trial % 3;
    if (axis.normal[c] == 0) axis.normal[c] = 1;
    axis.order = c == 0 ? std::array<int, 3>{1, 2, 0} : c == 1 ? std::array<int, 3>{0, 2, 1} : std::array<int, 3>{0, 1, 2};
    axis.predicts = trial % 2 == 0;
    std::array<std::int64_t, 3> d;
    for (std::int64_t& x : d) {
      const std::int64_t limit = std::int64_t(1) << scale(random);
      x = std::uniform_int_distribution<std::int64_t>(-limit, limit)(random);
    }
    ASSERT_EQ(axis.from_coded(axis.to_coded(d)), d) << trial;
  }
  // In the plane: the normal (1, 2, 4) and in-plane offsets (4, 0, -1), (0, 2, -1).
  geometry::NormalAxis axis;
  axis.normal = {1, 2, 4};
  axis.predicts = true;
  EXPECT_EQ(axis.prediction(4, 0), -1);
  EXPECT_EQ(axis.prediction(0, 2), -1);
  EXPECT_EQ(axis.to_coded({8, -6, 1}), (std::array<std::int64_t, 3>{8, -6, 0}));  // -(8 - 12) / 4 = 1
}

// Revision 3 also lets the encoder choose among a WITHIN position's polygonal parallelograms
// when they disagree by 4 grid steps or more (as ACROSS does from revision 1): triangles,
// quads and hexagons jittered in a tilted plane.
TEST(GeometryNormalAxis, DisagreeingWithinPredictionsAreSelected) {
  const IndexedMesh polygons = tilted_patch(30, 0.4, 0.9, 3, true);
  for (const unsigned bits : {12u, 16u}) {
    SCOPED_TRACE(bits);
    ConnectivityOptions options;
    options.geometry.bits = bits;
    options.keep_order = true;
    ConnectivityStats with_stats, without_stats;
    const CodedMesh with = encode_mesh(polygons, options, nullptr, &with_stats);
    options.geometry.normal_axis = false;
    const CodedMesh without = encode_mesh(polygons, options, nullptr, &without_stats);
    ASSERT_EQ(with.geometry.revision, CodedGeometry::kNormalAxisRevision);
    ASSERT_EQ(without.geometry.revision, 1);
    // Revision 1 selects for ACROSS only. Measured at 12 / 16 bits: 215 / 216 selections against
    // 21 / 22 (853 WITHIN positions), 2714 / 3811 bytes against 3312 / 4921.
    EXPECT_GT(with_stats.geometry.selections, without_stats.geometry.selections + with_stats.geometry.within / 10);
    EXPECT_GT(with_stats.geometry.subsets, without_stats.geometry.subsets);
    EXPECT_LT(with.geometry.stream.size(), without.geometry.stream.size());
    const IndexedMesh decoded = decode_mesh(read_coded_mesh(write_coded_mesh(with), "w.pscm"), "w.pscm");
    ASSERT_EQ(decoded.vertex_count(), polygons.vertex_count());
    const double bound = with.geometry.quantization.step() / 2 * (1 + 1e-9) + 1e-12;
    for (std::size_t v = 0; v < polygons.vertex_count(); ++v)
      for (int k = 0; k < 3; ++k) ASSERT_LE(std::fabs(decoded.positions[v][k] - polygons.positions[v][k]), bound) << v;
  }
}

// The revision-3 section of the planar patches at 12 bits is frozen.
TEST(GeometryNormalAxis, GoldenPlanarPatchesAt12Bits) {
  const IndexedMesh patches = planar_patches();
  const CodedGeometry coded = encode_geometry(patches.positions, faces_of(patches), at_bits(12));
  ASSERT_EQ(coded.revision, CodedGeometry::kNormalAxisRevision);
  const std::vector<std::uint8_t> bytes = write_geometry_section(coded);
  const std::vector<std::uint8_t> golden = test::golden_file("geometry/golden_normal_axis_patches_12.bin", bytes);
  ASSERT_FALSE(golden.empty()) << "missing golden file (POLYSTREAM_REGENERATE_GOLDEN=1 writes it)";
  EXPECT_EQ(bytes, golden) << "the geometry bitstream changed: add a revision or keep decoding the old one";
  expect_within_half_a_step(patches, read_geometry_section(golden, "golden", 0));
}

// Tilted mixed polygons at 16 bits in the degree coder's order, WITHIN selection included,
// are frozen too.
TEST(GeometryNormalAxis, GoldenTiltedPolygonsAt16Bits) {
  ConnectivityOptions options;
  options.geometry.bits = 16;
  const CodedMesh coded = encode_mesh(tilted_patch(16, 0.4, 0.9, 3, true), options);
  ASSERT_EQ(coded.geometry.revision, CodedGeometry::kNormalAxisRevision);
  const std::vector<std::uint8_t> bytes = write_geometry_section(coded.geometry);
  const std::vector<std::uint8_t> golden = test::golden_file("geometry/golden_normal_axis_polygons_16.bin", bytes);
  ASSERT_FALSE(golden.empty()) << "missing golden file (POLYSTREAM_REGENERATE_GOLDEN=1 writes it)";
  EXPECT_EQ(bytes, golden) << "the geometry bitstream changed: add a revision or keep decoding the old one";
}

}  // namespace
}  // namespace ps
