#include "widgets/layout_measure.h"

#include <algorithm>

#include "widgets/layout_render_job.h"
#include "widgets/number_text.h"

namespace ps::gui {

QImage to_qimage(const RgbaImage& image) {
  if (image.width == 0 || image.height == 0) return {};
  const QImage view(image.pixels.data(), int(image.width), int(image.height), int(image.width) * 4,
                    QImage::Format_RGBA8888);
  return view.copy();
}

QImage layout_diagram(const IndexedMesh& mesh, QSize size) {
  return render_layout(mesh, {0, mesh.face_count(), 0, mesh.vertex_count()},
                       QSize(std::clamp(size.width(), 1, 4096), std::clamp(size.height(), 1, 4096)));
}

LayoutMeasurement measure_layout(const IndexedMesh& mesh, QSize diagram_size) {
  LayoutMeasurement measurement;
  measurement.quality = measure_layout_quality(mesh);
  measurement.diagram = layout_diagram(mesh, diagram_size);
  return measurement;
}

std::vector<MetricRow> metric_rows(const LayoutQuality& q) {
  const StreamMetrics& m = q.stream;
  auto count = [](const char* name, std::uint64_t value) {
    return MetricRow{QString::fromLatin1(name), double(value), count_text(value), true};
  };
  auto real = [](const char* name, double value, int decimals) {
    return MetricRow{QString::fromLatin1(name), value, decimal_text(value, decimals), true, decimals};
  };
  return {
      MetricRow{QStringLiteral("compact"), m.compact ? 1.0 : 0.0, m.compact ? QStringLiteral("yes") : QStringLiteral("no"),
                false},
      count("width", m.width),
      real("width average", m.width_avg, 1),
      count("front span", m.front_span),
      count("vertex span max", m.vertex_span_max),
      real("vertex span average", m.vertex_span_avg, 1),
      count("triangle span max", m.triangle_span_max),
      real("triangle span average", m.triangle_span_avg, 1),
      count("triangle width", m.triangle_width),
      count("skips", m.skips),
      count("vertex lifetime max", m.lifetime_max),
      real("vertex lifetime average", m.lifetime_avg, 1),
      count("stored triangle span", q.stored_triangle_span_max),
      count("stored triangle width", q.stored_triangle_width),
      real("ACMR", q.acmr, 3),
      real("ATVR", q.atvr, 3),
      real("overfetch", q.overfetch, 3),
  };
}

}  // namespace ps::gui
