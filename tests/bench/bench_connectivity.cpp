// Connectivity compression rates and speeds next to the dissertation's numbers.
//
//   bench_connectivity MESH...      (e.g. ../shared/meshes/*.obj ../shared/meshes/*.ply)
//
// For every mesh and coder: label bits per vertex (the dissertation's measure: Table 3.2 for
// Face Fixer on polygon meshes, Table 3.3 for triangle meshes; Tables 4.2 and 4.3 for the
// degree coder, whose "labels" are its whole traversal section: header, face and vertex
// degrees, add/split/merge symbols, offsets), all connectivity bytes per
// vertex (labels + component sizes + stitching of non-manifold cuts + set-aside faces; for
// Edgebreaker also the dummy vertices and fan diagonals that recover polygons, shown
// separately as "poly"; "grids" is Face Fixer with the quad grids of section 3.3, whose
// paper numbers are galleon 2.190 and beethoven 2.591), the degree coder's split count, and
// encode / decode speed in faces per second (best of several runs, positions included; the
// input is read once). Every decode is checked against the input (same polygons up to order)
// before its time counts. The degree coder runs with each focus strategy: degree (0-or-1
// slot, the default), degree-0 (0 slot only), degree-bfs (oldest 0 slot, breadth-first),
// degree-tg (the focus never moves); degree-sealed and degree-bfs-sealed are degree and
// degree-bfs with seal_holes (holes stop boundary growth, section 4.9). POLYSTREAM_BENCH_NO_TIMING=1
// prints rates only.
//
// Then, for the meshes with holes, the holes table: connectivity and geometry bits per vertex
// (12-bit quantization, the default) with holes coded as marked large faces (4.1) and with
// sealed holes (4.9), for the 0-or-1-slot and the breadth-first focus.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "core/analysis/analysis.h"
#include "core/common/error.h"
#include "core/connectivity/connectivity.h"
#include "core/io/io.h"

