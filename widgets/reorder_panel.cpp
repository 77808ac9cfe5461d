#include "widgets/reorder_panel.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include <chrono>
#include <cmath>
#include <cstdint>

#include "widgets/number_text.h"

namespace ps::gui {
namespace {

// The diagrams are computed at this size and shown scaled to the panel.
const QSize kDiagramSize(360, 360);
constexpr int kShownDiagram = 180;
constexpr std::size_t kCachedMeshes = 6;
const char* const kMethodKey = "reorder/method";

bool is_spatial(ReorderMethod m) {
  return m == ReorderMethod::axis || m == ReorderMethod::morton || m == ReorderMethod::hilbert;
}
bool is_traversal(ReorderMethod m) { return m == ReorderMethod::breadth_first || m == ReorderMethod::depth_first; }
bool has_face_key(ReorderMethod m) { return m == ReorderMethod::sort_faces || m == ReorderMethod::spectral; }

QString change_text(const MetricRow& before, const MetricRow& after) {
  if (!before.lower_is_better || !after.lower_is_better) return before.text == after.text ? QString() : after.text;
  const double delta = after.value - before.value;
  if (delta == 0) return QStringLiteral("=");
  QString text = (delta > 0 ? QStringLiteral("+") : QString()) +
                 (after.value == std::floor(after.value) && before.value == std::floor(before.value)
                      ? signed_count_text(std::int64_t(delta))
                      : decimal_text(delta, after.decimals));
  if (before.value != 0) text += QStringLiteral(" (%1%)").arg(100.0 * delta / before.value, 0, 'f', 0);
  return text;
}

}  // namespace

QString reorder_method_title(ReorderMethod method) {
  switch (method) {
    case ReorderMethod::compact: return QStringLiteral("Compact (vertices by first use)");
    case ReorderMethod::sort_faces: return QStringLiteral("Sort faces by vertex order");
    case ReorderMethod::random: return QStringLiteral("Random shuffle");
    case ReorderMethod::axis: return QStringLiteral("Spatial: along an axis");
    case ReorderMethod::morton: return QStringLiteral("Spatial: Morton (Z-order) curve");
    case ReorderMethod::hilbert: return QStringLiteral("Spatial: Hilbert curve");
    case ReorderMethod::breadth_first: return QStringLiteral("Breadth-first over faces");
    case ReorderMethod::depth_first: return QStringLiteral("Depth-first over faces");
    case ReorderMethod::spectral: return QStringLiteral("Spectral sequencing (Fiedler vector)");
    case ReorderMethod::meshopt: return QStringLiteral("meshoptimizer vertex cache + fetch");
    case ReorderMethod::degree: return QStringLiteral("Compression order: degree coder");
    case ReorderMethod::degree_current: return QStringLiteral("Compression order: degree, current focus");
    case ReorderMethod::degree_zero: return QStringLiteral("Compression order: degree, 0-slot focus");
    case ReorderMethod::degree_breadth: return QStringLiteral("Compression order: degree, breadth-first focus");
    case ReorderMethod::face_fixer: return QStringLiteral("Compression order: Face Fixer");
    case ReorderMethod::edgebreaker: return QStringLiteral("Compression order: Edgebreaker");
  }
  return QString::fromLatin1(reorder_method_name(method).data());
}

QString reorder_method_description(ReorderMethod method) {
  switch (method) {
    case ReorderMethod::compact: return QStringLiteral("Faces kept; vertices renumbered in order of first use.");
    case ReorderMethod::sort_faces: return QStringLiteral("Vertices kept; faces sorted by their highest (or lowest) vertex.");
    case ReorderMethod::random: return QStringLiteral("Faces and vertices shuffled with a seed: the worst case.");
    case ReorderMethod::axis: return QStringLiteral("Faces by centroid along one axis (the longest by default).");
    case ReorderMethod::morton: return QStringLiteral("Faces by centroid along the Z-order curve of a 2^21 grid.");
    case ReorderMethod::hilbert: return QStringLiteral("Faces by centroid along the Hilbert curve of a 2^21 grid.");
    case ReorderMethod::breadth_first:
      return QStringLiteral("Breadth-first over face adjacency from a far end: a narrow front.");
    case ReorderMethod::depth_first: return QStringLiteral("Depth-first (preorder) over face adjacency.");
    case ReorderMethod::spectral:
      return QStringLiteral("Vertices by the Laplacian's Fiedler vector (multilevel on large components), faces by vertex.");
    case ReorderMethod::meshopt:
      return QStringLiteral("meshopt_optimizeVertexCache on the fan triangulation, then vertex-fetch order.");
    case ReorderMethod::degree:
    case ReorderMethod::degree_current:
    case ReorderMethod::degree_zero:
    case ReorderMethod::degree_breadth:
    case ReorderMethod::face_fixer:
    case ReorderMethod::edgebreaker: return QStringLiteral("The order in which this connectivity coder decodes the mesh.");
  }
  return {};
}

ReorderPanel::ReorderPanel(QWidget* parent) : QWidget(parent), task_(new BackgroundTask(this)) {
  auto* layout = new QVBoxLayout(this);
  auto* form = new QVBoxLayout;
  form->setSpacing(4);
  method_ = new QComboBox(this);
  for (const ReorderMethod method : all_reorder_methods())
    method_->addItem(QStringLiteral("%1  (%2)").arg(reorder_method_title(method),
                                                     QString::fromLatin1(reorder_method_name(method).data())),
                     int(method));
  form->addWidget(method_);
  description_ = new QLabel(this);
  description_->setWordWrap(true);
  form->addWidget(description_);
  buildParameters(form);
  layout->addLayout(form);

  auto* buttons = new QHBoxLayout;
  preview_ = new QPushButton(tr("Preview"), this);
  cancel_ = new QPushButton(tr("Cancel"), this);
  apply_ = new QPushButton(tr("Apply"), this);
  apply_->setToolTip(tr("Show the reordered mesh (Edit > Undo goes back)"));
  cancel_->setEnabled(false);
  apply_->setEnabled(false);
  buttons->addWidget(preview_);
  buttons->addWidget(cancel_);
  buttons->addStretch(1);
  buttons->addWidget(apply_);
  layout->addLayout(buttons);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1000);
  progress_->setTextVisible(true);
  progress_->hide();
  layout->addWidget(progress_);

