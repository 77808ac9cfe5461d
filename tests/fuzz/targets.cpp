#include "tests/fuzz/targets.h"

#include <cstring>
#include <string>

#include "core/common/error.h"
#include "core/compress/compress.h"
#include "core/connectivity/connectivity.h"
#include "core/io/io.h"
#include "core/stream/stream.h"
#include "core/streamcode/streamcode.h"

namespace ps::fuzz {
namespace {

std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// A mesh reader must give a mesh or a ps::Error; the mesh it gives must be valid.
template <MeshFormat format>
void mesh_reader(const std::uint8_t* data, std::size_t size) {
  MeshBuilder builder;
  try {
    read_mesh_bytes(as_text(data, size), "fuzz", format, builder);
  } catch (const Error&) {
    return;
  }
  const IndexedMesh mesh = builder.take();
  for (const IndexedMesh::Index v : mesh.face_vertices)
    if (v >= mesh.vertex_count()) __builtin_trap();  // a reader let an index out of range through
}

class NullStreamSink final : public StreamSink {
 public:
  void vertex(const std::array<double, 3>&) override {}
  void face(std::span<const StreamIndex>) override {}
  void finalize(StreamIndex) override {}
};

// A stream reader must deliver a valid stream (checked by the validator) or throw ps::Error.
template <StreamFormat format>
void stream_reader(const std::uint8_t* data, std::size_t size) {
  NullStreamSink sink;
  StreamValidator validator(sink);
  try {
    read_stream_bytes(as_text(data, size), "fuzz", format, validator);
  } catch (const Error&) {
  }
}

// An attribute section onto a bare mesh of the counts the section names (capped): a mesh or
// a ps::Error; what it gives must be accepted by the writer again.
void attribute_section(const std::uint8_t* data, std::size_t size) {
  std::uint32_t vertices = 0, faces = 0;
  std::uint64_t corners = 0;
  if (size >= 21) {
    std::memcpy(&vertices, data + 5, 4);
    std::memcpy(&faces, data + 9, 4);
    std::memcpy(&corners, data + 13, 8);
  }
  if (vertices > 4096 || faces > 4096 || corners > 16384 || (faces == 0 && corners > 0)) vertices = faces = 0, corners = 0;
  IndexedMesh mesh;
  mesh.positions.resize(vertices);
  std::vector<IndexedMesh::Index> cycle;
  for (std::uint32_t f = 0; f < faces; ++f) {
    cycle.assign(corners / faces + (f + 1 == faces ? corners % faces : 0), 0);
    mesh.add_face(cycle);
  }
  try {
    read_attributes({data, size}, mesh, "fuzz", 0);
  } catch (const Error&) {
    return;
  }
  (void)write_attributes(mesh, DecodedOrder{}, mesh.position_type);
}

// A coded mesh file: read (sizes, CRC-32s) and decode, or a ps::Error.
void coded_mesh(const std::uint8_t* data, std::size_t size) {
  try {
    decode_mesh(read_coded_mesh({data, size}, "fuzz"), "fuzz");
  } catch (const Error&) {
  }
}

// A streaming-coded file: decoded into the validator (the output must be a valid stream), or
// a ps::Error.
void stream_code(const std::uint8_t* data, std::size_t size) {
  NullStreamSink sink;
  StreamValidator validator(sink);
  try {
    decode_stream_code({data, size}, "fuzz", validator);
  } catch (const Error&) {
  }
}

}  // namespace

const std::vector<NamedTarget>& all_targets() {
  static const std::vector<NamedTarget> targets = {
      {"obj", mesh_reader<MeshFormat::obj>},
      {"smf", mesh_reader<MeshFormat::smf>},
      {"off", mesh_reader<MeshFormat::off>},
      {"ply", mesh_reader<MeshFormat::ply_ascii>},  // the header decides the encoding
      {"stl", mesh_reader<MeshFormat::stl_binary>},  // the content decides
      {"sma", stream_reader<StreamFormat::sma>},
      {"smb", stream_reader<StreamFormat::smb>},
      {"attributes", attribute_section},
      {"pscm", coded_mesh},
      {"pss", stream_code},
  };
  return targets;
}

}  // namespace ps::fuzz
