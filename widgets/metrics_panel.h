#pragma once
// The metrics view (issue #7): the stream-quality metrics core/stream computes in one pass
// (StreamMetricsSink: width, front span, vertex and triangle spans, triangle width, skips,
// vertex lifetimes and their histogram, compactness, order) as a table, the width along the
// stream as a plot, and the measuring pass's progress with a Cancel button. The table holds
// the values `polystream metrics --json` prints for the file, under the same keys (each row's
// key is its Qt::UserRole data), doubles in their shortest round-trip form.

#include <QString>
#include <QVariant>
#include <QWidget>

#include <vector>

#include "core/stream/stream.h"

class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace ps::gui {

class MetricsJob;
class WidthPlot;

struct StreamMetricRow {
  QString key;    // as in `polystream metrics --json`; "lifetime_histogram[k]" for bucket k
  QString label;  // what the table shows
  QString value;  // the value as text
};
std::vector<StreamMetricRow> stream_metric_rows(const StreamMetrics& metrics);

class MetricsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit MetricsPanel(MetricsJob* job, QWidget* parent = nullptr);

  void setMetrics(const StreamMetrics& metrics);
  void clear();

  QTableWidget* table() const { return table_; }
  WidthPlot* plot() const { return plot_; }
  QProgressBar* progress() const { return progress_; }
  QPushButton* cancelButton() const { return cancel_; }
  QLabel* status() const { return status_; }

 signals:
  // Measure again (after a cancel).
  void measureRequested();

 private:
  MetricsJob* job_;
  QTableWidget* table_;
  WidthPlot* plot_;
  QProgressBar* progress_;
  QPushButton* cancel_;
  QPushButton* measure_;
  QLabel* status_;
};

}  // namespace ps::gui
