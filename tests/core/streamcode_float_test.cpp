// The streaming coder's bounding-box-less float coding (mode 2, core/streamcode/positions.h):
// without a header box every decoded coordinate is within the documented bound
// 2^(floor(log2 L) - k) of its input (L: the decoded box's longest side), on generated meshes
// moved by random large offsets and scales; k = 0 is bit-exact float32 (negative zero,
// denormals, the largest exponents, infinities, NaN); what mode 2 cannot take is a clear error.
#include <gtest/gtest.h>

#include <bit>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "core/common/error.h"
#include "tests/core/stream_test_util.h"
#include "tests/core/streamcode_test_support.h"

namespace ps {
namespace {

// x rounded to float32 (a function of its own: inlined into the loops below, GCC 12 at -O3 left
// some coordinates unrounded).
[[gnu::noinline]] double float32(double x) { return static_cast<float>(x); }

// Streams the mesh with no bounding box in its header (as an SMA/SMB without one).
std::vector<std::uint8_t> encode_boxless(const IndexedMesh& mesh, unsigned bits, StreamCodeStats* stats = nullptr) {
  class DropBox final : public StreamFilter {
   public:
    using StreamFilter::StreamFilter;
    void begin(const StreamHeader& header) override {
      StreamHeader without = header;
      without.bounding_box.reset();
      next().begin(without);
    }
  };
  StreamCodeOptions options;
  options.bits = bits;
  options.faces_per_block = 64;
  std::vector<std::uint8_t> bytes;
  const auto encoder = open_stream_encoder(bytes, options);
  DropBox drop(*encoder);
  stream_indexed_mesh(mesh, drop);
  if (stats) *stats = encoder->stats();
  return bytes;
}

double longest_side(const std::vector<std::array<double, 3>>& positions) {
  std::array<double, 3> lo, hi;
  lo.fill(std::numeric_limits<double>::infinity());
  hi.fill(-std::numeric_limits<double>::infinity());
  for (const auto& p : positions)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  return std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
}

// The documented bound for k bits: 2^(floor(log2 L) - k).
double bound(double decoded_side, unsigned k) { return std::ldexp(1.0, std::ilogb(decoded_side) - static_cast<int>(k)); }

struct Moved {
  const char* name;
  Shape shape;
  std::uint64_t faces;
};
void PrintTo(const Moved& m, std::ostream* out) { *out << m.name; }

class StreamCodeFloat : public ::testing::TestWithParam<Moved> {};

TEST_P(StreamCodeFloat, EveryCoordinateWithinTheDocumentedBound) {
  std::mt19937_64 random(std::hash<std::string>{}(GetParam().name));
  const IndexedMesh base = test::generated_mesh(GetParam().shape, GetParam().faces);
  for (int trial = 0; trial < 4; ++trial) {
    // A random scale (1e-6 .. 1e6) and an offset up to 1e4 times the mesh's size, per axis,
    // possibly negative; the positions are then float32 values, as in SMB or PLY.
    const double scale = std::pow(10.0, std::uniform_real_distribution<double>(-6, 6)(random));
    std::array<double, 3> offset;
    for (double& o : offset)
      o = scale * std::uniform_real_distribution<double>(-1, 1)(random) *
          std::pow(10.0, std::uniform_real_distribution<double>(0, 4)(random));
    IndexedMesh mesh = base;
    for (auto& p : mesh.positions)
      for (int k = 0; k < 3; ++k) p[k] = float32(p[k] * scale + offset[k]);
    for (const unsigned k : {8u, 12u, 16u, 24u}) {
      SCOPED_TRACE(::testing::Message() << "trial " << trial << " scale " << scale << " bits " << k);
      StreamCodeStats stats;
      const test::DecodedStream decoded = test::decode_all(encode_boxless(mesh, k, &stats));
      EXPECT_FALSE(decoded.header.bounding_box.has_value());
      EXPECT_EQ(decoded.header.position_type, ScalarType::float32);
      const double side = longest_side(decoded.positions), b = bound(side, k);
      EXPECT_LE(b, longest_side(mesh.positions) / (std::ldexp(1.0, static_cast<int>(k)) - 2));
      for (const auto& p : decoded.positions)
        for (const double x : p) ASSERT_EQ(x, static_cast<double>(static_cast<float>(x))) << "decoded positions are floats";
      // Faces, cycles and the vertex map as in mode 1, every coordinate within b.
      test::expect_same_stream(mesh, decoded, 2 * b);
      if (HasFatalFailure()) return;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Shapes, StreamCodeFloat,
                         ::testing::Values(Moved{"torus", Shape::torus, 600}, Moved{"holes", Shape::holes, 500},
                                           Moved{"nonmanifold", Shape::nonmanifold, 400},
                                           Moved{"random_poly", Shape::random_poly, 300},
                                           Moved{"vdb_sphere", Shape::vdb_sphere, 1500}),
                         [](const auto& test_case) { return std::string(test_case.param.name); });

TEST(StreamCodeFloat, DoubleInputNearTheOriginKeepsTheBoundToo) {
  // Not float32 values (OBJ text): below 2^24 steps from 0 the grid is finer than float32, so
  // the bound holds for the doubles themselves.
  IndexedMesh mesh = test::generated_mesh(Shape::sphere, 400);
  for (auto& p : mesh.positions)
    for (double& x : p) x = x * 0.37 + 20.0 + 1e-9;
  const test::DecodedStream decoded = test::decode_all(encode_boxless(mesh, 16));
  test::expect_same_stream(mesh, decoded, 2 * bound(longest_side(decoded.positions), 16));
}

TEST(StreamCodeFloat, CostsAboutWhatTheQuantizedModeCostsAtTheSamePrecision) {
  const IndexedMesh mesh = test::generated_mesh(Shape::vdb_sphere, 4000);
  StreamCodeStats quantized, floating;
  StreamCodeOptions options;
  options.faces_per_block = 64;  // as encode_boxless
  options.block_positions = false;  // mode 1: the same predictions as mode 2
  test::encode_indexed(mesh, options, &quantized);  // 16 bits over the box
  encode_boxless(mesh, 16, &floating);
  const double v = double(quantized.vertices);
  EXPECT_LT(floating.geometry_bits / v, quantized.geometry_bits / v + 1.0);
  EXPECT_NEAR(floating.connectivity_bits, quantized.connectivity_bits, 1e-6 * quantized.connectivity_bits + 64);
}

std::uint64_t bits_of(double x) { return std::bit_cast<std::uint64_t>(x); }

TEST(StreamCodeFloat, LosslessIsBitExact) {
  // A strip: every face brings one new vertex, so the decoded numbering is the input's.
  const double denormal = std::numeric_limits<float>::denorm_min(), inf = std::numeric_limits<double>::infinity();
  const double nan = static_cast<double>(std::bit_cast<float>(0x7FC01234u));
  const std::vector<double> specials = {0.0,    -0.0,   denormal, -denormal * 77, FLT_MIN, FLT_MAX, -FLT_MAX,
                                        3.0e38f, -1e-30f, 1e30f,   0.1f,           -0.75,   12345.678f, inf,
                                        -inf,   nan,    1.0,      -1.0};
  IndexedMesh mesh;
  std::mt19937_64 random(3);
  for (std::size_t i = 0; i < 60; ++i)
    mesh.positions.push_back({specials[i % specials.size()], specials[(i * 7 + 3) % specials.size()],
                              static_cast<float>(std::uniform_real_distribution<double>(-5, 5)(random))});
  for (std::uint32_t i = 0; i + 2 < mesh.positions.size(); ++i)
    mesh.add_face(i % 2 ? std::vector<std::uint32_t>{i + 1, i, i + 2} : std::vector<std::uint32_t>{i, i + 1, i + 2});
  const std::vector<std::uint8_t> bytes = encode_boxless(mesh, 0);
  test::DecodedStream decoded;
  test::DecodedCollector collector(decoded);
  const StreamDecodeResult result = decode_stream_code(bytes, "lossless.pss", collector);
  EXPECT_TRUE(result.floating);
  EXPECT_EQ(result.bits, 0u);
  EXPECT_FALSE(result.bounding_box.has_value());
  ASSERT_EQ(decoded.positions.size(), mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i)
    for (int k = 0; k < 3; ++k)
      ASSERT_EQ(bits_of(decoded.positions[i][k]), bits_of(mesh.positions[i][k])) << "vertex " << i << " axis " << k;
  ASSERT_EQ(decoded.faces.size(), mesh.face_count());
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const auto input = mesh.face(f);
    EXPECT_EQ(decoded.faces[f], std::vector<StreamIndex>(input.begin(), input.end())) << "face " << f;
  }
}

TEST(StreamCodeFloat, LossyModeKeepsExtremesWithinTheBound) {
  // Tiny and huge magnitudes in one mesh: the range is huge, so the tiny values collapse to 0
  // (within the bound), the large ones keep their float precision.
  const IndexedMesh mesh = [] {
    IndexedMesh m;
    m.positions = {{1e-40, -0.0, 5e-39}, {FLT_MAX, -FLT_MAX, 1.0}, {-3e38, 2e38, -1e-3}, {7.0, 1e20, -1e37}};
    m.add_face(std::vector<std::uint32_t>{0, 1, 2});
    m.add_face(std::vector<std::uint32_t>{2, 1, 3});
    return m;
  }();
  for (const unsigned k : {8u, 24u}) {
    const test::DecodedStream decoded = test::decode_all(encode_boxless(mesh, k));
    const double b = bound(longest_side(decoded.positions), k);
    ASSERT_EQ(decoded.positions.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i)
      for (int a = 0; a < 3; ++a) EXPECT_LE(std::abs(decoded.positions[i][a] - mesh.positions[i][a]), b) << i << " " << a;
  }
}

TEST(StreamCodeFloat, WhatModeTwoCannotTakeIsAClearError) {
  StreamHeader header;
  header.source = "in.sma";
  std::vector<std::uint8_t> bytes;
  StreamCodeOptions lossless;
  lossless.bits = 0;
  EXPECT_EQ(test::error_of([&] {
              const auto encoder = open_stream_encoder(bytes, lossless);
              test::replay({"v 0 0 0", "v 0.1 0 0"}, *encoder, header);
            }),
            "in.sma: element 1: streaming coder: vertex 1 has a coordinate that is not a float32 value (the lossless "
            "float coding keeps float32 values bit-exact)");
  EXPECT_EQ(test::error_of([&] {
              const auto encoder = open_stream_encoder(bytes);
              test::replay({"v 0 0 0", "v 1e39 0 0"}, *encoder, header);
            }),
            "in.sma: element 1: streaming coder: vertex 1 has a coordinate that is not finite or beyond float32's "
            "range (the bounding-box-less coding stores float32)");
}

}  // namespace
}  // namespace ps
