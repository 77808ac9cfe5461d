// End-to-end tests of encode --coder stream and decode of its files.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_runner.h"

namespace ps::test {
namespace {

TEST(CliStreamCode, EncodesAnyInputAndDecodesToAnyFormat) {
  TempDir dir;
  const std::string mesh = dir.path("mesh.ply");
  ASSERT_EQ(run_polystream({"generate", "holes", mesh, "--faces", "600"}).exit_code, 0);
  ASSERT_EQ(run_polystream({"convert", mesh, dir.path("mesh.sma")}).exit_code, 0);
  ASSERT_EQ(run_polystream({"convert", mesh, dir.path("mesh.smb")}).exit_code, 0);
  for (const char* input : {"mesh.ply", "mesh.sma", "mesh.smb"}) {
    SCOPED_TRACE(input);
    const std::string coded = dir.path(std::string(input) + ".pss");
    const CommandResult encoded =
        run_polystream({"encode", dir.path(input), coded, "--coder", "stream", "--bits", "16", "--json"});
    ASSERT_EQ(encoded.exit_code, 0) << encoded.err;
    const auto report = nlohmann::json::parse(encoded.out);
    for (const char* key : {"coder", "vertices", "faces", "connectivity_bits", "geometry_bits", "total_bytes",
                            "bpv_connectivity", "bpv_total", "encode_seconds", "width", "blocks"})
      EXPECT_TRUE(report.contains(key)) << key;
    EXPECT_EQ(report["coder"], "stream");
    EXPECT_EQ(report["faces"], 600);
    EXPECT_EQ(report["bits"], 16);
    for (const char* output : {"back.obj", "back.sma", "back.smb"}) {
      SCOPED_TRACE(output);
      const CommandResult back = run_polystream({"decode", coded, dir.path(output)});
      ASSERT_EQ(back.exit_code, 0) << back.err;
      // Half a step at 16 bits over the sphere's box (longest side at most 2) is below 1.53e-5.
      const CommandResult same = run_polystream({"compare", mesh, dir.path(output), "--tolerance", "1.6e-5"});
      EXPECT_EQ(same.exit_code, 0) << same.out;
    }
  }
}

// A 0-based OBJ (a face before the first index 0, which proves it) through the two-pass
// streaming path: metrics, conversion to SMA and the streaming coder read it as the in-core
// reader does, with its warning.
TEST(CliStreamCode, AZeroBasedObjStreamsLikeItReadsInCore) {
  TempDir dir;
  const std::string mesh = dir.path("zero.obj");
  write_file(mesh, "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 3 2 0\nf 0 2 1\n");
  const std::string warning = "warning: indices are 0-based (index 0 at line 6); read as 0-based";
  const CommandResult metrics = run_polystream({"metrics", mesh, "--json"});
  ASSERT_EQ(metrics.exit_code, 0) << metrics.err;
  EXPECT_NE(metrics.err.find(warning), std::string::npos) << metrics.err;
  const auto report = nlohmann::json::parse(metrics.out);
  EXPECT_EQ(report["vertices"], 4);
  EXPECT_EQ(report["faces"], 3);
  ASSERT_EQ(run_polystream({"convert", mesh, dir.path("zero.sma")}).exit_code, 0);
  const CommandResult sma = run_polystream({"compare", mesh, dir.path("zero.sma")});
  EXPECT_EQ(sma.exit_code, 0) << sma.out << sma.err;
  const CommandResult encoded = run_polystream({"encode", mesh, dir.path("zero.pss"), "--coder", "stream"});
  ASSERT_EQ(encoded.exit_code, 0) << encoded.err;
  EXPECT_NE(encoded.err.find(warning), std::string::npos) << encoded.err;
  ASSERT_EQ(run_polystream({"decode", dir.path("zero.pss"), dir.path("back.obj")}).exit_code, 0);
  const CommandResult same = run_polystream({"compare", mesh, dir.path("back.obj"), "--tolerance", "1e-3"});
  EXPECT_EQ(same.exit_code, 0) << same.out << same.err;
}

// --block-positions writes mode 3 (positions at each block's end) instead of mode 1 (at each
// vertex): the same mesh back, a smaller file; the other coders refuse the flag.
TEST(CliStreamCode, BlockPositionsCodePositionsAtEachBlocksEnd) {
  TempDir dir;
  const std::string mesh = dir.path("mesh.ply");
  ASSERT_EQ(run_polystream({"generate", "vdb-sphere", mesh, "--faces", "3000"}).exit_code, 0);
  const std::string per_block = dir.path("block.pss"), per_vertex = dir.path("vertex.pss");
  const CommandResult block =
      run_polystream({"encode", mesh, per_block, "--coder", "stream", "--bits", "16", "--block-positions", "--json"});
  ASSERT_EQ(block.exit_code, 0) << block.err;
  EXPECT_EQ(nlohmann::json::parse(block.out)["position_mode"], 3);
  const CommandResult vertex = run_polystream({"encode", mesh, per_vertex, "--coder", "stream", "--bits", "16", "--json"});
  ASSERT_EQ(vertex.exit_code, 0) << vertex.err;
  EXPECT_EQ(nlohmann::json::parse(vertex.out)["position_mode"], 1);
  const std::string block_bytes = read_file(per_block), vertex_bytes = read_file(per_vertex);
  ASSERT_GT(block_bytes.size(), 7u);
  ASSERT_GT(vertex_bytes.size(), 7u);
  EXPECT_EQ(block_bytes[6], 3);   // the position mode byte
  EXPECT_EQ(vertex_bytes[6], 1);
  EXPECT_LT(block_bytes.size(), vertex_bytes.size());
  for (const std::string& coded : {per_block, per_vertex}) {
    ASSERT_EQ(run_polystream({"decode", coded, dir.path("back.obj")}).exit_code, 0);
    const CommandResult same = run_polystream({"compare", mesh, dir.path("back.obj"), "--tolerance", "1.6e-5"});
    EXPECT_EQ(same.exit_code, 0) << same.out;
  }
  const CommandResult degree = run_polystream({"encode", mesh, dir.path("d.psc"), "--block-positions"});
  EXPECT_NE(degree.exit_code, 0);
  EXPECT_NE(degree.err.find("--block-positions: only with --coder stream"), std::string::npos) << degree.err;
}

TEST(CliStreamCode, ADamagedFileIsAnErrorWithItsByteOffsetAndNoOutput) {
  TempDir dir;
  const std::string mesh = dir.path("mesh.obj");
  ASSERT_EQ(run_polystream({"generate", "torus", mesh, "--faces", "400"}).exit_code, 0);
  const std::string coded = dir.path("mesh.pss");
  ASSERT_EQ(run_polystream({"encode", mesh, coded, "--coder", "stream"}).exit_code, 0);
  std::string bytes = read_file(coded);
  bytes.resize(bytes.size() - 30);
  write_file(dir.path("cut.pss"), bytes);
  const CommandResult cut = run_polystream({"decode", dir.path("cut.pss"), dir.path("back.sma")});
  EXPECT_EQ(cut.exit_code, 1);
  EXPECT_NE(cut.err.find(dir.path("cut.pss") + ": byte "), std::string::npos) << cut.err;
  EXPECT_NE(cut.err.find("truncated"), std::string::npos) << cut.err;
  EXPECT_TRUE(read_file(dir.path("back.sma")).empty());  // nothing half-written
  // --lossless is the bounding-box-less float coding at 0 bits; --keep-order has no meaning here.
  const CommandResult lossless = run_polystream({"encode", mesh, dir.path("x.pss"), "--coder", "stream", "--lossless"});
  EXPECT_EQ(lossless.exit_code, 0) << lossless.err;
  const CommandResult keep = run_polystream({"encode", mesh, dir.path("y.pss"), "--coder", "stream", "--keep-order"});
  EXPECT_EQ(keep.exit_code, 1);
  EXPECT_NE(keep.err.find("the streaming coder keeps the face order"), std::string::npos) << keep.err;
}

TEST(CliStreamCode, OtherCommandsReadStreamCodedFilesAsStreams) {
  TempDir dir;
  const std::string mesh = dir.path("mesh.obj");
  ASSERT_EQ(run_polystream({"generate", "grid", mesh, "--faces", "300"}).exit_code, 0);
  const std::string coded = dir.path("mesh.pss");
  ASSERT_EQ(run_polystream({"encode", mesh, coded, "--coder", "stream"}).exit_code, 0);
  const CommandResult metrics = run_polystream({"metrics", coded, "--json"});
  ASSERT_EQ(metrics.exit_code, 0) << metrics.err;
  const auto report = nlohmann::json::parse(metrics.out);
  EXPECT_EQ(report["faces"], 300);
  EXPECT_EQ(report["order"], "pre");
  EXPECT_EQ(report["compact"], true);
  // A grid of spacing 1/18 over [0,1]: half a step at 12 bits is 1.23e-4.
  EXPECT_EQ(run_polystream({"compare", mesh, coded, "--tolerance", "1.3e-4"}).exit_code, 0);
}

}  // namespace
}  // namespace ps::test
