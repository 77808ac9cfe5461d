// Geometry coding rates (core/geometry, dissertation section 5.1) and whole-file sizes and
// speeds next to Draco and meshoptimizer.
//
//   bench_geometry MESH...      (e.g. ../shared/meshes/*.obj ../shared/meshes/*.ply)
//
// Table 1, per mesh: geometry bits per vertex (the geometry section's bytes * 8 / V, degree
// coder order) at 8, 10, 12, 14 and 16 quantization bits and lossless, with the share of
// vertices predicted WITHIN a polygon.
// Table 2, per mesh and quantization (10, 12, 14, 16 bits, the same grid for everyone: 2^B - 1
// steps over the bounding box's longest side): total compressed bytes of
//   - Polystream: the PSCM container (degree coder + geometry), polygons kept;
//   - Draco 1.5 in process (libdraco): a draco::Mesh from TriangleSoupMeshBuilder on the fan
//     triangulation of every face (Draco codes triangles only: polygon meshes are
//     triangulated, and the fan diagonals are not recoverable), positions only, at
//     compression level 10 (speed 0) and 7 (speed 3);
//   - meshoptimizer 0.18: meshopt_encodeIndexBuffer on the fan triangles after
//     meshopt_optimizeVertexCache / optimizeVertexFetch, plus meshopt_encodeVertexBuffer on
//     the positions quantized to the same grid (uint16 x 4, or uint32 x 3 above 16 bits);
//     meant to be followed by a general-purpose compressor, which is not applied here;
// and the encode and decode times of Draco level 10 and meshoptimizer divided by ours (best
// of several runs, > 1 means Polystream is faster). Table 3, for meshes with positions no face
// references (Draco drops them, Polystream keeps them): both coders on the mesh without them,
// the same content. Table 4 checks that the `draco` quantization convention is Draco's grid:
// the set of positions Draco decodes equals the set Polystream decodes with that convention
// (bit for bit, as floats), on meshes whose positions are all referenced (Draco's dropping the
// others changes its box). Every Polystream decode is checked to be within half a step (plus
// rounding) of the input. POLYSTREAM_BENCH_NO_TIMING=1 prints sizes only.

#include <meshoptimizer.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>

#include "core/common/error.h"
#include "core/connectivity/connectivity.h"
#include "core/io/io.h"
#include "tests/bench/draco_peer.h"

