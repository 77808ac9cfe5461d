#include "widgets/stats_panel.h"

#include <QFileInfo>
#include <QHeaderView>
#include <QLocale>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <map>

#include "widgets/number_text.h"

namespace ps::gui {
namespace {


QString count_with_share(std::uint64_t n, std::uint64_t total) {
  if (total == 0) return count_text(n);
  const double percent = 100.0 * double(n) / double(total);
  if (n > 0 && percent < 0.05) return QStringLiteral("%1 (<0.1%)").arg(count_text(n));
  return QStringLiteral("%1 (%2%)").arg(count_text(n)).arg(percent, 0, 'f', 1);
}

// The rows core/analysis fills, in display order (the histogram row among them).
const char* const kAnalysisRows[] = {
    QT_TRANSLATE_NOOP("StatsPanel", "Edges"),
    QT_TRANSLATE_NOOP("StatsPanel", "Vertex degrees"),
    QT_TRANSLATE_NOOP("StatsPanel", "Border edges"),
    QT_TRANSLATE_NOOP("StatsPanel", "Border loops"),
    QT_TRANSLATE_NOOP("StatsPanel", "Components"),
    QT_TRANSLATE_NOOP("StatsPanel", "Genus"),
    QT_TRANSLATE_NOOP("StatsPanel", "Non-manifold edges"),
    QT_TRANSLATE_NOOP("StatsPanel", "Non-manifold vertices"),
    QT_TRANSLATE_NOOP("StatsPanel", "Degenerate faces"),
    QT_TRANSLATE_NOOP("StatsPanel", "Duplicate faces"),
    QT_TRANSLATE_NOOP("StatsPanel", "Unreferenced vertices"),
};

}  // namespace

StatsPanel::StatsPanel(QWidget* parent) : QWidget(parent), tree_(new QTreeWidget(this)) {
  tree_->setColumnCount(2);
  tree_->setHeaderLabels({tr("Statistic"), tr("Value")});
  tree_->setRootIsDecorated(true);
  tree_->setUniformRowHeights(true);
  tree_->setSelectionMode(QAbstractItemView::NoSelection);
  tree_->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  tree_->header()->setStretchLastSection(true);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(tree_);
  clear();
}

void StatsPanel::clear() {
  tree_->clear();
  addRow(tr("Mesh"), tr("none loaded"));
}

QTreeWidgetItem* StatsPanel::addRow(const QString& label, const QString& value, QTreeWidgetItem* parent) {
  auto* item = parent != nullptr ? new QTreeWidgetItem(parent) : new QTreeWidgetItem(tree_);
  item->setText(0, label);
  item->setText(1, value);
  item->setTextAlignment(1, Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

void StatsPanel::setMesh(const IndexedMesh& mesh, const QString& source, const QString& format,
                         const QStringList& warnings) {
  tree_->clear();
  const QString name = QFileInfo(source).fileName();
  addRow(tr("Source"), name.isEmpty() ? source : name)->setToolTip(1, source);
  if (!format.isEmpty()) addRow(tr("Format"), format);
  addRow(tr("Vertices"), count_text(mesh.vertex_count()));
  addRow(tr("Faces"), count_text(mesh.face_count()));
  addRow(tr("Corners"), count_text(mesh.corner_count()));

  // Every degree present, exactly, in increasing order.
  std::map<std::size_t, std::size_t> histogram;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) ++histogram[mesh.degree(f)];
  QTreeWidgetItem* degrees = addRow(tr("Face degrees"), tr("%n distinct", nullptr, int(histogram.size())));
  for (const auto& [degree, faces] : histogram)
    addRow(QString::number(degree), count_with_share(faces, mesh.face_count()), degrees);
  degrees->setExpanded(true);

  for (const char* label : kAnalysisRows) {
    QTreeWidgetItem* item = addRow(tr(label), tr("computing..."));
    item->setForeground(1, palette().brush(QPalette::Disabled, QPalette::Text));
  }

  // What else the file carried, as the mesh model keeps it.
  if (!mesh.texcoords.empty()) addRow(tr("Texture coordinates"), count_text(mesh.texcoords.values.size()));
  if (!mesh.corner_normals.empty()) addRow(tr("Corner normals"), count_text(mesh.corner_normals.values.size()));
  auto names = [](const std::vector<PropertyColumn>& columns) {
    QStringList list;
    for (const PropertyColumn& column : columns) list << QString::fromStdString(column.spec.name);
    return list.join(QLatin1Char(' '));
  };
  if (!mesh.vertex_properties.empty()) addRow(tr("Vertex properties"), names(mesh.vertex_properties));
  if (!mesh.face_properties.empty()) addRow(tr("Face properties"), names(mesh.face_properties));
  if (!mesh.groups.empty()) addRow(tr("Face groups"), count_text(mesh.groups.size()));

  if (!warnings.isEmpty()) {
    QTreeWidgetItem* list = addRow(tr("Warnings"), count_text(std::uint64_t(warnings.size())));
    for (int i = 0; i < warnings.size(); ++i) {
      QTreeWidgetItem* item = addRow(QString::number(i + 1), warnings[i], list);
      item->setToolTip(1, warnings[i]);
      item->setTextAlignment(1, Qt::AlignLeft | Qt::AlignVCenter);
    }
    list->setExpanded(true);
  }
}

void StatsPanel::setValue(const QString& label, const QString& value, bool problem) {
  QTreeWidgetItem* item = find(label);
  if (item == nullptr) return;
  item->setText(1, value);
  item->setForeground(1, problem ? QBrush(QColor(200, 90, 0)) : palette().brush(QPalette::Active, QPalette::Text));
}

void StatsPanel::setStatistics(const MeshStatistics& s) {
  setValue(tr("Edges"), count_text(s.edges));
  setValue(tr("Border edges"), count_text(s.border_edges));
  setValue(tr("Border loops"), count_text(s.border_loops));
  setValue(tr("Components"), count_text(s.components));
  setValue(tr("Genus"), QString::number(s.genus));
  setValue(tr("Non-manifold edges"), count_text(s.nonmanifold_edges), s.nonmanifold_edges > 0);
  setValue(tr("Non-manifold vertices"), count_text(s.nonmanifold_vertices), s.nonmanifold_vertices > 0);
  setValue(tr("Degenerate faces"), count_text(s.degenerate_faces), s.degenerate_faces > 0);
  setValue(tr("Duplicate faces"), count_text(s.duplicate_faces), s.duplicate_faces > 0);
  setValue(tr("Unreferenced vertices"), count_text(s.unreferenced_vertices), s.unreferenced_vertices > 0);

  QTreeWidgetItem* degrees = find(tr("Vertex degrees"));
  if (degrees == nullptr) return;
  setValue(tr("Vertex degrees"), tr("%n distinct", nullptr, int(s.vertex_degrees.size())));
  qDeleteAll(degrees->takeChildren());
  for (const auto& [degree, vertices] : s.vertex_degrees)
    addRow(QString::number(degree), count_with_share(vertices, s.vertices), degrees);
  degrees->setExpanded(s.vertex_degrees.size() <= 12);
}

void StatsPanel::setStatisticsFailed(const QString& message) {
  for (const char* label : kAnalysisRows) {
    setValue(tr(label), tr("failed"), true);
    if (QTreeWidgetItem* item = find(tr(label))) item->setToolTip(1, message);
  }
}

QTreeWidgetItem* StatsPanel::find(const QString& path) const {
  QTreeWidgetItem* item = nullptr;
  for (const QString& part : path.split(QLatin1Char('/'))) {
    QTreeWidgetItem* found = nullptr;
    const int children = item != nullptr ? item->childCount() : tree_->topLevelItemCount();
    for (int i = 0; i < children && found == nullptr; ++i) {
      QTreeWidgetItem* child = item != nullptr ? item->child(i) : tree_->topLevelItem(i);
      if (child->text(0) == part) found = child;
    }
    if (found == nullptr) return nullptr;
    item = found;
  }
  return item;
}

QString StatsPanel::value(const QString& path) const {
  const QTreeWidgetItem* item = find(path);
  return item != nullptr ? item->text(1) : QString();
}

}  // namespace ps::gui
