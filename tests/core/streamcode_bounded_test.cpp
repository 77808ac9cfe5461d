// The streaming coder's work is bounded by its input: a few hundred bytes never make the
// decoder loop, allocate or search for long (issue 8; each case was quadratic or unbounded
// before). Not timed: each test checks the exact result, and would take seconds to minutes
// if the bound were lost.
#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/streamcode/container.h"
#include "tests/core/golden_file.h"
#include "tests/core/stream_test_util.h"
#include "tests/core/streamcode_test_support.h"

namespace ps {
namespace {

// One triangle repeated: every copy adds three open half-edges at the same three vertices, so
// the fan's lists grow by one per face. Finding the half-edge a face runs against scanned them
// (30,000 faces in 286 bytes: 10^9 steps, and 100,000 in 515 bytes took 20 s to decode and
// 40 s to encode); the lists are indexed once long, and removal knows each edge's place.
IndexedMesh duplicated_triangle(std::uint32_t copies) {
  IndexedMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  for (std::uint32_t f = 0; f < copies; ++f) mesh.add_face(std::vector<IndexedMesh::Index>{0, 1, 2});
  return mesh;
}

TEST(StreamCodeBounded, ADuplicatedTriangleFanCodesAndDecodesEveryCopy) {
  const std::vector<std::uint8_t> encoded = test::encode_indexed(duplicated_triangle(30000));
  const std::vector<std::uint8_t> stored = test::golden_file("streamcode/duplicated_triangle_30000.pss", encoded);
  EXPECT_EQ(encoded, stored);
  const test::DecodedStream decoded = test::decode_all(stored, "duplicated_triangle_30000.pss");
  ASSERT_EQ(decoded.positions.size(), 3u);
  ASSERT_EQ(decoded.faces.size(), 30000u);
  for (const auto& face : decoded.faces) ASSERT_EQ(face, (std::vector<StreamIndex>{0, 1, 2}));
}

// Mixed orientations: copies against each other close half-edges, so the long lists lose
// entries from their middle and the index must follow every move.
TEST(StreamCodeBounded, AFanOfBothOrientationsRoundTrips) {
  IndexedMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  for (std::uint32_t f = 0; f < 3000; ++f) {
    const IndexedMesh::Index third = f % 7 == 3 ? 3 : 2;
    if (f % 3 == 2) mesh.add_face(std::vector<IndexedMesh::Index>{0, third, 1});
    else mesh.add_face(std::vector<IndexedMesh::Index>{0, 1, third});
  }
  const test::DecodedStream decoded = test::decode_all(test::encode_indexed(mesh));
  test::expect_same_stream(mesh, decoded, 1.0 / 65535);
}

// A face of the largest degree with distinct corners: its finalization flags, one per
// distinct corner, were found by a search per corner (2 x 10^9 steps for this face).
TEST(StreamCodeBounded, AFaceOfTheLargestDegreeRoundTrips) {
  IndexedMesh mesh;
  std::vector<IndexedMesh::Index> cycle;
  for (std::uint32_t i = 0; i < 65536; ++i) {
    mesh.positions.push_back({double(i % 256), double(i / 256), 0});
    cycle.push_back(i);
  }
  mesh.add_face(cycle);
  const test::DecodedStream decoded = test::decode_all(test::encode_indexed(mesh));
  // All corners new: no rotation, numbered in cycle order (expect_same_stream tries every
  // rotation, quadratic at this degree).
  ASSERT_EQ(decoded.faces.size(), 1u);
  ASSERT_EQ(decoded.faces[0].size(), cycle.size());
  ASSERT_EQ(decoded.positions.size(), cycle.size());
  const double step = test::grid_step(mesh, 16);
  for (std::uint32_t i = 0; i < 65536; ++i) {
    ASSERT_EQ(decoded.faces[0][i], i);
    for (int k = 0; k < 3; ++k) ASSERT_LE(std::abs(decoded.positions[i][k] - mesh.positions[i][k]), step / 2 + 1e-12);
  }
  EXPECT_EQ(decoded.finalized, cycle.size());  // each right after the face (its flags)
}

// A block's op count says how many ops to decode, but bytes past its end decode as zeros at no
// cost: a damaged count of 2^20 made the decoder invent ops until the positions' bound.
// Decoding stops at the first op past the real bytes.
// A file of the holes mesh whose first block claims 2^20 ops (its real ones are 16).
struct InflatedCount {
  std::vector<std::uint8_t> bytes, file;
  std::uint64_t header_end = 0;
  streamcode::Block block;
};
InflatedCount inflated_count(bool block_positions) {
  InflatedCount out;
  const IndexedMesh mesh = test::generated_mesh(Shape::holes, 120);
  StreamCodeOptions options;
  options.faces_per_block = 16;
  options.block_positions = block_positions;
  out.bytes = test::encode_indexed(mesh, options);
  streamcode::BlockReader reader(out.bytes, "full.pss");
  out.header_end = reader.offset();
  EXPECT_TRUE(reader.next(out.block));
  out.file.assign(out.bytes.begin(), out.bytes.begin() + static_cast<std::ptrdiff_t>(out.header_end));
  streamcode::append_block(out.file, streamcode::kMaxBlockOps, out.block.stream);
  streamcode::append_end(out.file, 0, 0);
  return out;
}

TEST(StreamCodeBounded, AnOpCountBeyondTheBlocksBytesStopsAtItsEnd) {
  const InflatedCount inflated = inflated_count(false);  // mode 1; mode 3 below
  test::RecordingSink sink;
  const std::string at = std::to_string(inflated.header_end);
  EXPECT_EQ(test::error_of([&] { decode_stream_code(inflated.file, "count.pss", sink); }),
            "count.pss: byte " + at + ": damaged: the block's 1048576 ops need more than its " +
                std::to_string(inflated.block.stream.size()) + " coded bytes in the block at byte " + at);
  // What the real 16 ops give (the end marker's counts then disagree), and at most one op more.
  std::vector<std::uint8_t> honest(inflated.bytes.begin(),
                                   inflated.bytes.begin() + static_cast<std::ptrdiff_t>(inflated.header_end));
  streamcode::append_block(honest, inflated.block.ops, inflated.block.stream);
  streamcode::append_end(honest, 0, 0);
  test::RecordingSink first;
  EXPECT_NE(test::error_of([&] { decode_stream_code(honest, "honest.pss", first); }), "");
  EXPECT_LE(sink.events.size(), first.events.size() + 8);
}

// Mode 3 holds a block's events until its positions are decoded after its ops: the same
// damaged count stops at the block with none of its events delivered.
TEST(StreamCodeBounded, AnOpCountBeyondTheBlocksBytesDeliversNothingOfItInModeThree) {
  const InflatedCount inflated = inflated_count(true);
  ASSERT_TRUE(streamcode::BlockReader(inflated.bytes, "full.pss").header().block_positions);
  test::RecordingSink sink;
  const std::string error = test::error_of([&] { decode_stream_code(inflated.file, "count.pss", sink); });
  EXPECT_EQ(error.rfind("count.pss: byte " + std::to_string(inflated.header_end) + ": damaged: ", 0), 0u) << error;
  EXPECT_EQ(sink.events, std::vector<std::string>{"begin"});
}

// Found by fuzz_pss (UBSan: NaN converted to an integer in the grid): finite corners whose
// extent overflows a double made the grid step infinite and every position NaN.
TEST(StreamCodeBounded, ABoxWhoseExtentOverflowsIsRefused) {
  streamcode::FileHeader header;
  header.box = BoundingBox{{-1e308, 0, 0}, {1e308, 1, 1}};
  std::vector<std::uint8_t> file = streamcode::header_bytes(header);
  streamcode::append_end(file, 0, 0);
  const std::vector<std::uint8_t> stored = test::golden_file("streamcode/damaged_box_extent.pss", file);
  EXPECT_EQ(file, stored);
  test::RecordingSink sink;
  EXPECT_EQ(test::error_of([&] { decode_stream_code(stored, "box.pss", sink); }),
            "box.pss: byte 8: the bounding box's extent must be finite (max - min overflows)");
  // The encoder refuses such a header too.
  StreamHeader input;
  input.source = "in.sma";
  input.bounding_box = header.box;
  std::vector<std::uint8_t> bytes;
  const auto encoder = open_stream_encoder(bytes);
  EXPECT_EQ(test::error_of([&] { encoder->begin(input); }),
            "in.sma: the stream header's bounding box's extent must be finite (max - min overflows)");
}

// Found by fuzz_pss too (the same UBSan report): a box of denormal size has a grid step of 0,
// and an empty axis then gives 0 / 0.
TEST(StreamCodeBounded, ABoxTooSmallForItsGridIsRefused) {
  streamcode::FileHeader header;
  header.box = BoundingBox{{0, 0, 0}, {1e-320, 0, 0}};
  std::vector<std::uint8_t> file = streamcode::header_bytes(header);
  streamcode::append_end(file, 0, 0);
  test::RecordingSink sink;
  EXPECT_EQ(test::error_of([&] { decode_stream_code(file, "tiny.pss", sink); }),
            "tiny.pss: byte 8: the bounding box is too small for its grid (the step underflows to 0)");
}

}  // namespace
}  // namespace ps