namespace {

using namespace ps;

// Tables 3.2 and 3.3: Face Fixer label bits per vertex (adaptive order-3 arithmetic coding).
const std::map<std::string, double> kPaperFaceFixer = {
    {"triceratops", 2.115}, {"galleon", 2.595}, {"cessna", 2.841}, {"beethoven", 2.890}, {"sandal", 2.602},
    {"shark", 1.670},       {"al", 2.926},      {"cupie", 2.307},  {"tommygun", 2.611},  {"cow", 2.213},
    {"teapot", 1.669},      {"bun_zipper", 1.73}, {"bunny", 1.73}, {"fandisk", 1.67},    {"bishop", 1.86},
    {"eight", 1.43},        {"femur", 3.05},    {"skull", 2.96},   {"phone", 2.70},
};

// Section 3.3: Face Fixer with greedy quad grids.
const std::map<std::string, double> kPaperQuadGrids = {
    {"teapot", 1.069}, {"shark", 1.374}, {"galleon", 2.190}, {"beethoven", 2.591}};

// Tables 4.2 and 4.3: degree coder bits per vertex and splits, by focus strategy.
struct PaperDegree {
  double current_bpv; int current_splits;
  double zero_one_bpv; int zero_one_splits;
  double zero_bpv; int zero_splits;
};
const std::map<std::string, PaperDegree> kPaperDegree = {
    {"triceratops", {1.311, 53, 1.189, 25, 1.262, 47}}, {"galleon", {2.309, 78, 2.093, 18, 2.122, 22}},
    {"cessna", {2.882, 172, 2.543, 28, 2.637, 58}},     {"beethoven", {2.431, 99, 2.102, 15, 2.155, 27}},
    {"sandal", {2.295, 85, 2.115, 25, 2.173, 33}},      {"shark", {0.818, 24, 0.756, 13, 0.759, 12}},
    {"al", {2.616, 92, 2.429, 14, 2.418, 15}},          {"cupie", {1.786, 56, 1.640, 15, 1.637, 15}},
    {"tommygun", {2.449, 131, 2.258, 32, 2.251, 37}},   {"cow", {2.313, 154, 1.781, 13, 1.811, 19}},
    {"teapot", {1.167, 10, 1.127, 3, 1.102, 3}},
};

struct Run {
  const char* name;
  ConnectivityCoder coder;
  ConnectivityOptions::Focus focus = ConnectivityOptions::Focus::zero_or_one_slot;
  bool seal_holes = false;
};
const Run kRuns[] = {
    {"facefixer", ConnectivityCoder::face_fixer},
    {"facefixer-reverse", ConnectivityCoder::face_fixer_decoder_order},
    {"facefixer-grids", ConnectivityCoder::face_fixer_quad_grids},
    {"edgebreaker", ConnectivityCoder::edgebreaker},
    {"degree", ConnectivityCoder::degree, ConnectivityOptions::Focus::zero_or_one_slot},
    {"degree-0", ConnectivityCoder::degree, ConnectivityOptions::Focus::zero_slot},
    {"degree-bfs", ConnectivityCoder::degree, ConnectivityOptions::Focus::breadth_first},
    {"degree-tg", ConnectivityCoder::degree, ConnectivityOptions::Focus::current},
    {"degree-sealed", ConnectivityCoder::degree, ConnectivityOptions::Focus::zero_or_one_slot, true},
    {"degree-bfs-sealed", ConnectivityCoder::degree, ConnectivityOptions::Focus::breadth_first, true},
};

// One row of the holes table.
struct HolesRow {
  std::string mesh;
  std::uint64_t vertices = 0, holes = 0;
  const char* focus = "";
  double connectivity[2] = {0, 0}, geometry[2] = {0, 0};  // [marked, sealed], bits per vertex
  std::uint64_t splits[2] = {0, 0};
};

std::string stem(const std::string& path) {
  std::string name = path.substr(path.find_last_of('/') + 1);
  return name.substr(0, name.find('.'));
}

template <typename F>
double best_seconds(F run) {
  double best = 1e30, total = 0;
  for (int i = 0; i < 20 && (i < 3 || total < 1.0); ++i) {
    const auto start = std::chrono::steady_clock::now();
    run();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    best = std::min(best, seconds);
    total += seconds;
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s MESH...\n", argv[0]);
    return 2;
  }
  const bool timing = std::getenv("POLYSTREAM_BENCH_NO_TIMING") == nullptr;
  std::printf("%-22s %7s %7s %3s %3s %3s %4s | %-17s %6s %6s %6s %6s %6s %6s | %9s %9s\n", "mesh", "verts", "faces",
              "cmp", "hol", "gen", "cuts", "coder", "labels", "total", "poly", "paper", "splits", "paper", "enc f/s",
              "dec f/s");
  std::printf("%s\n", std::string(154, '-').c_str());
  int status = 0;
  std::vector<HolesRow> holes_table;
  for (int a = 1; a < argc; ++a) {
    const std::string path = argv[a];
    IndexedMesh mesh;
    try {
      mesh = load_mesh(path).mesh;
    } catch (const Error& error) {
      std::fprintf(stderr, "%s\n", error.what());
      status = 1;
      continue;
    }
    const std::string name = stem(path);
    for (const Run& run : kRuns) {
      const ConnectivityCoder coder = run.coder;
      ConnectivityOptions options;
      options.coder = coder;
      options.focus = run.focus;
      options.seal_holes = run.seal_holes;
      options.geometry.lossless = true;  // exact decode check; bench_geometry measures positions
      ConnectivityStats stats;
      CodedMesh coded;
      try {
        coded = encode_mesh(mesh, options, nullptr, &stats);
        CompareOptions compare;
        compare.mode = CompareMode::up_to_order;
        const MeshComparison check = compare_meshes(mesh, decode_mesh(coded, path), compare);
        if (!check.equal) {
          std::fprintf(stderr, "%s: %s round trip differs: %s\n", path.c_str(), run.name,
                       check.first_difference.c_str());
          status = 1;
          continue;
        }
      } catch (const Error& error) {
        std::fprintf(stderr, "%s\n", error.what());
        status = 1;
        continue;
      }
      const double encode_seconds = timing ? best_seconds([&] { encode_mesh(mesh, options); }) : 0;
      const double decode_seconds = timing ? best_seconds([&] { decode_mesh(coded, path); }) : 0;
      const double vertices = double(stats.vertices);
      const auto paper = kPaperFaceFixer.find(name);
      char paper_text[16] = "", splits_text[16] = "", paper_splits[16] = "";
      if (paper != kPaperFaceFixer.end() && coder == ConnectivityCoder::face_fixer)
        std::snprintf(paper_text, sizeof paper_text, "%.3f", paper->second);
      const auto grid_paper = kPaperQuadGrids.find(name);
      if (grid_paper != kPaperQuadGrids.end() && coder == ConnectivityCoder::face_fixer_quad_grids)
        std::snprintf(paper_text, sizeof paper_text, "%.3f", grid_paper->second);
      if (coder == ConnectivityCoder::degree) {
        std::snprintf(splits_text, sizeof splits_text, "%llu", (unsigned long long)stats.label_counts["S"]);
        const auto degree_paper = kPaperDegree.find(name);
        if (degree_paper != kPaperDegree.end() && run.focus != ConnectivityOptions::Focus::breadth_first) {
          const PaperDegree& p = degree_paper->second;
          const bool zero = run.focus == ConnectivityOptions::Focus::zero_slot;
          const bool current = run.focus == ConnectivityOptions::Focus::current;
          std::snprintf(paper_text, sizeof paper_text, "%.3f", current ? p.current_bpv : zero ? p.zero_bpv : p.zero_one_bpv);
          std::snprintf(paper_splits, sizeof paper_splits, "%d",
                        current ? p.current_splits : zero ? p.zero_splits : p.zero_one_splits);
        }
      }
      if (coder == ConnectivityCoder::degree && stats.holes > 0 && !run.seal_holes &&
          (run.focus == ConnectivityOptions::Focus::zero_or_one_slot ||
           run.focus == ConnectivityOptions::Focus::breadth_first)) {
        HolesRow row;
        row.mesh = name;
        row.vertices = stats.vertices;
        row.holes = stats.holes;
        row.focus = run.focus == ConnectivityOptions::Focus::breadth_first ? "bfs" : "0-or-1";
        for (int sealed = 0; sealed < 2; ++sealed) {
          ConnectivityOptions quantized;
          quantized.coder = coder;
          quantized.focus = run.focus;
          quantized.seal_holes = sealed == 1;  // geometry: 12 bits, the default
          ConnectivityStats q;
          const CodedMesh c = encode_mesh(mesh, quantized, nullptr, &q);
          row.connectivity[sealed] = 8.0 * double(c.connectivity.size()) / double(q.vertices);
          row.geometry[sealed] = 8.0 * double(c.geometry.stream.size()) / double(q.vertices);
          row.splits[sealed] = q.label_counts["S"];
        }
        holes_table.push_back(row);
      }
      const long genus = long(stats.handles);
      std::printf("%-22s %7llu %7llu %3llu %3llu %3ld %4llu | %-17s %6.3f %6.3f %6.3f %6s %6s %6s | %9.0f %9.0f\n",
                  name.c_str(), (unsigned long long)stats.vertices, (unsigned long long)stats.faces,
                  (unsigned long long)stats.components, (unsigned long long)stats.holes, genus,
                  (unsigned long long)stats.cut_copies, run.name, stats.label_bits / vertices,
                  8.0 * double(coded.connectivity.size()) / vertices, stats.polygon_bits / vertices, paper_text,
                  splits_text, paper_splits, timing ? double(stats.faces) / encode_seconds : 0.0,
                  timing ? double(stats.faces) / decode_seconds : 0.0);
      std::fflush(stdout);
    }
  }
  if (!holes_table.empty()) {
    std::printf("\nholes: bits per vertex, marked large faces (4.1) against sealed holes (4.9), geometry at 12 bits\n");
    std::printf("%-14s %7s %5s %-6s | %8s %8s %6s | %8s %8s %6s | %7s %7s | %8s %8s\n", "mesh", "verts", "holes", "focus",
                "conn", "sealed", "diff", "geom", "sealed", "diff", "splits", "sealed", "total", "sealed");
    for (const HolesRow& r : holes_table)
      std::printf("%-14s %7llu %5llu %-6s | %8.3f %8.3f %+6.3f | %8.3f %8.3f %+6.3f | %7llu %7llu | %8.3f %8.3f\n",
                  r.mesh.c_str(), (unsigned long long)r.vertices, (unsigned long long)r.holes, r.focus,
                  r.connectivity[0], r.connectivity[1], r.connectivity[1] - r.connectivity[0], r.geometry[0],
                  r.geometry[1], r.geometry[1] - r.geometry[0], (unsigned long long)r.splits[0],
                  (unsigned long long)r.splits[1], r.connectivity[0] + r.geometry[0], r.connectivity[1] + r.geometry[1]);
  }
  return status;
}
