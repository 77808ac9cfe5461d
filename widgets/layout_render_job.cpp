#include "widgets/layout_render_job.h"

#include "widgets/cancellable_stream.h"
#include "widgets/layout_measure.h"

namespace ps::gui {

QImage render_layout(const IndexedMesh& mesh, const LayoutRange& range, QSize size, TaskControl* control,
                     LayoutOrder order) {
  LayoutOptions options;
  options.width = std::uint32_t(std::max(size.width(), 1));
  options.height = std::uint32_t(std::max(size.height(), 1));
  options.face_begin = range.face_begin;
  options.face_end = range.face_end;
  options.vertex_begin = range.vertex_begin;
  options.vertex_end = range.vertex_end;
  LayoutRaster raster(options);
  const auto stream = [&mesh, order](StreamSink& sink) {
    if (order == LayoutOrder::compact)
      stream_indexed_mesh(mesh, sink);
    else
      stream_indexed_mesh_as_stored(mesh, sink);
  };
  if (control != nullptr) {
    CancellableStream cancellable(raster, *control, mesh.face_count(), QStringLiteral("rendering the layout diagram"));
    stream(cancellable);
  } else {
    stream(raster);
  }
  return to_qimage(raster.image());
}

LayoutRenderJob::LayoutRenderJob(QObject* parent) : QObject(parent), task_(new BackgroundTask(this)) {
  qRegisterMetaType<ps::gui::LayoutRange>();
  connect(task_, &BackgroundTask::failed, this, &LayoutRenderJob::failed);
}

void LayoutRenderJob::start(std::shared_ptr<const IndexedMesh> mesh, const LayoutRange& range, QSize size, LayoutOrder order) {
  // A running render is cancelled and its result dropped; this one starts when it has stopped.
  auto image = std::make_shared<QImage>();
  task_->start([mesh = std::move(mesh), range, size, order, image](TaskControl& control) {
                *image = render_layout(*mesh, range, size, &control, order);
              },
              [this, image, range] { emit rendered(*image, range); });
}

}  // namespace ps::gui
