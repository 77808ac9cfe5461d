#include "widgets/metrics_panel.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "widgets/metrics_job.h"
#include "widgets/width_plot.h"

namespace ps::gui {
namespace {

QString number(std::uint64_t v) { return QString::number(qulonglong(v)); }
QString number(double v) { return QString::number(v, 'g', QLocale::FloatingPointShortest); }
QString boolean(bool v) { return v ? QStringLiteral("true") : QStringLiteral("false"); }

// Bucket k of the lifetime histogram: 0 for k = 0, else [2^(k-1), 2^k).
QString bucket_label(std::size_t k) {
  if (k == 0) return QStringLiteral("lifetime 0");
  const std::uint64_t low = std::uint64_t(1) << (k - 1), high = (std::uint64_t(1) << k) - 1;
  return low == high ? QStringLiteral("lifetime %1").arg(low) : QStringLiteral("lifetime %1-%2").arg(low).arg(high);
}

}  // namespace

std::vector<StreamMetricRow> stream_metric_rows(const StreamMetrics& m) {
  std::vector<StreamMetricRow> rows = {
      {QStringLiteral("vertices"), QStringLiteral("vertices"), number(m.vertices)},
      {QStringLiteral("faces"), QStringLiteral("faces"), number(m.faces)},
      {QStringLiteral("order"), QStringLiteral("order"), QString::fromUtf8(stream_order_name(m.order).data(), int(stream_order_name(m.order).size()))},
      {QStringLiteral("compact"), QStringLiteral("compact"), boolean(m.compact)},
      {QStringLiteral("width"), QStringLiteral("width"), number(m.width)},
      {QStringLiteral("width_avg"), QStringLiteral("width, average"), number(m.width_avg)},
      {QStringLiteral("front_span"), QStringLiteral("front span"), number(m.front_span)},
      {QStringLiteral("front_span_avg"), QStringLiteral("front span, average"), number(m.front_span_avg)},
      {QStringLiteral("vertex_span_max"), QStringLiteral("vertex span, max"), number(m.vertex_span_max)},
      {QStringLiteral("vertex_span_avg"), QStringLiteral("vertex span, average"), number(m.vertex_span_avg)},
      {QStringLiteral("triangle_span_max"), QStringLiteral("triangle span, max"), number(m.triangle_span_max)},
      {QStringLiteral("triangle_span_avg"), QStringLiteral("triangle span, average"), number(m.triangle_span_avg)},
      {QStringLiteral("triangle_width"), QStringLiteral("triangle width"), number(m.triangle_width)},
      {QStringLiteral("skips"), QStringLiteral("skips"), number(m.skips)},
      {QStringLiteral("skip_length_avg"), QStringLiteral("skip length, average"), number(m.skip_length_avg)},
      {QStringLiteral("skip_length_max"), QStringLiteral("skip length, max"), number(m.skip_length_max)},
      {QStringLiteral("skip_overlap_max"), QStringLiteral("skip overlap, max"), number(m.skip_overlap_max)},
      {QStringLiteral("lifetime_max"), QStringLiteral("vertex lifetime, max"), number(m.lifetime_max)},
      {QStringLiteral("lifetime_avg"), QStringLiteral("vertex lifetime, average"), number(m.lifetime_avg)},
      {QStringLiteral("unreferenced_vertices"), QStringLiteral("unreferenced vertices"), number(m.unreferenced_vertices)},
      {QStringLiteral("vertex_compact"), QStringLiteral("vertex compact"), boolean(m.vertex_compact)},
      {QStringLiteral("finalize_compact"), QStringLiteral("finalize compact"), boolean(m.finalize_compact)},
  };
  for (std::size_t k = 0; k < m.lifetime_histogram.size(); ++k)
    rows.push_back({QStringLiteral("lifetime_histogram[%1]").arg(k), bucket_label(k), number(m.lifetime_histogram[k])});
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
    progress_->setFormat(tr("measuring: %1 of %2 faces").arg(done).arg(faces));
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
    value->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    table_->setItem(int(i), 0, label);
    table_->setItem(int(i), 1, value);
  }
  status_->setText(tr("Metrics of the compact pre-order stream in the mesh's face order (as polystream metrics)."));
  plot_->setMetrics(metrics);
}

}  // namespace ps::gui
