#include "widgets/layout_controller.h"

#include <algorithm>
#include <cmath>

#include "widgets/layout_render_job.h"
#include "widgets/metrics_job.h"

namespace ps::gui {
namespace {

// [begin, begin + n) of at least one element inside [0, total), as close to what was asked.
std::pair<std::uint64_t, std::uint64_t> clamp_span(double begin, double n, std::uint64_t total) {
  if (total == 0) return {0, 0};
  const std::uint64_t length = std::uint64_t(std::clamp(std::llround(n), 1LL, (long long)total));
  const double latest = double(total - length);
  const std::uint64_t first = std::uint64_t(std::clamp(std::llround(begin), 0LL, (long long)latest));
  return {first, first + length};
}

}  // namespace

LayoutController::LayoutController(QObject* parent)
    : QObject(parent), render_job_(new LayoutRenderJob(this)), metrics_job_(new MetricsJob(this)) {
  qRegisterMetaType<ps::gui::FaceSpan>();
  render_timer_.setSingleShot(true);
  render_timer_.setInterval(0);
  connect(&render_timer_, &QTimer::timeout, this, &LayoutController::render);
  connect(render_job_, &LayoutRenderJob::rendered, this, [this](const QImage& image, const LayoutRange& range) {
    image_ = image;
    image_range_ = range;
    render_pending_ = render_timer_.isActive() || render_job_->isRunning();
    emit imageChanged(isCurrent());
  });
  connect(render_job_, &LayoutRenderJob::failed, this, [this](const QString& message) {
    render_pending_ = false;
    emit renderFailed(message);
  });
  connect(metrics_job_, &MetricsJob::finished, this, [this](const StreamMetrics& metrics) {
    metrics_ = metrics;
    const std::vector<StreamIndex>& original = metrics_job_->originalOfStream();
    stream_of_mesh_.assign(original.size(), 0);
    for (std::size_t s = 0; s < original.size(); ++s) stream_of_mesh_[original[s]] = StreamIndex(s);
    emit metricsReady(metrics);
  });
}

LayoutController::~LayoutController() = default;

void LayoutController::setRequestedRange(std::optional<FaceSpan> faces, std::optional<FaceSpan> vertices) {
  requested_faces_ = faces;
  requested_vertices_ = vertices;
}

void LayoutController::setMesh(std::shared_ptr<const IndexedMesh> mesh) {
  render_job_->cancel();
  metrics_job_->cancel();
  mesh_ = std::move(mesh);
  image_ = QImage();
  metrics_.reset();
  stream_of_mesh_.clear();
  hovered_ = selected_ = {0, 0};
  LayoutRange range = fullRange();
  if (requested_faces_) {
    range.face_begin = requested_faces_->first;
    range.face_end = std::min(requested_faces_->second, range.face_end);
  }
  if (requested_vertices_) {
    range.vertex_begin = requested_vertices_->first;
    range.vertex_end = std::min(requested_vertices_->second, range.vertex_end);
  }
  if (mesh_ != nullptr) {  // a request waits for a mesh to apply to
    requested_faces_.reset();
    requested_vertices_.reset();
  }
  emit meshChanged();
  emit hoveredChanged(hovered_);
  emit selectedChanged(selected_);
  range_ = {};
  setRange(range);
  if (mesh_ != nullptr && requested_hover_) {
    setHovered({requested_hover_->first, std::min<std::uint64_t>(requested_hover_->second, mesh_->face_count())});
    requested_hover_.reset();
  }
  if (mesh_ != nullptr && requested_pick_) {
    pick(*requested_pick_);  // nothing when the mesh has fewer faces
    requested_pick_.reset();
  }
  remeasure();
}

void LayoutController::setOrder(LayoutOrder order) {
  if (order == order_) return;
  order_ = order;
  image_ = QImage();  // the old image's rows mean other vertices
  emit orderChanged(order_);
  scheduleRender();
}

std::optional<std::uint64_t> LayoutController::rowOfVertex(std::uint64_t v) const {
  if (order_ == LayoutOrder::stored) return v;
  if (v >= stream_of_mesh_.size()) return std::nullopt;
  return stream_of_mesh_[v];
}

void LayoutController::remeasure() {
  if (mesh_ == nullptr) return;
  metrics_.reset();
  metrics_job_->start(mesh_);
}

LayoutRange LayoutController::fullRange() const {
  if (mesh_ == nullptr) return {};
  return {0, mesh_->face_count(), 0, mesh_->vertex_count()};
}

void LayoutController::setRange(const LayoutRange& wanted) {
  const LayoutRange full = fullRange();
  LayoutRange range;
  const double faces = wanted.face_end > wanted.face_begin ? double(wanted.face_end - wanted.face_begin) : 1.0;
  const double vertices = wanted.vertex_end > wanted.vertex_begin ? double(wanted.vertex_end - wanted.vertex_begin) : 1.0;
  std::tie(range.face_begin, range.face_end) = clamp_span(double(wanted.face_begin), faces, full.face_end);
  std::tie(range.vertex_begin, range.vertex_end) = clamp_span(double(wanted.vertex_begin), vertices, full.vertex_end);
  if (range == range_ && (isCurrent() || render_pending_)) return;
  range_ = range;
  emit rangeChanged(range_);
  scheduleRender();
}

void LayoutController::zoom(double factor, double fx, double fy) {
  const auto axis = [factor](std::uint64_t begin, std::uint64_t n, double f) {
    const double anchor = double(begin) + f * double(n);
    const double length = std::max(1.0, double(n) * factor);
    return std::pair<double, double>{anchor - f * length, length};
  };
  const auto [fb, fn] = axis(range_.face_begin, range_.faces(), std::clamp(fx, 0.0, 1.0));
  const auto [vb, vn] = axis(range_.vertex_begin, range_.vertices(), std::clamp(fy, 0.0, 1.0));
  const LayoutRange full = fullRange();
  LayoutRange range;
  std::tie(range.face_begin, range.face_end) = clamp_span(fb, fn, full.face_end);
  std::tie(range.vertex_begin, range.vertex_end) = clamp_span(vb, vn, full.vertex_end);
  setRange(range);
}

LayoutRange LayoutController::moved(const LayoutRange& range, double faces, double vertices) const {
  const LayoutRange full = fullRange();
  LayoutRange out;
  std::tie(out.face_begin, out.face_end) = clamp_span(double(range.face_begin) + faces, double(range.faces()), full.face_end);
  std::tie(out.vertex_begin, out.vertex_end) =
      clamp_span(double(range.vertex_begin) + vertices, double(range.vertices()), full.vertex_end);
  return out;
}

void LayoutController::reveal(std::uint64_t face) {
  if (mesh_ == nullptr || face >= mesh_->face_count()) return;
  LayoutRange range = range_;
  if (face < range.face_begin || face >= range.face_end) {
    const std::uint64_t n = range.faces();
    range.face_begin = face > n / 2 ? face - n / 2 : 0;
    range.face_end = range.face_begin + n;
  }
  std::vector<std::uint64_t> rows;
  for (const IndexedMesh::Index v : mesh_->face(face))
    if (const std::optional<std::uint64_t> row = rowOfVertex(v)) rows.push_back(*row);
  const bool row_shown = std::any_of(rows.begin(), rows.end(), [&](std::uint64_t row) {
    return row >= range.vertex_begin && row < range.vertex_end;
  });
  if (!row_shown && !rows.empty()) {
    const std::uint64_t n = range.vertices(), v = *std::min_element(rows.begin(), rows.end());
    range.vertex_begin = v > n / 2 ? v - n / 2 : 0;
    range.vertex_end = range.vertex_begin + n;
  }
  setRange(range);  // clamped to the mesh
}

void LayoutController::pick(std::uint64_t face) {
  if (mesh_ == nullptr || face >= mesh_->face_count()) return;
  setSelected({face, face + 1});
  reveal(face);
}

void LayoutController::setImageSize(QSize size) {
  size = size.expandedTo(QSize(1, 1));
  if (size == size_) return;
  size_ = size;
  scheduleRender();
}

void LayoutController::scheduleRender() {
  if (mesh_ == nullptr || size_.isEmpty()) return;
  render_pending_ = true;
  render_timer_.start();
}

void LayoutController::render() {
  if (mesh_ == nullptr) return;
  if (range_.faces() == 0 || range_.vertices() == 0) {
    // Nothing to draw (a mesh without faces or vertices): a blank diagram.
    image_ = QImage(size_, QImage::Format_RGBA8888);
    image_.fill(Qt::white);
    image_range_ = range_;
    render_pending_ = false;
    emit imageChanged(true);
    return;
  }
  render_job_->start(mesh_, range_, size_, order_);
}

void LayoutController::setHovered(FaceSpan faces) {
  if (faces.first >= faces.second) faces = {0, 0};
  if (faces == hovered_) return;
  hovered_ = faces;
  emit hoveredChanged(hovered_);
}

void LayoutController::setSelected(FaceSpan faces) {
  if (faces.first >= faces.second) faces = {0, 0};
  if (faces == selected_) return;
  selected_ = faces;
  emit selectedChanged(selected_);
}

FaceSpan LayoutController::facesInColumn(int x) const {
  if (mesh_ == nullptr || x < 0 || x >= size_.width() || range_.faces() == 0) return {0, 0};
  return layout_elements_in_pixel(range_.face_begin, range_.faces(), std::uint32_t(size_.width()), std::uint32_t(x));
}

}  // namespace ps::gui
