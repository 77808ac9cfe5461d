#pragma once
// Generated test meshes by category (closed, with holes, genus > 0, several components,
// large faces, triangles only, mixed polygons), for the connectivity coders' tests.

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <array>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "core/generate/generate.h"
#include "core/mesh/mesh.h"

namespace ps::coding_fixtures {

using Index = IndexedMesh::Index;

inline void add(IndexedMesh& mesh, std::initializer_list<Index> face) {
  const std::vector<Index> f(face);
  mesh.add_face(f);
}
inline void add(IndexedMesh& mesh, const std::vector<Index>& face) { mesh.add_face(face); }

// Quad grid of w x h cells in the plane (one border hole).
inline IndexedMesh grid(int w, int h) {
  IndexedMesh mesh;
  for (int y = 0; y <= h; ++y)
    for (int x = 0; x <= w; ++x) mesh.positions.push_back({double(x), double(y), 0.0});
  const auto at = [&](int x, int y) { return Index(y * (w + 1) + x); };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) add(mesh, {at(x, y), at(x + 1, y), at(x + 1, y + 1), at(x, y + 1)});
  return mesh;
}

// Triangle grid: each cell split along a diagonal.
inline IndexedMesh triangle_grid(int w, int h) {
  IndexedMesh mesh;
  for (int y = 0; y <= h; ++y)
    for (int x = 0; x <= w; ++x) mesh.positions.push_back({double(x), double(y), 0.0});
  const auto at = [&](int x, int y) { return Index(y * (w + 1) + x); };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      add(mesh, {at(x, y), at(x + 1, y), at(x + 1, y + 1)});
      add(mesh, {at(x, y), at(x + 1, y + 1), at(x, y + 1)});
    }
  return mesh;
}

