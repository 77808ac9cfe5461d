#include "widgets/width_plot.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolTip>

#include <algorithm>

namespace ps::gui {
namespace {

constexpr int kLeft = 48, kRight = 48, kTop = 6, kBottom = 18;

// A scale's top label in at most five characters: 1267, 35k, 1.2M.
QString scale_label(std::uint64_t v) {
  if (v >= 1000000) return QString::number(double(v) / 1e6, 'g', 2) + QLatin1Char('M');
  if (v >= 100000) return QString::number(v / 1000) + QLatin1Char('k');
  return QString::number(qulonglong(v));
}

}  // namespace

WidthPlot::WidthPlot(QWidget* parent) : QWidget(parent) { setMouseTracking(true); }

void WidthPlot::setMetrics(const StreamMetrics& metrics) {
  series_ = metrics.width_series;
  faces_ = metrics.faces;
  width_ = metrics.width;
  update();
}

QRect WidthPlot::plotRect() const {
  return QRect(kLeft, kTop, std::max(width() - kLeft - kRight, 1), std::max(height() - kTop - kBottom, 1));
}

void WidthPlot::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().base());
  const QRect plot = plotRect();
  painter.setPen(palette().color(QPalette::Mid));
  painter.drawRect(plot.adjusted(0, 0, -1, -1));
  if (series_.empty() || faces_ == 0) {
    painter.setPen(palette().color(QPalette::WindowText));
    painter.drawText(plot, Qt::AlignCenter, tr("no width data"));
    return;
  }
  // Width on the left scale, front span (often far wider) on its own scale on the right.
  std::uint64_t span_max = 1;
  for (const WidthSample& sample : series_) span_max = std::max(span_max, sample.front_span_max);
  const double top = double(std::max<std::uint64_t>(width_, 1)) * 1.1, span_top = double(span_max) * 1.1;
  const auto x_of = [&](double face) { return plot.left() + face / double(faces_) * plot.width(); };
  const auto y_of = [&](double value) { return plot.bottom() - std::min(value, top) / top * plot.height(); };
  const auto y_span = [&](double value) { return plot.bottom() - std::min(value, span_top) / span_top * plot.height(); };
  QPainterPath width_path, span_path;
  for (std::size_t i = 0; i < series_.size(); ++i) {
    const WidthSample& s = series_[i];
    const double x0 = x_of(double(s.first_face)), x1 = x_of(double(s.first_face + s.faces));
    // Steps: each sample holds over its faces.
    if (i == 0) {
      width_path.moveTo(x0, y_of(double(s.width_max)));
      span_path.moveTo(x0, y_span(double(s.front_span_max)));
    } else {
      width_path.lineTo(x0, y_of(double(s.width_max)));
      span_path.lineTo(x0, y_span(double(s.front_span_max)));
    }
    width_path.lineTo(x1, y_of(double(s.width_max)));
    span_path.lineTo(x1, y_span(double(s.front_span_max)));
  }
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setClipRect(plot);
  painter.setPen(QPen(QColor(200, 120, 40), 1.0, Qt::DashLine));
  painter.drawPath(span_path);
  painter.setPen(QPen(QColor(20, 110, 40), 1.5));
  painter.drawPath(width_path);
  painter.setClipping(false);
  painter.setPen(palette().color(QPalette::WindowText));
  const QFontMetrics metrics(font());
  painter.drawText(QRect(0, plot.top() - 2, plot.left() - 4, metrics.height()), Qt::AlignRight | Qt::AlignTop,
                   scale_label(width_));
  painter.drawLine(plot.left() - 3, int(y_of(double(width_))), plot.left(), int(y_of(double(width_))));
  painter.drawText(QRect(0, plot.bottom() - metrics.height() + 2, plot.left() - 4, metrics.height()),
                   Qt::AlignRight | Qt::AlignBottom, QStringLiteral("0"));
  painter.drawText(QRect(plot.left(), plot.bottom() + 2, plot.width(), metrics.height()), Qt::AlignLeft, QStringLiteral("0"));
  painter.setPen(QColor(200, 120, 40));
  painter.drawText(QRect(plot.right() + 4, plot.top() - 2, kRight - 4, metrics.height()), Qt::AlignLeft | Qt::AlignTop,
                   scale_label(span_max));
  painter.drawLine(plot.right(), int(y_span(double(span_max))), plot.right() + 3, int(y_span(double(span_max))));
  painter.setPen(palette().color(QPalette::WindowText));
  painter.drawText(QRect(plot.left(), plot.bottom() + 2, plot.width(), metrics.height()), Qt::AlignRight,
                   tr("%1 faces").arg(qulonglong(faces_)));
}

void WidthPlot::mouseMoveEvent(QMouseEvent* event) {
  const QRect plot = plotRect();
  if (series_.empty() || faces_ == 0 || !plot.contains(event->pos())) {
    QToolTip::hideText();
    return;
  }
  const double face = double(event->pos().x() - plot.left()) / plot.width() * double(faces_);
  const auto it = std::upper_bound(series_.begin(), series_.end(), face,
                                   [](double f, const WidthSample& s) { return f < double(s.first_face + s.faces); });
  if (it == series_.end()) return;
  QToolTip::showText(event->globalPos(),
                     tr("faces %1 to %2: width %3, front span %4")
                         .arg(it->first_face)
                         .arg(it->first_face + it->faces - 1)
                         .arg(it->width_max)
                         .arg(it->front_span_max),
                     this);
}

}  // namespace ps::gui
