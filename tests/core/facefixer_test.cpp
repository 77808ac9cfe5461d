// Face Fixer (dissertation chapter 3): traversal invariants of Table 3.1 and exact round trips.

#include <gtest/gtest.h>

#include <map>
#include <random>

#include "core/connectivity/connectivity.h"
#include "core/connectivity/face_fixer.h"
#include "core/connectivity/label_coding.h"
#include "core/connectivity/mesh_sections.h"
#include "tests/core/connectivity_test_support.h"
#include "tests/core/connectivity_fixtures.h"

namespace ps {
namespace {

using connectivity::SurfaceComplex;
namespace ff = connectivity::face_fixer;

enum class ConnectivityTestMode { encoder_order, decoder_order, edgebreaker };

SurfaceComplex complex_of(const IndexedMesh& mesh) {
  const auto om = coding_fixtures::to_openmesh(mesh);
  SurfaceComplex complex = connectivity::complex_from_openmesh(om);
  EXPECT_EQ(complex.validate(), "");
  return complex;
}

TEST(FaceFixerTraversal, LabelCountsFollowTable31PerComponent) {
  for (const auto& [name, mesh] : coding_fixtures::manifold_fixtures()) {
    SCOPED_TRACE(name);
    const SurfaceComplex complex = complex_of(mesh);
    const ff::Traversal traversal = ff::encode(complex);
    const auto components = testing_support::component_counts(complex);
    ASSERT_EQ(traversal.code.component_sizes.size(), components.size());
    std::size_t first = 0;
    for (std::size_t c = 0; c < components.size(); ++c) {
      const auto& counts = components[c];
      std::map<ff::Op, long> ops;
      for (std::size_t i = first; i < first + traversal.code.component_sizes[c]; ++i) ++ops[traversal.code.labels[i].op];
      first += traversal.code.component_sizes[c];
      EXPECT_EQ(long(traversal.code.component_sizes[c]), counts.edges + 1);
      EXPECT_EQ(ops[ff::Op::F], counts.faces);
      EXPECT_EQ(ops[ff::Op::H], counts.holes);
      EXPECT_EQ(ops[ff::Op::M], counts.genus());
      EXPECT_EQ(ops[ff::Op::E], ops[ff::Op::S] - ops[ff::Op::M] + 1);
      EXPECT_EQ(ops[ff::Op::R] + ops[ff::Op::L] + ops[ff::Op::S] + ops[ff::Op::E], counts.vertices - 1 + counts.genus());
    }
    EXPECT_EQ(traversal.face_order.size(), complex.face_count);
  }
}

TEST(FaceFixerTraversal, GenusShowsAsHandleLabels) {
  EXPECT_EQ(testing_support::component_counts(complex_of(coding_fixtures::torus(8, 6)))[0].genus(), 1);
  EXPECT_EQ(testing_support::component_counts(complex_of(coding_fixtures::holed_slab(2)))[0].genus(), 2);
  const ff::Traversal traversal = ff::encode(complex_of(coding_fixtures::holed_slab(3)));
  long handles = 0;
  for (const auto& label : traversal.code.labels) handles += label.op == ff::Op::M;
  EXPECT_EQ(handles, 3);
}

TEST(FaceFixerTraversal, FaceLabelsAreNeverFollowedByLOrE) {
  for (const auto& [name, mesh] : coding_fixtures::manifold_fixtures()) {
    SCOPED_TRACE(name);
    const ff::Traversal traversal = ff::encode(complex_of(mesh));
    const auto& labels = traversal.code.labels;
    for (std::size_t i = 0; i + 1 < labels.size(); ++i) {
      if (labels[i].op != ff::Op::F && labels[i].op != ff::Op::H) continue;
      EXPECT_NE(labels[i + 1].op, ff::Op::L) << i;
      EXPECT_NE(labels[i + 1].op, ff::Op::E) << i;
    }
  }
}

TEST(FaceFixerTraversal, ReverseDecodingRebuildsEveryFixtureExactly) {
  for (const auto& [name, mesh] : coding_fixtures::manifold_fixtures()) {
    SCOPED_TRACE(name);
    const SurfaceComplex complex = complex_of(mesh);
    const ff::Traversal traversal = ff::encode(complex);
    ff::VectorLabelSource source(traversal.code.labels);
    const ff::DecodeLimits limits{complex.vertex_count, complex.face_count, complex.halfedge_count()};
    const ff::DecodedFaces decoded = ff::decode(source, traversal.code.component_sizes, limits);
    const auto expected = testing_support::canonical_faces(complex, traversal.face_start);
    EXPECT_EQ(decoded.offsets, expected.offsets);
    EXPECT_EQ(decoded.vertices, expected.vertices);
    EXPECT_EQ(decoded.vertex_count, expected.vertex_of.size());
    EXPECT_EQ(decoded.hole_count, complex.hole_count());
  }
}

TEST(FaceFixerTraversal, DecodedCyclesAreTheOriginalFacesUpToRenumbering) {
  // Independent of the canonical order: map decoded vertices back and compare face sets.
  const IndexedMesh mesh = coding_fixtures::mixed_polygons(9, 6);
  const SurfaceComplex complex = complex_of(mesh);
  const ff::Traversal traversal = ff::encode(complex);
  ff::VectorLabelSource source(traversal.code.labels);
  const ff::DecodedFaces decoded =
      ff::decode(source, traversal.code.component_sizes, {complex.vertex_count, complex.face_count, complex.halfedge_count()});
  const auto expected = testing_support::canonical_faces(complex, traversal.face_start);
  ASSERT_EQ(decoded.face_count(), mesh.face_count());
  for (std::size_t j = 0; j < decoded.face_count(); ++j) {
    const std::uint32_t f = traversal.face_order[j];
    const auto original = mesh.face(f);
    std::vector<IndexedMesh::Index> cycle;
    for (std::uint32_t c = decoded.offsets[j]; c < decoded.offsets[j + 1]; ++c)
      cycle.push_back(expected.vertex_of[decoded.vertices[c]]);
    // Same cycle up to rotation.
    ASSERT_EQ(cycle.size(), original.size());
    const auto at = std::find(cycle.begin(), cycle.end(), original[0]);
    ASSERT_NE(at, cycle.end());
    std::rotate(cycle.begin(), at, cycle.end());
    EXPECT_TRUE(std::equal(cycle.begin(), cycle.end(), original.begin())) << "face " << f;
  }
}

}  // namespace
}  // namespace ps

