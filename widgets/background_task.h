#pragma once
// One piece of work at a time on a QtConcurrent worker, with progress and cancel: the shape the
// reorder preview, the compression view and Export share. The work reports its progress
// through a TaskControl (a fraction and a line of text, polled by the UI thread ten times a
// second, no signal per step) and checks it for a cancel request between its passes (the
// core's algorithms cannot be interrupted in the middle of one). Starting while busy cancels
// the running work; the new one starts when the old has unwound, and the old result is dropped.
//
// The work keeps its result wherever its closure says (a shared_ptr it fills); `done` runs on
// the UI thread only when the work returned normally. Failures (ps::Error, std::exception,
// std::bad_alloc) become failed(message), never an escaped exception.

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QTimer>

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>

namespace ps::gui {

// Thrown by TaskControl::check() once the user has cancelled. Not an error.
struct TaskCancelled {};

class TaskControl {
 public:
  // Between passes: throws TaskCancelled when a cancel was requested.
  void check() const {
    if (cancel_.load(std::memory_order_relaxed)) throw TaskCancelled{};
  }
  // fraction in [0, 1], or negative for "unknown".
  void report(double fraction, const QString& text);
  bool cancelRequested() const { return cancel_.load(); }
  // What BackgroundTask::cancel does; for work run without a BackgroundTask (tests).
  void requestCancel() { cancel_.store(true); }
  // The last reported fraction (negative: none yet).
  double fraction() const;

 private:
  friend class BackgroundTask;
  std::atomic<bool> cancel_{false};
  mutable std::mutex mutex_;
  double fraction_ = -1.0;
  QString text_;
};

class BackgroundTask : public QObject {
  Q_OBJECT
 public:
  using Work = std::function<void(TaskControl&)>;
  using Done = std::function<void()>;

  explicit BackgroundTask(QObject* parent = nullptr);
  ~BackgroundTask() override;  // cancels and waits for running work

  void start(Work work, Done done);
  void cancel();
  bool isBusy() const { return busy_; }

 signals:
  void started();
  void progressChanged(double fraction, const QString& text);
  void failed(const QString& message);
  void cancelled();
  // After `done` has run.
  void finished();

 private:
  struct Outcome {
    enum class Status { done, failed, cancelled } status = Status::failed;
    QString message;
  };
  struct Request {
    Work work;
    Done done;
  };
  void launch(Request request);
  void finish();
  void poll();

  QFutureWatcher<Outcome> watcher_;
  QTimer poll_;
  std::shared_ptr<TaskControl> control_;
  Done done_;
  std::optional<Request> pending_;
  bool busy_ = false;
};

}  // namespace ps::gui
