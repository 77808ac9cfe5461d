// The streaming coder's round trips: generated meshes (grids, tori, holes, handles,
// non-manifold parts, polygons), hand-made non-oriented and degenerate faces, the empty mesh,
// explicit late finalizations, and the errors for input the coder cannot take.
#include <gtest/gtest.h>

#include "core/common/error.h"
#include "tests/core/stream_test_util.h"
#include "tests/core/streamcode_test_support.h"

namespace ps {
namespace {

using test::decode_all;
using test::encode_indexed;
using test::expect_same_stream;
using test::generated_mesh;

struct Case {
  const char* name;
  Shape shape;
  std::uint64_t faces;
  bool triangles;
};

// Names the case in messages (gtest would otherwise print its bytes, padding included).
void PrintTo(const Case& c, std::ostream* out) { *out << c.name; }

class StreamCodeGenerated : public ::testing::TestWithParam<Case> {};

TEST_P(StreamCodeGenerated, RoundTripsFaceByFaceAtEveryPrecision) {
  const Case& c = GetParam();
  const IndexedMesh mesh = generated_mesh(c.shape, c.faces, c.triangles);
  for (const unsigned bits : {8u, 16u, 24u}) {
    SCOPED_TRACE(bits);
    StreamCodeOptions options;
    options.bits = bits;
    options.faces_per_block = 100;  // several blocks
    StreamCodeStats stats;
    const std::vector<std::uint8_t> bytes = encode_indexed(mesh, options, &stats);
    EXPECT_EQ(stats.faces, mesh.face_count());
    EXPECT_EQ(stats.vertices, mesh.vertex_count());
    EXPECT_EQ(stats.bytes, bytes.size());
    EXPECT_GE(stats.blocks, mesh.face_count() / 100);
    const test::DecodedStream decoded = decode_all(bytes);
    expect_same_stream(mesh, decoded, test::grid_step(mesh, bits));
    EXPECT_EQ(decoded.finalized, mesh.vertex_count());  // stream_indexed_mesh finalizes every vertex
    EXPECT_EQ(decoded.header.vertex_count, mesh.vertex_count());
    EXPECT_EQ(decoded.header.face_count, mesh.face_count());
  }
}

INSTANTIATE_TEST_SUITE_P(Shapes, StreamCodeGenerated,
                         ::testing::Values(Case{"quad_grid", Shape::grid, 400, false},
                                           Case{"triangle_grid", Shape::grid, 800, true},
                                           Case{"torus", Shape::torus, 600, false},
                                           Case{"ntorus", Shape::ntorus, 900, false},
                                           Case{"sphere", Shape::sphere, 600, false},
                                           Case{"holes", Shape::holes, 800, false},
                                           Case{"random_poly", Shape::random_poly, 500, false},
                                           Case{"nonmanifold", Shape::nonmanifold, 500, false},
                                           Case{"vdb_sphere", Shape::vdb_sphere, 2000, false}),
                         [](const auto& test_case) { return std::string(test_case.param.name); });

IndexedMesh hand_mesh(std::vector<std::array<double, 3>> positions, const std::vector<std::vector<std::uint32_t>>& faces) {
  IndexedMesh mesh;
  mesh.positions = std::move(positions);
  for (const auto& f : faces) mesh.add_face(f);
  return mesh;
}

void expect_round_trip(const IndexedMesh& mesh, unsigned bits = 16) {
  StreamCodeOptions options;
  options.bits = bits;
  const test::DecodedStream decoded = decode_all(encode_indexed(mesh, options));
  expect_same_stream(mesh, decoded, test::grid_step(mesh, bits));
}

TEST(StreamCode, NonOrientedAndNonManifoldFacesNeedNoSpecialCase) {
  // Two triangles sharing an edge in the same direction, a fan of three triangles on one edge,
  // a Moebius-like strip of quads, a duplicate face.
  const IndexedMesh mesh = hand_mesh(
      {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0.5}, {0.5, 0.5, 1}, {0.2, 0.9, -1}, {2, 0, 0}, {2, 1, 0.3}, {3, 0, 1}},
      {{0, 1, 2}, {0, 1, 3}, {1, 0, 4}, {0, 1, 5}, {1, 6, 7, 3}, {6, 8, 7}, {7, 8, 6}, {0, 1, 2}, {2, 1, 0}});
  expect_round_trip(mesh);
}

TEST(StreamCode, DegenerateFacesRepeatingAVertex) {
  const IndexedMesh mesh = hand_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 1}, {2, 2, 0}},
                                     {{0, 0, 1}, {0, 1, 0}, {2, 3, 2, 4}, {4, 4, 4}, {1, 2, 3}, {3, 2, 1, 2}});
  expect_round_trip(mesh);
}

