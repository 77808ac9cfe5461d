#pragma once
// The layout view's model (issue #7), plain Qt, no VTK: the mesh whose layout diagram is shown
// (dissertation Figure 1.2, the mesh as stored: column f is face f, row v is vertex v, the
// numbering of the 3D view), the range the diagram shows (zoom and pan), the last image
// rendered for it (a LayoutRenderJob on a worker renders each new range at the diagram's
// full resolution, the stale render cancelled), the faces hovered and selected in either view,
// and the stream-quality metrics (a MetricsJob on a worker).
//
// Hover and selection are face ranges [first, last): a pixel column of a zoomed-out diagram
// covers many faces. A face picked in the 3D view is a selection of one face; its vertices'
// rows are marked too.

#include <QImage>
#include <QObject>
#include <QSize>
#include <QTimer>

#include <memory>
#include <optional>
#include <utility>

#include "core/mesh/mesh.h"
#include "core/stream/stream.h"
#include "widgets/layout_range.h"

namespace ps::gui {

class LayoutRenderJob;
class MetricsJob;

using FaceSpan = std::pair<std::uint64_t, std::uint64_t>;  // faces [first, last); empty when equal

class LayoutController : public QObject {
  Q_OBJECT
 public:
  explicit LayoutController(QObject* parent = nullptr);
  ~LayoutController() override;

  // Shows `mesh` (whole, or the requested range), renders its diagram and measures it.
  void setMesh(std::shared_ptr<const IndexedMesh> mesh);
  const IndexedMesh* mesh() const { return mesh_.get(); }
  const std::shared_ptr<const IndexedMesh>& sharedMesh() const { return mesh_; }

  // The range the next mesh opens with (the command line's --faces / --vertices); unset ends
  // are the mesh's counts. Applied by setMesh, clamped to the mesh.
  void setRequestedRange(std::optional<FaceSpan> faces, std::optional<FaceSpan> vertices);

  // The rows' vertex order (kept across meshes); changing it re-renders.
  void setOrder(LayoutOrder order);
  LayoutOrder order() const { return order_; }
  // The row of mesh vertex v in the current order (as stored: v; compact: its stream index,
  // known once the metrics pass, which streams the compact order, is done).
  std::optional<std::uint64_t> rowOfVertex(std::uint64_t v) const;

  LayoutRange fullRange() const;
  const LayoutRange& range() const { return range_; }
  // Clamped to the mesh (at least one element each way); re-renders.
  void setRange(const LayoutRange& range);
  void resetRange() { setRange(fullRange()); }
  // Zooms by `factor` (< 1 in) keeping the element at fractions (fx, fy) of the range in place.
  void zoom(double factor, double fx, double fy);
  // `range` moved by this many faces and vertices, clamped to the mesh (what a drag does).
  LayoutRange moved(const LayoutRange& range, double faces, double vertices) const;

  // Moves the range (keeping its size) so that face f's column and at least one of its
  // vertices' rows are in it, centring what was outside; nothing when they already are. A face
  // picked in 3D is then marked even when the diagram was zoomed elsewhere.
  void reveal(std::uint64_t face);
  // What a click on face f in the 3D view does: f selected, and revealed in the diagram.
  void pick(std::uint64_t face);
  // The face the next mesh opens picked, when it has it (after any requested range; the
  // command line's --select-face). Forgotten once a mesh is set.
  void setRequestedPick(std::optional<std::uint64_t> face) { requested_pick_ = face; }
  // Faces the next mesh opens hovered, as if the cursor rested on their column (--hover-faces).
  void setRequestedHover(std::optional<FaceSpan> faces) { requested_hover_ = faces; }

  // The diagram's pixel size: images are rendered at it.
  void setImageSize(QSize size);
  QSize imageSize() const { return size_; }
  // The last image rendered, and the range and size it shows (equal to range() and
  // imageSize() when isCurrent()).
  const QImage& image() const { return image_; }
  const LayoutRange& imageRange() const { return image_range_; }
  bool isCurrent() const { return !image_.isNull() && image_range_ == range_ && image_.size() == size_; }
  bool isRendering() const { return render_pending_; }

  // Hover (transient) and selection (sticky), as face ranges.
  void setHovered(FaceSpan faces);
  FaceSpan hovered() const { return hovered_; }
  void setSelected(FaceSpan faces);
  FaceSpan selected() const { return selected_; }
  // The faces under pixel column x of the current range at the current size.
  FaceSpan facesInColumn(int x) const;

  MetricsJob* metricsJob() const { return metrics_job_; }
  // The metrics of the current mesh, once measured.
  const std::optional<StreamMetrics>& metrics() const { return metrics_; }
  void remeasure();

 signals:
  void meshChanged();
  void rangeChanged(const ps::gui::LayoutRange& range);
  // A new image is there; `current` when it shows range() at imageSize().
  void imageChanged(bool current);
  void renderFailed(const QString& message);
  void hoveredChanged(ps::gui::FaceSpan faces);
  void selectedChanged(ps::gui::FaceSpan faces);
  void metricsReady(const ps::StreamMetrics& metrics);
  void orderChanged(ps::gui::LayoutOrder order);

 private:
  void scheduleRender();
  void render();

  std::shared_ptr<const IndexedMesh> mesh_;
  LayoutRange range_;
  LayoutOrder order_ = LayoutOrder::stored;
  std::vector<StreamIndex> stream_of_mesh_;  // compact order: per mesh vertex, its stream index
  QSize size_;
  QImage image_;
  LayoutRange image_range_;
  std::optional<FaceSpan> requested_faces_, requested_vertices_;
  std::optional<std::uint64_t> requested_pick_;
  std::optional<FaceSpan> requested_hover_;
  FaceSpan hovered_{0, 0}, selected_{0, 0};
  LayoutRenderJob* render_job_;
  MetricsJob* metrics_job_;
  std::optional<StreamMetrics> metrics_;
  QTimer render_timer_;  // coalesces the range changes of one event-loop turn into one render
  bool render_pending_ = false;
};

}  // namespace ps::gui

Q_DECLARE_METATYPE(ps::gui::FaceSpan)
Q_DECLARE_METATYPE(ps::gui::LayoutOrder)