  auto* images = new QHBoxLayout;
  for (QLabel** image : {&current_image_, &new_image_}) {
    auto* column = new QVBoxLayout;
    auto* title = new QLabel(image == &current_image_ ? tr("<b>Current layout</b>") : tr("<b>New layout</b>"), this);
    *image = new QLabel(this);
    (*image)->setFixedSize(kShownDiagram, kShownDiagram);
    (*image)->setFrameShape(QFrame::StyledPanel);
    (*image)->setAlignment(Qt::AlignCenter);
    (*image)->setToolTip(tr("Layout diagram: faces along x, vertices along y, in stored order"));
    column->addWidget(title);
    column->addWidget(*image);
    images->addLayout(column);
  }
  images->addStretch(1);
  layout->addLayout(images);

  table_ = new QTableWidget(0, 4, this);
  table_->setHorizontalHeaderLabels({tr("Metric"), tr("Current"), tr("New"), tr("Change")});
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionMode(QAbstractItemView::NoSelection);
  table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  for (int c = 1; c < 4; ++c) table_->horizontalHeader()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
  table_->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 2);
  layout->addWidget(table_, 1);
  message_ = new QLabel(this);
  message_->setWordWrap(true);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(message_);

  connect(method_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
    if (updating_) return;
    options_.method = ReorderMethod(method_->currentData().toInt());
    showParameters();
    preview();
  });
  connect(preview_, &QPushButton::clicked, this, &ReorderPanel::preview);
  connect(cancel_, &QPushButton::clicked, this, &ReorderPanel::cancel);
  connect(apply_, &QPushButton::clicked, this, &ReorderPanel::apply);
  connect(task_, &BackgroundTask::started, this, [this] {
    cancel_->setEnabled(true);
    apply_->setEnabled(false);
    progress_->setValue(0);
    progress_->show();
  });
  connect(task_, &BackgroundTask::progressChanged, this, &ReorderPanel::onProgress);
  auto stopped = [this] {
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
    message_->setText(QStringLiteral("<span style='color:#b00020'>%1</span>").arg(message.toHtmlEscaped()));
    emit previewFailed(message);
  });
  showParameters();
  clearPreview();
}

