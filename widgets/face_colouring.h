#pragma once
// Per-face colourings of a mesh view, written IN PLACE into the poly data's face colour
// array (recolouring never rebuilds the mesh), and the lookup tables their legends show.
//
// - degree: categorical, one colour per face degree class (<3 degenerate, 3, 4, 5, 6, 7+).
// - order:  continuous, face f gets ramp(f / (F - 1)): the layout colouring of the
//           dissertation's Figure 1.2, which shows how coherently a mesh is ordered (a
//           coherent layout is a smooth sweep, an incoherent one is confetti).

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <vtkSmartPointer.h>

#include "core/mesh/mesh.h"

class vtkLookupTable;
class vtkUnsignedCharArray;

namespace ps::gui {

// external: the colours belong to someone else (the traversal view writes them); apply_colouring
// leaves them as they are and the view shows no legend.
enum class FaceColouring : std::uint8_t { uniform, degree, order, external, vertex_order, vertex_span };

using Rgb = std::array<std::uint8_t, 3>;

struct DegreeClass {
  std::string_view label;
  Rgb colour;
};
// The degree classes in legend order: "<3", "3", "4", "5", "6", "7+".
std::span<const DegreeClass> degree_classes();
// The index into degree_classes() of a face of this degree.
std::size_t degree_class(std::size_t degree);

// The continuous ramp of the order colouring, t in [0, 1] (clamped): blue, cyan, green,
// yellow, red.
Rgb order_ramp(double t);

// The colour every face gets in the uniform colouring.
inline constexpr Rgb kUniformColour{200, 200, 190};
// The colour of border edges (the rims of holes), drawn over every colouring: a pink that is
// neither in the degree palette nor on the order ramp.
inline constexpr Rgb kBorderColour{255, 0, 160};

// A face's vertex span: largest - smallest of its vertex indices + 1 (0 for a face without
// vertices). This is core/stream's per-face triangle span of stream_indexed_mesh_as_stored,
// the height of the face's column in the layout diagram.
std::uint64_t face_vertex_span(const IndexedMesh& mesh, std::size_t face);

// The vertex order colouring's value of a face: the mean of its corners' v / (V - 1), in [0, 1].
// The mean (not the first corner, nor colours interpolated across the face): one colour per
// face keeps the colour array per cell, so recolouring, highlighting and picking stay per
// face; a face whose corners lie far apart in the vertex order shows up in the span colouring,
// which says it directly, instead of as a gradient across it.
double vertex_order_value(const IndexedMesh& mesh, std::size_t face);

// How the vertex span colouring maps spans to the ramp: [low, high] are the smallest and largest
// span of the mesh's faces; log when high / low > kLogSpanRatio (then t = log(s / low) /
// log(high / low)), else linear.
inline constexpr double kLogSpanRatio = 50.0;
struct SpanScale {
  std::uint64_t low = 1, high = 1;
  bool log = false;
  double position(std::uint64_t span) const;  // in [0, 1]
};
SpanScale span_scale(const IndexedMesh& mesh);

// Writes the colouring of every face into `colours` (3 components, one tuple per face, as
// made by make_polydata) and marks it modified. O(faces).
void apply_colouring(const IndexedMesh& mesh, FaceColouring colouring, vtkUnsignedCharArray* colours);

// The categorical legend of the degree colouring: one entry per degree class present in
// `mesh` (a pure quad mesh gets one, not six), labelled with its face count ("4 sides: 1200").
struct LegendEntry {
  std::string label;
  Rgb colour;
};
std::vector<LegendEntry> degree_legend(const IndexedMesh& mesh);

// 1234567 as "1,234,567", as the statistics panel prints counts.
std::string grouped(std::uint64_t n);

// The continuous legend of the order colouring: the ramp over face numbers 0 .. F-1, for a
// vtkScalarBarActor.
vtkSmartPointer<vtkLookupTable> order_lookup_table(std::size_t face_count);
// The vertex span colouring's legend: the ramp over [low, high], log-scaled when scale.log.
vtkSmartPointer<vtkLookupTable> span_lookup_table(const SpanScale& scale);

}  // namespace ps::gui
