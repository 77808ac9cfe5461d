#include "widgets/face_colouring.h"

#include <vtkLookupTable.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

namespace ps::gui {
namespace {

constexpr DegreeClass kDegreeClasses[] = {
    {"<3", {90, 90, 90}},     {"3", {231, 111, 81}},   {"4", {138, 177, 205}},
    {"5", {233, 196, 106}},   {"6", {42, 157, 143}},   {"7+", {155, 93, 229}},
};

constexpr std::array<Rgb, 5> kRampStops{{
    {40, 70, 200}, {40, 190, 220}, {70, 190, 80}, {240, 220, 50}, {215, 45, 40},
}};

constexpr int kRampEntries = 256;

// The ramp quantised to the legends' entries, so the faces and the scalar bars agree exactly.
std::array<Rgb, kRampEntries> ramp_table() {
  std::array<Rgb, kRampEntries> table{};
  for (int i = 0; i < kRampEntries; ++i) table[i] = order_ramp(i / double(kRampEntries - 1));
  return table;
}

vtkSmartPointer<vtkLookupTable> ramp_lookup_table(double low, double high, bool log) {
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  if (log) table->SetScaleToLog10();
  table->SetRange(low, high > low ? high : low + 1.0);
  table->SetNumberOfTableValues(kRampEntries);
  // SetTableValue marks the table as explicitly filled, so Build() (the legend calls it)
  // keeps these colours instead of regenerating a hue ramp; it must stay the last change.
  for (int i = 0; i < kRampEntries; ++i) {
    const Rgb c = order_ramp(i / double(kRampEntries - 1));
    table->SetTableValue(i, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0, 1.0);
  }
  return table;
}

}  // namespace

std::uint64_t face_vertex_span(const IndexedMesh& mesh, std::size_t face) {
  const std::span<const IndexedMesh::Index> corners = mesh.face(face);
  if (corners.empty()) return 0;
  const auto [low, high] = std::minmax_element(corners.begin(), corners.end());
  return std::uint64_t(*high) - *low + 1;
}

double vertex_order_value(const IndexedMesh& mesh, std::size_t face) {
  const std::span<const IndexedMesh::Index> corners = mesh.face(face);
  if (corners.empty() || mesh.vertex_count() < 2) return 0.0;
  double sum = 0;
  for (const IndexedMesh::Index v : corners) sum += double(v);
  return std::clamp(sum / double(corners.size()) / double(mesh.vertex_count() - 1), 0.0, 1.0);
}

double SpanScale::position(std::uint64_t span) const {
  if (high <= low) return 0.0;
  const double s = double(std::clamp(span, low, high));
  if (log) return std::log(s / double(low)) / std::log(double(high) / double(low));
  return (s - double(low)) / double(high - low);
}

SpanScale span_scale(const IndexedMesh& mesh) {
  SpanScale scale;
  bool any = false;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const std::uint64_t span = face_vertex_span(mesh, f);
    if (span == 0) continue;
    scale.low = any ? std::min(scale.low, span) : span;
    scale.high = any ? std::max(scale.high, span) : span;
    any = true;
  }
  scale.log = double(scale.high) > kLogSpanRatio * double(scale.low);
  return scale;
}

std::string grouped(std::uint64_t n) {
  const std::string digits = std::to_string(n);
  std::string out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

std::span<const DegreeClass> degree_classes() { return kDegreeClasses; }

std::size_t degree_class(std::size_t degree) {
  if (degree < 3) return 0;
  return std::min<std::size_t>(degree - 2, std::size(kDegreeClasses) - 1);
}

Rgb order_ramp(double t) {
  t = std::clamp(std::isnan(t) ? 0.0 : t, 0.0, 1.0);
  const double scaled = t * static_cast<double>(kRampStops.size() - 1);
  const auto low = std::min(static_cast<std::size_t>(scaled), kRampStops.size() - 2);
  const double w = scaled - static_cast<double>(low);
  Rgb rgb{};
  for (int k = 0; k < 3; ++k)
    rgb[k] = static_cast<std::uint8_t>(
        std::lround((1.0 - w) * kRampStops[low][k] + w * kRampStops[low + 1][k]));
  return rgb;
}

void apply_colouring(const IndexedMesh& mesh, FaceColouring colouring, vtkUnsignedCharArray* colours) {
  assert(colours->GetNumberOfComponents() == 3);
  assert(static_cast<std::size_t>(colours->GetNumberOfTuples()) == mesh.face_count());
  std::uint8_t* out = colours->GetPointer(0);
  const std::size_t faces = mesh.face_count();
  auto put = [&out](const Rgb& rgb) {
    *out++ = rgb[0];
    *out++ = rgb[1];
    *out++ = rgb[2];
  };
  switch (colouring) {
    case FaceColouring::uniform:
      for (std::size_t f = 0; f < faces; ++f) put(kUniformColour);
      break;
    case FaceColouring::degree:
      for (std::size_t f = 0; f < faces; ++f) put(kDegreeClasses[degree_class(mesh.degree(f))].colour);
      break;
    case FaceColouring::order: {
      // Quantise to the legend's entries so the faces and the scalar bar agree exactly.
      std::array<Rgb, kRampEntries> table = ramp_table();
      const double scale = faces > 1 ? double(kRampEntries - 1) / double(faces - 1) : 0.0;
      for (std::size_t f = 0; f < faces; ++f) put(table[std::lround(double(f) * scale)]);
      break;
    }
    case FaceColouring::vertex_order: {
      std::array<Rgb, kRampEntries> table = ramp_table();
      for (std::size_t f = 0; f < faces; ++f) put(table[std::lround(vertex_order_value(mesh, f) * (kRampEntries - 1))]);
      break;
    }
    case FaceColouring::vertex_span: {
      std::array<Rgb, kRampEntries> table = ramp_table();
      const SpanScale scale = span_scale(mesh);
      for (std::size_t f = 0; f < faces; ++f)
        put(table[std::lround(scale.position(face_vertex_span(mesh, f)) * (kRampEntries - 1))]);
      break;
    }
    case FaceColouring::external: return;
  }
  colours->Modified();
}

std::vector<LegendEntry> degree_legend(const IndexedMesh& mesh) {
  std::array<std::size_t, std::size(kDegreeClasses)> counts{};
  for (std::size_t f = 0; f < mesh.face_count(); ++f) ++counts[degree_class(mesh.degree(f))];
  std::vector<LegendEntry> entries;
  for (std::size_t i = 0; i < counts.size(); ++i)
    if (counts[i] > 0)
      entries.push_back({std::string(kDegreeClasses[i].label) + " sides: " + grouped(counts[i]),
                         kDegreeClasses[i].colour});
  return entries;
}

vtkSmartPointer<vtkLookupTable> order_lookup_table(std::size_t face_count) {
  return ramp_lookup_table(0.0, face_count > 1 ? double(face_count - 1) : 1.0, false);
}

vtkSmartPointer<vtkLookupTable> span_lookup_table(const SpanScale& scale) {
  return ramp_lookup_table(double(scale.low), double(scale.high), scale.log);
}

}  // namespace ps::gui
