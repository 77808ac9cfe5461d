#include "widgets/background_task.h"

#include <QtConcurrent>

#include <exception>
#include <new>

#include "core/common/error.h"

namespace ps::gui {

void TaskControl::report(double fraction, const QString& text) {
  const std::lock_guard<std::mutex> lock(mutex_);
  fraction_ = fraction;
  text_ = text;
}

double TaskControl::fraction() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return fraction_;
}

BackgroundTask::BackgroundTask(QObject* parent) : QObject(parent) {
  connect(&watcher_, &QFutureWatcherBase::finished, this, &BackgroundTask::finish);
  poll_.setInterval(100);
  connect(&poll_, &QTimer::timeout, this, &BackgroundTask::poll);
}

BackgroundTask::~BackgroundTask() {
  pending_.reset();
  if (control_) control_->requestCancel();
  watcher_.waitForFinished();
}

void BackgroundTask::start(Work work, Done done) {
  Request request{std::move(work), std::move(done)};
  if (busy_) {  // the running work unwinds first; finish() starts this one
    pending_ = std::move(request);
    control_->requestCancel();
    return;
  }
  launch(std::move(request));
}

void BackgroundTask::cancel() {
  pending_.reset();
  if (control_) control_->requestCancel();
}

void BackgroundTask::launch(Request request) {
  busy_ = true;
  control_ = std::make_shared<TaskControl>();
  done_ = std::move(request.done);
  emit started();
  watcher_.setFuture(QtConcurrent::run([control = control_, work = std::move(request.work)] {
    Outcome outcome;
    try {
      work(*control);
      outcome.status = Outcome::Status::done;
    } catch (const TaskCancelled&) {
      outcome.status = Outcome::Status::cancelled;
    } catch (const std::bad_alloc&) {
      outcome.message = QStringLiteral("not enough memory");
    } catch (const std::exception& error) {
      outcome.message = QString::fromStdString(error.what());
    }
    return outcome;
  }));
  poll_.start();
}

void BackgroundTask::finish() {
  poll_.stop();
  Outcome outcome = watcher_.result();
  // Cancel wins even when the work finished before it could notice.
  if (control_->cancelRequested()) outcome.status = Outcome::Status::cancelled;
  busy_ = false;
  control_.reset();
  Done done = std::move(done_);
  done_ = nullptr;
  if (pending_) {  // superseded: the result is stale
    Request next = std::move(*pending_);
    pending_.reset();
    launch(std::move(next));
    return;
  }
  switch (outcome.status) {
    case Outcome::Status::done:
      if (done) done();
      emit finished();
      return;
    case Outcome::Status::cancelled: emit cancelled(); return;
    case Outcome::Status::failed: emit failed(outcome.message); return;
  }
}

void BackgroundTask::poll() {
  if (!control_) return;
  double fraction = 0;
  QString text;
  {
    const std::lock_guard<std::mutex> lock(control_->mutex_);
    fraction = control_->fraction_;
    text = control_->text_;
  }
  emit progressChanged(fraction, text);
}

}  // namespace ps::gui
