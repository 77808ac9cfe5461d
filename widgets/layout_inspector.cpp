#include "widgets/layout_inspector.h"

#include <QDockWidget>
#include <QMainWindow>

#include "widgets/layout_controller.h"
#include "widgets/layout_panel.h"
#include "widgets/layout_scene.h"
#include "widgets/mesh_view.h"

namespace ps::gui {

LayoutInspector::LayoutInspector(QMainWindow* window, MeshView* view)
    : QObject(window),
      controller_(new LayoutController(this)),
      panel_(new LayoutPanel(controller_, window)),
      dock_(new QDockWidget(tr("Layout"), window)),
      scene_(new LayoutScene(view, controller_, this)) {
  dock_->setObjectName(QStringLiteral("layout"));
  dock_->setWidget(panel_);
  dock_->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetClosable | QDockWidget::DockWidgetFloatable);
  window->addDockWidget(Qt::RightDockWidgetArea, dock_);
  dock_->hide();
  connect(controller_, &LayoutController::imageChanged, this, &LayoutInspector::checkComplete);
  connect(controller_, &LayoutController::metricsReady, this, &LayoutInspector::checkComplete);
}

LayoutInspector::~LayoutInspector() = default;

void LayoutInspector::setMesh(std::shared_ptr<const IndexedMesh> mesh) {
  mesh_ = std::move(mesh);
  if (mesh_ == controller_->sharedMesh() || (!active_ && controller_->sharedMesh() == nullptr)) return;
  // Inactive, the old mesh is let go at once (and its renders and metrics stopped) rather
  // than held until the view is next looked at.
  controller_->setMesh(active_ ? mesh_ : nullptr);
}

void LayoutInspector::setActive(bool active) {
  if (active == active_) return;
  active_ = active;
  dock_->setVisible(active);
  if (active) {
    dock_->raise();
    if (mesh_ != controller_->sharedMesh()) controller_->setMesh(mesh_);
  }
  scene_->setActive(active);
  if (active) checkComplete();
}

bool LayoutInspector::isComplete() const {
  return controller_->mesh() != nullptr && controller_->isCurrent() && controller_->metrics().has_value();
}

void LayoutInspector::checkComplete() {
  if (active_ && isComplete()) emit shown();
}

}  // namespace ps::gui
