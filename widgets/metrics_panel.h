#pragma once
// The metrics view (issue #7): the stream-quality metrics core/stream computes in one pass
// (StreamMetricsSink: width, front span, vertex and triangle spans, triangle width, skips,
// vertex lifetimes and their histogram, compactness, order) as a table, the width along the
// stream as a plot, and the measuring pass's progress with a Cancel button. The table holds
// the values `polystream metrics --json` prints for the file, under the same keys (each row's
// key is its Qt::UserRole data). The value column shows counts with thousands separators and
// averages with one decimal; the exact number is the value item's kExactValueRole data (and its
// tooltip, in shortest round-trip form), so nothing is lost to the rounding of the text.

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

// The value item's role holding the exact value (a double, an unsigned count, a bool or a string).
constexpr int kExactValueRole = Qt::UserRole + 1;

struct StreamMetricRow {
  QString key;     // as in `polystream metrics --json`; "lifetime_histogram[k]" for bucket k
  QString label;   // what the table shows
  QString value;   // the value as shown
  QVariant exact;  // the value itself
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
