#pragma once
// The layout view's side of the 3D view (issue #7): the faces hovered or selected in the
// layout diagram highlighted in place in the view's face colour array (their own colours saved
// and written back when the highlight moves, so a highlight costs the faces it covers, not the
// mesh), and picking: a click (press and release without a drag, so the trackball still
// rotates) on the 3D view picks the face under the cursor: the first face the pick ray meets,
// found by a vtkStaticCellLocator built once per mesh on a worker as soon as the view is active
// (0.35 s on a million faces would otherwise freeze the first click), not per click. A click
// that comes before the locator is ready is answered when it is.
//
// The colours change at once; the frame that shows them is scheduled: on the next event-loop
// turn, and on large meshes (whose frame in a software renderer takes a second) only once the
// highlight has rested for kLargeMeshFrameDelayMs, so sweeping the cursor over the diagram
// stays fluid and the 3D view follows when it stops.

#include <QFutureWatcher>
#include <QObject>
#include <QPoint>
#include <QTimer>
#include <vtkSmartPointer.h>

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "widgets/face_colouring.h"
#include "widgets/layout_controller.h"

class vtkPolyData;
class vtkStaticCellLocator;

namespace ps::gui {

class MeshView;

inline constexpr Rgb kHoveredFaceColour{25, 25, 30};
inline constexpr Rgb kSelectedFaceColour{255, 255, 255};
inline constexpr std::size_t kLargeMeshFaces = 200000;
inline constexpr int kLargeMeshFrameDelayMs = 150;

class LayoutScene : public QObject {
  Q_OBJECT
 public:
  LayoutScene(MeshView* view, LayoutController* controller, QObject* parent = nullptr);
  ~LayoutScene() override;

  // Active: highlights drawn and clicks picked. Inactive: the colours are the view's own.
  void setActive(bool active);
  bool isActive() const { return active_; }

  // The face under widget point `at` of the 3D view, if any (what a click selects). Waits for
  // the locator when it is still being built.
  std::optional<std::uint64_t> pickAt(QPoint at);
  // Whether the locator of the shown faces is built (picks are answered at once).
  bool locatorReady() const { return located_ != nullptr && located_ == view_polydata(); }
  // How many times the locator was built (once per mesh), for tests.
  int locatorBuilds() const { return locator_builds_; }

 signals:
  void facePicked(std::uint64_t face);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void restore();
  void highlight();
  void rehighlight();
  vtkPolyData* view_polydata() const;
  // Starts building the locator of the shown faces on a worker unless it exists or is underway.
  void prepareLocator();
  void adoptLocator();
  void click(QPoint at);
  std::optional<std::uint64_t> castRay(QPoint at);

  MeshView* view_;
  LayoutController* controller_;
  bool active_ = false;
  // The colours under the highlight: (face, its own colour).
  std::vector<std::pair<std::uint64_t, Rgb>> saved_;
  // The poly data `saved_` and the locator belong to, held so that a new mesh's poly data can
  // never reuse the address and inherit stale colours.
  vtkSmartPointer<vtkPolyData> saved_for_;
  // The locator and the poly data it answers for; while one is built on a worker, `locating_`
  // and the poly data it is for.
  vtkSmartPointer<vtkStaticCellLocator> locator_;
  vtkSmartPointer<vtkPolyData> located_;
  QFutureWatcher<vtkSmartPointer<vtkStaticCellLocator>> locating_;
  vtkSmartPointer<vtkPolyData> locating_for_;
  std::optional<QPoint> pending_click_;
  int locator_builds_ = 0;
  QTimer frame_;
  QPoint press_;
  bool pressed_ = false;
};

}  // namespace ps::gui
