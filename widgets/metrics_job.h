#pragma once
// The stream-quality metrics of the shown mesh (core/stream's StreamMetricsSink over its
// compact pre-order stream in its own face order: measure_indexed_layout, what `polystream
// metrics` prints for the file) in one pass on a BackgroundTask, with progress (faces
// streamed) and cancel (within a few thousand faces). A new start cancels the running pass.

#include <QObject>
#include <QString>

#include <memory>

#include "core/mesh/mesh.h"
#include "core/stream/stream.h"
#include "widgets/background_task.h"

namespace ps::gui {

// The metrics as the job computes them (blocking): measure_indexed_layout, with a control
// reporting the faces streamed and throwing TaskCancelled once a cancel was requested.
// `original_of_stream`, when given, receives the stream's vertex order (stream_indexed_mesh's).
StreamMetrics measure_stream_layout(const IndexedMesh& mesh, TaskControl* control = nullptr,
                                    std::vector<StreamIndex>* original_of_stream = nullptr);

class MetricsJob : public QObject {
  Q_OBJECT
 public:
  explicit MetricsJob(QObject* parent = nullptr);

  void start(std::shared_ptr<const IndexedMesh> mesh);
  void cancel() { task_->cancel(); }
  bool isRunning() const { return task_->isBusy(); }
  // For each stream vertex of the last finished pass, its mesh vertex (the compact order).
  const std::vector<StreamIndex>& originalOfStream() const { return original_of_stream_; }

 signals:
  void started();
  // Faces streamed so far, of `faces`.
  void progressChanged(std::uint64_t done, std::uint64_t faces);
  void finished(const ps::StreamMetrics& metrics);
  void failed(const QString& message);
  // Once the cancelled pass has stopped.
  void cancelled();

 private:
  BackgroundTask* task_;
  std::uint64_t faces_ = 0;
  std::vector<StreamIndex> original_of_stream_;
};

}  // namespace ps::gui

Q_DECLARE_METATYPE(ps::StreamMetrics)
