// Mode 3 (format version 6, core/streamcode/block_geometry.h): each block's new positions are
// coded at the block's end. On the same grid as mode 1 it must decode to exactly the same
// stream, for any block size (small blocks make most matched edges reach into earlier
// blocks), and cost fewer bits where faces give a vertex more than one parallelogram.
#include <gtest/gtest.h>

#include "core/streamcode/container.h"
#include "tests/core/stream_test_util.h"
#include "tests/core/streamcode_test_support.h"

namespace ps {
namespace {

struct Case {
  const char* name;
  Shape shape;
  std::uint64_t faces;
  bool triangles;
};

class StreamCodeBlockPositions : public ::testing::TestWithParam<Case> {};

std::vector<std::uint8_t> encode(const IndexedMesh& mesh, bool block_positions, std::uint32_t faces_per_block,
                                 StreamCodeStats* stats = nullptr) {
  StreamCodeOptions options;
  options.block_positions = block_positions;
  options.faces_per_block = faces_per_block;
  return test::encode_indexed(mesh, options, stats);
}

TEST_P(StreamCodeBlockPositions, DecodesToModeOnesStreamAtEveryBlockSize) {
  const IndexedMesh mesh = test::generated_mesh(GetParam().shape, GetParam().faces, GetParam().triangles);
  const test::DecodedStream per_vertex = test::decode_all(encode(mesh, false, 8192));
  test::expect_same_stream(mesh, per_vertex, test::grid_step(mesh, 16));
  for (const std::uint32_t per_block : {1u, 7u, 64u, 8192u}) {
    SCOPED_TRACE(per_block);
    const std::vector<std::uint8_t> bytes = encode(mesh, true, per_block);
    ASSERT_TRUE(streamcode::BlockReader(bytes, "mode3").header().block_positions);
    const test::DecodedStream per_block_positions = test::decode_all(bytes);
    // The same grid: the same decoded positions, bit for bit, and the same faces.
    EXPECT_EQ(per_block_positions.positions, per_vertex.positions);
    EXPECT_EQ(per_block_positions.faces, per_vertex.faces);
    EXPECT_EQ(per_block_positions.finalized, per_vertex.finalized);
  }
}

INSTANTIATE_TEST_SUITE_P(Shapes, StreamCodeBlockPositions,
                         ::testing::Values(Case{"torus", Shape::torus, 800, false},
                                           Case{"torus_triangles", Shape::torus, 800, true},
                                           Case{"holes", Shape::holes, 600, false},
                                           Case{"nonmanifold", Shape::nonmanifold, 400, false},
                                           Case{"random_poly", Shape::random_poly, 300, false},
                                           Case{"vdb_sphere", Shape::vdb_sphere, 1500, false}),
                         [](const auto& test_case) { return std::string(test_case.param.name); });

// A strip-like triangle order gives each new vertex its ADD face's parallelogram at once and
// its FILL face's later in the block: mode 3 averages (or selects) them.
TEST(StreamCodeBlockPositions, CostsLessGeometryThanModeOne) {
  for (const bool triangles : {false, true}) {
    SCOPED_TRACE(triangles);
    const IndexedMesh mesh = test::generated_mesh(Shape::vdb_sphere, 6000, triangles);
    StreamCodeStats per_vertex, per_block;
    encode(mesh, false, 8192, &per_vertex);
    encode(mesh, true, 8192, &per_block);
    EXPECT_NEAR(per_block.connectivity_bits, per_vertex.connectivity_bits, 1e-6 * per_vertex.connectivity_bits + 64);
    EXPECT_LT(per_block.geometry_bits, 0.97 * per_vertex.geometry_bits);
    EXPECT_LT(per_block.bytes, per_vertex.bytes);
  }
}

// Positions in no face (LONE ops) wait for their block's end too and come back in place.
TEST(StreamCodeBlockPositions, LoneVerticesKeepTheirPlace) {
  const std::vector<std::string> stream = {"v 0 0 0", "v 10 0 0", "v 0 10 0", "v 5 5 5", "x 3",    "f 0 1 2",
                                           "v 10 10 0", "f 2 1 4", "v 1 2 3", "x 5",    "x 0",    "v 9 9 9"};
  StreamHeader header;
  header.source = "lone.sma";
  header.bounding_box = BoundingBox{{0, 0, 0}, {65535, 65535, 65535}};
  for (const std::uint32_t per_block : {1u, 2u, 100u}) {
    SCOPED_TRACE(per_block);
    StreamCodeOptions options;
    options.faces_per_block = per_block;
    std::vector<std::uint8_t> bytes;
    {
      const auto encoder = open_stream_encoder(bytes, options);
      test::replay(stream, *encoder, header);
    }
    test::RecordingSink decoded;
    decode_stream_code(bytes, "lone.pss", decoded);
    EXPECT_EQ(decoded.events, (std::vector<std::string>{"begin", "v 5 5 5", "x 0", "v 0 0 0", "v 10 0 0", "v 0 10 0",
                                                        "f 1 2 3", "v 10 10 0", "f 3 2 4", "v 1 2 3", "x 5", "x 1",
                                                        "v 9 9 9", "end"}))
        << ::testing::PrintToString(decoded.events);
  }
}

}  // namespace
}  // namespace ps
