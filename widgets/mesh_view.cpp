#include "widgets/mesh_view.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkLookupTable.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <QResizeEvent>

#include <algorithm>
#include <cctype>
#include <vector>

#include "widgets/camera_framing.h"
#include "widgets/mesh_polydata.h"

namespace ps::gui {
namespace {

// The trackball camera without vtkInteractorStyle's other keys ('e'/'q' exit, 'w' wireframe,
// 'p' pick, '3' stereo, ...), which would bypass the view's state. 'r' resets the camera the
// way MeshView::resetCamera does.
class TrackballStyle : public vtkInteractorStyleTrackballCamera {
 public:
  static TrackballStyle* New();
  vtkTypeMacro(TrackballStyle, vtkInteractorStyleTrackballCamera)
  MeshView* view = nullptr;
  void OnChar() override {
    const char key = this->Interactor->GetKeyCode();
    if (view != nullptr && std::tolower(static_cast<unsigned char>(key)) == 'r') view->resetCamera();
  }
};
vtkStandardNewMacro(TrackballStyle);

// A legend symbol: a rectangle in one colour, 1.6 times wider than high (the legend box gives
// symbols a share of its width by their aspect ratio).
vtkSmartPointer<vtkPolyData> swatch(const Rgb& colour) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->InsertNextPoint(-1.6, -1, 0);
  points->InsertNextPoint(1.6, -1, 0);
  points->InsertNextPoint(1.6, 1, 0);
  points->InsertNextPoint(-1.6, 1, 0);
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType square[] = {0, 1, 2, 3};
  cells->InsertNextCell(4, square);
  auto rgb = vtkSmartPointer<vtkUnsignedCharArray>::New();
  rgb->SetNumberOfComponents(3);
  rgb->InsertNextTypedTuple(colour.data());
  auto symbol = vtkSmartPointer<vtkPolyData>::New();
  symbol->SetPoints(points);
  symbol->SetPolys(cells);
  symbol->GetCellData()->SetScalars(rgb);
  return symbol;
}

}  // namespace

MeshView::MeshView(QWidget* parent)
    : QVTKOpenGLNativeWidget(parent),
      mapper_(vtkSmartPointer<vtkPolyDataMapper>::New()),
      actor_(vtkSmartPointer<vtkActor>::New()),
      outline_mapper_(vtkSmartPointer<vtkPolyDataMapper>::New()),
      outline_actor_(vtkSmartPointer<vtkActor>::New()),
      border_mapper_(vtkSmartPointer<vtkPolyDataMapper>::New()),
      border_actor_(vtkSmartPointer<vtkActor>::New()),
      renderer_(vtkSmartPointer<vtkRenderer>::New()),
      degree_legend_(vtkSmartPointer<vtkLegendBoxActor>::New()),
      order_legend_(vtkSmartPointer<vtkScalarBarActor>::New()) {
  auto window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  setRenderWindow(window);
  window->AddRenderer(renderer_);
  renderer_->GradientBackgroundOn();
  renderer_->SetBackground(0.20, 0.22, 0.25);
  renderer_->SetBackground2(0.55, 0.58, 0.63);

  // Colours are the cell array's RGB bytes as they are: no lookup table, no scalar range.
  mapper_->SetScalarModeToUseCellData();
  mapper_->SetColorModeToDirectScalars();
  mapper_->ScalarVisibilityOn();
  actor_->SetMapper(mapper_);
  vtkProperty* property = actor_->GetProperty();
  property->SetInterpolationToFlat();
  property->SetAmbient(0.15);
  property->SetDiffuse(0.85);
  actor_->VisibilityOff();
  renderer_->AddActor(actor_);

  // The polygons' edges: unlit dark lines, pulled in front of the coplanar faces by the
  // mappers' default coincident-topology polygon offset.
  outline_mapper_->ScalarVisibilityOff();
  outline_actor_->SetMapper(outline_mapper_);
  outline_actor_->GetProperty()->SetColor(0.10, 0.10, 0.12);
  outline_actor_->GetProperty()->LightingOff();
  outline_actor_->GetProperty()->SetLineWidth(1.0);
  outline_actor_->VisibilityOff();
  outline_actor_->PickableOff();
  renderer_->AddActor(outline_actor_);

  border_mapper_->ScalarVisibilityOff();
  border_actor_->SetMapper(border_mapper_);
  border_actor_->GetProperty()->SetColor(kBorderColour[0] / 255.0, kBorderColour[1] / 255.0, kBorderColour[2] / 255.0);
  border_actor_->GetProperty()->LightingOff();
  border_actor_->GetProperty()->SetLineWidth(3.0);
  border_actor_->VisibilityOff();
  border_actor_->PickableOff();
  renderer_->AddActor(border_actor_);

  // The order ramp: a vertical bar hugging the right margin, tick labels left of it.
  order_legend_->SetOrientationToVertical();
  order_legend_->SetTextPositionToPrecedeScalarBar();
  order_legend_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  order_legend_->SetPosition(0.80, 0.10);
  order_legend_->SetWidth(0.18);
  order_legend_->SetHeight(0.80);
  order_legend_->SetBarRatio(0.25);
  order_legend_->SetMaximumWidthInPixels(180);
  order_legend_->SetVerticalTitleSeparation(8);
  order_legend_->SetNumberOfLabels(5);
  order_legend_->SetLabelFormat("%.0f");
  order_legend_->SetTitle("Face order");
  order_legend_->UnconstrainedFontSizeOn();
  for (vtkTextProperty* text : {order_legend_->GetTitleTextProperty(), order_legend_->GetLabelTextProperty()}) {
    text->SetItalic(false);
    text->SetShadow(false);
    text->SetColor(0.95, 0.95, 0.95);
    text->SetFontSize(13);
  }
  order_legend_->GetTitleTextProperty()->SetBold(true);
  order_legend_->VisibilityOff();
  renderer_->AddViewProp(order_legend_);

  // The degree classes: a box of colour swatches at the top right.
  degree_legend_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  degree_legend_->GetPosition2Coordinate()->SetCoordinateSystemToNormalizedViewport();
  degree_legend_->BorderOff();
  degree_legend_->UseBackgroundOn();
  degree_legend_->SetBackgroundColor(0.12, 0.13, 0.15);
  degree_legend_->SetBackgroundOpacity(0.6);
  degree_legend_->SetPadding(6);
  degree_legend_->GetEntryTextProperty()->SetColor(0.95, 0.95, 0.95);
  degree_legend_->GetEntryTextProperty()->SetShadow(false);
  degree_legend_->GetEntryTextProperty()->SetItalic(false);
  degree_legend_->VisibilityOff();
  renderer_->AddViewProp(degree_legend_);

  auto style = vtkSmartPointer<TrackballStyle>::New();
  style->view = this;
  style->SetDefaultRenderer(renderer_);
  window->GetInteractor()->SetInteractorStyle(style);
  setFocusPolicy(Qt::StrongFocus);
}

