#pragma once
// Renders a mesh's layout diagram (core/stream's LayoutRaster over the mesh as stored: column
// f is face f, row v is vertex v, the numbering of the 3D view) for one range at one size on a
// BackgroundTask. Starting a new render cancels the running one (its pass stops within a few
// thousand faces, its result is dropped), so zooming and panning never wait for a stale image
// and the UI thread never waits at all.

#include <QImage>
#include <QObject>
#include <QSize>
#include <QString>

#include <memory>

#include "core/mesh/mesh.h"
#include "widgets/background_task.h"
#include "widgets/layout_range.h"

namespace ps::gui {

// The diagram of `range` at `size` (blocking; what the job runs). With a control, reports the
// faces streamed and throws TaskCancelled once a cancel was requested; ps::Error as
// LayoutRaster does.
QImage render_layout(const IndexedMesh& mesh, const LayoutRange& range, QSize size, TaskControl* control = nullptr,
                     LayoutOrder order = LayoutOrder::stored);

class LayoutRenderJob : public QObject {
  Q_OBJECT
 public:
  explicit LayoutRenderJob(QObject* parent = nullptr);

  void start(std::shared_ptr<const IndexedMesh> mesh, const LayoutRange& range, QSize size,
             LayoutOrder order = LayoutOrder::stored);
  void cancel() { task_->cancel(); }
  bool isRunning() const { return task_->isBusy(); }

 signals:
  void rendered(const QImage& image, const ps::gui::LayoutRange& range);
  void failed(const QString& message);

 private:
  BackgroundTask* task_;
};

}  // namespace ps::gui

Q_DECLARE_METATYPE(ps::gui::LayoutRange)
