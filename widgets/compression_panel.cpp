#include "widgets/compression_panel.h"

#include <QCheckBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QStringList>
#include <QTableWidget>
#include <QVBoxLayout>

#include <exception>
#include <mutex>

#include "core/common/output.h"
#include "widgets/number_text.h"

namespace ps::gui {
namespace {

const char* const kBitsKey = "compression/bits";
const char* const kLosslessKey = "compression/lossless";

constexpr int kColumns = kCompressionColumns;

// What the attribute section holds, in words: the property names, then the other kinds.
QString attribute_contents(const IndexedMesh& mesh) {
  QStringList parts;
  for (const PropertyColumn& column : mesh.vertex_properties) parts << QString::fromStdString(column.spec.name);
  for (const PropertyColumn& column : mesh.face_properties)
    parts << QStringLiteral("face %1").arg(QString::fromStdString(column.spec.name));
  if (!mesh.texcoords.empty()) parts << QStringLiteral("texture coordinates");
  if (!mesh.corner_normals.empty()) parts << QStringLiteral("normals");
  if (!mesh.face_group.empty()) parts << QStringLiteral("face groups");
  for (const ExtraElement& element : mesh.extra_elements) parts << QString::fromStdString(element.name);
  if (!mesh.comments.empty()) parts << QStringLiteral("comments");
  if (parts.size() > 6) parts = parts.mid(0, 6) << QStringLiteral("...");
  return parts.join(QStringLiteral(", "));
}

}  // namespace

struct CompressionPanel::Partial {
  std::mutex mutex;
  std::vector<CoderResult> results;
};

CompressionPanel::CompressionPanel(QWidget* parent) : QWidget(parent), task_(new BackgroundTask(this)) {
  auto* layout = new QVBoxLayout(this);
  auto* settings = new QHBoxLayout;
  bits_ = new QSpinBox(this);
  bits_->setRange(int(Quantization::kMinBits), int(Quantization::kMaxBits));
  bits_->setValue(12);
  bits_->setSuffix(tr(" bits"));
  bits_->setKeyboardTracking(false);
  bits_->setToolTip(tr("Quantization: positions on a grid of 2^bits steps over the bounding box's longest side"));
  lossless_ = new QCheckBox(tr("Lossless"), this);
  run_ = new QPushButton(tr("Encode"), this);
  cancel_ = new QPushButton(tr("Cancel"), this);
  cancel_->setEnabled(false);
  save_ = new QPushButton(tr("Save..."), this);
  save_->setToolTip(tr("Save the selected coder's compressed file (.psc)"));
  save_->setEnabled(false);
  settings->addWidget(new QLabel(tr("Positions"), this));
  settings->addWidget(bits_);
  settings->addWidget(lossless_);
  settings->addStretch(1);
  settings->addWidget(run_);
  settings->addWidget(cancel_);
  settings->addWidget(save_);
  layout->addLayout(settings);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1000);
  progress_->hide();
  layout->addWidget(progress_);