TEST(StreamCode, PolygonsOfManyDegrees) {
  IndexedMesh mesh;
  for (int i = 0; i < 40; ++i) mesh.positions.push_back({std::cos(i * 0.3) * (1 + i * 0.05), std::sin(i * 0.3), i * 0.01});
  mesh.add_face(std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19});
  mesh.add_face(std::vector<std::uint32_t>{1, 0, 20, 21, 22});
  mesh.add_face(std::vector<std::uint32_t>{22, 21, 23, 24});
  mesh.add_face(std::vector<std::uint32_t>{2, 1, 22, 24, 25, 26, 27});
  mesh.add_face(std::vector<std::uint32_t>{30, 31, 32});
  mesh.add_face(std::vector<std::uint32_t>{3, 2, 27, 33, 34, 35, 36, 37, 38, 39});
  expect_round_trip(mesh);
}

TEST(StreamCode, UnreferencedVerticesAreKeptInOrder) {
  const IndexedMesh mesh = hand_mesh({{0, 0, 0}, {5, 5, 5}, {1, 0, 0}, {0, 1, 0}, {-3, 2, 1}}, {{0, 2, 3}});
  expect_round_trip(mesh);
}

TEST(StreamCode, EmptyMeshAndVerticesOnly) {
  StreamHeader header;
  header.bounding_box = BoundingBox{};
  std::vector<std::uint8_t> bytes;
  {
    const auto encoder = open_stream_encoder(bytes);
    encoder->begin(header);
    encoder->end();
  }
  test::RecordingSink empty;
  const StreamDecodeResult result = decode_stream_code(bytes, "empty.pss", empty);
  EXPECT_EQ(result.vertices, 0u);
  EXPECT_EQ(result.faces, 0u);
  EXPECT_EQ(empty.events, (std::vector<std::string>{"begin", "end"}));

  const IndexedMesh points = hand_mesh({{0, 0, 0}, {1, 2, 3}}, {});
  expect_round_trip(points);
}

// Hand-made streams: the exact decoded events (renumbered in order of first use).
std::vector<std::string> recode(const std::vector<std::string>& lines, const BoundingBox& box) {
  StreamHeader header;
  header.source = "hand.sma";
  header.bounding_box = box;
  std::vector<std::uint8_t> bytes;
  {
    const auto encoder = open_stream_encoder(bytes);
    test::replay(lines, *encoder, header);
  }
  test::RecordingSink out;
  decode_stream_code(bytes, "hand.pss", out);
  return {out.events.begin() + 1, out.events.end() - 1};
}

