// The main window's reorder and compression views (issue #7): their docks, Apply with Undo and
// Redo, File > Export on a worker thread, and the settings that persist between sessions.
// Kept apart from main_window.cpp so the views can grow without the window's core changing.
#include <QAction>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>

#include <algorithm>

#include "widgets/background_task.h"
#include "widgets/compression_panel.h"
#include "widgets/main_window.h"
#include "widgets/mesh_view.h"
#include "widgets/reorder_panel.h"
#include "widgets/statistics_job.h"
#include "widgets/stats_panel.h"

namespace ps::gui {
namespace {

const char* const kGeometryKey = "window/geometry";
const char* const kStateKey = "window/state";
const char* const kViewKey = "window/view";
const char* const kColouringKey = "window/colouring";

QDockWidget* make_dock(QMainWindow* window, const QString& title, const char* name, QWidget* panel) {
  auto* dock = new QDockWidget(title, window);
  dock->setObjectName(QLatin1String(name));
  dock->setWidget(panel);
  dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetClosable | QDockWidget::DockWidgetFloatable);
  window->addDockWidget(Qt::RightDockWidgetArea, dock);
  dock->hide();
  return dock;
}

}  // namespace

void MainWindow::createInspectorDocks() {
  reorder_panel_ = new ReorderPanel(this);
  reorder_dock_ = make_dock(this, tr("Reorder"), "reorder", reorder_panel_);
  compression_panel_ = new CompressionPanel(this);
  compression_dock_ = make_dock(this, tr("Compression"), "compression", compression_panel_);
  resizeDocks({reorder_dock_, compression_dock_}, {460, 620}, Qt::Horizontal);
  export_task_ = new BackgroundTask(this);

  connect(reorder_panel_, &ReorderPanel::applyRequested, this,
          [this](std::shared_ptr<const IndexedMesh> mesh, const QString& method) {
            applyMesh(std::move(mesh), tr("reordered by %1").arg(method));
          });
  connect(reorder_panel_, &ReorderPanel::previewFailed, this,
          [this](const QString& message) { statusBar()->showMessage(tr("Reorder failed: %1").arg(message)); });
  connect(compression_panel_, &CompressionPanel::runFailed, this,
          [this](const QString& message) { statusBar()->showMessage(tr("Compression failed: %1").arg(message)); });
  connect(export_task_, &BackgroundTask::progressChanged, this,
          [this](double, const QString& text) { statusBar()->showMessage(text); });
  connect(export_task_, &BackgroundTask::failed, this, [this](const QString& message) {
    statusBar()->showMessage(tr("Export failed: %1").arg(message));
    if (interactive_) {
      auto* box = new QMessageBox(QMessageBox::Warning, tr("Export failed"), message, QMessageBox::Ok, this);
      box->setAttribute(Qt::WA_DeleteOnClose);
      box->open();
    }
    emit exportFailed(message);
  });
}

void MainWindow::createInspectorActions(QMenu* file, QMenu* view) {
  export_action_ = file->addAction(tr("&Export..."), this, &MainWindow::chooseExportFile);
  export_action_->setShortcut(QKeySequence(int(Qt::CTRL) | int(Qt::SHIFT) | int(Qt::Key_E)));
  export_action_->setStatusTip(tr("Write the shown mesh (as reordered) as OBJ, PLY, OFF, SMA, SMB or compressed"));
  export_action_->setEnabled(false);
  file->addSeparator();

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  undo_action_ = edit->addAction(tr("&Undo"), this, &MainWindow::undo);
  undo_action_->setShortcut(QKeySequence(int(Qt::CTRL) | int(Qt::Key_Z)));
  redo_action_ = edit->addAction(tr("&Redo"), this, &MainWindow::redo);
  redo_action_->setShortcut(QKeySequence(int(Qt::CTRL) | int(Qt::SHIFT) | int(Qt::Key_Z)));
  updateUndoActions();

  view->addAction(reorder_dock_->toggleViewAction());
  view->addAction(compression_dock_->toggleViewAction());
}

void MainWindow::showInspectorDocks() {
  const bool reorder = view_mode_ == InspectorView::reorder, compression = view_mode_ == InspectorView::compression;
  if (reorder || compression) stats_dock_->hide();
  reorder_dock_->setVisible(reorder);
  compression_dock_->setVisible(compression);
  if (reorder) {
    reorder_dock_->raise();
    reorder_panel_->setMesh(shown_mesh_);
  }
  if (compression) {
    // The table is what this view is about: give it its width the first time.
    if (!compression_dock_->property("sized").toBool()) {
      compression_dock_->setProperty("sized", true);
      resizeDocks({compression_dock_}, {std::max(compression_dock_->width(), 800)}, Qt::Horizontal);
    }
    compression_dock_->raise();
    compression_panel_->setMesh(shown_mesh_, shown_mesh_name_);
  }
  if (export_action_ != nullptr) export_action_->setEnabled(shown_mesh_ != nullptr);
  updateUndoActions();
}