  table_ = new QTableWidget(0, kColumns, this);
  table_->setHorizontalHeaderLabels({tr("Coder"), tr("Conn. bpv"), tr("Geom. bpv"), tr("Attributes"), tr("Bytes"),
                                     tr("Splits"), tr("Merges"), tr("Enc. ms"), tr("Dec. ms"), tr("Round trip")});
  table_->horizontalHeaderItem(kConnectivityColumn)->setToolTip(tr("Connectivity bits per vertex (the whole stream)"));
  table_->horizontalHeaderItem(kGeometryColumn)->setToolTip(tr("Geometry bits per vertex"));
  table_->horizontalHeaderItem(kAttributesColumn)
      ->setToolTip(tr("Bytes of the raw attribute section: properties, texture coordinates, normals, groups, comments "
                      "(kept lossless and uncoded; the same for every coder)"));
  table_->horizontalHeaderItem(kBytesColumn)->setToolTip(tr("The whole compressed file, attributes included"));
  table_->horizontalHeaderItem(kEncodeColumn)->setToolTip(tr("encode_mesh + write_coded_mesh, milliseconds"));
  table_->horizontalHeaderItem(kDecodeColumn)->setToolTip(tr("read_coded_mesh + decode_mesh, milliseconds"));
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  // Columns as wide as their numbers; the round trip column takes what is left. A horizontal
  // scroll bar only when the numbers do not fit (per pixel: a one-pixel overflow scrolled per
  // column showed a scroll bar with nothing to scroll to at 1280 pixels).
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setSectionResizeMode(kRoundTripColumn, QHeaderView::Stretch);
  table_->setHorizontalScrollMode(QAbstractItemView::ScrollPerPixel);
  table_->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 4);
  layout->addWidget(table_, 1);
  message_ = new QLabel(this);
  message_->setWordWrap(true);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(message_);

  connect(bits_, qOverload<int>(&QSpinBox::valueChanged), this, [this] {
    if (!updating_) run();
  });
  connect(lossless_, &QCheckBox::toggled, this, [this](bool lossless) {
    bits_->setEnabled(!lossless);
    if (!updating_) run();
  });
  connect(run_, &QPushButton::clicked, this, &CompressionPanel::run);
  connect(cancel_, &QPushButton::clicked, this, &CompressionPanel::cancel);
  connect(save_, &QPushButton::clicked, this, &CompressionPanel::chooseSaveFile);
  connect(table_, &QTableWidget::itemSelectionChanged, this,
          [this] { save_->setEnabled(!results_.empty() && !table_->selectedItems().isEmpty()); });
  connect(task_, &BackgroundTask::started, this, [this] {
    cancel_->setEnabled(true);
    progress_->setValue(0);
    progress_->show();
  });
  connect(task_, &BackgroundTask::progressChanged, this, [this](double fraction, const QString& text) {
    progress_->setValue(int(std::max(0.0, fraction) * 1000));
    progress_->setFormat(text);
    showPartial();
  });
  auto stopped = [this] {
    partial_.reset();  // rows already shown stay: those coders did finish
    cancel_->setEnabled(false);
    progress_->hide();
  };
  connect(task_, &BackgroundTask::finished, this, stopped);
  connect(task_, &BackgroundTask::cancelled, this, [this, stopped] {
    stopped();
    message_->setText(tr("Cancelled."));
  });
  connect(task_, &BackgroundTask::failed, this, [this, stopped](const QString& message) {
    stopped();
    showError(message);
    emit runFailed(message);
  });
}

CompressionPanel::~CompressionPanel() = default;

unsigned CompressionPanel::bits() const { return unsigned(bits_->value()); }
bool CompressionPanel::lossless() const { return lossless_->isChecked(); }

GeometryOptions CompressionPanel::geometryOptions() const {
  GeometryOptions options;
  options.lossless = lossless();
  options.bits = bits();
  return options;
}

void CompressionPanel::setPrecision(unsigned bits, bool lossless) {
  updating_ = true;
  bits_->setValue(int(bits));
  lossless_->setChecked(lossless);
  bits_->setEnabled(!lossless);
  updating_ = false;
  run();
}

void CompressionPanel::setMesh(std::shared_ptr<const IndexedMesh> mesh, const QString& name) {
  if (mesh == mesh_) return;
  mesh_ = std::move(mesh);
  name_ = name;
  results_.clear();
  table_->setRowCount(0);
  if (!mesh_) {
    task_->cancel();
    return;
  }
  run();
}

void CompressionPanel::run() {
  if (!mesh_) return;
  results_.clear();
  save_->setEnabled(false);
  message_->clear();
  table_->setRowCount(0);
  auto partial = std::make_shared<Partial>();
  partial_ = partial;
  const std::shared_ptr<const IndexedMesh> mesh = mesh_;
  const GeometryOptions geometry = geometryOptions();
  const std::string source = name_.toStdString();
  const Decoder decoder = decoder_;
  task_->start(
      [partial, mesh, geometry, source, decoder](TaskControl& control) {
        const std::vector<CoderSetup> setups = compression_coders();
        for (std::size_t i = 0; i < setups.size(); ++i) {
          control.check();
          control.report(double(i) / double(setups.size()),
                         tr("%1 of %2: %3").arg(i + 1).arg(setups.size()).arg(setups[i].name));
          CoderResult result = run_coder(*mesh, setups[i], geometry, source, decoder);
          const std::lock_guard<std::mutex> lock(partial->mutex);
          partial->results.push_back(std::move(result));
        }
      },
      [this, partial] {
        {
          const std::lock_guard<std::mutex> lock(partial->mutex);
          results_ = std::move(partial->results);
        }
        if (partial_ == partial) partial_.reset();
        showResults();
        emit resultsShown();
      });
}

void CompressionPanel::cancel() { task_->cancel(); }

void CompressionPanel::showPartial() {
  if (!partial_) return;
  std::vector<CoderResult> rows;
  {
    const std::lock_guard<std::mutex> lock(partial_->mutex);
    if (partial_->results.size() > std::size_t(table_->rowCount())) rows = partial_->results;
  }
  if (!rows.empty()) showRows(rows);
}