TEST(StreamCode, LateFinalizationsAndLateVerticesKeepTheirPlace) {
  const BoundingBox box{{0, 0, 0}, {65535, 65535, 0}};  // a grid step of exactly 1 at 16 bits
  // All vertices first (not compact); vertex 4 never used and never finalized; 3, 1 and 2
  // finalized right after their last face (flags, emitted in the decoded cycle's order), 0
  // after them but not in that face: an explicit op.
  const std::vector<std::string> in = {"v 0 0 0", "v 400 0 0", "v 0 400 0", "v 400 400 0", "v 200 200 0",
                                       "f 0 1 2", "f 2 1 3",   "x 3",       "x 1",         "x 2",
                                       "x 0"};
  EXPECT_EQ(recode(in, box), (std::vector<std::string>{"v 0 0 0", "v 400 0 0", "v 0 400 0", "f 0 1 2", "v 400 400 0",
                                                       "f 2 1 3", "x 2", "x 1", "x 3", "x 0", "v 200 200 0"}));

  // Vertex 4, finalized unused, keeps its place between the faces; 0 is finalized after a face
  // that does not use it.
  const std::vector<std::string> late = {"v 0 0 0", "v 400 0 0", "v 0 400 0", "f 0 1 2", "v 400 400 0", "v 200 200 0",
                                         "x 4",     "f 2 1 3",   "x 0"};
  EXPECT_EQ(recode(late, box), (std::vector<std::string>{"v 0 0 0", "v 400 0 0", "v 0 400 0", "f 0 1 2", "v 200 200 0",
                                                         "x 3", "v 400 400 0", "f 2 1 4", "x 0"}));
}

TEST(StreamCode, InputItCannotCodeIsAClearError) {
  const BoundingBox box{{0, 0, 0}, {1, 1, 1}};
  StreamHeader header;
  header.source = "in.sma";
  std::vector<std::uint8_t> bytes;
  header.bounding_box = BoundingBox{{0, 0, 0}, {1, -1, 1}};
  EXPECT_EQ(test::error_of([&] {
              const auto encoder = open_stream_encoder(bytes);
              encoder->begin(header);
            }),
            "in.sma: the stream header's bounding box must be finite with min <= max");
  header.bounding_box = box;
  EXPECT_EQ(test::error_of([&] {
              const auto encoder = open_stream_encoder(bytes);
              test::replay({"v 0 0 0", "v 1 1 1", "f 0 1 2", "v 0 1 0"}, *encoder, header);
            }),
            "in.sma: element 2: streaming coder: the face references vertex 2, which is not read yet or already "
            "finalized (the streaming coder needs pre-order input)");
  EXPECT_EQ(test::error_of([&] {
              const auto encoder = open_stream_encoder(bytes);
              test::replay({"v 0 0 0", "v 2 1 1"}, *encoder, header);
            }),
            "in.sma: element 1: streaming coder: vertex 1 lies outside the header's bounding box (or is not finite)");
  EXPECT_EQ(test::error_of([&] {
              const auto encoder = open_stream_encoder(bytes);
              test::replay({"v 0 0 0", "v 1 1 1", "f 0 1"}, *encoder, header);
            }),
            "in.sma: element 2: streaming coder: a face of 2 corners (the streaming coder codes 3..65536)");
  StreamCodeOptions bad;
  bad.bits = 7;
  EXPECT_EQ(test::error_of([&] { open_stream_encoder(bytes, bad); }),
            "streaming coder: quantization bits must be 8..24 (or 0: lossless float32), not 7");
}

TEST(StreamCode, BitsPerVertexOnATriangleGridAreSmall) {
  // A coherent (row by row) triangle grid: connectivity mostly ADD and FILL with cache hits.
  const IndexedMesh mesh = generated_mesh(Shape::grid, 20000, true);
  StreamCodeStats stats;
  const std::vector<std::uint8_t> bytes = encode_indexed(mesh, {}, &stats);
  const double connectivity_bpv = stats.connectivity_bits / double(stats.vertices);
  EXPECT_LT(connectivity_bpv, 4.0) << "start " << stats.start << " add " << stats.add << " join " << stats.join
                                   << " fill " << stats.fill << " index " << stats.index_codes;
  EXPECT_GT(stats.add + stats.fill, 9 * stats.faces / 10);
}

}  // namespace
}  // namespace ps
