// Decoding, Polystream against Draco, counted in instructions rather than timed: on a shared,
// noisy machine (and in a VM without hardware counters) callgrind's instruction count is the
// stable measure of decode work. Each run decodes one file of one coder N times inside
// decode_loop, the only function callgrind collects:
//
//   valgrind --tool=callgrind --collect-atstart=no --toggle-collect=decode_loop
//            bench_decode_profile MESH polystream|draco [BITS=12] [N=10]
//
// then `callgrind_annotate` shows where the instructions go, and the ratio of the two coders'
// totals ("Collected" / N) is what "decoding at least as fast as Draco" asks. Both decode the
// same input as bench_geometry's table: positions and faces, Draco the fan triangles at
// compression level 10; Polystream reads the container and decodes to an IndexedMesh.
// Without valgrind it prints the wall time per decode as well (noisy; for orientation).

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "core/common/error.h"
#include "core/connectivity/connectivity.h"
#include "core/io/io.h"
#include "tests/bench/draco_peer.h"

namespace {

using namespace ps;

struct Work {
  const std::vector<std::uint8_t>* polystream = nullptr;
  const draco::EncoderBuffer* draco = nullptr;
  std::size_t draco_faces = 0;
  std::size_t faces = 0;
};

}  // namespace

// Not inlined and not mangled: callgrind's --toggle-collect names it.
extern "C" __attribute__((noinline)) std::size_t decode_loop(const Work* work, int iterations) {
  std::size_t faces = 0;
  for (int i = 0; i < iterations; ++i) {
    if (work->polystream != nullptr) {
      faces += decode_mesh(read_coded_mesh(*work->polystream, "bench"), "bench").face_count();
    } else {
      bench::draco_decode(*work->draco, work->draco_faces);
      faces += work->draco_faces;
    }
  }
  return faces;
}

int main(int argc, char** argv) {
  if (argc < 3 || (std::strcmp(argv[2], "polystream") != 0 && std::strcmp(argv[2], "draco") != 0)) {
    std::fprintf(stderr, "usage: bench_decode_profile MESH polystream|draco [BITS=12] [N=10]\n");
    return 2;
  }
  const unsigned bits = argc > 3 ? unsigned(std::atoi(argv[3])) : 12u;
  const int iterations = argc > 4 ? std::atoi(argv[4]) : 10;
  IndexedMesh mesh;
  try {
    mesh = bench::positions_and_faces(load_mesh(argv[1]).mesh);
  } catch (const Error& error) {
    std::fprintf(stderr, "%s\n", error.what());
    return 1;
  }
  Work work;
  std::vector<std::uint8_t> polystream;
  draco::EncoderBuffer draco_file;
  if (std::strcmp(argv[2], "polystream") == 0) {
    ConnectivityOptions options;
    options.geometry.bits = bits;
    polystream = write_coded_mesh(encode_mesh(mesh, options));
    work.polystream = &polystream;
  } else {
    const std::vector<std::uint32_t> triangles = bench::fan_triangles(mesh);
    const std::unique_ptr<draco::Mesh> dmesh = bench::draco_mesh(mesh, triangles);
    draco_file = bench::draco_encode(*dmesh, bits, 0);
    work.draco = &draco_file;
    work.draco_faces = dmesh->num_faces();
  }
  const auto start = std::chrono::steady_clock::now();
  const std::size_t faces = decode_loop(&work, iterations);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s %s %u bits: %zu bytes, %d decodes, %zu faces, %.3f ms per decode\n", argv[1], argv[2], bits,
              work.polystream != nullptr ? polystream.size() : draco_file.size(), iterations, faces,
              1000.0 * seconds / std::max(1, iterations));
  return 0;
}