namespace {

using namespace ps;
using bench::draco_mesh;
using bench::fan_triangles;
using bench::positions_and_faces;

double best_seconds(const std::function<void()>& run) {
  double best = 1e30, total = 0;
  for (int i = 0; i < 7 && (i < 2 || total < 1.0); ++i) {
    const auto start = std::chrono::steady_clock::now();
    run();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    best = std::min(best, seconds);
    total += seconds;
  }
  return best;
}

std::string stem(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  return name.substr(0, name.find_last_of('.'));
}

ConnectivityOptions polystream_options(unsigned bits, bool lossless = false) {
  ConnectivityOptions options;
  options.geometry.bits = bits;
  options.geometry.lossless = lossless;
  return options;
}

struct Measured {
  std::size_t bytes = 0;
  double encode_seconds = 0, decode_seconds = 0;
};

Measured measure_polystream(const IndexedMesh& mesh, unsigned bits, bool timing, const std::string& path) {
  const ConnectivityOptions options = polystream_options(bits);
  const std::vector<std::uint8_t> bytes = write_coded_mesh(encode_mesh(mesh, options));
  Measured m;
  m.bytes = bytes.size();
  // Keep order for the check: positions compare one to one.
  ConnectivityOptions ordered = options;
  ordered.keep_order = true;
  const CodedMesh check = encode_mesh(mesh, ordered);
  const IndexedMesh decoded = decode_mesh(check, path);
  const Quantization& grid = check.geometry.quantization;
  double magnitude = 0;
  for (int k = 0; k < 3; ++k) magnitude = std::max({magnitude, std::fabs(grid.min[k]), std::fabs(grid.max[k])});
  const double bound = grid.step() / 2 + 8 * 2.220446049250313e-16 * magnitude;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
    for (int k = 0; k < 3; ++k)
      if (std::fabs(decoded.positions[v][k] - mesh.positions[v][k]) > bound) {
        std::fprintf(stderr, "%s: vertex %zu is %.3g off (bound %.3g)\n", path.c_str(), v,
                     std::fabs(decoded.positions[v][k] - mesh.positions[v][k]), bound);
        std::exit(1);
      }
  if (timing) {
    m.encode_seconds = best_seconds([&] { write_coded_mesh(encode_mesh(mesh, options)); });
    m.decode_seconds = best_seconds([&] { decode_mesh(read_coded_mesh(bytes, path), path); });
  }
  return m;
}

Measured measure_draco(const draco::Mesh& mesh, unsigned bits, int speed, bool timing) {
  const draco::EncoderBuffer buffer = bench::draco_encode(mesh, bits, speed);
  Measured m;
  m.bytes = buffer.size();
  const auto decode = [&] { bench::draco_decode(buffer, mesh.num_faces()); };
  decode();
  if (timing) {
    m.encode_seconds = best_seconds([&] { (void)bench::draco_encode(mesh, bits, speed); });
    m.decode_seconds = best_seconds(decode);
  }
  return m;
}

Measured measure_meshopt(const IndexedMesh& mesh, const std::vector<std::uint32_t>& triangles, unsigned bits,
                         bool timing) {
  // Positions on the same grid as ours (Polystream's convention).
  const Quantization grid = Quantization::fit(mesh.positions, bits, QuantizationConvention::polystream);
  const bool wide = bits > 16;
  const std::size_t vertex_size = wide ? 12 : 8;
  std::vector<std::uint8_t> vertices(mesh.vertex_count() * vertex_size, 0);
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t q = grid.quantize(mesh.positions[v][k], k);
      if (wide) std::memcpy(&vertices[v * 12 + 4 * k], &q, 4);
      else {
        const std::uint16_t s = static_cast<std::uint16_t>(q);
        std::memcpy(&vertices[v * 8 + 2 * k], &s, 2);
      }
    }
  Measured m;
  std::vector<std::uint8_t> index_bytes, vertex_bytes;
  const auto encode = [&] {
    std::vector<std::uint32_t> indices(triangles.size());
    meshopt_optimizeVertexCache(indices.data(), triangles.data(), triangles.size(), mesh.vertex_count());
    std::vector<std::uint8_t> fetched(vertices.size());
    const std::size_t used =
        meshopt_optimizeVertexFetch(fetched.data(), indices.data(), indices.size(), vertices.data(), mesh.vertex_count(), vertex_size);
    index_bytes.resize(meshopt_encodeIndexBufferBound(indices.size(), used));
    index_bytes.resize(meshopt_encodeIndexBuffer(index_bytes.data(), index_bytes.size(), indices.data(), indices.size()));
    vertex_bytes.resize(meshopt_encodeVertexBufferBound(used, vertex_size));
    vertex_bytes.resize(meshopt_encodeVertexBuffer(vertex_bytes.data(), vertex_bytes.size(), fetched.data(), used, vertex_size));
    return used;
  };
  const std::size_t used = encode();
  m.bytes = index_bytes.size() + vertex_bytes.size();
  if (timing) {
    m.encode_seconds = best_seconds([&] { encode(); });
    std::vector<std::uint32_t> indices(triangles.size());
    std::vector<std::uint8_t> decoded(used * vertex_size);
    m.decode_seconds = best_seconds([&] {
      if (meshopt_decodeIndexBuffer(indices.data(), indices.size(), 4, index_bytes.data(), index_bytes.size()) != 0 ||
          meshopt_decodeVertexBuffer(decoded.data(), used, vertex_size, vertex_bytes.data(), vertex_bytes.size()) != 0) {
        std::fprintf(stderr, "meshopt: decoding failed\n");
        std::exit(1);
      }
    });
  }
  return m;
}

// Sorted distinct float triples.
using Triples = std::vector<std::array<float, 3>>;
Triples sorted_unique(Triples points) {
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  return points;
}