// --- entropy-coded traversal sections ----------------------------------------------------

namespace ps {
namespace {

using connectivity::FaceCycles;

void expect_section_round_trip(const SurfaceComplex& complex, ConnectivityTestMode mode, const std::string& name) {
  SCOPED_TRACE(name);
  RangeEncoder encoder;
  connectivity::EncodedTraversal encoded =
      mode == ConnectivityTestMode::edgebreaker
          ? connectivity::encode_edgebreaker(encoder, complex, false, {}, kLatestConnectivityRevision)
          : connectivity::encode_face_fixer(encoder, complex, mode == ConnectivityTestMode::decoder_order, false, {}, false, kLatestConnectivityRevision);
  const std::vector<std::uint8_t> bytes = encoder.finish();
  RangeDecoder decoder(bytes);
  const connectivity::TraversalLimits limits{complex.face_count, complex.halfedge_count()};
  const connectivity::StreamPlace place{"test", 0};
  const connectivity::DecodedTraversal decoded =
      mode == ConnectivityTestMode::edgebreaker
          ? connectivity::decode_edgebreaker(decoder, limits, place, false, kLatestConnectivityRevision)
          : connectivity::decode_face_fixer(decoder, mode == ConnectivityTestMode::decoder_order, limits, place, false, kLatestConnectivityRevision);
  EXPECT_TRUE(decoder.consumed_exactly());
  FaceCycles expected = encoded.faces;
  const auto order = connectivity::renumber_by_first_reference(expected, complex.vertex_count);
  EXPECT_EQ(decoded.faces.offsets, expected.offsets);
  EXPECT_EQ(decoded.faces.vertices, expected.vertices);
  EXPECT_EQ(decoded.cut_vertex_count, order.size());
  EXPECT_EQ(decoded.faces.count(), complex.face_count);
}

TEST(FaceFixerCoding, EncoderOrderSectionsRoundTripExactly) {
  for (const auto& [name, mesh] : coding_fixtures::manifold_fixtures())
    expect_section_round_trip(complex_of(mesh), ConnectivityTestMode::encoder_order, name);
}

TEST(FaceFixerCoding, DecoderOrderSectionsRoundTripExactly) {
  for (const auto& [name, mesh] : coding_fixtures::manifold_fixtures())
    expect_section_round_trip(complex_of(mesh), ConnectivityTestMode::decoder_order, name);
}

TEST(FaceFixerCoding, EdgebreakerSectionsRecoverPolygonsExactly) {
  for (const auto& [name, mesh] : coding_fixtures::manifold_fixtures())
    expect_section_round_trip(complex_of(mesh), ConnectivityTestMode::edgebreaker, name);
}

TEST(FaceFixerCoding, LabelsSurviveTheArithmeticCoderInBothOrders) {
  const SurfaceComplex complex = complex_of(coding_fixtures::concatenate(coding_fixtures::holed_slab(2), coding_fixtures::prism(9)));
  const ff::Traversal traversal = ff::encode(complex);
  for (const std::uint8_t revision : {std::uint8_t{0}, std::uint8_t{1}, std::uint8_t{2}}) {
    RangeEncoder encoder;
    const auto bits = connectivity::write_face_fixer_labels(encoder, traversal.code, revision);
    ASSERT_EQ(bits.size(), traversal.code.labels.size());
    const auto bytes = encoder.finish();
    RangeDecoder decoder(bytes);
    const auto read = connectivity::read_face_fixer_labels(decoder, 1u << 20, "test", 0, revision);
    EXPECT_EQ(read.labels, traversal.code.labels);
    EXPECT_EQ(read.component_sizes, traversal.code.component_sizes);
    ASSERT_EQ(read.bits.size(), bits.size());
    for (std::size_t i = 0; i < bits.size(); ++i) EXPECT_NEAR(read.bits[i], bits[i], 1e-9) << i;
  }
}

TEST(FaceFixerCoding, RegularQuadGridsCostFewBits) {
  // A 60 x 60 torus is perfectly regular: order-3 contexts learn it.
  const SurfaceComplex complex = complex_of(coding_fixtures::torus(60, 60));
  for (const bool decoder_order : {false, true}) {
    RangeEncoder encoder;
    const auto encoded = connectivity::encode_face_fixer(encoder, complex, decoder_order, false, {}, false, kLatestConnectivityRevision);
    EXPECT_LT(encoded.label_bits / complex.vertex_count, 0.5) << decoder_order;
  }
}

}  // namespace
}  // namespace ps