ReorderPanel::~ReorderPanel() = default;

void ReorderPanel::buildParameters(QVBoxLayout* form) {
  auto combo = [this](std::initializer_list<const char*> items) {
    auto* box = new QComboBox(this);
    for (const char* item : items) box->addItem(QString::fromLatin1(item));
    connect(box, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
      if (updating_) return;
      readParameters();
      preview();
    });
    return box;
  };
  auto spin = [this](int low, int high) {
    auto* box = new QSpinBox(this);
    box->setRange(low, high);
    box->setKeyboardTracking(false);
    connect(box, qOverload<int>(&QSpinBox::valueChanged), this, [this] {
      if (updating_) return;
      readParameters();
      preview();
    });
    return box;
  };
  axis_ = combo({"longest", "x", "y", "z"});
  vertices_ = combo({"first use", "by position"});
  face_key_ = combo({"highest vertex", "lowest vertex"});
  seed_ = combo({"automatic (a far end)", "lowest face", "face number"});
  seed_face_ = spin(0, 2147483647);
  random_seed_ = spin(0, 2147483647);
  direct_limit_ = spin(10, 100000000);
  coarse_size_ = spin(10, 10000000);
  smoothing_ = spin(0, 10000);
  // One widget per row, so a hidden parameter leaves no gap (a QFormLayout keeps the spacing
  // of hidden rows).
  const std::pair<QString, QWidget*> rows[] = {
      {tr("Axis"), axis_},           {tr("Vertices"), vertices_},
      {tr("Face key"), face_key_},   {tr("Start"), seed_},
      {tr("Start face"), seed_face_}, {tr("Random seed"), random_seed_},
      {tr("Direct solve up to"), direct_limit_}, {tr("Coarsest level"), coarse_size_},
      {tr("Smoothing iterations"), smoothing_}};
  for (const auto& [label, field] : rows) {
    auto* row = new QWidget(this);
    auto* line = new QHBoxLayout(row);
    line->setContentsMargins(0, 0, 0, 0);
    auto* text = new QLabel(label, row);
    text->setMinimumWidth(150);
    line->addWidget(text);
    line->addWidget(field, 1);
    form->addWidget(row);
    parameter_rows_.push_back(row);
  }
  direct_limit_->setSuffix(tr(" vertices"));
  coarse_size_->setSuffix(tr(" vertices"));
}

void ReorderPanel::readParameters() {
  options_.method = ReorderMethod(method_->currentData().toInt());
  options_.axis = SortAxis(axis_->currentIndex());
  options_.spatial_vertices = vertices_->currentIndex() == 0 ? SpatialVertices::first_use : SpatialVertices::position;
  options_.face_key = face_key_->currentIndex() == 0 ? FaceKey::highest : FaceKey::lowest;
  options_.seed = seed_->currentIndex() == 1 ? TraversalSeed::lowest_face : TraversalSeed::automatic;
  options_.seed_face = seed_->currentIndex() == 2 ? std::optional<std::uint32_t>(std::uint32_t(seed_face_->value()))
                                                  : std::nullopt;
  options_.random_seed = std::uint64_t(random_seed_->value());
  options_.spectral.direct_limit = std::size_t(direct_limit_->value());
  options_.spectral.coarse_size = std::size_t(coarse_size_->value());
  options_.spectral.smoothing_iterations = smoothing_->value();
  showParameters();
}