MeshView::~MeshView() = default;

void MeshView::setMesh(std::shared_ptr<const IndexedMesh> mesh, MeshGeometry geometry) {
  if (mesh == nullptr) {
    clearMesh();
    return;
  }
  if (geometry.faces == nullptr || geometry.outlines == nullptr || geometry.borders == nullptr)
    geometry = make_geometry(*mesh);
  mesh_ = std::move(mesh);
  geometry_ = std::move(geometry);
  apply_colouring(*mesh_, colouring_, face_colours(geometry_.faces));
  mapper_->SetInputData(geometry_.faces);
  outline_mapper_->SetInputData(geometry_.outlines);
  border_mapper_->SetInputData(geometry_.borders);
  actor_->VisibilityOn();
  outline_actor_->SetVisibility(edges_visible_);
  border_actor_->SetVisibility(borders_visible_);
  updateLegend();
  resetCamera();
}

void MeshView::clearMesh() {
  mesh_.reset();
  geometry_ = {};
  mapper_->RemoveAllInputs();
  outline_mapper_->RemoveAllInputs();
  border_mapper_->RemoveAllInputs();
  actor_->VisibilityOff();
  outline_actor_->VisibilityOff();
  border_actor_->VisibilityOff();
  degree_legend_->VisibilityOff();
  order_legend_->VisibilityOff();
  renderWindow()->Render();
}

void MeshView::setColouring(FaceColouring colouring) {
  if (colouring == colouring_) return;
  colouring_ = colouring;
  if (mesh_ != nullptr) {
    apply_colouring(*mesh_, colouring_, face_colours(geometry_.faces));
    updateLegend();
    renderWindow()->Render();
  }
  emit colouringChanged(colouring_);
}

void MeshView::setEdgesVisible(bool visible) {
  if (visible == edges_visible_) return;
  edges_visible_ = visible;
  outline_actor_->SetVisibility(visible && mesh_ != nullptr);
  if (mesh_ != nullptr) renderWindow()->Render();
}

void MeshView::setBordersVisible(bool visible) {
  if (visible == borders_visible_) return;
  borders_visible_ = visible;
  border_actor_->SetVisibility(visible && mesh_ != nullptr);
  updateLegend();
  if (mesh_ != nullptr) renderWindow()->Render();
}