// --- damaged input -------------------------------------------------------------------------

namespace ps {
namespace {

// Decodes; returns true when it succeeded, false on ps::Error; anything else fails the test.
bool decodes(std::span<const std::uint8_t> bytes, ConnectivityTestMode mode, const connectivity::TraversalLimits& limits) {
  try {
    RangeDecoder decoder(bytes);
    const connectivity::StreamPlace place{"damaged", 0};
    if (mode == ConnectivityTestMode::edgebreaker) connectivity::decode_edgebreaker(decoder, limits, place, true, kLatestConnectivityRevision);
    else connectivity::decode_face_fixer(decoder, mode == ConnectivityTestMode::decoder_order, limits, place, true, kLatestConnectivityRevision);
    return decoder.consumed_exactly();  // what decode_mesh requires after the last section
  } catch (const Error&) {
    return false;
  }
}

TEST(FaceFixerCoding, DamagedSectionsFailCleanly) {
  std::mt19937 random(7);
  const SurfaceComplex complex = complex_of(coding_fixtures::concatenate(coding_fixtures::holed_slab(2), coding_fixtures::mixed_polygons(6, 5)));
  const connectivity::TraversalLimits limits{complex.face_count, complex.halfedge_count()};
  for (const auto mode : {ConnectivityTestMode::encoder_order, ConnectivityTestMode::decoder_order,
                          ConnectivityTestMode::edgebreaker}) {
    SCOPED_TRACE(int(mode));
    RangeEncoder encoder;
    if (mode == ConnectivityTestMode::edgebreaker) connectivity::encode_edgebreaker(encoder, complex, false, {}, kLatestConnectivityRevision);
    else connectivity::encode_face_fixer(encoder, complex, mode == ConnectivityTestMode::decoder_order, false, {}, false, kLatestConnectivityRevision);
    const std::vector<std::uint8_t> bytes = encoder.finish();
    ASSERT_TRUE(decodes(bytes, mode, limits));
    // Every truncation fails cleanly. (One cut inside the final bytes can still decode to
    // something valid: the range coder's last two bytes only pin an interval. The container's
    // declared sizes catch truncated files; here we require that almost all are detected.)
    std::size_t detected = 0;
    for (std::size_t size = 0; size < bytes.size(); ++size)
      detected += !decodes(std::span<const std::uint8_t>(bytes.data(), size), mode, limits);
    EXPECT_GE(detected + 2, bytes.size());
    // Flipped bytes and random streams: any outcome but a crash or another exception type.
    for (int trial = 0; trial < 300; ++trial) {
      std::vector<std::uint8_t> damaged = bytes;
      damaged[random() % damaged.size()] ^= std::uint8_t(1 + random() % 255);
      decodes(damaged, mode, limits);
      std::vector<std::uint8_t> noise(1 + random() % (2 * bytes.size()));
      for (auto& b : noise) b = std::uint8_t(random());
      decodes(noise, mode, limits);
    }
  }
}

}  // namespace
}  // namespace ps