void MainWindow::updateUndoActions() {
  if (undo_action_ == nullptr) return;
  undo_action_->setEnabled(history_.canUndo());
  redo_action_->setEnabled(history_.canRedo());
}

void MainWindow::replaceShownMesh(std::shared_ptr<const IndexedMesh> mesh, const QString& message) {
  // The file and its name stay: the mesh is the same up to order.
  stats_->setMesh(*mesh, current_file_.isEmpty() ? shown_name_ : current_file_, tr("in memory, %1").arg(message), {});
  statistics_->start(mesh);
  view_->setMesh(mesh);  // in the colouring chosen: face order shows the new order
  meshChanged(mesh, shown_mesh_name_, nullptr);
  statusBar()->showMessage(tr("%1: %2").arg(shown_name_, message));
  emit meshShown(shown_name_);
}

void MainWindow::applyMesh(std::shared_ptr<const IndexedMesh> mesh, const QString& what) {
  if (!mesh || !shown_mesh_) return;
  history_.push(shown_mesh_);
  replaceShownMesh(std::move(mesh), what);
}

void MainWindow::undo() {
  if (auto previous = history_.undo(shown_mesh_)) replaceShownMesh(std::move(previous), tr("undone"));
}

void MainWindow::redo() {
  if (auto next = history_.redo(shown_mesh_)) replaceShownMesh(std::move(next), tr("redone"));
}

bool MainWindow::isExporting() const { return export_task_->isBusy(); }

void MainWindow::exportTo(const QString& path, ExportFormat format) {
  if (!shown_mesh_) return;
  const std::shared_ptr<const IndexedMesh> mesh = shown_mesh_;
  ConnectivityOptions coding;
  coding.geometry = compression_panel_->geometryOptions();
  auto warnings = std::make_shared<std::vector<std::string>>();
  export_task_->start(
      [mesh, path, format, coding, warnings](TaskControl& control) {
        control.report(-1, tr("Exporting %1...").arg(path));
        *warnings = export_mesh(*mesh, path.toStdString(), format, coding);
      },
      [this, path, warnings] {
        QStringList lines;
        for (const std::string& warning : *warnings) lines << QString::fromStdString(warning);
        statusBar()->showMessage(lines.isEmpty() ? tr("Exported %1").arg(path)
                                                 : tr("Exported %1 (%2)").arg(path, lines.join(QStringLiteral("; "))));
        emit exported(path, lines);
      });
}

void MainWindow::chooseExportFile() {
  if (!shown_mesh_) return;
  QStringList filters;
  for (const ExportFormat format : export_formats()) filters << export_filter(format);
  const QString start = current_file_.isEmpty() ? shown_name_ : current_file_;
  const QString base = QFileInfo(start).absolutePath() + QLatin1Char('/') + QFileInfo(start).completeBaseName();
  QString filter = filters.front();
  QString path = QFileDialog::getSaveFileName(this, tr("Export Mesh"), base + QStringLiteral("-reordered.obj"),
                                              filters.join(QStringLiteral(";;")), &filter);
  if (path.isEmpty()) return;
  std::optional<ExportFormat> format = export_format_from_filter(filter);
  if (!format) format = export_format_from_path(path);
  if (!format) format = ExportFormat::obj;
  if (QFileInfo(path).suffix().isEmpty()) path += QLatin1Char('.') + export_extension(*format);
  exportTo(path, *format);
}

void MainWindow::saveSettings() const {
  QSettings settings;
  settings.setValue(QLatin1String(kGeometryKey), saveGeometry());
  settings.setValue(QLatin1String(kStateKey), saveState());
  settings.setValue(QLatin1String(kViewKey), inspector_view_name(view_mode_));
  const FaceColouring colouring = view_mode_ == InspectorView::traversal ? mesh_colouring_ : view_->colouring();
  settings.setValue(QLatin1String(kColouringKey), int(colouring));
  reorder_panel_->saveSettings(settings);
  compression_panel_->saveSettings(settings);
}

void MainWindow::restoreSettings() {
  const QSettings settings;
  reorder_panel_->restoreSettings(settings);
  compression_panel_->restoreSettings(settings);
  if (settings.contains(QLatin1String(kGeometryKey))) restoreGeometry(settings.value(QLatin1String(kGeometryKey)).toByteArray());
  const int colouring = settings.value(QLatin1String(kColouringKey), int(FaceColouring::degree)).toInt();
  if (colouring == int(FaceColouring::degree) || colouring == int(FaceColouring::order) ||
      colouring == int(FaceColouring::uniform) || colouring == int(FaceColouring::vertex_order) ||
      colouring == int(FaceColouring::vertex_span))
    setColouring(FaceColouring(colouring));
  if (const auto view = inspector_view_from_name(settings.value(QLatin1String(kViewKey)).toString())) setView(*view);
  // The docks last: the view just chose which are visible, the saved state says where.
  if (settings.contains(QLatin1String(kStateKey))) restoreState(settings.value(QLatin1String(kStateKey)).toByteArray());
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (interactive_) saveSettings();
  QMainWindow::closeEvent(event);
}

}  // namespace ps::gui
