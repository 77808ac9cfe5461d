#pragma once
// The width along the stream (issue #7's metrics view): StreamMetrics::width_series, the
// largest number of alive vertices in each group of samples_face_step faces, as a line over
// the face index (left scale), with the front span dashed on its own scale (right: it is
// often far wider), painted with QPainter. The hovered sample's values are shown in a tooltip.

#include <QWidget>

#include "core/stream/stream.h"

namespace ps::gui {

class WidthPlot : public QWidget {
  Q_OBJECT
 public:
  explicit WidthPlot(QWidget* parent = nullptr);

  void setMetrics(const StreamMetrics& metrics);
  const std::vector<WidthSample>& series() const { return series_; }

  QSize sizeHint() const override { return {320, 120}; }
  QSize minimumSizeHint() const override { return {160, 80}; }

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;

 private:
  QRect plotRect() const;

  std::vector<WidthSample> series_;
  std::uint64_t faces_ = 0;
  std::uint64_t width_ = 0;  // the largest width: the top of the scale
};

}  // namespace ps::gui