// Quad torus with n x m cells (genus 1, closed).
inline IndexedMesh torus(int n, int m, bool triangles = false) {
  IndexedMesh mesh;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double u = 2 * M_PI * i / n, v = 2 * M_PI * j / m;
      mesh.positions.push_back({(2 + std::cos(v)) * std::cos(u), (2 + std::cos(v)) * std::sin(u), std::sin(v)});
    }
  const auto at = [&](int i, int j) { return Index(((i + n) % n) * m + (j + m) % m); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      if (triangles) {
        add(mesh, {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
        add(mesh, {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
      } else {
        add(mesh, {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
      }
    }
  return mesh;
}

// The outer surface of a set of unit voxels, as outward quads with shared corners. Voxel sets
// without edge- or corner-only contacts give manifold surfaces; a slab with k through-holes
// has genus k.
inline IndexedMesh voxel_surface(const std::set<std::array<int, 3>>& cells) {
  IndexedMesh mesh;
  std::map<std::array<int, 3>, Index> corner_index;
  const auto corner = [&](int x, int y, int z) {
    const std::array<int, 3> key{x, y, z};
    const auto found = corner_index.find(key);
    if (found != corner_index.end()) return found->second;
    const Index index = Index(mesh.positions.size());
    mesh.positions.push_back({double(x), double(y), double(z)});
    corner_index.emplace(key, index);
    return index;
  };
  for (const auto& c : cells) {
    const int x = c[0], y = c[1], z = c[2];
    const auto empty = [&](int dx, int dy, int dz) { return !cells.count({x + dx, y + dy, z + dz}); };
    if (empty(1, 0, 0)) add(mesh, {corner(x + 1, y, z), corner(x + 1, y + 1, z), corner(x + 1, y + 1, z + 1), corner(x + 1, y, z + 1)});
    if (empty(-1, 0, 0)) add(mesh, {corner(x, y, z), corner(x, y, z + 1), corner(x, y + 1, z + 1), corner(x, y + 1, z)});
    if (empty(0, 1, 0)) add(mesh, {corner(x, y + 1, z), corner(x, y + 1, z + 1), corner(x + 1, y + 1, z + 1), corner(x + 1, y + 1, z)});
    if (empty(0, -1, 0)) add(mesh, {corner(x, y, z), corner(x + 1, y, z), corner(x + 1, y, z + 1), corner(x, y, z + 1)});
    if (empty(0, 0, 1)) add(mesh, {corner(x, y, z + 1), corner(x + 1, y, z + 1), corner(x + 1, y + 1, z + 1), corner(x, y + 1, z + 1)});
    if (empty(0, 0, -1)) add(mesh, {corner(x, y, z), corner(x, y + 1, z), corner(x + 1, y + 1, z), corner(x + 1, y, z)});
  }
  return mesh;
}

inline IndexedMesh cube() { return voxel_surface({{0, 0, 0}}); }

// A (2k+1) x 3 x 1 slab with k square through-holes: genus k.
inline IndexedMesh holed_slab(int holes) {
  std::set<std::array<int, 3>> cells;
  for (int x = 0; x < 2 * holes + 1; ++x)
    for (int y = 0; y < 3; ++y)
      if (!(y == 1 && x % 2 == 1)) cells.insert({x, y, 0});
  return voxel_surface(cells);
}

inline IndexedMesh tetrahedron() {
  IndexedMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  add(mesh, {0, 2, 1});
  add(mesh, {0, 1, 3});
  add(mesh, {0, 3, 2});
  add(mesh, {1, 2, 3});
  return mesh;
}

// UV sphere: triangle fans at the poles, quads in between (closed, genus 0).
inline IndexedMesh uv_sphere(int rings, int segments, bool triangles = false) {
  IndexedMesh mesh;
  mesh.positions.push_back({0, 0, 1});
  for (int r = 1; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const double t = M_PI * r / rings, p = 2 * M_PI * s / segments;
      mesh.positions.push_back({std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)});
    }
  mesh.positions.push_back({0, 0, -1});
  const Index south = Index(mesh.positions.size() - 1);
  const auto at = [&](int r, int s) { return Index(1 + (r - 1) * segments + (s + segments) % segments); };
  for (int s = 0; s < segments; ++s) add(mesh, {0, at(1, s), at(1, s + 1)});
  for (int r = 1; r + 1 < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      if (triangles) {
        add(mesh, {at(r, s), at(r + 1, s), at(r + 1, s + 1)});
        add(mesh, {at(r, s), at(r + 1, s + 1), at(r, s + 1)});
      } else {
        add(mesh, {at(r, s), at(r + 1, s), at(r + 1, s + 1), at(r, s + 1)});
      }
    }
  for (int s = 0; s < segments; ++s) add(mesh, {at(rings - 1, s), south, at(rings - 1, s + 1)});
  return mesh;
}

// A prism whose caps are single n-gons (large faces), closed.
inline IndexedMesh prism(int n) {
  IndexedMesh mesh;
  for (int z = 0; z < 2; ++z)
    for (int i = 0; i < n; ++i)
      mesh.positions.push_back({std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n), double(z)});
  std::vector<Index> bottom, top;
  for (int i = 0; i < n; ++i) {
    bottom.push_back(Index(n - 1 - i));
    top.push_back(Index(n + i));
    add(mesh, {Index(i), Index((i + 1) % n), Index(n + (i + 1) % n), Index(n + i)});
  }
  add(mesh, bottom);
  add(mesh, top);
  return mesh;
}

// A grid with interior holes: the cells listed are left out.
inline IndexedMesh grid_with_holes(int w, int h, const std::set<std::pair<int, int>>& missing) {
  IndexedMesh mesh;
  for (int y = 0; y <= h; ++y)
    for (int x = 0; x <= w; ++x) mesh.positions.push_back({double(x), double(y), 0.0});
  const auto at = [&](int x, int y) { return Index(y * (w + 1) + x); };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (!missing.count({x, y})) add(mesh, {at(x, y), at(x + 1, y), at(x + 1, y + 1), at(x, y + 1)});
  return mesh;
}

// A mixed polygon mesh: a grid whose cells are merged into pentagons/hexagons in places and
// split into triangles in others.
inline IndexedMesh mixed_polygons(int w, int h) {
  IndexedMesh mesh;
  for (int y = 0; y <= h; ++y)
    for (int x = 0; x <= w; ++x) mesh.positions.push_back({double(x), double(y), 0.0});
  const auto at = [&](int x, int y) { return Index(y * (w + 1) + x); };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const int kind = (x * 7 + y * 3) % 5;
      if (kind == 0 && x + 1 < w) {  // a hexagon from two cells
        add(mesh, {at(x, y), at(x + 1, y), at(x + 2, y), at(x + 2, y + 1), at(x + 1, y + 1), at(x, y + 1)});
        ++x;
      } else if (kind == 1) {
        add(mesh, {at(x, y), at(x + 1, y), at(x + 1, y + 1)});
        add(mesh, {at(x, y), at(x + 1, y + 1), at(x, y + 1)});
      } else {
        add(mesh, {at(x, y), at(x + 1, y), at(x + 1, y + 1), at(x, y + 1)});
      }
    }
  }
  return mesh;
}

// A generated shape (core/generate) as an indexed mesh.
inline IndexedMesh generated(Shape shape, std::uint64_t faces, std::uint64_t seed = 0) {
  MeshBuilder builder;
  GenerateOptions options;
  options.faces = faces;
  options.seed = seed;
  generate(shape, options, builder);
  return builder.take();
}

// Appends b to a (a second component).
inline IndexedMesh concatenate(IndexedMesh a, const IndexedMesh& b, double shift = 10) {
  const Index base = Index(a.positions.size());
  for (auto p : b.positions) a.positions.push_back({p[0] + shift, p[1], p[2]});
  for (std::size_t f = 0; f < b.face_count(); ++f) {
    std::vector<Index> face;
    for (const Index v : b.face(f)) face.push_back(v + base);
    a.add_face(face);
  }
  return a;
}

using OpenMeshPoly = OpenMesh::PolyMesh_ArrayKernelT<>;

// The OpenMesh mesh of a manifold IndexedMesh; throws when OpenMesh refuses a face.
inline OpenMeshPoly to_openmesh(const IndexedMesh& mesh) {
  OpenMeshPoly om;
  std::vector<OpenMeshPoly::VertexHandle> handles;
  for (const auto& p : mesh.positions) handles.push_back(om.add_vertex(OpenMeshPoly::Point(float(p[0]), float(p[1]), float(p[2]))));
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    std::vector<OpenMeshPoly::VertexHandle> face;
    for (const Index v : mesh.face(f)) face.push_back(handles[v]);
    if (!om.add_face(face).is_valid()) throw std::runtime_error("fixture face " + std::to_string(f) + " is not manifold");
  }
  return om;
}