void CompressionPanel::showRows(const std::vector<CoderResult>& rows) {
  table_->setRowCount(int(rows.size()));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const CoderResult& result = rows[r];
    const QString texts[kColumns] = {
        result.setup.name,
        QString::number(result.bpv_connectivity, 'f', 3),
        QString::number(result.bpv_geometry, 'f', 3),
        count_text(result.attribute_bytes),
        count_text(result.total_bytes),
        count_text(result.splits),
        count_text(result.merges),
        decimal_text(result.encode_seconds * 1000.0, 1),
        decimal_text(result.decode_seconds * 1000.0, 1),
        result.round_trip ? tr("pass") : tr("FAIL"),
    };
    for (int c = 0; c < kColumns; ++c) {
      auto* item = new QTableWidgetItem(texts[c]);
      if (c != kCoderColumn) item->setTextAlignment((c == kRoundTripColumn ? Qt::AlignHCenter : Qt::AlignRight) | Qt::AlignVCenter);
      table_->setItem(int(r), c, item);
    }
    QTableWidgetItem* check = table_->item(int(r), kRoundTripColumn);
    check->setForeground(result.round_trip ? QColor(0, 130, 0) : QColor(180, 0, 30));
    if (!result.round_trip) check->setToolTip(result.message);
  }
}

void CompressionPanel::showResults() {
  showRows(results_);
  QStringList failures;
  for (const CoderResult& result : results_)
    if (!result.round_trip) failures << QStringLiteral("%1: %2").arg(result.setup.name, result.message);
  const QString precision = lossless() ? tr("lossless") : tr("%1 bits").arg(bits());
  if (failures.isEmpty()) {
    QString text = tr("%1: %2 vertices, every coder at %3; all round trips pass (decoded and compared up to order).")
                       .arg(name_, count_text(results_.empty() ? 0 : results_.front().vertices), precision);
    const std::uint64_t attributes = results_.empty() ? 0 : results_.front().attribute_bytes;
    if (attributes > 0 && mesh_)
    {
      const QString contents = attribute_contents(*mesh_);
      text += tr(" Bytes include %1 bytes of raw attributes%2, stored uncoded by every coder.")
                  .arg(count_text(attributes), contents.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(contents));
    }
    message_->setText(text);
  } else {
    showError(tr("Round trip failed: %1").arg(failures.join(QStringLiteral("; "))));
  }
}

void CompressionPanel::showError(const QString& message) {
  message_->setText(QStringLiteral("<span style='color:#b00020'>%1</span>").arg(message.toHtmlEscaped()));
}

bool CompressionPanel::saveCoded(int row, const QString& path) {
  if (row < 0 || std::size_t(row) >= results_.size()) return false;
  try {
    const std::vector<std::uint8_t>& bytes = *results_[std::size_t(row)].bytes;
    AtomicOutputFile out(path.toStdString());
    out.write(bytes.data(), bytes.size());
    out.commit();
  } catch (const std::exception& error) {
    showError(QString::fromStdString(error.what()));
    return false;
  }
  message_->setText(tr("Saved %1 (%2, %3 bytes)")
                        .arg(path, results_[std::size_t(row)].setup.name, count_text(results_[std::size_t(row)].total_bytes)));
  return true;
}

void CompressionPanel::chooseSaveFile() {
  const QList<QTableWidgetItem*> selected = table_->selectedItems();
  if (selected.isEmpty()) return;
  const int row = selected.front()->row();
  const QString base = QFileInfo(name_).completeBaseName();
  const QString path = QFileDialog::getSaveFileName(this, tr("Save Compressed Mesh"), base + QStringLiteral(".psc"),
                                                    tr("Compressed meshes (*.psc)"));
  if (!path.isEmpty()) saveCoded(row, path);
}

void CompressionPanel::saveSettings(QSettings& settings) const {
  settings.setValue(QLatin1String(kBitsKey), bits());
  settings.setValue(QLatin1String(kLosslessKey), lossless());
}

void CompressionPanel::restoreSettings(const QSettings& settings) {
  const unsigned saved = settings.value(QLatin1String(kBitsKey), 12u).toUInt();
  updating_ = true;
  if (saved >= Quantization::kMinBits && saved <= Quantization::kMaxBits) bits_->setValue(int(saved));
  lossless_->setChecked(settings.value(QLatin1String(kLosslessKey), false).toBool());
  bits_->setEnabled(!lossless());
  updating_ = false;
}

}  // namespace ps::gui
