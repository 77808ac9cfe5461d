#pragma once
// Draco as the benchmarks' peer, shared by bench_geometry (sizes and speeds) and
// bench_decode_profile (instruction counts): the same input (fan triangles, positions only)
// and the same settings for every comparison. Header-only: tests/bench/*.cpp are one
// executable each.

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include "core/mesh/mesh.h"

namespace ps::bench {

// Fan triangulation from each face's first corner (faces of fewer than 3 corners dropped).
inline std::vector<std::uint32_t> fan_triangles(const IndexedMesh& mesh) {
  std::vector<std::uint32_t> triangles;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const auto face = mesh.face(f);
    for (std::size_t i = 2; i < face.size(); ++i) triangles.insert(triangles.end(), {face[0], face[i - 1], face[i]});
  }
  return triangles;
}

// Positions and faces only: what Draco is given, so what Polystream is given too (its lossless
// raw attribute section would otherwise count normals, texture coordinates and colours).
inline IndexedMesh positions_and_faces(const IndexedMesh& mesh) {
  IndexedMesh bare;
  bare.positions = mesh.positions;
  bare.position_type = mesh.position_type;
  bare.face_offsets = mesh.face_offsets;
  bare.face_vertices = mesh.face_vertices;
  return bare;
}

// The positions and faces Draco's mesh encoders code: positions no face references are dropped
// (Polystream keeps them). The others keep their relative order; faces are renumbered.
inline IndexedMesh referenced_only(const IndexedMesh& mesh) {
  std::vector<std::uint32_t> renumbered(mesh.vertex_count(), ~std::uint32_t(0));
  for (const auto v : mesh.face_vertices) renumbered[v] = 0;
  IndexedMesh kept = positions_and_faces(mesh);
  kept.positions.clear();
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
    if (renumbered[v] == 0) {
      renumbered[v] = static_cast<std::uint32_t>(kept.positions.size());
      kept.positions.push_back(mesh.positions[v]);
    }
  for (auto& v : kept.face_vertices) v = renumbered[v];
  return kept;
}

inline std::unique_ptr<draco::Mesh> draco_mesh(const IndexedMesh& mesh, const std::vector<std::uint32_t>& triangles) {
  draco::TriangleSoupMeshBuilder builder;
  builder.Start(static_cast<int>(triangles.size() / 3));
  const int position = builder.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
  for (std::size_t t = 0; t < triangles.size() / 3; ++t) {
    float corners[3][3];
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) corners[c][k] = static_cast<float>(mesh.positions[triangles[3 * t + c]][k]);
    builder.SetAttributeValuesForFace(position, draco::FaceIndex(static_cast<std::uint32_t>(t)), corners[0], corners[1],
                                      corners[2]);
  }
  return builder.Finalize();
}

// Draco's file for `mesh` at `bits` and speed option `speed` (0: compression level 10, 3: 7).
inline draco::EncoderBuffer draco_encode(const draco::Mesh& mesh, unsigned bits, int speed) {
  draco::Encoder encoder;
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, static_cast<int>(bits));
  encoder.SetSpeedOptions(speed, speed);
  draco::EncoderBuffer buffer;
  if (!encoder.EncodeMeshToBuffer(mesh, &buffer).ok()) {
    std::fprintf(stderr, "draco: encoding failed\n");
    std::exit(1);
  }
  return buffer;
}

// Decodes Draco's file; exits when it fails or loses faces (a benchmark must not time garbage).
inline void draco_decode(const draco::EncoderBuffer& buffer, std::size_t faces) {
  draco::DecoderBuffer in;
  in.Init(buffer.data(), buffer.size());
  draco::Decoder decoder;
  auto result = decoder.DecodeMeshFromBuffer(&in);
  if (!result.ok() || result.value()->num_faces() != faces) {
    std::fprintf(stderr, "draco: decoding failed\n");
    std::exit(1);
  }
}

}  // namespace ps::bench
