#pragma once
// The reorder view's dock (issue #7, "Reorder and export"): choose a method of core/reorder
// with its parameters, compute it on a worker thread (progress, cancel), and preview the
// current and the new layout diagram and layout metrics side by side, with the change. Apply
// hands the reordered mesh to the window (applyRequested), which shows it and keeps the undo
// history; the panel then measures whatever mesh it is given next.
//
// A preview runs when the view is shown with a new mesh, when the method or a parameter
// changes, and on Preview. The measurements of the last few meshes are kept, so Undo, Redo and
// a re-shown mesh cost only the new order.

#include <QImage>
#include <QWidget>

#include <memory>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/reorder/reorder.h"
#include "widgets/background_task.h"
#include "widgets/layout_measure.h"

class QComboBox;
class QVBoxLayout;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QSettings;

namespace ps::gui {

// Reorder options as the panel and `--method` name them: "hilbert", "bfs", ... (reorder.h).
QString reorder_method_title(ReorderMethod method);        // "Hilbert curve", ...
QString reorder_method_description(ReorderMethod method);  // one sentence

struct ReorderPreview {
  std::shared_ptr<const IndexedMesh> source;  // the mesh the order was computed for
  ReorderOptions options;
  std::shared_ptr<const IndexedMesh> mesh;    // the reordered mesh
  std::shared_ptr<const LayoutMeasurement> before, after;
  double seconds = 0;  // compute_order + apply_order
};

class ReorderPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ReorderPanel(QWidget* parent = nullptr);
  ~ReorderPanel() override;

  // The mesh the preview starts from; nullptr stops showing one.
  void setMesh(std::shared_ptr<const IndexedMesh> mesh);
  const IndexedMesh* mesh() const { return mesh_.get(); }

  const ReorderOptions& options() const { return options_; }
  void setOptions(const ReorderOptions& options);  // shows them and previews
  void setMethod(ReorderMethod method);

  void preview();
  void cancel();
  bool isBusy() const { return task_->isBusy(); }
  // The finished preview for the current mesh and options, or nullptr.
  const ReorderPreview* result() const { return result_.get(); }
  // The measurements of the mesh shown (after a preview), or nullptr.
  const LayoutMeasurement* current() const;
  // Emits applyRequested with the preview's mesh; false when there is no finished preview.
  bool apply();

  void saveSettings(QSettings& settings) const;
  void restoreSettings(const QSettings& settings);

  // Widgets, for tests.
  QComboBox* methodBox() const { return method_; }
  QTableWidget* table() const { return table_; }
  QLabel* messageLabel() const { return message_; }
  QLabel* currentDiagram() const { return current_image_; }
  QLabel* newDiagram() const { return new_image_; }
  QPushButton* applyButton() const { return apply_; }

 signals:
  void previewReady();
  void previewFailed(const QString& message);
  void applyRequested(std::shared_ptr<const ps::IndexedMesh> mesh, const QString& method);

 private:
  void buildParameters(QVBoxLayout* form);
  void readParameters();
  void showParameters();
  void showPreview();
  void clearPreview();
  void onProgress(double fraction, const QString& text);
  std::shared_ptr<const LayoutMeasurement> cached(const IndexedMesh* mesh) const;
  void remember(const std::shared_ptr<const IndexedMesh>& mesh, std::shared_ptr<const LayoutMeasurement> measured);

  ReorderOptions options_;
  std::shared_ptr<const IndexedMesh> mesh_;
  std::shared_ptr<const ReorderPreview> result_;
  BackgroundTask* task_;
  // Measurements by mesh (weak: a mesh no longer held anywhere is forgotten).
  std::vector<std::pair<std::weak_ptr<const IndexedMesh>, std::shared_ptr<const LayoutMeasurement>>> cache_;

  QComboBox* method_;
  QLabel* description_;
  std::vector<QWidget*> parameter_rows_;  // in the order showParameters lists them
  QComboBox* axis_;
  QComboBox* vertices_;
  QComboBox* face_key_;
  QComboBox* seed_;
  QSpinBox* seed_face_;
  QSpinBox* random_seed_;
  QSpinBox* direct_limit_;
  QSpinBox* coarse_size_;
  QSpinBox* smoothing_;
  QPushButton* preview_;
  QPushButton* cancel_;
  QPushButton* apply_;
  QProgressBar* progress_;
  QLabel* current_image_;
  QLabel* new_image_;
  QTableWidget* table_;
  QLabel* message_;
  bool updating_ = false;  // showParameters is writing the widgets
};

}  // namespace ps::gui
