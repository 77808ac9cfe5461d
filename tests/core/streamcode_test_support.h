#pragma once
// Shared by the streaming-coder tests: encode an indexed mesh or hand-made events, decode into
// a recording, and check a decoded stream against its input face by face.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/generate/generate.h"
#include "core/geometry/geometry.h"
#include "core/mesh/mesh.h"
#include "core/stream/stream.h"
#include "core/streamcode/streamcode.h"

namespace ps::test {

inline IndexedMesh generated_mesh(Shape shape, std::uint64_t faces, bool triangles = false, std::uint32_t holes = 3) {
  GenerateOptions options;
  options.faces = faces;
  options.triangles = triangles;
  options.holes = holes;
  MeshBuilder builder;
  generate(shape, options, builder);
  return builder.take();
}

inline std::vector<std::uint8_t> encode_indexed(const IndexedMesh& mesh, const StreamCodeOptions& options = {},
                                                StreamCodeStats* stats = nullptr) {
  std::vector<std::uint8_t> bytes;
  const auto encoder = open_stream_encoder(bytes, options);
  stream_indexed_mesh(mesh, *encoder);
  if (stats) *stats = encoder->stats();
  return bytes;
}

// A decoded stream kept whole (tests only): positions by decoded index, faces in order.
struct DecodedStream {
  StreamHeader header;
  std::vector<std::array<double, 3>> positions;
  std::vector<std::vector<StreamIndex>> faces;
  std::uint64_t finalized = 0;
  StreamMetrics metrics;
};

class DecodedCollector final : public StreamSink {
 public:
  explicit DecodedCollector(DecodedStream& out) : out_(&out) {}
  void begin(const StreamHeader& header) override { out_->header = header; }
  void vertex(const std::array<double, 3>& p) override { out_->positions.push_back(p); }
  void face(std::span<const StreamIndex> vertices) override { out_->faces.emplace_back(vertices.begin(), vertices.end()); }
  void finalize(StreamIndex) override { ++out_->finalized; }

 private:
  DecodedStream* out_;
};

// Decodes through a StreamValidator (the output must be a valid stream) and the metrics.
inline DecodedStream decode_all(const std::vector<std::uint8_t>& bytes, const std::string& name = "test.pss") {
  DecodedStream out;
  DecodedCollector collector(out);
  StreamMetricsSink metrics;
  StreamTee tee({&collector, &metrics});
  StreamValidator validator(tee);
  decode_stream_code(bytes, name, validator);
  out.metrics = metrics.metrics();
  return out;
}

// The grid step of `bits` over the mesh's bounding box (what stream_indexed_mesh declares).
inline double grid_step(const IndexedMesh& mesh, unsigned bits) {
  return Quantization::fit(mesh.positions, bits, QuantizationConvention::polystream).step();
}

// Faces in the same order with the same cycles up to rotation, through one consistent
// one-to-one vertex map, positions within half a grid step; referenced vertices numbered in
// order of first use (a compact pre-order output); the unreferenced ones kept too.
inline void expect_same_stream(const IndexedMesh& mesh, const DecodedStream& decoded, double step) {
  const double tolerance = step / 2 * (1 + 1e-9) + 1e-12;
  ASSERT_EQ(decoded.faces.size(), mesh.face_count());
  ASSERT_EQ(decoded.positions.size(), mesh.vertex_count());
  constexpr std::uint32_t kUnset = 0xFFFFFFFFu;
  std::vector<std::uint32_t> to_input(decoded.positions.size(), kUnset), to_decoded(mesh.vertex_count(), kUnset);
  const auto close = [&](std::uint32_t d, std::uint32_t i) {
    for (int k = 0; k < 3; ++k)
      if (std::abs(decoded.positions[d][k] - mesh.positions[i][k]) > tolerance) return false;
    return true;
  };
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const auto input = mesh.face(f);
    const auto& output = decoded.faces[f];
    ASSERT_EQ(output.size(), input.size()) << "face " << f;
    const std::size_t n = input.size();
    bool found = false;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> added;  // this rotation's new pairs
    for (std::size_t r = 0; r < n && !found; ++r) {
      added.clear();
      const auto input_of = [&](std::uint32_t d) {
        for (const auto& [ad, ai] : added)
          if (ad == d) return ai;
        return to_input[d];
      };
      const auto decoded_of = [&](std::uint32_t i) {
        for (const auto& [ad, ai] : added)
          if (ai == i) return ad;
        return to_decoded[i];
      };
      bool ok = true;
      for (std::size_t j = 0; j < n && ok; ++j) {
        const std::uint32_t d = output[(j + r) % n], i = input[j];
        if (input_of(d) == kUnset && decoded_of(i) == kUnset && close(d, i)) added.emplace_back(d, i);
        ok = input_of(d) == i && decoded_of(i) == d;
      }
      if (ok) {
        found = true;
        for (const auto& [ad, ai] : added) to_input[ad] = ai, to_decoded[ai] = ad;
      }
    }
    ASSERT_TRUE(found) << "face " << f << " has no matching rotation";
  }
  // Unreferenced vertices: in input order, after the referenced ones.
  std::uint32_t next = 0;
  for (std::uint32_t d = 0; d < to_input.size(); ++d)
    if (to_input[d] != kUnset) next = d + 1;
  for (std::uint32_t i = 0; i < mesh.vertex_count(); ++i) {
    if (to_decoded[i] != kUnset) continue;
    ASSERT_LT(next, to_input.size());
    EXPECT_TRUE(close(next, i)) << "unreferenced vertex " << i;
    ++next;
  }
  EXPECT_TRUE(decoded.metrics.compact) << "the decoded stream is compact pre-order";
  EXPECT_EQ(decoded.metrics.order, StreamOrder::pre);
}

}  // namespace ps::test
