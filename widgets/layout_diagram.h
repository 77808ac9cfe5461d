#pragma once
// The layout diagram widget (issue #7; dissertation Figure 1.2): the LayoutController's image
// for the range it shows, with axes (face index along x, vertex index along y, vertex 0 at
// the top as core/stream draws it), and the links to the 3D view drawn over it: the hovered
// faces' columns, the selected faces' columns and, for a single selected face (say, one picked
// in 3D), its vertices' rows.
//
// Wheel zooms about the cursor, left drag pans, shift + left drag or right drag draws a rubber
// band to zoom into, double click (or 0) shows everything; hovering a column hovers its faces, a
// click selects them (a click beside every column clears the selection). While the render of
// a new range runs on its worker, the last image is drawn stretched to where its range lies in
// the new one, so zoom and pan follow the mouse at once.

#include <QImage>
#include <QPoint>
#include <QWidget>

#include "widgets/layout_range.h"

class QRubberBand;

namespace ps::gui {

class LayoutController;

class LayoutDiagram : public QWidget {
  Q_OBJECT
 public:
  explicit LayoutDiagram(LayoutController* controller, QWidget* parent = nullptr);

  // Where the image is drawn, in widget coordinates (the controller renders at its size).
  QRect plotRect() const;
  // The widget's x of the centre of face f's column, and y of row r (the vertex with index r in
  // the controller's order), -1 when outside the range shown.
  int columnOf(std::uint64_t face) const;
  int rowOf(std::uint64_t row) const;

  QSize sizeHint() const override { return {460, 380}; }
  QSize minimumSizeHint() const override { return {200, 160}; }

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void leaveEvent(QEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  void drawAxes(QPainter& painter, const QRect& plot, const LayoutRange& range);
  void drawMarks(QPainter& painter, const QRect& plot, const LayoutRange& range);

  LayoutController* controller_;
  QRubberBand* band_;
  QPoint press_;
  LayoutRange press_range_;
  enum class Drag : std::uint8_t { none, pending, pan, band } drag_ = Drag::none;
};

}  // namespace ps::gui