void ReorderPanel::showParameters() {
  updating_ = true;
  const ReorderMethod m = options_.method;
  method_->setCurrentIndex(method_->findData(int(m)));
  description_->setText(reorder_method_description(m));
  axis_->setCurrentIndex(int(options_.axis));
  vertices_->setCurrentIndex(options_.spatial_vertices == SpatialVertices::first_use ? 0 : 1);
  face_key_->setCurrentIndex(options_.face_key == FaceKey::highest ? 0 : 1);
  seed_->setCurrentIndex(options_.seed_face ? 2 : options_.seed == TraversalSeed::lowest_face ? 1 : 0);
  if (options_.seed_face) seed_face_->setValue(int(*options_.seed_face));
  random_seed_->setValue(int(options_.random_seed));
  direct_limit_->setValue(int(options_.spectral.direct_limit));
  coarse_size_->setValue(int(options_.spectral.coarse_size));
  smoothing_->setValue(options_.spectral.smoothing_iterations);
  const std::pair<QWidget*, bool> rows[] = {
      {axis_, m == ReorderMethod::axis},
      {vertices_, is_spatial(m)},
      {face_key_, has_face_key(m)},
      {seed_, is_traversal(m)},
      {seed_face_, is_traversal(m) && options_.seed_face.has_value()},
      {random_seed_, m == ReorderMethod::random},
      {direct_limit_, m == ReorderMethod::spectral},
      {coarse_size_, m == ReorderMethod::spectral},
      {smoothing_, m == ReorderMethod::spectral},
  };
  for (std::size_t i = 0; i < std::size(rows); ++i) parameter_rows_[i]->setVisible(rows[i].second);
  updating_ = false;
}

void ReorderPanel::setOptions(const ReorderOptions& options) {
  options_ = options;
  showParameters();
  preview();
}

void ReorderPanel::setMethod(ReorderMethod method) {
  ReorderOptions options = options_;
  options.method = method;
  setOptions(options);
}

void ReorderPanel::setMesh(std::shared_ptr<const IndexedMesh> mesh) {
  if (mesh == mesh_) return;
  mesh_ = std::move(mesh);
  result_.reset();
  clearPreview();
  if (!mesh_) {
    task_->cancel();
    return;
  }
  preview();
}

const LayoutMeasurement* ReorderPanel::current() const { return cached(mesh_.get()).get(); }

std::shared_ptr<const LayoutMeasurement> ReorderPanel::cached(const IndexedMesh* mesh) const {
  for (const auto& [key, measured] : cache_)
    if (const auto held = key.lock(); held && held.get() == mesh) return measured;
  return nullptr;
}

void ReorderPanel::remember(const std::shared_ptr<const IndexedMesh>& mesh,
                            std::shared_ptr<const LayoutMeasurement> measured) {
  std::erase_if(cache_, [&](const auto& entry) { return entry.first.expired() || entry.first.lock() == mesh; });
  cache_.emplace_back(mesh, std::move(measured));
  if (cache_.size() > kCachedMeshes) cache_.erase(cache_.begin());
}

