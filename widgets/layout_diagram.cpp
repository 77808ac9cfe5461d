#include "widgets/layout_diagram.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QRubberBand>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

#include "core/mesh/mesh.h"
#include "widgets/layout_controller.h"

namespace ps::gui {
namespace {

constexpr int kLeft = 62, kRight = 10, kTop = 8, kBottom = 38;
constexpr int kDragThreshold = 4;
const QColor kHoverColour(40, 110, 255, 90);
const QColor kSelectedColour(230, 0, 200);

// Ticks every 1, 2 or 5 times a power of ten elements, about `spacing` pixels apart.
std::uint64_t tick_step(std::uint64_t n, int pixels, int spacing) {
  const double raw = double(n) * spacing / std::max(pixels, 1);
  if (raw <= 1.0) return 1;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= raw) return std::uint64_t(m * magnitude);
  return std::uint64_t(10 * magnitude);
}

// 2500000 as "2.5M", 40000 as "40k", small numbers as they are.
QString short_count(std::uint64_t v) {
  if (v >= 1000000 && v % 100000 == 0) return QString::number(double(v) / 1e6, 'g', 6) + QLatin1Char('M');
  if (v >= 10000 && v % 1000 == 0) return QString::number(v / 1000) + QLatin1Char('k');
  return QString::number(v);
}

}  // namespace

LayoutDiagram::LayoutDiagram(LayoutController* controller, QWidget* parent)
    : QWidget(parent), controller_(controller), band_(new QRubberBand(QRubberBand::Rectangle, this)) {
  setMouseTracking(true);
  setFocusPolicy(Qt::ClickFocus);
  setCursor(Qt::CrossCursor);
  setToolTip(tr("Layout diagram: faces along x, vertices along y.\nWheel zooms, drag pans, shift+drag or right "
                "drag zooms into a box, double click shows all.\nHover or click a column to highlight its faces in 3D."));
  connect(controller_, &LayoutController::imageChanged, this, qOverload<>(&QWidget::update));
  connect(controller_, &LayoutController::rangeChanged, this, qOverload<>(&QWidget::update));
  connect(controller_, &LayoutController::hoveredChanged, this, qOverload<>(&QWidget::update));
  connect(controller_, &LayoutController::selectedChanged, this, qOverload<>(&QWidget::update));
  connect(controller_, &LayoutController::meshChanged, this, qOverload<>(&QWidget::update));
  connect(controller_, &LayoutController::orderChanged, this, qOverload<>(&QWidget::update));
  connect(controller_, &LayoutController::metricsReady, this, qOverload<>(&QWidget::update));  // compact rows known
}

QRect LayoutDiagram::plotRect() const {
  return QRect(kLeft, kTop, std::max(width() - kLeft - kRight, 1), std::max(height() - kTop - kBottom, 1));
}

int LayoutDiagram::columnOf(std::uint64_t face) const {
  const LayoutRange& r = controller_->range();
  if (face < r.face_begin || face >= r.face_end) return -1;
  const QRect plot = plotRect();
  return plot.left() + int(layout_pixel_of(face, r.face_begin, r.faces(), std::uint32_t(plot.width())));
}

int LayoutDiagram::rowOf(std::uint64_t vertex) const {
  const LayoutRange& r = controller_->range();
  if (vertex < r.vertex_begin || vertex >= r.vertex_end) return -1;
  const QRect plot = plotRect();
  return plot.top() + int(layout_pixel_of(vertex, r.vertex_begin, r.vertices(), std::uint32_t(plot.height())));
}

void LayoutDiagram::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  controller_->setImageSize(plotRect().size());
}

void LayoutDiagram::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().window());
  const QRect plot = plotRect();
  painter.fillRect(plot, Qt::white);
  const LayoutRange& range = controller_->range();
  if (controller_->mesh() == nullptr) {
    painter.drawText(plot, Qt::AlignCenter, tr("No mesh"));
    return;
  }
  const QImage& image = controller_->image();
  if (!image.isNull()) {
    painter.save();
    painter.setClipRect(plot);
    if (controller_->isCurrent()) {
      painter.drawImage(plot.topLeft(), image);
    } else if (range.faces() > 0 && range.vertices() > 0) {
      // The last image where its range lies in the one shown now, until the new one is there.
      const LayoutRange& old = controller_->imageRange();
      const double sx = double(plot.width()) / double(range.faces());
      const double sy = double(plot.height()) / double(range.vertices());
      const QRectF target(plot.left() + (double(old.face_begin) - double(range.face_begin)) * sx,
                          plot.top() + (double(old.vertex_begin) - double(range.vertex_begin)) * sy,
                          double(old.faces()) * sx, double(old.vertices()) * sy);
      painter.drawImage(target, image);
    }
    painter.restore();
  }
  drawMarks(painter, plot, range);
  drawAxes(painter, plot, range);
  if (controller_->isRendering()) {
    painter.setPen(QColor(90, 90, 90));
    painter.drawText(plot.adjusted(4, 2, -4, -2), Qt::AlignTop | Qt::AlignRight, tr("rendering..."));
  }
}

