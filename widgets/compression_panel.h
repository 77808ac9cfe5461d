#pragma once
// The compression view's dock (issue #7): the shown mesh encoded with every coder (the degree
// coder with each focus strategy, Face Fixer and its variants, Edgebreaker) at a chosen
// quantization (8..24 bits, default 12, or lossless) on a worker thread, with progress and
// cancel; one table row per coder: connectivity and geometry bits per vertex, the bytes of the
// raw attribute section (properties, vt/vn, groups, comments: the same for every coder) and of
// the whole file, splits and merges, encode and decode time, and the round trip (pass, or the failure's
// message). The selected coder's file can be saved.

#include <QWidget>

#include <memory>
#include <vector>

#include "core/mesh/mesh.h"
#include "widgets/background_task.h"
#include "widgets/compression_run.h"

class QCheckBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSettings;
class QSpinBox;
class QTableWidget;

namespace ps::gui {

// The table's columns.
enum CompressionColumn {
  kCoderColumn,
  kConnectivityColumn,
  kGeometryColumn,
  kAttributesColumn,
  kBytesColumn,
  kSplitsColumn,
  kMergesColumn,
  kEncodeColumn,
  kDecodeColumn,
  kRoundTripColumn,
  kCompressionColumns
};

class CompressionPanel : public QWidget {
  Q_OBJECT
 public:
  explicit CompressionPanel(QWidget* parent = nullptr);
  ~CompressionPanel() override;

  // Encodes `mesh` with every coder (when it differs from the one measured); `name` stands
  // for it in messages.
  void setMesh(std::shared_ptr<const IndexedMesh> mesh, const QString& name);
  const IndexedMesh* mesh() const { return mesh_.get(); }

  // Quantization bits (8..24) or lossless; changing them runs again.
  void setPrecision(unsigned bits, bool lossless);
  unsigned bits() const;
  bool lossless() const;
  GeometryOptions geometryOptions() const;

  void run();
  void cancel();
  bool isBusy() const { return task_->isBusy(); }
  // The finished measurements, one per compression_coders() entry (empty while running; the
  // table shows each coder's row as soon as it is done).
  const std::vector<CoderResult>& results() const { return results_; }
  // The test's hook: how the round trip decodes.
  void setDecoder(Decoder decoder) { decoder_ = std::move(decoder); }

  // Writes row `row`'s container to `path` atomically; false (and the message shown) on failure.
  bool saveCoded(int row, const QString& path);
  void chooseSaveFile();

  void saveSettings(QSettings& settings) const;
  void restoreSettings(const QSettings& settings);

  QTableWidget* table() const { return table_; }
  QLabel* messageLabel() const { return message_; }
  QSpinBox* bitsBox() const { return bits_; }

 signals:
  void resultsShown();
  void runFailed(const QString& message);

 private:
  // What the worker has finished so far, shared with the UI thread.
  struct Partial;
  void showResults();
  void showRows(const std::vector<CoderResult>& rows);
  void showPartial();
  void showError(const QString& message);

  std::shared_ptr<const IndexedMesh> mesh_;
  QString name_;
  std::vector<CoderResult> results_;
  std::shared_ptr<Partial> partial_;
  Decoder decoder_;
  BackgroundTask* task_;
  QSpinBox* bits_;
  QCheckBox* lossless_;
  QPushButton* run_;
  QPushButton* cancel_;
  QPushButton* save_;
  QProgressBar* progress_;
  QTableWidget* table_;
  QLabel* message_;
  bool updating_ = false;
};

}  // namespace ps::gui
