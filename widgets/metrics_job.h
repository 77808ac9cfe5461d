#pragma once
// The stream-quality metrics of the shown mesh (core/stream's StreamMetricsSink over its
// compact pre-order stream in its own face order: measure_indexed_layout, what `polystream
// metrics` prints for the file) in one pass on a QtConcurrent worker, with progress (faces
// streamed, polled by a timer) and cancel. A new start cancels the running pass.

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QTimer>

#include <memory>

#include "core/mesh/mesh.h"
#include "core/stream/stream.h"
#include "widgets/cancellable_stream.h"

namespace ps::gui {

// The metrics as the job computes them (blocking): measure_indexed_layout through a
// CancellableStream. Throws StreamCancelled when progress->cancel is set.
// `original_of_stream`, when given, receives the stream's vertex order (stream_indexed_mesh's).
StreamMetrics measure_stream_layout(const IndexedMesh& mesh, StreamProgress* progress = nullptr,
                             std::vector<StreamIndex>* original_of_stream = nullptr);

class MetricsJob : public QObject {
  Q_OBJECT
 public:
  explicit MetricsJob(QObject* parent = nullptr);
  ~MetricsJob() override;  // cancels and waits

  void start(std::shared_ptr<const IndexedMesh> mesh);
  void cancel();
  bool isRunning() const { return running_; }
  // For each stream vertex of the last finished pass, its mesh vertex (the compact order).
  const std::vector<StreamIndex>& originalOfStream() const { return original_of_stream_; }

 signals:
  void started();
  // Faces streamed so far, of `faces`.
  void progressChanged(std::uint64_t done, std::uint64_t faces);
  void finished(const ps::StreamMetrics& metrics);
  void failed(const QString& message);
  void cancelled();

 private:
  struct Outcome {
    StreamMetrics metrics;
    std::vector<StreamIndex> original_of_stream;
    QString error;
    bool cancelled = false;
    unsigned generation = 0;
  };
  void deliver();

  QFutureWatcher<Outcome> watcher_;
  QTimer poll_;
  std::shared_ptr<StreamProgress> progress_;
  std::uint64_t faces_ = 0;
  std::vector<StreamIndex> original_of_stream_;
  unsigned generation_ = 0;
  bool running_ = false;
};

}  // namespace ps::gui

Q_DECLARE_METATYPE(ps::StreamMetrics)
