// The prediction plan (core/geometry/prediction.cpp) frozen on meshes that reach its corner
// cases: edges with three or more faces, faces that repeat a vertex, faces of one and two
// corners, vertices with more than the 256 corners the searches look at. Encoder and decoder
// both build this plan, so any change in it changes the bitstream. The hashes were taken from
// the planner that scans the corners around the far vertex for every across lookup; a table of
// the faces across each edge (tried and reverted, core/geometry/README.md) gave the same plans.

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry/prediction.h"
#include "tests/core/connectivity_fixtures.h"

namespace ps {
namespace {

using geometry::PlannedVertex;

// FNV-1a over every position's vertex, rule, count and the candidates that count covers.
std::uint64_t plan_hash(const IndexedMesh& mesh) {
  std::uint64_t hash = 1469598103934665603ull;
  const auto mix = [&](std::uint64_t value) {
    for (int k = 0; k < 8; ++k) {
      hash ^= (value >> (8 * k)) & 0xFF;
      hash *= 1099511628211ull;
    }
  };
  std::uint64_t planned = 0;
  geometry::plan_prediction(std::uint32_t(mesh.vertex_count()), {mesh.face_offsets, mesh.face_vertices},
                            [&](const PlannedVertex& p) {
                              ++planned;
                              mix(p.vertex);
                              mix(std::uint64_t(p.rule));
                              mix(p.count);
                              for (int c = 0; c < p.count; ++c) {
                                mix(p.candidates[c].p1);
                                mix(p.candidates[c].p2);
                                mix(p.candidates[c].p3);
                                mix(std::uint64_t(std::uint32_t(p.candidates[c].coefficient)));
                              }
                            });
  EXPECT_EQ(planned, mesh.vertex_count());
  return hash;
}

// Faces of 1 to 7 corners drawn from `vertices` vertices, repeats allowed: with few vertices
// most edges have many faces and many faces name a vertex twice.
IndexedMesh soup(std::uint32_t vertices, int faces, std::uint32_t seed) {
  IndexedMesh mesh;
  mesh.positions.assign(vertices, {0, 0, 0});
  std::uint32_t state = seed;
  const auto next = [&](std::uint32_t bound) {
    state = state * 1664525u + 1013904223u;
    return (state >> 8) % bound;
  };
  for (int f = 0; f < faces; ++f) {
    std::vector<IndexedMesh::Index> face(1 + next(7));
    for (auto& v : face) v = next(vertices);
    mesh.add_face(face);
  }
  return mesh;
}

// A fan of `spokes` triangles around vertex 0 (more corners than the searches look at), a ring
// of quads around it, and a book of five triangles on the first spoke's edge.
IndexedMesh hub(std::uint32_t spokes) {
  IndexedMesh mesh;
  mesh.positions.assign(2 * spokes + 4, {0, 0, 0});
  const auto rim = [&](std::uint32_t i) { return 1 + i % spokes; };
  const auto outer = [&](std::uint32_t i) { return 1 + spokes + i % spokes; };
  for (std::uint32_t i = 0; i < spokes; ++i) coding_fixtures::add(mesh, {0, rim(i), rim(i + 1)});
  for (std::uint32_t i = 0; i < spokes; ++i) coding_fixtures::add(mesh, {rim(i), outer(i), outer(i + 1), rim(i + 1)});
  for (std::uint32_t k = 0; k < 5; ++k) coding_fixtures::add(mesh, {0, rim(0), 2 * spokes + 1 + k % 3});
  return mesh;
}

TEST(GeometryPlan, NonManifoldAndDegenerateFacesKeepTheirPlan) {
  const std::vector<std::pair<std::string, IndexedMesh>> meshes = {
      {"soup-40", soup(40, 400, 1)},
      {"soup-8", soup(8, 600, 2)},
      {"soup-300", soup(300, 3000, 3)},
      {"hub-300", hub(300)},
      {"hub-40", hub(40)},
      {"mixed-polygons", coding_fixtures::mixed_polygons(9, 7)},
      {"triangle-grid", coding_fixtures::triangle_grid(11, 8)},
  };
  const std::vector<std::uint64_t> expected = {17804902815342688100ull, 9144223354748615353ull, 17669937140817077789ull,
                                               13232133897296822049ull, 15645343006304627006ull, 12546541878888612976ull,
                                               15163110186675494468ull};
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    SCOPED_TRACE(meshes[m].first);
    EXPECT_EQ(plan_hash(meshes[m].second), expected[m]);
  }
}

}  // namespace
}  // namespace ps
