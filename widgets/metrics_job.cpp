#include "widgets/metrics_job.h"

#include <QtConcurrent>

#include <exception>
#include <new>

namespace ps::gui {

StreamMetrics measure_stream_layout(const IndexedMesh& mesh, StreamProgress* progress,
                             std::vector<StreamIndex>* original_of_stream) {
  if (progress == nullptr && original_of_stream == nullptr) return measure_indexed_layout(mesh);
  // measure_indexed_layout's pass, with the cancel check in between.
  StreamMetricsSink sink;
  StreamProgress never;
  CancellableStream cancellable(sink, progress != nullptr ? *progress : never);
  stream_indexed_mesh(mesh, cancellable, original_of_stream);
  return sink.metrics();
}

MetricsJob::MetricsJob(QObject* parent) : QObject(parent) {
  qRegisterMetaType<ps::StreamMetrics>();
  qRegisterMetaType<std::uint64_t>("std::uint64_t");
  connect(&watcher_, &QFutureWatcherBase::finished, this, &MetricsJob::deliver);
  poll_.setInterval(100);
  connect(&poll_, &QTimer::timeout, this, [this] {
    if (progress_ != nullptr) emit progressChanged(progress_->faces.load(std::memory_order_relaxed), faces_);
  });
}

MetricsJob::~MetricsJob() {
  if (progress_ != nullptr) progress_->cancel = true;
  watcher_.waitForFinished();
}

void MetricsJob::cancel() {
  if (!running_) return;
  ++generation_;
  if (progress_ != nullptr) progress_->cancel = true;
  progress_.reset();
  poll_.stop();
  running_ = false;
  emit cancelled();
}

void MetricsJob::start(std::shared_ptr<const IndexedMesh> mesh) {
  if (progress_ != nullptr) progress_->cancel = true;
  ++generation_;
  progress_ = std::make_shared<StreamProgress>();
  faces_ = mesh->face_count();
  running_ = true;
  const unsigned generation = generation_;
  watcher_.setFuture(QtConcurrent::run([mesh = std::move(mesh), progress = progress_, generation] {
    Outcome outcome;
    outcome.generation = generation;
    try {
      outcome.metrics = measure_stream_layout(*mesh, progress.get(), &outcome.original_of_stream);
    } catch (const StreamCancelled&) {
      outcome.cancelled = true;
    } catch (const std::bad_alloc&) {
      outcome.error = QStringLiteral("not enough memory to measure this mesh");
    } catch (const std::exception& error) {
      outcome.error = QString::fromStdString(error.what());
    }
    return outcome;
  }));
  poll_.start();
  emit started();
  emit progressChanged(0, faces_);
}

void MetricsJob::deliver() {
  Outcome outcome = watcher_.result();
  if (outcome.generation != generation_ || outcome.cancelled) return;
  original_of_stream_ = std::move(outcome.original_of_stream);
  poll_.stop();
  running_ = false;
  progress_.reset();
  if (outcome.error.isEmpty())
    emit finished(outcome.metrics);
  else
    emit failed(outcome.error);
}

}  // namespace ps::gui
