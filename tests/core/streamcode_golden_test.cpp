// Golden files freeze the streaming coder's format: re-encoding gives the same bytes, and the
// stored files decode to the same stream (POLYSTREAM_REGENERATE_GOLDEN=1 rewrites them after
// an intended format change, which must also bump the version).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include "core/streamcode/container.h"
#include "tests/core/golden_file.h"
#include "tests/core/stream_test_util.h"
#include "tests/core/streamcode_test_support.h"

namespace ps {
namespace {

std::vector<std::uint8_t> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string golden(const std::string& name) { return std::string(POLYSTREAM_TEST_DATA) + "/streamcode/" + name; }

void check_golden(const std::string& name, const std::vector<std::uint8_t>& encoded) {
  const std::vector<std::uint8_t> golden = test::golden_file("streamcode/" + name, encoded);
  ASSERT_FALSE(golden.empty()) << "missing golden file " << name << " (POLYSTREAM_REGENERATE_GOLDEN=1 writes it)";
  EXPECT_EQ(encoded, golden) << "the bitstream changed: bump the version or keep decoding the old one";
}

// Triangles, a quad, a pentagon, an unused vertex finalized between faces, a late
// finalization, an unused vertex left at the end; the box gives a grid step of exactly 1.
const std::vector<std::string> kHandStream = {
    "v 0 0 0",   "v 100 0 0",   "v 0 100 0", "f 0 1 2",     "v 100 100 0", "f 2 1 3",   "x 1",
    "v 50 50 9", "x 4",         "v 0 200 5", "v 100 200 5", "f 2 3 6 5",   "x 2",       "v 200 0 0",
    "v 200 100 1", "v 300 50 2", "f 3 0 7 9 8", "x 7", "x 9", "x 0", "x 3", "v 7 7 7", "x 8"};

// Mode 1 (the default) and mode 3 (positions per block), each frozen in its golden file.
struct GoldenMode {
  const char* suffix;
  bool block_positions;
};
constexpr GoldenMode kQuantizedModes[] = {{"", false}, {"_mode3", true}};

TEST(StreamCodeGolden, HandMadeStreamDecodesToTheSameEvents) {
  for (const GoldenMode& mode : kQuantizedModes) {
  SCOPED_TRACE(mode.suffix);
  const std::string name = std::string("golden_hand") + mode.suffix + ".pss";
  StreamHeader header;
  header.source = "hand.sma";
  header.bounding_box = BoundingBox{{0, 0, 0}, {65535, 65535, 65535}};
  header.comments = {"golden"};
  StreamCodeOptions options;
  options.block_positions = mode.block_positions;
  std::vector<std::uint8_t> encoded;
  {
    const auto encoder = open_stream_encoder(encoded, options);
    test::replay(kHandStream, *encoder, header);
  }
  check_golden(name, encoded);
  test::RecordingSink decoded;
  decode_stream_code(read_bytes(golden(name)), name, decoded);
  EXPECT_EQ(decoded.header.comments, header.comments);
  // Renumbered in order of first use; flags follow their face in its cycle's order; the unused
  // vertex 4 is coded where it was finalized, input 8's late finalization after the flags, and
  // the unused, unfinalized input 10 at the end.
  EXPECT_EQ(decoded.events,
            (std::vector<std::string>{"begin", "v 0 0 0", "v 100 0 0", "v 0 100 0", "f 0 1 2", "v 100 100 0", "f 2 1 3",
                                      "x 1", "v 50 50 9", "x 4", "v 100 200 5", "v 0 200 5", "f 2 3 5 6", "x 2",
                                      "v 200 0 0", "v 300 50 2", "v 200 100 1", "f 3 0 7 8 9", "x 3", "x 0", "x 7",
                                      "x 8", "x 9", "v 7 7 7", "end"}))
      << ::testing::PrintToString(decoded.events);
  }
}

TEST(StreamCodeGolden, TorusDecodesFaceByFace) {
  const IndexedMesh mesh = test::generated_mesh(Shape::torus, 64);
  for (const GoldenMode& mode : kQuantizedModes) {
    SCOPED_TRACE(mode.suffix);
    const std::string name = std::string("golden_torus") + mode.suffix + ".pss";
    StreamCodeOptions options;
    options.faces_per_block = 20;
    options.block_positions = mode.block_positions;
    const std::vector<std::uint8_t> encoded = test::encode_indexed(mesh, options);
    check_golden(name, encoded);
    const test::DecodedStream decoded = test::decode_all(read_bytes(golden(name)));
    test::expect_same_stream(mesh, decoded, test::grid_step(mesh, 16));
  }
}

// An incoherent order (faces visited with a stride of 37): most corners are cache misses coded
// by active index, so the index widths and their contexts are frozen too (the torus above is
// coded almost entirely from the cache).
TEST(StreamCodeGolden, ShuffledTorusFreezesActiveIndices) {
  const IndexedMesh torus = test::generated_mesh(Shape::torus, 64);
  IndexedMesh shuffled;
  shuffled.positions = torus.positions;
  const std::size_t faces = torus.face_count();
  ASSERT_NE(faces % 37, 0u);
  for (std::size_t i = 0; i < faces; ++i) shuffled.add_face(torus.face((i * 37) % faces));
  for (const GoldenMode& mode : kQuantizedModes) {
    SCOPED_TRACE(mode.suffix);
    const std::string name = std::string("golden_torus_shuffled") + mode.suffix + ".pss";
    StreamCodeOptions options;
    options.block_positions = mode.block_positions;
    StreamCodeStats stats;
    const std::vector<std::uint8_t> encoded = test::encode_indexed(shuffled, options, &stats);
    EXPECT_GT(stats.index_codes, faces / 4);
    check_golden(name, encoded);
    const test::DecodedStream decoded = test::decode_all(read_bytes(golden(name)));
    test::expect_same_stream(shuffled, decoded, test::grid_step(shuffled, 16));
  }
}

// Mode 2 (no header box): the hand stream at 12 bits relative to the running box, and the torus
// lossless (float32 bit-exact).
TEST(StreamCodeGolden, BoxlessFloatModeDecodesToTheSameEvents) {
  StreamHeader header;
  header.source = "hand.sma";
  std::vector<std::uint8_t> encoded;
  {
    StreamCodeOptions options;
    options.bits = 12;
    const auto encoder = open_stream_encoder(encoded, options);
    test::replay(kHandStream, *encoder, header);
  }
  check_golden("golden_hand_float.pss", encoded);
  test::RecordingSink decoded;
  decode_stream_code(read_bytes(golden("golden_hand_float.pss")),
                     "golden_hand_float.pss", decoded);
  // The first vertices are exact (the running box is still empty or small); the later ones on
  // steps of 2^(floor(log2 300) + 1 - 12) = 1/8 at most, here exact too (integers).
  EXPECT_EQ(decoded.events,
            (std::vector<std::string>{"begin", "v 0 0 0", "v 100 0 0", "v 0 100 0", "f 0 1 2", "v 100 100 0", "f 2 1 3",
                                      "x 1", "v 50 50 9", "x 4", "v 100 200 5", "v 0 200 5", "f 2 3 5 6", "x 2",
                                      "v 200 0 0", "v 300 50 2", "v 200 100 1", "f 3 0 7 8 9", "x 3", "x 0", "x 7",
                                      "x 8", "x 9", "v 7 7 7", "end"}))
      << ::testing::PrintToString(decoded.events);
}

TEST(StreamCodeGolden, LosslessTorusDecodesBitExact) {
  IndexedMesh mesh = test::generated_mesh(Shape::torus, 64);
  for (auto& p : mesh.positions)
    for (double& x : p) x = static_cast<float>(x * 3.7 - 1000.25);
  StreamCodeOptions options;
  options.bits = 0;
  options.faces_per_block = 20;
  const std::vector<std::uint8_t> encoded = test::encode_indexed(mesh, options);
  check_golden("golden_torus_lossless.pss", encoded);
  const test::DecodedStream decoded =
      test::decode_all(read_bytes(golden("golden_torus_lossless.pss")));
  test::expect_same_stream(mesh, decoded, 0);
}

// Older format versions still decode to the same events: version 5 (positions at each vertex,
// mode 1), version 4 (before the normal axis), version 3 (the narrower op and edge contexts)
// and version 2 (also activation-order indices, before move to front).
TEST(StreamCodeGolden, OlderVersionsStillDecode) {
  test::RecordingSink v2, v3, v4, v5, v6;
  decode_stream_code(read_bytes(golden("golden_hand_v2.pss")), "v2.pss", v2);
  decode_stream_code(read_bytes(golden("golden_hand_v3.pss")), "v3.pss", v3);
  decode_stream_code(read_bytes(golden("golden_hand_v4.pss")), "v4.pss", v4);
  decode_stream_code(read_bytes(golden("golden_hand_v5.pss")), "v5.pss", v5);
  decode_stream_code(read_bytes(golden("golden_hand_mode3.pss")), "v6.pss", v6);
  EXPECT_EQ(v2.events, v6.events);
  EXPECT_EQ(v3.events, v6.events);
  EXPECT_EQ(v4.events, v6.events);
  EXPECT_EQ(v5.events, v6.events);
  const IndexedMesh mesh = test::generated_mesh(Shape::torus, 64);
  for (const char* old : {"golden_torus_v2.pss", "golden_torus_v3.pss", "golden_torus_v4.pss", "golden_torus_v5.pss"}) {
    SCOPED_TRACE(old);
    const test::DecodedStream decoded = test::decode_all(read_bytes(golden(old)));
    test::expect_same_stream(mesh, decoded, test::grid_step(mesh, 16));
  }
}

// Version 6 is what the current encoder writes; in mode 3 (positions at each block's end) the
// hand stream and the torus differ from their version-5 bytes (the version, the mode and the
// coded streams), so the mode-3 goldens above freeze mode 3 and not a copy of version 5.
TEST(StreamCodeGolden, CurrentVersionIsSixAndModeThreeDiffersFromFive) {
  for (const std::string name : {"golden_hand", "golden_torus"}) {
    SCOPED_TRACE(name);
    const std::vector<std::uint8_t> mode1 = read_bytes(golden(name + ".pss"));
    ASSERT_GE(mode1.size(), 7u);
    EXPECT_EQ(mode1[4] | mode1[5] << 8, 6);
    EXPECT_EQ(mode1[6], 1);
    const std::vector<std::uint8_t> v6 = read_bytes(golden(name + "_mode3.pss")), v5 = read_bytes(golden(name + "_v5.pss"));
    ASSERT_GE(v6.size(), 7u);
    ASSERT_GE(v5.size(), 7u);
    EXPECT_EQ(v6[4] | v6[5] << 8, 6);
    EXPECT_EQ(v6[6], 3);
    EXPECT_EQ(v5[4] | v5[5] << 8, 5);
    EXPECT_EQ(v5[6], 1);
    EXPECT_FALSE(std::equal(v6.begin() + 7, v6.end(), v5.begin() + 7, v5.end()));
  }
}

// Mode 1 (positions at each vertex, StreamCodeOptions::block_positions = false) is still
// coded exactly as version 5 coded it: the same blocks byte for byte, only the header's
// version and CRC differ.
TEST(StreamCodeGolden, ModeOneIsCodedAsInVersionFive) {
  const IndexedMesh mesh = test::generated_mesh(Shape::torus, 64);
  StreamCodeOptions options;
  options.faces_per_block = 20;
  options.block_positions = false;
  const std::vector<std::uint8_t> encoded = test::encode_indexed(mesh, options);
  const std::vector<std::uint8_t> v5 = read_bytes(golden("golden_torus_v5.pss"));
  ASSERT_EQ(encoded.size(), v5.size());
  std::vector<std::size_t> differing;
  for (std::size_t i = 0; i < v5.size(); ++i)
    if (encoded[i] != v5[i]) differing.push_back(i);
  ASSERT_FALSE(differing.empty());
  EXPECT_EQ(differing.front(), 4u);  // the version's low byte
  const streamcode::BlockReader reader(v5, "v5");
  EXPECT_LT(differing.back(), reader.offset()) << "a difference after the header";
}

}  // namespace
}  // namespace ps
