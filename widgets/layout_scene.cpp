#include "widgets/layout_scene.h"

#include <QMouseEvent>
#include <algorithm>
#include <vtkCellPicker.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkPolyData.h>
#include <vtkStaticCellLocator.h>
#include <vtkUnsignedCharArray.h>

#include "widgets/mesh_polydata.h"
#include "widgets/mesh_view.h"

namespace ps::gui {
namespace {

constexpr int kClickSlop = 3;  // pixels a click may move and still be a click, not a drag

}  // namespace

LayoutScene::LayoutScene(MeshView* view, LayoutController* controller, QObject* parent)
    : QObject(parent), view_(view), controller_(controller) {
  view_->installEventFilter(this);
  frame_.setSingleShot(true);
  connect(&frame_, &QTimer::timeout, view_, &MeshView::refresh);
  connect(controller_, &LayoutController::hoveredChanged, this, &LayoutScene::rehighlight);
  connect(controller_, &LayoutController::selectedChanged, this, &LayoutScene::rehighlight);
  // A new mesh: the old one's locator and poly data go.
  connect(controller_, &LayoutController::meshChanged, this, [this] {
    locator_ = nullptr;
    picker_ = nullptr;
    located_ = nullptr;
  });
  // A colouring rewrites every face, the highlighted ones too: their saved colours are stale.
  connect(view_, &MeshView::colouringChanged, this, [this] {
    saved_.clear();
    if (active_) rehighlight();
  });
}

LayoutScene::~LayoutScene() = default;

void LayoutScene::setActive(bool active) {
  if (active == active_) return;
  active_ = active;
  rehighlight();
}

void LayoutScene::restore() {
  vtkPolyData* faces = view_->polyData();
  if (faces != nullptr && faces == saved_for_ && !saved_.empty()) {
    vtkUnsignedCharArray* colours = face_colours(faces);
    for (const auto& [face, rgb] : saved_)
      for (int k = 0; k < 3; ++k) colours->SetValue(vtkIdType(3 * face + k), rgb[k]);
    colours->Modified();
  }
  saved_.clear();
}

void LayoutScene::highlight() {
  vtkPolyData* faces = view_->polyData();
  saved_for_ = faces;
  const IndexedMesh* mesh = view_->mesh();
  if (!active_ || faces == nullptr || mesh == nullptr || controller_->mesh() != mesh) return;
  vtkUnsignedCharArray* colours = face_colours(faces);
  const auto paint = [&](FaceSpan span, const Rgb& rgb) {
    const std::uint64_t last = std::min<std::uint64_t>(span.second, mesh->face_count());
    for (std::uint64_t f = span.first; f < last; ++f) {
      saved_.push_back({f, Rgb{colours->GetValue(vtkIdType(3 * f)), colours->GetValue(vtkIdType(3 * f + 1)),
                               colours->GetValue(vtkIdType(3 * f + 2))}});
      for (int k = 0; k < 3; ++k) colours->SetValue(vtkIdType(3 * f + k), rgb[k]);
    }
  };
  // Selected over hovered; the saved list is restored in reverse so overlaps come back right.
  paint(controller_->hovered(), kHoveredFaceColour);
  paint(controller_->selected(), kSelectedFaceColour);
  std::reverse(saved_.begin(), saved_.end());
  colours->Modified();
}

void LayoutScene::rehighlight() {
  if (view_->polyData() != saved_for_) saved_.clear();  // a new mesh: its colours are fresh
  const bool had = !saved_.empty();
  restore();
  highlight();
  if (had || !saved_.empty()) {
    const bool large = view_->mesh() != nullptr && view_->mesh()->face_count() > kLargeMeshFaces;
    frame_.start(large ? kLargeMeshFrameDelayMs : 0);
  }
}

std::optional<std::uint64_t> LayoutScene::pickAt(QPoint at) {
  vtkPolyData* faces = view_->polyData();
  if (faces == nullptr || faces->GetNumberOfCells() == 0) return std::nullopt;
  if (faces != located_) {
    locator_ = vtkSmartPointer<vtkStaticCellLocator>::New();
    locator_->SetDataSet(faces);
    locator_->BuildLocator();
    picker_ = vtkSmartPointer<vtkCellPicker>::New();
    picker_->SetTolerance(0.0);
    picker_->AddLocator(locator_);
    located_ = faces;
    ++locator_builds_;
  }
  const double ratio = view_->devicePixelRatioF();
  const int* size = view_->renderWindow()->GetSize();
  const double x = at.x() * ratio, y = size[1] - 1 - at.y() * ratio;
  if (picker_->Pick(x, y, 0.0, view_->renderer()) == 0) return std::nullopt;
  if (picker_->GetDataSet() != faces) return std::nullopt;  // an overlay, not the mesh
  const vtkIdType cell = picker_->GetCellId();
  if (cell < 0) return std::nullopt;
  return std::uint64_t(cell);
}

bool LayoutScene::eventFilter(QObject* watched, QEvent* event) {
  if (watched != view_ || !active_) return false;
  if (event->type() == QEvent::MouseButtonPress) {
    auto* mouse = static_cast<QMouseEvent*>(event);
    pressed_ = mouse->button() == Qt::LeftButton && mouse->modifiers() == Qt::NoModifier;
    press_ = mouse->pos();
  } else if (event->type() == QEvent::MouseButtonRelease && pressed_) {
    auto* mouse = static_cast<QMouseEvent*>(event);
    pressed_ = false;
    if (mouse->button() == Qt::LeftButton && (mouse->pos() - press_).manhattanLength() <= kClickSlop) {
      const std::optional<std::uint64_t> face = pickAt(mouse->pos());
      if (face) {
        controller_->pick(*face);
        emit facePicked(*face);
      } else {
        controller_->setSelected({0, 0});
      }
    }
  }
  return false;  // the trackball still sees every event
}

}  // namespace ps::gui