void ReorderPanel::preview() {
  if (!mesh_) return;
  result_.reset();
  apply_->setEnabled(false);
  message_->clear();
  auto preview = std::make_shared<ReorderPreview>();
  preview->source = mesh_;
  preview->options = options_;
  preview->before = cached(mesh_.get());
  const QString method = QString::fromLatin1(reorder_method_name(options_.method).data());
  task_->start(
      [preview, method](TaskControl& control) {
        if (!preview->before) {
          control.report(0.0, tr("measuring the current layout"));
          preview->before = std::make_shared<LayoutMeasurement>(measure_layout(*preview->source, kDiagramSize));
        }
        control.check();
        control.report(0.3, tr("computing the %1 order").arg(method));
        const auto start = std::chrono::steady_clock::now();
        const MeshOrder order = compute_order(*preview->source, preview->options);
        control.check();
        control.report(0.6, tr("applying the %1 order").arg(method));
        preview->mesh = std::make_shared<IndexedMesh>(apply_order(*preview->source, order));
        preview->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        control.check();
        control.report(0.75, tr("measuring the new layout"));
        preview->after = std::make_shared<LayoutMeasurement>(measure_layout(*preview->mesh, kDiagramSize));
        control.report(1.0, tr("done"));
      },
      [this, preview] {
        remember(preview->source, preview->before);
        remember(preview->mesh, preview->after);
        result_ = preview;
        showPreview();
        emit previewReady();
      });
}

void ReorderPanel::cancel() { task_->cancel(); }

bool ReorderPanel::apply() {
  if (!result_ || result_->source != mesh_) return false;
  const std::shared_ptr<const ReorderPreview> applied = result_;
  emit applyRequested(applied->mesh, QString::fromLatin1(reorder_method_name(applied->options.method).data()));
  return true;
}

void ReorderPanel::onProgress(double fraction, const QString& text) {
  if (fraction < 0) {
    progress_->setRange(0, 0);
  } else {
    progress_->setRange(0, 1000);
    progress_->setValue(int(fraction * 1000));
  }
  progress_->setFormat(text);
}

void ReorderPanel::clearPreview() {
  current_image_->clear();
  new_image_->clear();
  table_->setRowCount(0);
  apply_->setEnabled(false);
  if (const auto measured = cached(mesh_.get()))
    current_image_->setPixmap(QPixmap::fromImage(measured->diagram.scaled(kShownDiagram, kShownDiagram)));
}

void ReorderPanel::showPreview() {
  const ReorderPreview& p = *result_;
  current_image_->setPixmap(
      QPixmap::fromImage(p.before->diagram.scaled(kShownDiagram, kShownDiagram, Qt::IgnoreAspectRatio, Qt::SmoothTransformation)));
  new_image_->setPixmap(
      QPixmap::fromImage(p.after->diagram.scaled(kShownDiagram, kShownDiagram, Qt::IgnoreAspectRatio, Qt::SmoothTransformation)));
  const std::vector<MetricRow> before = metric_rows(p.before->quality), after = metric_rows(p.after->quality);
  table_->setRowCount(int(before.size()));
  for (std::size_t r = 0; r < before.size(); ++r) {
    const int row = int(r);
    const QString change = change_text(before[r], after[r]);
    const QString texts[] = {before[r].name, before[r].text, after[r].text, change};
    for (int c = 0; c < 4; ++c) {
      auto* item = new QTableWidgetItem(texts[c]);
      if (c > 0) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table_->setItem(row, c, item);
    }
    if (before[r].lower_is_better && after[r].value != before[r].value)
      table_->item(row, 3)->setForeground(after[r].value < before[r].value ? QColor(0, 130, 0) : QColor(180, 0, 30));
  }
  message_->setText(tr("%1: %2 faces reordered in %3 s. Apply shows the new order (face-order colouring shows it in 3D).")
                        .arg(QString::fromLatin1(reorder_method_name(p.options.method).data()))
                        .arg(p.source->face_count())
                        .arg(p.seconds, 0, 'f', 3));
  apply_->setEnabled(true);
}

void ReorderPanel::saveSettings(QSettings& settings) const {
  settings.setValue(QLatin1String(kMethodKey), QString::fromLatin1(reorder_method_name(options_.method).data()));
}

void ReorderPanel::restoreSettings(const QSettings& settings) {
  const QString name = settings.value(QLatin1String(kMethodKey)).toString();
  if (const auto method = reorder_method_from_name(name.toStdString())) {
    options_.method = *method;
    showParameters();
  }
}

}  // namespace ps::gui
