// End to end: an indexed file -> out-of-core reorder -> the streaming coder's .pss, in one run
// (reorder --out-of-core ... OUT.pss --bits B), read back by decode and metrics; and the
// progress line of the long commands (--progress on stderr, --json stdout untouched, --quiet).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/cli/cli_runner.h"

namespace ps::test {
namespace {

class CliOutOfCore : public ::testing::Test {
 protected:
  void SetUp() override {
    // A sphere with 4 holes (its border loops exercise the coder's START/JOIN cases), as PLY.
    ASSERT_EQ(run_polystream({"generate", "holes", mesh_, "--faces", "3000", "--holes", "4", "--seed", "3"}).exit_code, 0);
    std::filesystem::create_directories(temp_);
  }
  TempDir dir_;
  const std::string mesh_ = dir_.path("holes.ply");
  const std::string temp_ = dir_.path("scratch");
};

// Half a grid step at 16 bits over the sphere's box (longest side at most 2.4 with the seeded
// displacement) is below 1.9e-5.
constexpr const char* kHalfStep16 = "1.9e-5";

TEST_F(CliOutOfCore, ReorderWritesTheStreamingCoderFileDirectly) {
  for (const char* method : {"hilbert", "bfs"}) {
    SCOPED_TRACE(method);
    const std::string smb = dir_.path("ooc.smb"), pss = dir_.path("ooc.pss"), in_core = dir_.path("in.pss");
    ASSERT_EQ(run_polystream({"reorder", mesh_, smb, "--method", method, "--out-of-core", "--memory", "1M",
                              "--temp-dir", temp_})
                  .exit_code,
              0);
    const CommandResult coded = run_polystream({"reorder", mesh_, pss, "--method", method, "--out-of-core", "--bits",
                                                "16", "--memory", "1M", "--temp-dir", temp_, "--json"});
    ASSERT_EQ(coded.exit_code, 0) << coded.err;
    EXPECT_TRUE(std::filesystem::is_empty(temp_));  // no intermediate stream file, nothing left
    const auto report = nlohmann::json::parse(coded.out);
    EXPECT_EQ(report["out_of_core"], true);
    EXPECT_EQ(report["faces"], 3000);
    EXPECT_EQ(report["coded"]["coder"], "stream");
    EXPECT_EQ(report["coded"]["bits"], 16);
    EXPECT_EQ(report["coded"]["faces"], 3000);
    EXPECT_EQ(report["coded"]["vertices"], report["vertices"]);
    EXPECT_EQ(report["coded"]["total_bytes"], std::filesystem::file_size(pss));
    ASSERT_TRUE(report["phases"].is_array());
    EXPECT_EQ(report["phases"].front()["phase"], "reading");
    EXPECT_EQ(report["phases"].back()["phase"], "writing");
    EXPECT_EQ(read_file(pss).substr(0, 4), "PSSC");

    // The in-core reorder into .pss codes the same stream: the same bytes.
    const CommandResult in = run_polystream({"reorder", mesh_, in_core, "--method", method, "--bits", "16"});
    ASSERT_EQ(in.exit_code, 0) << in.err;
    EXPECT_EQ(read_file(in_core), read_file(pss));

    // decode and metrics read it: the reordered mesh up to quantization, in the same layout.
    const std::string back = dir_.path("back.smb");
    const CommandResult decoded = run_polystream({"decode", pss, back});
    ASSERT_EQ(decoded.exit_code, 0) << decoded.err;
    const CommandResult same = run_polystream({"compare", smb, back, "--tolerance", kHalfStep16});
    EXPECT_EQ(same.exit_code, 0) << same.out << same.err;
    const CommandResult original = run_polystream({"compare", mesh_, back, "--tolerance", kHalfStep16});
    EXPECT_EQ(original.exit_code, 0) << original.out << original.err;
    const CommandResult too_tight = run_polystream({"compare", smb, back, "--tolerance", "1e-9"});
    EXPECT_EQ(too_tight.exit_code, 1) << "quantization should show at 1e-9";
    const auto coded_metrics = nlohmann::json::parse(run_polystream({"metrics", pss, "--json"}).out);
    const auto stream_metrics = nlohmann::json::parse(run_polystream({"metrics", smb, "--json"}).out);
    for (const char* key : {"vertices", "faces", "width", "front_span", "vertex_span_max", "triangle_span_max", "skips"})
      EXPECT_EQ(coded_metrics[key], stream_metrics[key]) << key;
    EXPECT_EQ(coded_metrics["faces"], 3000);
  }
}

TEST_F(CliOutOfCore, BitsDefaultTo16AndBelongToPssOutputsOnly) {
  const std::string pss = dir_.path("default.pss");
  const CommandResult coded =
      run_polystream({"reorder", mesh_, pss, "--method", "morton", "--out-of-core", "--no-metrics", "--no-before", "--json"});
  ASSERT_EQ(coded.exit_code, 0) << coded.err;
  const auto report = nlohmann::json::parse(coded.out);
  EXPECT_EQ(report["coded"]["bits"], 16);
  EXPECT_TRUE(report["before"].is_null());
  EXPECT_TRUE(report["after"]["width"].is_null());

  auto fails = [&](std::vector<std::string> arguments, const std::string& message) {
    const CommandResult result = run_polystream(arguments);
    EXPECT_EQ(result.exit_code, 1) << arguments[2];
    EXPECT_NE(result.err.find(message), std::string::npos) << result.err;
    EXPECT_FALSE(std::filesystem::exists(arguments[2])) << arguments[2];
  };
  const std::string smb = dir_.path("x.smb");
  fails({"reorder", mesh_, smb, "--method", "hilbert", "--out-of-core", "--bits", "12"},
        "--bits: only a .pss output (the streaming coder) is quantized; " + smb + " is written with exact positions");
  fails({"reorder", mesh_, dir_.path("x.obj"), "--method", "hilbert", "--bits", "12"}, "--bits: only a .pss output");
  fails({"reorder", mesh_, dir_.path("x.pss"), "--method", "hilbert", "--out-of-core", "--bits", "30"}, "--bits");
  fails({"reorder", mesh_, dir_.path("x.ply"), "--method", "hilbert", "--out-of-core"},
        "expected .smb or .sma, or .pss (the streaming coder)");
  fails({"reorder", mesh_, dir_.path("x.pss"), "--method", "spectral", "--out-of-core"},
        "supports the methods axis, morton, hilbert and bfs, not spectral");
  fails({"reorder", mesh_, dir_.path("x.pss"), "--method", "hilbert", "--no-before"}, "--no-before: only with --out-of-core");
  // Bad input: an error naming the file and element, and no half-written .pss.
  const std::string line = dir_.path("line.obj");
  write_file(line, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2\n");
  fails({"reorder", line, dir_.path("line.pss"), "--method", "hilbert", "--out-of-core", "--temp-dir", temp_},
        line + ": line 5: a face needs at least 3 vertices, found 2");
  EXPECT_TRUE(std::filesystem::is_empty(temp_));
  for (const auto& entry : std::filesystem::directory_iterator(dir_.dir()))
    EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos) << entry.path();
}

// encode --coder stream --out-of-core runs the same passes with the file's own face order: the
// file the in-core two-pass interleaving codes, byte for byte.
TEST_F(CliOutOfCore, EncodeOutOfCoreKeepsTheFileOrderAndCodesTheSameBytes) {
  const std::string in_core = dir_.path("in.pss"), ooc = dir_.path("ooc.pss");
  ASSERT_EQ(run_polystream({"encode", mesh_, in_core, "--coder", "stream", "--bits", "14"}).exit_code, 0);
  const CommandResult coded = run_polystream({"encode", mesh_, ooc, "--coder", "stream", "--bits", "14", "--out-of-core",
                                              "--memory", "1M", "--temp-dir", temp_, "--json"});
  ASSERT_EQ(coded.exit_code, 0) << coded.err;
  EXPECT_EQ(nlohmann::json::parse(coded.out)["faces"], 3000);
  EXPECT_EQ(read_file(ooc), read_file(in_core));
  EXPECT_TRUE(std::filesystem::is_empty(temp_));
  const CommandResult degree = run_polystream({"encode", mesh_, dir_.path("x.psc"), "--out-of-core"});
  EXPECT_EQ(degree.exit_code, 1);
  EXPECT_NE(degree.err.find("--out-of-core: only with --coder stream"), std::string::npos) << degree.err;
}

// Counts the occurrences of `needle` in `text`.
std::size_t count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

TEST_F(CliOutOfCore, ProgressGoesToStderrAndLeavesJsonParseable) {
  const std::string pss = dir_.path("p.pss");
  const CommandResult shown = run_polystream(
      {"reorder", mesh_, pss, "--method", "hilbert", "--out-of-core", "--progress", "--json", "--temp-dir", temp_});
  ASSERT_EQ(shown.exit_code, 0) << shown.err;
  EXPECT_TRUE(nlohmann::json::accept(shown.out)) << shown.out;
  EXPECT_EQ(shown.out.find('\r'), std::string::npos);
  // Each phase ends on a line of its own at 100%, in the order they ran.
  std::size_t at = 0;
  for (const char* phase : {"\rreading: 100.0% of ", "\rcentroids: 100.0% of ", "\rsorting faces: 100.0% of 3000",
                            "\rinput order: writing: 100.0% of 3000", "\rwriting: 100.0% of 3000"}) {
    at = shown.err.find(phase, at);
    EXPECT_NE(at, std::string::npos) << phase << " in " << shown.err;
  }
  EXPECT_EQ(count(shown.err, "\rwriting: 100.0% of 3000, "), 1u) << shown.err;
  EXPECT_EQ(shown.err.back(), '\n');

  // Not a terminal (the test's pipe) and no --progress: nothing; --quiet: nothing either.
  const CommandResult hidden = run_polystream({"reorder", mesh_, pss, "--method", "hilbert", "--out-of-core"});
  ASSERT_EQ(hidden.exit_code, 0) << hidden.err;
  EXPECT_TRUE(hidden.err.empty()) << hidden.err;
  const CommandResult quiet = run_polystream({"reorder", mesh_, pss, "--method", "hilbert", "--out-of-core", "--quiet"});
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_TRUE(quiet.err.empty()) << quiet.err;
  const CommandResult both =
      run_polystream({"reorder", mesh_, pss, "--method", "hilbert", "--out-of-core", "--quiet", "--progress"});
  EXPECT_EQ(both.exit_code, 1);
  EXPECT_NE(both.err.find("excludes"), std::string::npos) << both.err;

  // The streaming coder's encode and decode, and convert.
  const CommandResult encoded =
      run_polystream({"encode", mesh_, dir_.path("e.pss"), "--coder", "stream", "--progress", "--json"});
  ASSERT_EQ(encoded.exit_code, 0) << encoded.err;
  EXPECT_TRUE(nlohmann::json::accept(encoded.out)) << encoded.out;
  EXPECT_NE(encoded.err.find("\rreading (pass 1 of 2): 100.0% of "), std::string::npos) << encoded.err;
  EXPECT_NE(encoded.err.find("\rstreaming (pass 2 of 2): 100.0% of "), std::string::npos) << encoded.err;
  const CommandResult decoded = run_polystream({"decode", pss, dir_.path("d.smb"), "--progress"});
  ASSERT_EQ(decoded.exit_code, 0) << decoded.err;
  EXPECT_NE(decoded.err.find("\rdecoding: 100.0% of 3000, "), std::string::npos) << decoded.err;
  const CommandResult converted = run_polystream({"convert", dir_.path("d.smb"), dir_.path("c.obj"), "--progress"});
  ASSERT_EQ(converted.exit_code, 0) << converted.err;
  EXPECT_NE(converted.err.find("\rreading: 100.0% of 3000, "), std::string::npos) << converted.err;
  EXPECT_NE(converted.err.find("\rwriting: 100.0% of "), std::string::npos) << converted.err;
}

}  // namespace
}  // namespace ps::test
