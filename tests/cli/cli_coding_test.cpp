// End-to-end tests of encode, decode and trace.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "tests/cli/cli_runner.h"

namespace ps::test {
namespace {

TEST(CliCoding, EveryCoderRoundTripsAGeneratedMeshToTheSameMesh) {
  TempDir dir;
  const std::string mesh = dir.path("mesh.obj");
  ASSERT_EQ(run_polystream({"generate", "random-poly", mesh, "--faces", "300", "--seed", "7"}).exit_code, 0);
  for (const char* coder : {"degree", "facefixer", "facefixer-reverse", "facefixer-grids", "edgebreaker"}) {
    SCOPED_TRACE(coder);
    const std::string coded = dir.path(std::string(coder) + ".psc");
    const CommandResult encoded = run_polystream({"encode", mesh, coded, "--coder", coder, "--lossless", "--json"});
    ASSERT_EQ(encoded.exit_code, 0) << encoded.err;
    const auto report = nlohmann::json::parse(encoded.out);
    for (const char* key : {"coder", "vertices", "faces", "connectivity_bits", "geometry_bits", "total_bytes",
                            "bpv_connectivity", "bpv_geometry", "bpv_total", "bits", "within_share", "encode_seconds",
                            "splits", "merges", "predictions", "selections"})
      EXPECT_TRUE(report.contains(key)) << key;
    EXPECT_EQ(report["coder"], coder);
    EXPECT_EQ(report["faces"], 300);
    const std::string decoded = dir.path(std::string(coder) + ".ply");
    const CommandResult back = run_polystream({"decode", coded, decoded});
    ASSERT_EQ(back.exit_code, 0) << back.err;
    const CommandResult same = run_polystream({"compare", mesh, decoded});
    EXPECT_EQ(same.exit_code, 0) << same.out;
  }
}

TEST(CliCoding, TheDefaultCoderIsTheDegreeCoderAndCountsOneMergePerHandle) {
  TempDir dir;
  const std::string mesh = dir.path("torus.obj");
  ASSERT_EQ(run_polystream({"generate", "ntorus", mesh, "--faces", "2000", "--genus", "3"}).exit_code, 0);
  const CommandResult encoded = run_polystream({"encode", mesh, dir.path("t.psc"), "--json"});
  ASSERT_EQ(encoded.exit_code, 0) << encoded.err;
  const auto report = nlohmann::json::parse(encoded.out);
  EXPECT_EQ(report["coder"], "degree");
  EXPECT_EQ(report["merges"], 3);  // section 4.5: one merge per handle
  EXPECT_EQ(report["handles"], 3);
}

TEST(CliCoding, KeepOrderDecodesInTheInputOrder) {
  TempDir dir;
  const std::string mesh = dir.path("mesh.obj");
  ASSERT_EQ(run_polystream({"generate", "holes", mesh, "--faces", "500"}).exit_code, 0);
  ASSERT_EQ(run_polystream({"encode", mesh, dir.path("m.psc"), "--keep-order", "--lossless"}).exit_code, 0);
  ASSERT_EQ(run_polystream({"decode", dir.path("m.psc"), dir.path("back.obj")}).exit_code, 0);
  EXPECT_EQ(run_polystream({"compare", mesh, dir.path("back.obj"), "--exact-order"}).exit_code, 0);
}

TEST(CliCoding, QuantizedPositionsComeBackWithinHalfAGridStep) {
  TempDir dir;
  const std::string mesh = dir.path("mesh.ply");
  ASSERT_EQ(run_polystream({"generate", "random-poly", mesh, "--faces", "400", "--seed", "3"}).exit_code, 0);
  for (const char* bits : {"8", "12"}) {
    SCOPED_TRACE(bits);
    const std::string coded = dir.path(std::string("q") + bits + ".psc");
    const CommandResult encoded = run_polystream({"encode", mesh, coded, "--bits", bits, "--keep-order", "--json"});
    ASSERT_EQ(encoded.exit_code, 0) << encoded.err;
    const auto report = nlohmann::json::parse(encoded.out);
    EXPECT_EQ(report["bits"], std::stoi(bits));
    EXPECT_EQ(report["geometry_mode"], "quantized");
    // Revision 3 (the normal axis) where it is smaller, else 1 (no free positions here).
    const int revision = report["geometry_revision"].get<int>();
    EXPECT_TRUE(revision == 1 || revision == 3) << revision;
    EXPECT_GT(report["within_share"].get<double>(), 0.3);  // random-poly: faces of degree 5 on average
    EXPECT_DOUBLE_EQ(report["bpv_geometry"].get<double>(),
                     report["geometry_bits"].get<double>() / report["vertices"].get<double>());
    const std::string decoded = dir.path(std::string("q") + bits + ".obj");
    ASSERT_EQ(run_polystream({"decode", coded, decoded}).exit_code, 0);
    const double step = report["grid_step"].get<double>();
    EXPECT_GT(step, 2.0 / ((1 << std::stoi(bits)) - 1));  // the torus (radii 1, 0.4) is about 2.8 wide
    EXPECT_LT(step, 3.0 / ((1 << std::stoi(bits)) - 1));
    const CommandResult within = run_polystream({"compare", mesh, decoded, "--exact-order", "--tolerance",
                                                 std::to_string(step * 0.5000001)});
    EXPECT_EQ(within.exit_code, 0) << within.out << within.err;
    const CommandResult tighter = run_polystream({"compare", mesh, decoded, "--exact-order", "--tolerance",
                                                  std::to_string(step * 0.3)});
    EXPECT_NE(tighter.exit_code, 0) << "the grid is finer than asked";
  }
  EXPECT_GT(read_file(dir.path("q12.psc")).size(), read_file(dir.path("q8.psc")).size());
  const CommandResult both = run_polystream({"encode", mesh, dir.path("x.psc"), "--bits", "10", "--lossless"});
  EXPECT_NE(both.exit_code, 0);
  const CommandResult range = run_polystream({"encode", mesh, dir.path("x.psc"), "--bits", "30"});
  EXPECT_NE(range.exit_code, 0);
}

TEST(CliCoding, ADamagedFileIsRejectedWithAMessage) {
  TempDir dir;
  const std::string mesh = dir.path("mesh.obj");
  ASSERT_EQ(run_polystream({"generate", "torus", mesh, "--faces", "200"}).exit_code, 0);
  ASSERT_EQ(run_polystream({"encode", mesh, dir.path("m.psc")}).exit_code, 0);
  const std::string bytes = read_file(dir.path("m.psc"));
  write_file(dir.path("cut.psc"), bytes.substr(0, bytes.size() / 2));
  const CommandResult result = run_polystream({"decode", dir.path("cut.psc"), dir.path("x.obj")});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find(dir.path("cut.psc")), std::string::npos) << result.err;
  write_file(dir.path("junk.psc"), "this is not a compressed mesh");
  EXPECT_EQ(run_polystream({"decode", dir.path("junk.psc"), dir.path("y.obj")}).exit_code, 1);
}

TEST(CliCoding, TraceJsonHasOneEntryPerStepWithTheContractKeys) {
  TempDir dir;
  const std::string mesh = dir.path("mesh.obj");
  ASSERT_EQ(run_polystream({"generate", "grid", mesh, "--faces", "16"}).exit_code, 0);
  const CommandResult result = run_polystream({"trace", mesh, "--coder", "facefixer", "--json"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto steps = nlohmann::json::parse(result.out);
  ASSERT_TRUE(steps.is_array());
  // Face Fixer writes e + 1 labels per component (core/connectivity/face_fixer.h: Table 3.1's
  // counts, the initial gate edge labelled twice): a 4x4 grid has 40 edges.
  EXPECT_EQ(steps.size(), 41u);
  for (const char* key : {"step", "label", "values", "gate", "boundary_length", "stack_depth", "bits"})
    EXPECT_TRUE(steps.front().contains(key)) << key;
  EXPECT_EQ(steps.back()["boundary_length"], 0);
  EXPECT_EQ(steps.back()["stack_depth"], 0);
}

TEST(CliCoding, TheDegreeTraceAddsEveryFaceOnce) {
  TempDir dir;
  const std::string mesh = dir.path("mesh.obj");
  ASSERT_EQ(run_polystream({"generate", "grid", mesh, "--faces", "16"}).exit_code, 0);
  const CommandResult result = run_polystream({"trace", mesh, "--json"});  // default: degree
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto steps = nlohmann::json::parse(result.out);
  ASSERT_TRUE(steps.is_array());
  std::size_t faces = 0;
  for (const auto& step : steps) {
    const std::string label = step["label"];
    faces += label[0] == 'F' || label[0] == 'f';
  }
  EXPECT_EQ(faces, 16u);
  EXPECT_EQ(steps.back()["stack_depth"], 0);
}


// Counts the lines of `text` that start with `prefix`.
std::size_t lines_starting(const std::string& text, const std::string& prefix) {
  std::size_t count = 0, at = 0;
  while (at < text.size()) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    if (text.compare(at, prefix.size(), prefix) == 0) ++count;
    at = end + 1;
  }
  return count;
}

TEST(CliCoding, TextureCoordinatesNormalsAndGroupsSurviveEncodeAndDecode) {
  TempDir dir;
  const std::string mesh = std::string(POLYSTREAM_TEST_DATA) + "/compress/decorated.obj";
  const std::string original = read_file(mesh);
  for (const char* coder : {"degree", "edgebreaker"}) {
    SCOPED_TRACE(coder);
    const std::string coded = dir.path(std::string(coder) + ".psc");
    const CommandResult encoded = run_polystream({"encode", mesh, coded, "--coder", coder, "--lossless", "--json"});
    ASSERT_EQ(encoded.exit_code, 0) << encoded.err;
    EXPECT_GT(nlohmann::json::parse(encoded.out)["attribute_bytes"].get<int>(), 100);
    const std::string decoded = dir.path(std::string(coder) + ".obj");
    ASSERT_EQ(run_polystream({"decode", coded, decoded}).exit_code, 0);
    const CommandResult same = run_polystream({"compare", mesh, decoded});
    EXPECT_EQ(same.exit_code, 0) << same.out;
    const std::string text = read_file(decoded);
    for (const char* prefix : {"vt ", "vn ", "mtllib "})
      EXPECT_EQ(lines_starting(text, prefix), lines_starting(original, prefix)) << prefix;
    // Faces come in decoded order, so groups may switch more often than in the input.
    for (const char* prefix : {"g ", "usemtl ", "o ", "s "}) EXPECT_GE(lines_starting(text, prefix), 1u) << prefix;
    EXPECT_NE(text.find("mtllib second library.mtl"), std::string::npos);
  }
  // A format without per-corner normals loses them, and compare says so.
  ASSERT_EQ(run_polystream({"decode", dir.path("degree.psc"), dir.path("lossy.ply")}).exit_code, 0);
  const CommandResult lossy = run_polystream({"compare", mesh, dir.path("lossy.ply")});
  EXPECT_EQ(lossy.exit_code, 1) << lossy.out;
  EXPECT_EQ(lossy.out.substr(0, 11), "different: ") << lossy.out;
  EXPECT_EQ(run_polystream({"compare", mesh, dir.path("lossy.ply"), "--ignore-attributes"}).exit_code, 0);
}

}  // namespace
}  // namespace ps::test
