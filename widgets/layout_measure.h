#pragma once
// What the reorder view shows of one mesh's layout: the layout diagram of the mesh as stored
// (core/stream LayoutRaster over stream_indexed_mesh_as_stored: faces along x, vertices along
// y, the dissertation's Figure 1.2) and its layout quality (core/reorder
// measure_layout_quality: the stream metrics of its compact pre-order stream, the numbers
// `polystream metrics FILE` prints for the mesh written in this order, plus the stored spans
// and meshoptimizer's cache statistics). Plain functions, run on a worker thread.

#include <QImage>
#include <QSize>
#include <QString>

#include <vector>

#include "core/mesh/mesh.h"
#include "core/reorder/reorder.h"
#include "core/stream/stream.h"

namespace ps::gui {

// An RGBA8 image of core/stream as a QImage (a deep copy).
QImage to_qimage(const RgbaImage& image);

// The layout diagram of `mesh` as stored, `size` pixels (clamped to what LayoutRaster takes).
QImage layout_diagram(const IndexedMesh& mesh, QSize size);

struct LayoutMeasurement {
  LayoutQuality quality;
  QImage diagram;
};
LayoutMeasurement measure_layout(const IndexedMesh& mesh, QSize diagram_size);

// One row of the metrics table: its name, its value as shown and as a number, and whether
// smaller is better (so the change can be judged).
struct MetricRow {
  QString name;
  double value = 0;
  QString text;
  bool lower_is_better = true;
  int decimals = 0;
};
std::vector<MetricRow> metric_rows(const LayoutQuality& quality);

}  // namespace ps::gui
