// The streaming decoder on damaged input: a file cut at every byte and every byte flipped
// ends in a ps::Error naming the file and a byte offset, after exactly the events of the
// blocks before the damage; random bytes after a valid header never crash.
#include <gtest/gtest.h>

#include <random>

#include "core/common/error.h"
#include "core/streamcode/container.h"
#include "tests/core/stream_test_util.h"
#include "tests/core/streamcode_test_support.h"

namespace ps {
namespace {

// A small file of several blocks: quantized with positions per block (mode 3) or per vertex
// (mode 1), or float (mode 2) at 12 bits or lossless.
std::vector<std::uint8_t> small_file(bool floating = false, unsigned bits = 16, bool block_positions = true) {
  const IndexedMesh mesh = test::generated_mesh(Shape::holes, 120);
  StreamCodeOptions options;
  options.faces_per_block = 16;
  options.floating = floating;
  options.bits = bits;
  options.block_positions = block_positions;
  return test::encode_indexed(mesh, options);
}

struct Attempt {
  std::vector<std::string> events;  // delivered before the error (no "end")
  std::string error;
};

Attempt decode_damaged(const std::vector<std::uint8_t>& bytes) {
  Attempt attempt;
  test::RecordingSink sink;
  attempt.error = test::error_of([&] { decode_stream_code(bytes, "cut.pss", sink); });
  attempt.events = sink.events;
  return attempt;
}

// The byte after each block (and after the header), from the intact file.
std::vector<std::uint64_t> block_ends(const std::vector<std::uint8_t>& bytes) {
  streamcode::BlockReader reader(bytes, "full.pss");
  std::vector<std::uint64_t> ends{reader.offset()};
  streamcode::Block block;
  while (reader.next(block)) ends.push_back(reader.offset());
  return ends;
}

class StreamCodeHostileModes : public ::testing::TestWithParam<int> {
 protected:
  std::vector<std::uint8_t> file() const {
    switch (GetParam()) {
      case 0: return small_file();
      case 1: return small_file(true, 12);
      case 2: return small_file(true, 0);
      default: return small_file(false, 16, false);
    }
  }
};

TEST_P(StreamCodeHostileModes, TruncationAtEveryByteDeliversEveryCompleteBlock) {
  const std::vector<std::uint8_t> bytes = file();
  test::RecordingSink full;
  decode_stream_code(bytes, "full.pss", full);
  const std::vector<std::uint64_t> ends = block_ends(bytes);
  ASSERT_GE(ends.size(), 6u);
  // Events delivered after each complete block.
  std::vector<std::size_t> delivered(ends.size());
  for (std::size_t b = 0; b < ends.size(); ++b) {
    const Attempt at_end = decode_damaged({bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(ends[b])});
    ASSERT_NE(at_end.error, "");
    delivered[b] = at_end.events.size();
    if (b > 0) {
      EXPECT_GT(delivered[b], delivered[b - 1]);
    }
  }
  EXPECT_EQ(delivered.back() + 1, full.events.size());  // everything but "end"
  for (std::size_t cut = 0; cut < bytes.size(); ++cut) {
    SCOPED_TRACE(cut);
    const Attempt attempt = decode_damaged({bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(cut)});
    ASSERT_NE(attempt.error, "") << "a cut file must not decode";
    EXPECT_EQ(attempt.error.rfind("cut.pss: byte ", 0), 0u) << attempt.error;
    std::size_t complete = 0;  // blocks entirely before the cut
    while (complete + 1 < ends.size() && ends[complete + 1] <= cut) ++complete;
    const std::size_t expected = cut < ends[0] ? 0 : delivered[complete];
    ASSERT_EQ(attempt.events.size(), expected) << attempt.error;
    for (std::size_t e = 0; e < attempt.events.size(); ++e) ASSERT_EQ(attempt.events[e], full.events[e]);
  }
}

TEST_P(StreamCodeHostileModes, EveryFlippedByteIsCaughtAtItsBlock) {
  const std::vector<std::uint8_t> bytes = file();
  test::RecordingSink full;
  decode_stream_code(bytes, "full.pss", full);
  const std::vector<std::uint64_t> ends = block_ends(bytes);
  for (std::size_t at = 0; at < bytes.size(); ++at) {
    for (const std::uint8_t mask : {std::uint8_t(0x01), std::uint8_t(0x80)}) {
      std::vector<std::uint8_t> damaged = bytes;
      damaged[at] ^= mask;
      const Attempt attempt = decode_damaged(damaged);
      ASSERT_NE(attempt.error, "") << "flipping byte " << at << " went unnoticed";
      // Everything before the damaged block was delivered, unchanged.
      std::size_t block = 0;  // the block (or end marker) holding the flipped byte
      while (block < ends.size() && ends[block] <= at) ++block;
      const std::uint64_t block_start = block > 0 ? ends[block - 1] : 0;
      EXPECT_NE(attempt.error.find("byte "), std::string::npos) << attempt.error;
      for (std::size_t e = 0; e < attempt.events.size(); ++e) ASSERT_EQ(attempt.events[e], full.events[e]);
      if (at >= ends[0]) {
        EXPECT_EQ(attempt.error.rfind("cut.pss: byte " + std::to_string(block_start) + ": ", 0), 0u)
            << "byte " << at << ": " << attempt.error;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Modes, StreamCodeHostileModes, ::testing::Values(0, 1, 2, 3), [](const auto& mode) {
  return std::string(mode.param == 0   ? "quantized_per_block"
                     : mode.param == 1 ? "float12"
                     : mode.param == 2 ? "lossless"
                                       : "quantized_per_vertex");
});

TEST(StreamCodeHostile, MessagesNameWhatIsWrong) {
  const std::vector<std::uint8_t> bytes = small_file();
  std::vector<std::uint8_t> copy = bytes;
  copy[0] = 'X';
  EXPECT_EQ(decode_damaged(copy).error, "cut.pss: byte 0: not a streaming-coded mesh (expected the magic PSSC)");
  copy = bytes;
  copy[4] = 9;
  EXPECT_EQ(decode_damaged(copy).error, "cut.pss: byte 4: unsupported streaming-coder version 9 (this build reads versions 2 to 6)");
  copy = bytes;
  copy[6] = 4;
  EXPECT_EQ(decode_damaged(copy).error,
            "cut.pss: byte 6: unknown position mode 4 (expected 1, quantized, 2, float, or 3, quantized per block)");
  copy = small_file(true, 12);
  copy[7] = 5;
  EXPECT_EQ(decode_damaged(copy).error, "cut.pss: byte 7: float precision bits must be 0 (lossless) or 8..24, not 5");
  copy = bytes;
  copy.push_back(0);
  EXPECT_EQ(decode_damaged(copy).error, "cut.pss: byte " + std::to_string(bytes.size()) + ": 1 bytes after the end marker");
  const std::vector<std::uint64_t> ends = block_ends(bytes);
  copy = bytes;
  copy[ends[1] + 9] ^= 0x10;  // inside the second block's coded bytes
  EXPECT_EQ(decode_damaged(copy).error.substr(0, 60),
            ("cut.pss: byte " + std::to_string(ends[1]) + ": damaged: the CRC-32 of the block at byte " +
             std::to_string(ends[1]))
                .substr(0, 60));
}

// Coded bytes that pass the CRC but were not written by the encoder: decoding must end in a
// ps::Error or a valid stream, never a crash.
TEST_P(StreamCodeHostileModes, RandomBlocksWithValidChecksumsNeverCrash) {
  const std::vector<std::uint8_t> bytes = file();
  const std::uint64_t header_end = block_ends(bytes)[0];
  std::mt19937_64 random(7);
  std::size_t errors = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<std::uint8_t> file(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(header_end));
    std::vector<std::uint8_t> stream(1 + random() % 200);
    for (auto& b : stream) b = static_cast<std::uint8_t>(random());
    streamcode::append_block(file, static_cast<std::uint32_t>(1 + random() % 300), stream);
    streamcode::append_end(file, 0, 0);
    test::DecodedStream kept;
    test::DecodedCollector sink(kept);
    StreamValidator validator(sink);
    if (!test::error_of([&] { decode_stream_code(file, "random.pss", validator); }).empty()) ++errors;
  }
  EXPECT_GT(errors, 250u);
}

}  // namespace
}  // namespace ps