void LayoutDiagram::drawMarks(QPainter& painter, const QRect& plot, const LayoutRange& range) {
  const auto columns = [&](FaceSpan faces, const QColor& colour) {
    if (faces.first >= faces.second || range.faces() == 0) return;
    const std::uint64_t first = std::max(faces.first, range.face_begin);
    const std::uint64_t last = std::min(faces.second, range.face_end);
    if (first >= last) return;
    const int x0 = columnOf(first), x1 = columnOf(last - 1);
    // At least three pixels wide, so one face's column is visible over a dense diagram.
    const int centre = (x0 + x1) / 2, half = std::max((x1 - x0) / 2, 1);
    painter.fillRect(QRect(QPoint(std::min(x0, centre - half), plot.top()), QPoint(std::max(x1, centre + half), plot.bottom())),
                     colour);
  };
  columns(controller_->hovered(), kHoverColour);
  const FaceSpan selected = controller_->selected();
  QColor column_colour = kSelectedColour;
  column_colour.setAlpha(150);
  columns(selected, column_colour);
  const IndexedMesh* mesh = controller_->mesh();
  if (selected.second == selected.first + 1 && mesh != nullptr && selected.first < mesh->face_count()) {
    // The picked face's vertices: their rows, and a dot where each meets the face's column.
    QColor row_colour = kSelectedColour;
    row_colour.setAlpha(110);
    const int x = columnOf(selected.first);
    for (const IndexedMesh::Index v : mesh->face(selected.first)) {
      const std::optional<std::uint64_t> row = controller_->rowOfVertex(v);
      const int y = row ? rowOf(*row) : -1;
      if (y < 0) continue;
      painter.fillRect(QRect(plot.left(), y - 1, plot.width(), 3), row_colour);
      if (x >= 0) {
        painter.setPen(Qt::NoPen);
        painter.setBrush(kSelectedColour);
        painter.drawEllipse(QPoint(x, y), 4, 4);
      }
    }
  }
}

void LayoutDiagram::drawAxes(QPainter& painter, const QRect& plot, const LayoutRange& range) {
  painter.setPen(palette().color(QPalette::WindowText));
  painter.setBrush(Qt::NoBrush);
  painter.drawRect(plot.adjusted(0, 0, -1, -1));
  const QFontMetrics metrics(font());
  if (range.faces() > 0) {
    const std::uint64_t step = tick_step(range.faces(), plot.width(), 90);
    for (std::uint64_t f = (range.face_begin + step - 1) / step * step; f < range.face_end; f += step) {
      const int x = columnOf(f);
      painter.drawLine(x, plot.bottom(), x, plot.bottom() + 4);
      const QString label = short_count(f);
      const int w = metrics.horizontalAdvance(label);
      painter.drawText(std::clamp(x - w / 2, 0, width() - w), plot.bottom() + 5 + metrics.ascent(), label);
    }
  }
  if (range.vertices() > 0) {
    const std::uint64_t step = tick_step(range.vertices(), plot.height(), 50);
    for (std::uint64_t v = (range.vertex_begin + step - 1) / step * step; v < range.vertex_end; v += step) {
      const int y = rowOf(v);
      painter.drawLine(plot.left() - 4, y, plot.left(), y);
      const QString label = short_count(v);
      painter.drawText(QRect(0, y - metrics.height() / 2, plot.left() - 6, metrics.height()), Qt::AlignRight | Qt::AlignVCenter,
                       label);
    }
  }
  const QString faces_title = tr("face index (%1 to %2 of %3)")
                                  .arg(range.face_begin)
                                  .arg(range.face_end == 0 ? 0 : range.face_end - 1)
                                  .arg(controller_->fullRange().face_end);
  painter.drawText(QRect(plot.left(), height() - metrics.height() - 1, plot.width(), metrics.height()), Qt::AlignHCenter,
                   faces_title);
  painter.save();
  painter.translate(metrics.height() - metrics.descent(), plot.center().y());
  painter.rotate(-90);
  painter.drawText(QRect(-plot.height() / 2, -metrics.ascent(), plot.height(), metrics.height()), Qt::AlignHCenter,
                   (controller_->order() == LayoutOrder::compact ? tr("compact vertex (%1 to %2 of %3)")
                                                                 : tr("vertex index (%1 to %2 of %3)"))
                       .arg(range.vertex_begin)
                       .arg(range.vertex_end == 0 ? 0 : range.vertex_end - 1)
                       .arg(controller_->fullRange().vertex_end));
  painter.restore();
}

