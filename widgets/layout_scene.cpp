#include "widgets/layout_scene.h"

#include <QMouseEvent>
#include <QtConcurrent>
#include <algorithm>
#include <array>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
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
  // A new mesh: the old one's locator and poly data go, the new one's is prepared.
  connect(controller_, &LayoutController::meshChanged, this, [this] {
    locator_ = nullptr;
    located_ = nullptr;
    pending_click_.reset();
    if (active_) prepareLocator();
  });
  connect(&locating_, &QFutureWatcherBase::finished, this, &LayoutScene::adoptLocator);
  // A colouring rewrites every face, the highlighted ones too: their saved colours are stale.
  connect(view_, &MeshView::colouringChanged, this, [this] {
    saved_.clear();
    if (active_) rehighlight();
  });
}

LayoutScene::~LayoutScene() { locating_.waitForFinished(); }

void LayoutScene::setActive(bool active) {
  if (active == active_) return;
  active_ = active;
  if (active_) prepareLocator();
  rehighlight();
}

vtkPolyData* LayoutScene::view_polydata() const { return view_->polyData(); }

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

void LayoutScene::prepareLocator() {
  vtkPolyData* faces = view_polydata();
  if (faces == nullptr || faces->GetNumberOfCells() == 0 || faces == located_) return;
  if (locating_.isRunning() && faces == locating_for_) return;
  // The worker builds over a shallow copy: it shares the points and polygons (which nothing
  // changes while this poly data is shown) but builds its own cell links, so the UI thread's
  // rendering never sees the copy's lazily built structures change. Cell ids are the same.
  vtkSmartPointer<vtkPolyData> copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(faces);
  locating_.waitForFinished();  // a stale build for another mesh (rare: a new mesh within a build)
  locating_for_ = faces;
  locating_.setFuture(QtConcurrent::run([copy] {
    auto locator = vtkSmartPointer<vtkStaticCellLocator>::New();
    locator->SetDataSet(copy);
    locator->BuildLocator();
    return locator;
  }));
}

void LayoutScene::adoptLocator() {
  // Nothing built, already adopted (pickAt waited for it), or the mesh changed meanwhile.
  if (locating_for_ == nullptr || located_ == locating_for_ || locating_for_ != view_polydata() || !locating_.isFinished())
    return;
  locator_ = locating_.result();
  located_ = locating_for_;
  ++locator_builds_;
  if (pending_click_) {
    const QPoint at = *pending_click_;
    pending_click_.reset();
    click(at);
  }
}

std::optional<std::uint64_t> LayoutScene::pickAt(QPoint at) {
  if (!locatorReady()) {
    prepareLocator();
    locating_.waitForFinished();
    adoptLocator();
  }
  return castRay(at);
}

// The first face along the ray through pixel `at`, from the near to the far clipping plane.
std::optional<std::uint64_t> LayoutScene::castRay(QPoint at) {
  if (!locatorReady()) return std::nullopt;
  vtkRenderer* renderer = view_->renderer();
  const double ratio = view_->devicePixelRatioF();
  const int* size = view_->renderWindow()->GetSize();
  const double x = at.x() * ratio, y = size[1] - 1 - at.y() * ratio;
  std::array<std::array<double, 3>, 2> ends{};
  for (int end = 0; end < 2; ++end) {
    renderer->SetDisplayPoint(x, y, double(end));
    renderer->DisplayToWorld();
    const double* world = renderer->GetWorldPoint();
    if (world[3] == 0.0) return std::nullopt;
    for (int k = 0; k < 3; ++k) ends[std::size_t(end)][std::size_t(k)] = world[k] / world[3];
  }
  double t = 0, point[3], parametric[3];
  int sub_id = 0;
  vtkIdType cell = -1;
  if (locator_->IntersectWithLine(ends[0].data(), ends[1].data(), 0.0, t, point, parametric, sub_id, cell) == 0 || cell < 0)
    return std::nullopt;
  return std::uint64_t(cell);
}

void LayoutScene::click(QPoint at) {
  if (!locatorReady()) {  // answered once the locator is ready
    pending_click_ = at;
    prepareLocator();
    return;
  }
  const std::optional<std::uint64_t> face = castRay(at);
  if (face) {
    controller_->pick(*face);
    emit facePicked(*face);
  } else {
    controller_->setSelected({0, 0});
  }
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
    if (mouse->button() == Qt::LeftButton && (mouse->pos() - press_).manhattanLength() <= kClickSlop) click(mouse->pos());
  }
  return false;  // the trackball still sees every event
}

}  // namespace ps::gui