void MeshView::resetCamera() {
  vtkCamera* camera = renderer_->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(0, 0, 1);
  camera->SetViewUp(0, 1, 0);
  camera->Azimuth(30);
  camera->Elevation(20);
  camera->OrthogonalizeViewUp();
  renderer_->ResetCamera();
  if (geometry_.faces != nullptr) {
    // Fill the view with a margin, keeping clear of the legend's strip on the right (at most a
    // quarter of the width: in narrow views the legend overlaps the mesh's corner instead).
    const double w = std::max(width(), 1);
    const double legend_pixels = colouring_ == FaceColouring::degree  ? std::min(150.0, 0.4 * w) + 12.0
                                 : colouring_ == FaceColouring::order || colouring_ == FaceColouring::vertex_order ||
                                           colouring_ == FaceColouring::vertex_span
                                       ? 0.2 * w
                                       : 0.0;
    const double legend_strip = std::min(2.0 * legend_pixels / w, 0.5);
    // The widget's own size: the render window learns it only when first painted.
    const double aspect = w / std::max(height(), 1);
    frame_points(renderer_, geometry_.faces->GetPoints(), aspect, NdcRect{-0.92, 0.92 - legend_strip, -0.92, 0.92});
  }
  renderer_->ResetCameraClippingRange();
  renderWindow()->Render();
}

void MeshView::refresh() { renderWindow()->Render(); }

QImage MeshView::renderImage() {
  // grabFramebuffer() repaints the widget from VTK's last frame, so render first: a camera
  // or prop changed behind the view's back (a test, a future overlay) is in the image too.
  renderWindow()->Render();
  return grabFramebuffer();
}

void MeshView::updateLegend() {
  const bool has_mesh = mesh_ != nullptr;
  const bool ramp = colouring_ == FaceColouring::order || colouring_ == FaceColouring::vertex_order ||
                    colouring_ == FaceColouring::vertex_span;
  order_legend_->SetVisibility(has_mesh && ramp);
  degree_legend_->SetVisibility(has_mesh && colouring_ == FaceColouring::degree);
  if (!has_mesh) return;
  if (colouring_ == FaceColouring::order) {
    order_legend_->SetTitle("Face order");
    order_legend_->SetLookupTable(order_lookup_table(mesh_->face_count()));
  } else if (colouring_ == FaceColouring::vertex_order) {
    order_legend_->SetTitle("Vertex order");
    order_legend_->SetLookupTable(order_lookup_table(mesh_->vertex_count()));
  } else if (colouring_ == FaceColouring::vertex_span) {
    const SpanScale scale = span_scale(*mesh_);
    order_legend_->SetTitle(scale.log ? "Vertex span (log)" : "Vertex span");
    order_legend_->SetLookupTable(span_lookup_table(scale));
  }
  if (ramp) {
    // Integer scales: no more labels than integers in the range (a 3-face mesh's bar would
    // otherwise repeat rounded labels).
    const double* range = order_legend_->GetLookupTable()->GetRange();
    order_legend_->SetNumberOfLabels(std::clamp(int(range[1] - range[0]) + 1, 2, 5));
  }
  if (colouring_ == FaceColouring::degree) {
    std::vector<LegendEntry> entries = degree_legend(*mesh_);
    const vtkIdType border_edges = geometry_.borders->GetNumberOfLines();
    if (borders_visible_ && border_edges > 0)
      entries.push_back({"border edges: " + grouped(std::uint64_t(border_edges)), kBorderColour});
    degree_legend_->SetNumberOfEntries(static_cast<int>(entries.size()));
    // An entry with a negative colour keeps the legend's white text; its symbol, a square
    // carrying its own RGB cell scalars, shows the class colour.
    double keep_text_colour[3] = {-1.0, -1.0, -1.0};
    for (std::size_t i = 0; i < entries.size(); ++i)
      degree_legend_->SetEntry(static_cast<int>(i), swatch(entries[i].colour), entries[i].label.c_str(),
                               keep_text_colour);
  }
  layoutLegend();
}

void MeshView::layoutLegend() {
  // The legend box scales its text to fit each entry's row, so size it in pixels: rows of
  // 22 pixels, 150 wide, 12 from the top right corner.
  const double w = std::max(width(), 1), h = std::max(height(), 1);
  const int rows = std::max(degree_legend_->GetNumberOfEntries(), 1);
  const double box_width = std::min(150.0, 0.4 * w) / w;
  const double box_height = std::min(22.0 * rows + 12.0, 0.8 * h) / h;
  degree_legend_->SetPosition(1.0 - 12.0 / w - box_width, 1.0 - 12.0 / h - box_height);
  degree_legend_->SetPosition2(box_width, box_height);
}

void MeshView::resizeEvent(QResizeEvent* event) {
  QVTKOpenGLNativeWidget::resizeEvent(event);
  layoutLegend();
}

}  // namespace ps::gui
