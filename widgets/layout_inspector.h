#pragma once
// The layout view (issue #7) as the main window sees it: the controller, the dock with the
// diagram and the metrics, and the 3D view's highlights and picking, switched on and off as
// one. The mesh is handed over always, but the diagram is rendered and the metrics measured
// only while the view is active (or when it becomes active), as the traversal view runs its
// coder only when looked at.

#include <QObject>

#include <memory>

#include "core/mesh/mesh.h"

class QDockWidget;
class QMainWindow;

namespace ps::gui {

class LayoutController;
class LayoutPanel;
class LayoutScene;
class MeshView;

class LayoutInspector : public QObject {
  Q_OBJECT
 public:
  // Adds the (hidden) dock to `window`, beside its right-hand docks.
  LayoutInspector(QMainWindow* window, MeshView* view);
  ~LayoutInspector() override;

  void setMesh(std::shared_ptr<const IndexedMesh> mesh);
  void setActive(bool active);
  bool isActive() const { return active_; }

  LayoutController* controller() const { return controller_; }
  LayoutPanel* panel() const { return panel_; }
  LayoutScene* scene() const { return scene_; }
  QDockWidget* dock() const { return dock_; }
  // The diagram shows the current range at its size and the metrics are in.
  bool isComplete() const;

 signals:
  // isComplete() became true (for --screenshot and tests).
  void shown();

 private:
  void checkComplete();

  LayoutController* controller_;
  LayoutPanel* panel_;
  QDockWidget* dock_;
  LayoutScene* scene_;
  std::shared_ptr<const IndexedMesh> mesh_;
  bool active_ = false;
};

}  // namespace ps::gui
