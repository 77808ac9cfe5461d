#include "widgets/metrics_job.h"

#include <cmath>

#include "widgets/cancellable_stream.h"

namespace ps::gui {

StreamMetrics measure_stream_layout(const IndexedMesh& mesh, TaskControl* control,
                                    std::vector<StreamIndex>* original_of_stream) {
  if (control == nullptr && original_of_stream == nullptr) return measure_indexed_layout(mesh);
  // measure_indexed_layout's pass, with the cancel check in between.
  StreamMetricsSink sink;
  TaskControl never;
  CancellableStream cancellable(sink, control != nullptr ? *control : never, mesh.face_count(),
                                QStringLiteral("measuring"));
  stream_indexed_mesh(mesh, cancellable, original_of_stream);
  return sink.metrics();
}

MetricsJob::MetricsJob(QObject* parent) : QObject(parent), task_(new BackgroundTask(this)) {
  qRegisterMetaType<ps::StreamMetrics>();
  qRegisterMetaType<std::uint64_t>("std::uint64_t");
  connect(task_, &BackgroundTask::started, this, [this] {
    emit started();
    emit progressChanged(0, faces_);
  });
  connect(task_, &BackgroundTask::progressChanged, this, [this](double fraction, const QString&) {
    if (fraction >= 0) emit progressChanged(std::uint64_t(std::llround(fraction * double(faces_))), faces_);
  });
  connect(task_, &BackgroundTask::failed, this, &MetricsJob::failed);
  connect(task_, &BackgroundTask::cancelled, this, &MetricsJob::cancelled);
}

void MetricsJob::start(std::shared_ptr<const IndexedMesh> mesh) {
  struct Result {
    StreamMetrics metrics;
    std::vector<StreamIndex> original_of_stream;
  };
  auto result = std::make_shared<Result>();
  faces_ = mesh->face_count();
  task_->start([mesh = std::move(mesh), result](TaskControl& control) {
                 result->metrics = measure_stream_layout(*mesh, &control, &result->original_of_stream);
               },
               [this, result] {
                 original_of_stream_ = std::move(result->original_of_stream);
                 emit finished(result->metrics);
               });
}

}  // namespace ps::gui
