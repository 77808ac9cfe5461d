#include "widgets/metrics_panel.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "widgets/metrics_job.h"
#include "widgets/number_text.h"
#include "widgets/width_plot.h"

namespace ps::gui {
namespace {

StreamMetricRow count(const char* key, const char* label, std::uint64_t v) {
  return {QLatin1String(key), QLatin1String(label), count_text(v), QVariant::fromValue(qulonglong(v))};
}
// Averages: one decimal is what a reader compares; the exact value is in the tooltip.
StreamMetricRow average(const char* key, const char* label, double v) {
  return {QLatin1String(key), QLatin1String(label), decimal_text(v, 1), QVariant(v)};
}
StreamMetricRow boolean(const char* key, const char* label, bool v) {
  return {QLatin1String(key), QLatin1String(label), v ? QStringLiteral("true") : QStringLiteral("false"), QVariant(v)};
}

// Bucket k of the lifetime histogram: 0 for k = 0, else [2^(k-1), 2^k).
QString bucket_label(std::size_t k) {
  if (k == 0) return QStringLiteral("lifetime 0");
  const std::uint64_t low = std::uint64_t(1) << (k - 1), high = (std::uint64_t(1) << k) - 1;
  return low == high ? QStringLiteral("lifetime %1").arg(low) : QStringLiteral("lifetime %1-%2").arg(low).arg(high);
}

}  // namespace

std::vector<StreamMetricRow> stream_metric_rows(const StreamMetrics& m) {
  const QString order = QString::fromUtf8(stream_order_name(m.order).data(), int(stream_order_name(m.order).size()));
  std::vector<StreamMetricRow> rows = {
      count("vertices", "vertices", m.vertices),
      count("faces", "faces", m.faces),
      {QStringLiteral("order"), QStringLiteral("order"), order, QVariant(order)},
      boolean("compact", "compact", m.compact),
      count("width", "width", m.width),
      average("width_avg", "width, average", m.width_avg),
      count("front_span", "front span", m.front_span),
      average("front_span_avg", "front span, average", m.front_span_avg),
      count("vertex_span_max", "vertex span, max", m.vertex_span_max),
      average("vertex_span_avg", "vertex span, average", m.vertex_span_avg),
      count("triangle_span_max", "triangle span, max", m.triangle_span_max),
      average("triangle_span_avg", "triangle span, average", m.triangle_span_avg),
      count("triangle_width", "triangle width", m.triangle_width),
      count("skips", "skips", m.skips),
      average("skip_length_avg", "skip length, average", m.skip_length_avg),
      count("skip_length_max", "skip length, max", m.skip_length_max),
      count("skip_overlap_max", "skip overlap, max", m.skip_overlap_max),
      count("lifetime_max", "vertex lifetime, max", m.lifetime_max),
      average("lifetime_avg", "vertex lifetime, average", m.lifetime_avg),
      count("unreferenced_vertices", "unreferenced vertices", m.unreferenced_vertices),
      boolean("vertex_compact", "vertex compact", m.vertex_compact),
      boolean("finalize_compact", "finalize compact", m.finalize_compact),
  };
  for (std::size_t k = 0; k < m.lifetime_histogram.size(); ++k)
    rows.push_back({QStringLiteral("lifetime_histogram[%1]").arg(k), bucket_label(k), count_text(m.lifetime_histogram[k]),
                    QVariant::fromValue(qulonglong(m.lifetime_histogram[k]))});
  return rows;
}

MetricsPanel::MetricsPanel(MetricsJob* job, QWidget* parent)
    : QWidget(parent),
      job_(job),
      table_(new QTableWidget(0, 2, this)),
      plot_(new WidthPlot(this)),
      progress_(new QProgressBar(this)),
      cancel_(new QPushButton(tr("Cancel"), this)),
      measure_(new QPushButton(tr("Measure"), this)),
      status_(new QLabel(this)) {
  table_->setHorizontalHeaderLabels({tr("metric"), tr("value")});
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 4);
  status_->setWordWrap(true);
  status_->setText(tr("Metrics of the compact pre-order stream in the mesh's face order (as polystream metrics)."));
  progress_->setRange(0, 1000);
  progress_->setTextVisible(true);
  progress_->hide();
  cancel_->hide();
  measure_->hide();

  auto* bar = new QHBoxLayout;
  bar->setContentsMargins(0, 0, 0, 0);
  bar->addWidget(progress_, 1);
  bar->addWidget(cancel_);
  bar->addWidget(measure_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(status_);
  layout->addLayout(bar);
  layout->addWidget(table_, 3);
  layout->addWidget(new QLabel(tr("Width along the stream (alive vertices, left scale; front span dashed, right scale):"), this));
  layout->addWidget(plot_, 2);

  connect(cancel_, &QPushButton::clicked, job_, &MetricsJob::cancel);
  connect(job_, &MetricsJob::started, this, [this] {
    clear();
    status_->setText(tr("Measuring the compact pre-order stream in the mesh's face order..."));
    progress_->setValue(0);
    progress_->show();
    cancel_->show();
    measure_->hide();
  });
  connect(job_, &MetricsJob::progressChanged, this, [this](std::uint64_t done, std::uint64_t faces) {
    progress_->setValue(faces == 0 ? 0 : int(1000.0 * double(done) / double(faces)));
    progress_->setFormat(tr("measuring: %1 of %2 faces").arg(count_text(done), count_text(faces)));
  });
  const auto idle = [this] {
    progress_->hide();
    cancel_->hide();
  };
  connect(job_, &MetricsJob::finished, this, [this, idle](const StreamMetrics& metrics) {
    idle();
    setMetrics(metrics);
  });
  connect(job_, &MetricsJob::failed, this, [this, idle](const QString& message) {
    idle();
    status_->setText(tr("<span style='color:#b00'>Metrics failed: %1</span>").arg(message.toHtmlEscaped()));
  });
  connect(job_, &MetricsJob::cancelled, this, [this, idle] {
    idle();
    measure_->show();
    status_->setText(tr("Measuring cancelled."));
  });
  connect(measure_, &QPushButton::clicked, this, &MetricsPanel::measureRequested);
}

void MetricsPanel::clear() {
  table_->setRowCount(0);
  plot_->setMetrics({});
}

void MetricsPanel::setMetrics(const StreamMetrics& metrics) {
  const std::vector<StreamMetricRow> rows = stream_metric_rows(metrics);
  table_->setRowCount(int(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    auto* label = new QTableWidgetItem(rows[i].label);
    label->setData(Qt::UserRole, rows[i].key);
    label->setToolTip(rows[i].key);
    auto* value = new QTableWidgetItem(rows[i].value);
    value->setData(kExactValueRole, rows[i].exact);
    if (rows[i].exact.userType() == QMetaType::Double) value->setToolTip(exact_text(rows[i].exact.toDouble()));
    value->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    table_->setItem(int(i), 0, label);
    table_->setItem(int(i), 1, value);
  }
  status_->setText(tr("Metrics of the compact pre-order stream in the mesh's face order (as polystream metrics)."));
  plot_->setMetrics(metrics);
}

}  // namespace ps::gui
