#include "widgets/layout_render_job.h"

#include <QtConcurrent>

#include "widgets/layout_measure.h"

#include <exception>
#include <new>

namespace ps::gui {

QImage render_layout(const IndexedMesh& mesh, const LayoutRange& range, QSize size, StreamProgress* progress,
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
  if (progress != nullptr) {
    CancellableStream cancellable(raster, *progress);
    stream(cancellable);
  } else {
    stream(raster);
  }
  return to_qimage(raster.image());
}

LayoutRenderJob::LayoutRenderJob(QObject* parent) : QObject(parent) {
  qRegisterMetaType<ps::gui::LayoutRange>();
  connect(&watcher_, &QFutureWatcherBase::finished, this, &LayoutRenderJob::deliver);
}

LayoutRenderJob::~LayoutRenderJob() {
  cancel();
  watcher_.waitForFinished();
}

void LayoutRenderJob::cancel() {
  ++generation_;
  if (progress_ != nullptr) progress_->cancel = true;
  progress_.reset();
}

void LayoutRenderJob::start(std::shared_ptr<const IndexedMesh> mesh, const LayoutRange& range, QSize size, LayoutOrder order) {
  cancel();
  progress_ = std::make_shared<StreamProgress>();
  const unsigned generation = generation_;
  // The stale render, if any, keeps its own progress (now cancelled) and mesh until it stops.
  watcher_.setFuture(QtConcurrent::run([mesh = std::move(mesh), range, size, progress = progress_, generation, order] {
    Outcome outcome;
    outcome.range = range;
    outcome.generation = generation;
    try {
      outcome.image = render_layout(*mesh, range, size, progress.get(), order);
    } catch (const StreamCancelled&) {
      outcome.cancelled = true;
    } catch (const std::bad_alloc&) {
      outcome.error = QStringLiteral("not enough memory for the layout diagram");
    } catch (const std::exception& error) {
      outcome.error = QString::fromStdString(error.what());
    }
    return outcome;
  }));
}

void LayoutRenderJob::deliver() {
  const Outcome outcome = watcher_.result();
  if (outcome.generation != generation_ || outcome.cancelled) return;
  if (outcome.error.isEmpty())
    emit rendered(outcome.image, outcome.range);
  else
    emit failed(outcome.error);
}

}  // namespace ps::gui