// How many of Draco's decoded positions Polystream's draco-convention decode lacks (0: the
// same grid), and how many distinct positions Draco decoded.
std::pair<std::size_t, std::size_t> draco_grid_mismatches(const IndexedMesh& mesh, const draco::Mesh& dmesh, unsigned bits) {
  const draco::EncoderBuffer buffer = bench::draco_encode(dmesh, bits, 0);
  draco::DecoderBuffer in;
  in.Init(buffer.data(), buffer.size());
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&in);
  if (!decoded.ok()) return {~std::size_t(0), 0};
  const draco::PointAttribute* position = decoded.value()->GetNamedAttribute(draco::GeometryAttribute::POSITION);
  Triples theirs;
  for (std::uint32_t i = 0; i < position->size(); ++i) {
    std::array<float, 3> p;
    position->GetValue(draco::AttributeValueIndex(i), p.data());
    theirs.push_back(p);
  }
  ConnectivityOptions options = polystream_options(bits);
  options.geometry.convention = QuantizationConvention::draco;
  const IndexedMesh ours_mesh = decode_mesh(encode_mesh(mesh, options));
  Triples ours;
  for (const auto& p : ours_mesh.positions) ours.push_back({float(p[0]), float(p[1]), float(p[2])});
  theirs = sorted_unique(std::move(theirs));
  ours = sorted_unique(std::move(ours));
  std::size_t missing = 0;
  for (const auto& p : theirs) missing += !std::binary_search(ours.begin(), ours.end(), p);
  return {missing, theirs.size()};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_geometry MESH...\n");
    return 2;
  }
  const bool timing = std::getenv("POLYSTREAM_BENCH_NO_TIMING") == nullptr;
  std::vector<std::pair<std::string, IndexedMesh>> meshes;
  for (int i = 1; i < argc; ++i) {
    try {
      meshes.emplace_back(argv[i], load_mesh(argv[i]).mesh);
    } catch (const Error& error) {
      std::fprintf(stderr, "%s\n", error.what());
      return 1;
    }
  }

  std::printf("Geometry bits per vertex (degree coder order; within = share of vertices predicted within a polygon)\n");
  std::printf("%-20s %8s %7s | %13s %13s %13s %13s %13s | %8s\n", "mesh", "V", "poly%", "8 bits", "10 bits", "12 bits",
              "14 bits", "16 bits", "lossless");
  for (const auto& [path, mesh] : meshes) {
    std::size_t polygons = 0;
    for (std::size_t f = 0; f < mesh.face_count(); ++f) polygons += mesh.degree(f) > 3;
    std::printf("%-20s %8zu %6.1f%% |", stem(path).c_str(), mesh.vertex_count(),
                100.0 * double(polygons) / double(std::max<std::size_t>(1, mesh.face_count())));
    const double vertices = double(std::max<std::size_t>(1, mesh.vertex_count()));
    for (const unsigned bits : {8u, 10u, 12u, 14u, 16u}) {
      ConnectivityStats stats;
      encode_mesh(mesh, polystream_options(bits), nullptr, &stats);
      std::printf(" %6.2f (%3.0f%%)", stats.geometry.bits / vertices, 100.0 * stats.geometry.within_share());
    }
    ConnectivityStats stats;
    const CodedMesh lossless = encode_mesh(mesh, polystream_options(12, true), nullptr, &stats);
    std::printf(" | %6.2f%s\n", stats.geometry.bits / vertices,
                lossless.geometry.mode == CodedGeometry::Mode::float64 ? " (raw f64)" : "");
  }

  std::printf("\nTotal bytes, same quantization grid (Draco triangulates polygons: it codes the fan triangles; "
              "meshopt codecs without a general-purpose compressor)\n");
  std::printf("%-20s %4s | %9s | %9s %7s %9s %7s | %9s %7s | %12s %12s | %12s %12s\n", "mesh", "bits", "polystrm",
              "draco-10", "ours/", "draco-7", "ours/", "meshopt", "ours/", "draco10 enc/", "dec/", "meshopt enc/",
              "dec/");
  for (const auto& [path, decorated] : meshes) {
    // Draco is given positions and faces only: so is Polystream here (its lossless raw
    // attribute section would otherwise count normals, texture coordinates and colours).
    const IndexedMesh mesh = positions_and_faces(decorated);
    const std::vector<std::uint32_t> triangles = fan_triangles(mesh);
    const std::unique_ptr<draco::Mesh> dmesh = draco_mesh(mesh, triangles);
    for (const unsigned bits : {10u, 12u, 14u, 16u}) {
      const Measured ours = measure_polystream(mesh, bits, timing, path);
      const Measured draco10 = measure_draco(*dmesh, bits, 0, timing);
      const Measured draco7 = measure_draco(*dmesh, bits, 3, false);
      const Measured meshopt = measure_meshopt(mesh, triangles, bits, timing);
      const auto ratio = [](double a, double b) { return b > 0 ? a / b : 0.0; };
      std::printf("%-20s %4u | %9zu | %9zu %6.1f%% %9zu %6.1f%% | %9zu %6.1f%% | %12.2f %12.2f | %12.2f %12.2f\n",
                  stem(path).c_str(), bits, ours.bytes, draco10.bytes, 100.0 * ratio(double(ours.bytes), double(draco10.bytes)),
                  draco7.bytes, 100.0 * ratio(double(ours.bytes), double(draco7.bytes)), meshopt.bytes,
                  100.0 * ratio(double(ours.bytes), double(meshopt.bytes)),
                  ratio(draco10.encode_seconds, ours.encode_seconds), ratio(draco10.decode_seconds, ours.decode_seconds),
                  ratio(meshopt.encode_seconds, ours.encode_seconds), ratio(meshopt.decode_seconds, ours.decode_seconds));
    }
  }

  // Draco codes the referenced positions only, so where a mesh has others the table above
  // compares different content; this one compares the same (both sides on the referenced ones).
  bool header = false;
  for (const auto& [path, decorated] : meshes) {
    const IndexedMesh mesh = bench::referenced_only(positions_and_faces(decorated));
    const std::size_t dropped = decorated.vertex_count() - mesh.vertex_count();
    if (dropped == 0) continue;
    if (!header) {
      std::printf("\nThe same content as Draco's: meshes with unreferenced positions, coded without them on both sides\n");
      std::printf("%-20s %4s %9s | %9s | %9s %7s\n", "mesh", "bits", "dropped", "polystrm", "draco-10", "ours/");
      header = true;
    }
    const std::unique_ptr<draco::Mesh> dmesh = draco_mesh(mesh, fan_triangles(mesh));
    for (const unsigned bits : {10u, 12u, 14u, 16u}) {
      const Measured ours = measure_polystream(mesh, bits, false, path);
      const Measured draco10 = measure_draco(*dmesh, bits, 0, false);
      std::printf("%-20s %4u %9zu | %9zu | %9zu %6.1f%%\n", stem(path).c_str(), bits, dropped, ours.bytes, draco10.bytes,
                  100.0 * double(ours.bytes) / double(std::max<std::size_t>(1, draco10.bytes)));
    }
  }

  std::printf("\nDraco's grid: Draco's decoded positions missing from Polystream's --convention draco decode\n");
  for (const auto& [path, mesh] : meshes) {
    std::size_t unreferenced = mesh.vertex_count();
    std::vector<std::uint8_t> used(mesh.vertex_count(), 0);
    for (const auto v : mesh.face_vertices) unreferenced -= !used[v]++;
    if (unreferenced) {
      std::printf("%-20s skipped (%zu unreferenced positions change Draco's box)\n", stem(path).c_str(), unreferenced);
      continue;
    }
    const std::unique_ptr<draco::Mesh> dmesh = draco_mesh(mesh, fan_triangles(mesh));
    std::printf("%-20s", stem(path).c_str());
    for (const unsigned bits : {8u, 12u, 16u}) {
      const auto [missing, total] = draco_grid_mismatches(mesh, *dmesh, bits);
      std::printf("  %2u bits: %zu of %zu", bits, missing, total);
    }
    std::printf("\n");
  }
  return 0;
}
