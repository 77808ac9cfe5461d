// The streaming coder (core/streamcode; chapters-5-9 brief section 4) against the SMC
// numbers and the in-core degree coder: for each mesh, in the file's own face order and after
// the breadth-first and Hilbert reorders, bytes and bits per vertex at B bits (default 16),
// encode and decode throughput (million faces per second, best of R runs), the stream width;
// each order in mode 1 (positions at each vertex, the default) and mode 3 ("block positions":
// at each block's end).
//
//   bench_streamcode [--bits B] [--runs R] FILE...
//   bench_streamcode --decode [--runs R] FILE.pss...   decode throughput of coded files (e.g. the
//                     100M-face benchmark's), into a sink that only counts: no output format's cost
//
// The degree coder row is `polystream encode --bits B` in process (encode_mesh +
// write_coded_mesh) on the positions and faces alone. Not a test: ctest never runs it.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/connectivity/connectivity.h"
#include "core/io/io.h"
#include "core/reorder/reorder.h"
#include "core/stream/stream.h"
#include "core/streamcode/streamcode.h"

namespace {

class NullSink final : public ps::StreamSink {
 public:
  void vertex(const std::array<double, 3>&) override { ++events; }
  void face(std::span<const ps::StreamIndex>) override { ++events; }
  void finalize(ps::StreamIndex) override { ++events; }
  std::uint64_t events = 0;
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Where the bits went, in bits per vertex (one more encoding, with the breakdown on).
std::vector<std::string> breakdowns;
void breakdown(const std::string& name, const std::string& order, const ps::IndexedMesh& mesh, ps::StreamCodeOptions options) {
  options.breakdown = true;
  std::vector<std::uint8_t> bytes;
  const auto encoder = ps::open_stream_encoder(bytes, options);
  ps::stream_indexed_mesh(mesh, *encoder);
  const ps::StreamCodeStats& stats = encoder->stats();
  const ps::StreamCodeBits& b = stats.bits;
  const double v = double(stats.vertices);
  char line[512];
  std::snprintf(line, sizeof line,
                "| %s | %s | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |",
                name.c_str(), order.c_str(), b.op / v, b.degree / v, b.old_flag / v, b.edge / v, b.cache / v, b.index / v,
                b.candidates / v, b.next / v, b.final / v, b.none / v, b.delta / v, b.across / v, b.within / v);
  breakdowns.push_back(line);
}

void row(const std::string& name, const std::string& order, const ps::IndexedMesh& mesh, unsigned bits, int runs,
         bool floating = false, bool block_positions = false) {
  ps::StreamCodeOptions options;
  options.bits = bits;
  options.floating = floating;
  options.block_positions = block_positions;
  std::vector<std::uint8_t> bytes;
  ps::StreamCodeStats stats;
  double encode = 1e30, decode = 1e30;
  for (int r = 0; r < runs; ++r) {
    bytes.clear();
    const auto start = std::chrono::steady_clock::now();
    const auto encoder = ps::open_stream_encoder(bytes, options);
    ps::stream_indexed_mesh(mesh, *encoder);
    encode = std::min(encode, seconds_since(start));
    stats = encoder->stats();
  }
  for (int r = 0; r < runs; ++r) {
    NullSink sink;
    const auto start = std::chrono::steady_clock::now();
    ps::decode_stream_code(bytes, name, sink);
    decode = std::min(decode, seconds_since(start));
  }
  const double v = double(stats.vertices), f = double(stats.faces);
  std::printf("| %s | %s | %llu | %llu | %zu | %.2f | %.2f | %.2f | %.2f | %.2f | %llu |\n", name.c_str(), order.c_str(),
              static_cast<unsigned long long>(stats.vertices), static_cast<unsigned long long>(stats.faces), bytes.size(),
              8.0 * double(bytes.size()) / v, stats.connectivity_bits / v, stats.geometry_bits / v, f / encode / 1e6,
              f / decode / 1e6, static_cast<unsigned long long>(stats.width));
  std::fflush(stdout);
  breakdown(name, order, mesh, options);
}

// Decodes a mapped .pss file into the counting sink (best of R runs): the decoder's
// own throughput, without the cost of writing a mesh file or the disk.
void decode_row(const std::string& file, int runs) {
  double best = 1e30;
  ps::StreamDecodeResult result{};
  for (int r = 0; r < runs; ++r) {
    NullSink sink;
    const auto start = std::chrono::steady_clock::now();
    result = ps::decode_stream_code_file(file, sink);  // mapped; after the first run from the page cache
    best = std::min(best, seconds_since(start));
  }
  const std::string name = file.substr(file.find_last_of('/') + 1);
  std::printf("| %s | %llu | %llu | %llu | %.2f | %.2f |\n", name.c_str(), static_cast<unsigned long long>(result.vertices),
              static_cast<unsigned long long>(result.faces), static_cast<unsigned long long>(std::filesystem::file_size(file)), best,
              double(result.faces) / best / 1e6);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  unsigned bits = 16;
  int runs = 3;
  bool decode_only = false;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--decode") decode_only = true;
    else if (arg == "--bits" && i + 1 < argc) bits = static_cast<unsigned>(std::atoi(argv[++i]));
    else if (arg == "--runs" && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
    else files.push_back(arg);
  }
  if (files.empty()) {
    std::fprintf(stderr, "usage: bench_streamcode [--bits B] [--runs R] FILE...\n"
                         "       bench_streamcode --decode [--runs R] FILE.pss...\n");
    return 1;
  }
  if (decode_only) {
    std::printf("| file | V | F | bytes | decode s (best of %d) | dec Mf/s |\n|---|---|---|---|---|---|\n", runs);
    try {
      for (const std::string& file : files) decode_row(file, runs);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_streamcode: %s\n", e.what());
      return 1;
    }
    return 0;
  }
  std::printf("| mesh | order | V | F | bytes | bpv | conn bpv | geom bpv | enc Mf/s | dec Mf/s | width |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  try {
    for (const std::string& file : files) {
      const std::string name = file.substr(file.find_last_of('/') + 1);
      ps::IndexedMesh mesh = ps::load_mesh(file).mesh;
      row(name, "file", mesh, bits, runs);
      row(name, "file, block positions", mesh, bits, runs, false, true);
      // The bounding-box-less float coding at k and k + 1 bits (its step is 2^(floor(log2 L) + 1 - k),
      // between 1 and 2 times L / 2^k, against L / (2^B - 1) here), and lossless float32.
      row(name, "file, float k=" + std::to_string(bits), mesh, bits, runs, true);
      row(name, "file, float k=" + std::to_string(bits + 1), mesh, bits + 1, runs, true);
      row(name, "file, lossless float", mesh, 0, runs, true);
      for (const ps::ReorderMethod method : {ps::ReorderMethod::breadth_first, ps::ReorderMethod::hilbert}) {
        ps::ReorderOptions reorder;
        reorder.method = method;
        const ps::IndexedMesh reordered = ps::apply_order(mesh, ps::compute_order(mesh, reorder));
        row(name, std::string(ps::reorder_method_name(method)), reordered, bits, runs);
        row(name, std::string(ps::reorder_method_name(method)) + ", block positions", reordered, bits, runs, false, true);
      }
      ps::ConnectivityOptions degree;
      degree.geometry.bits = bits;
      // Positions and faces only, as in a stream (bun_zipper's confidence and intensity would
      // otherwise travel raw in the attribute section).
      ps::IndexedMesh bare;
      bare.positions = mesh.positions;
      bare.position_type = mesh.position_type;
      bare.face_offsets = mesh.face_offsets;
      bare.face_vertices = mesh.face_vertices;
      const auto start = std::chrono::steady_clock::now();
      const std::vector<std::uint8_t> coded = ps::write_coded_mesh(ps::encode_mesh(bare, degree));
      const double seconds = seconds_since(start);
      std::printf("| %s | degree coder (in core) | %zu | %zu | %zu | %.2f | | | %.2f | | |\n", name.c_str(),
                  mesh.vertex_count(), mesh.face_count(), coded.size(), 8.0 * double(coded.size()) / double(mesh.vertex_count()),
                  double(mesh.face_count()) / seconds / 1e6);
    }
    std::printf("\nBits per vertex by category (positions by prediction rule):\n\n");
    std::printf("| mesh | order | op | degree | old flag | edge | cache | index | candidates | next | final | none | delta | across | within |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const std::string& line : breakdowns) std::printf("%s\n", line.c_str());
  } catch (const ps::Error& error) {
    std::fprintf(stderr, "bench_streamcode: %s\n", error.what());
    return 1;
  }
  return 0;
}