// The named fixtures every connectivity coder runs over.
inline std::vector<std::pair<std::string, IndexedMesh>> manifold_fixtures() {
  std::vector<std::pair<std::string, IndexedMesh>> all;
  all.emplace_back("tetrahedron", tetrahedron());
  all.emplace_back("cube", cube());
  all.emplace_back("grid 1x1", grid(1, 1));
  all.emplace_back("grid 7x5", grid(7, 5));
  all.emplace_back("triangle grid 6x6", triangle_grid(6, 6));
  all.emplace_back("torus 8x6", torus(8, 6));
  all.emplace_back("triangle torus 7x5", torus(7, 5, true));
  all.emplace_back("genus 2 slab", holed_slab(2));
  all.emplace_back("genus 3 slab", holed_slab(3));
  all.emplace_back("uv sphere", uv_sphere(6, 9));
  all.emplace_back("triangle uv sphere", uv_sphere(7, 8, true));
  all.emplace_back("prism 12", prism(12));
  all.emplace_back("prism 40", prism(40));
  all.emplace_back("grid with holes", grid_with_holes(9, 7, {{2, 2}, {3, 2}, {6, 4}, {4, 5}}));
  all.emplace_back("mixed polygons", mixed_polygons(11, 7));
  all.emplace_back("three components", concatenate(concatenate(cube(), torus(5, 4)), grid_with_holes(4, 4, {{1, 1}}), 20));
  all.emplace_back("torus with holes", [] {
    IndexedMesh t = torus(9, 7);
    IndexedMesh out;
    out.positions = t.positions;
    for (std::size_t f = 0; f < t.face_count(); ++f)
      if (f != 10 && f != 11 && f != 40) out.add_face(std::vector<Index>(t.face(f).begin(), t.face(f).end()));
    return out;
  }());
  return all;
}

}  // namespace ps::coding_fixtures