void LayoutDiagram::mousePressEvent(QMouseEvent* event) {
  press_ = event->pos();
  press_range_ = controller_->range();
  const bool band = event->button() == Qt::RightButton ||
                    (event->button() == Qt::LeftButton && (event->modifiers() & Qt::ShiftModifier));
  if (band) {
    drag_ = Drag::band;
    band_->setGeometry(QRect(press_, QSize()));
    band_->show();
  } else if (event->button() == Qt::LeftButton) {
    drag_ = Drag::pending;
  }
}

void LayoutDiagram::mouseMoveEvent(QMouseEvent* event) {
  const QRect plot = plotRect();
  if (drag_ == Drag::band) {
    band_->setGeometry(QRect(press_, event->pos()).normalized().intersected(plot));
    return;
  }
  if (drag_ == Drag::pending && (event->pos() - press_).manhattanLength() >= kDragThreshold) drag_ = Drag::pan;
  if (drag_ == Drag::pan) {
    const QPoint delta = event->pos() - press_;
    controller_->setRange(controller_->moved(press_range_, -double(delta.x()) * double(press_range_.faces()) / plot.width(),
                                             -double(delta.y()) * double(press_range_.vertices()) / plot.height()));
    return;
  }
  if (plot.contains(event->pos()))
    controller_->setHovered(controller_->facesInColumn(event->pos().x() - plot.left()));
  else
    controller_->setHovered({0, 0});
}

void LayoutDiagram::mouseReleaseEvent(QMouseEvent* event) {
  const QRect plot = plotRect();
  const Drag drag = std::exchange(drag_, Drag::none);
  if (drag == Drag::band) {
    band_->hide();
    const QRect box = QRect(press_, event->pos()).normalized().intersected(plot);
    if (box.width() < kDragThreshold || box.height() < kDragThreshold) return;
    const LayoutRange& r = controller_->range();
    const double sx = double(r.faces()) / plot.width(), sy = double(r.vertices()) / plot.height();
    LayoutRange zoomed;
    zoomed.face_begin = r.face_begin + std::uint64_t(std::floor((box.left() - plot.left()) * sx));
    zoomed.face_end = r.face_begin + std::uint64_t(std::ceil((box.right() + 1 - plot.left()) * sx));
    zoomed.vertex_begin = r.vertex_begin + std::uint64_t(std::floor((box.top() - plot.top()) * sy));
    zoomed.vertex_end = r.vertex_begin + std::uint64_t(std::ceil((box.bottom() + 1 - plot.top()) * sy));
    controller_->setRange(zoomed);
    return;
  }
  if (drag == Drag::pending && event->button() == Qt::LeftButton)
    controller_->setSelected(plot.contains(event->pos()) ? controller_->facesInColumn(event->pos().x() - plot.left())
                                                         : FaceSpan{0, 0});
}

void LayoutDiagram::mouseDoubleClickEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) controller_->resetRange();
}

void LayoutDiagram::wheelEvent(QWheelEvent* event) {
  const QRect plot = plotRect();
  const double steps = event->angleDelta().y() / 120.0;
  if (steps == 0) return;
  const QPointF at = event->position();
  controller_->zoom(std::pow(0.8, steps), (at.x() - plot.left()) / plot.width(), (at.y() - plot.top()) / plot.height());
  event->accept();
}

void LayoutDiagram::leaveEvent(QEvent* event) {
  QWidget::leaveEvent(event);
  if (drag_ == Drag::none) controller_->setHovered({0, 0});
}

void LayoutDiagram::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_0) {
    controller_->resetRange();
    return;
  }
  QWidget::keyPressEvent(event);
}

}  // namespace ps::gui
