#include "widgets/main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QDateTime>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressDialog>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QStyle>
#include <QTimer>
#include <QToolBar>
#include <vtkGenericOpenGLRenderWindow.h>

#include "widgets/layout_inspector.h"
#include "widgets/mesh_view.h"
#include "widgets/number_text.h"
#include "widgets/statistics_job.h"
#include "widgets/stats_panel.h"
#include "widgets/traversal_controller.h"
#include "widgets/traversal_panel.h"
#include "widgets/traversal_scene.h"

namespace ps::gui {
namespace {

constexpr int kMaxRecentFiles = 10;
// Above this many faces the outlines merge into a dark carpet (and cost most of the frame
// time in software rendering), so a mesh this large opens with edges hidden.
constexpr std::size_t kEdgesByDefaultMaxFaces = 100000;
const char* const kRecentFilesKey = "recentFiles";

}  // namespace

QString inspector_view_name(InspectorView view) {
  switch (view) {
    case InspectorView::mesh: return QStringLiteral("mesh");
    case InspectorView::traversal: return QStringLiteral("traversal");
    case InspectorView::reorder: return QStringLiteral("reorder");
    case InspectorView::compression: return QStringLiteral("compression");
    case InspectorView::layout: return QStringLiteral("layout");
  }
  return QStringLiteral("mesh");
}

std::optional<InspectorView> inspector_view_from_name(const QString& name) {
  for (const InspectorView view : {InspectorView::mesh, InspectorView::traversal, InspectorView::reorder,
                                   InspectorView::compression, InspectorView::layout})
    if (name == inspector_view_name(view)) return view;
  return std::nullopt;
}

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      view_(new MeshView(this)),
      stats_(new StatsPanel(this)),
      stats_dock_(new QDockWidget(tr("Statistics"), this)),
      loader_(new MeshLoader(this)),
      statistics_(new StatisticsJob(this)),
      traversal_(new TraversalController(this)),
      traversal_panel_(new TraversalPanel(traversal_, this)),
      traversal_dock_(new QDockWidget(tr("Traversal"), this)),
      scene_(std::make_unique<TraversalScene>(view_->renderer())),
      layout_(new LayoutInspector(this, view_)) {
  setCentralWidget(view_);
  stats_dock_->setObjectName(QStringLiteral("statistics"));
  stats_dock_->setWidget(stats_);
  stats_dock_->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetClosable |
                           QDockWidget::DockWidgetFloatable);
  addDockWidget(Qt::RightDockWidgetArea, stats_dock_);
  traversal_dock_->setObjectName(QStringLiteral("traversal"));
  traversal_dock_->setWidget(traversal_panel_);
  traversal_dock_->setFeatures(stats_dock_->features());
  addDockWidget(Qt::RightDockWidgetArea, traversal_dock_);
  traversal_dock_->hide();
  resizeDocks({stats_dock_, traversal_dock_, layout_->dock()}, {330, 420, 500}, Qt::Horizontal);
  setAcceptDrops(true);
  createInspectorDocks();
  createActions();

  connect(loader_, &MeshLoader::started, this, &MainWindow::onStarted);
  connect(loader_, &MeshLoader::progressChanged, this, &MainWindow::onProgress);
  connect(loader_, &MeshLoader::loaded, this, &MainWindow::onLoaded);
  connect(loader_, &MeshLoader::failed, this, &MainWindow::onFailed);
  connect(loader_, &MeshLoader::cancelled, this, &MainWindow::onCancelled);
  connect(statistics_, &StatisticsJob::finished, this, [this](const MeshStatistics& statistics) {
    stats_->setStatistics(statistics);
    emit statisticsShown();
  });
  connect(statistics_, &StatisticsJob::failed, this, [this](const QString& message) {
    stats_->setStatisticsFailed(message);
    statusBar()->showMessage(tr("Statistics failed: %1").arg(message));
    emit statisticsShown();
  });
  connect(traversal_, &TraversalController::ready, this, &MainWindow::onTraversalReady);
  connect(traversal_, &TraversalController::failed, this, &MainWindow::onTraversalFailed);
  connect(traversal_, &TraversalController::positionChanged, this, &MainWindow::showTraversalPosition);
  connect(traversal_, &TraversalController::started, this, [this] {
    scene_->clear();
    if (view_mode_ == InspectorView::traversal) statusBar()->showMessage(tr("Running the coder..."));
  });
  updateTitle();
  statusBar()->showMessage(tr("Open a mesh (Ctrl+O) or drop one here."));
}

MainWindow::~MainWindow() = default;

QStringList MainWindow::meshFileExtensions() {
  // The formats core/io reads (io.h), and compressed files (core/connectivity).
  return {QStringLiteral("obj"), QStringLiteral("smf"), QStringLiteral("off"), QStringLiteral("ply"),
          QStringLiteral("stl"), QStringLiteral("psc")};
}

void MainWindow::createActions() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(style()->standardIcon(QStyle::SP_DialogOpenButton), tr("&Open..."), this,
                                  &MainWindow::chooseFile);
  open->setShortcut(QKeySequence::Open);
  recent_menu_ = file->addMenu(tr("Open &Recent"));
  reload_action_ = file->addAction(style()->standardIcon(QStyle::SP_BrowserReload), tr("Re&load"), this,
                                   &MainWindow::reload);
  reload_action_->setShortcut(QKeySequence::Refresh);
  reload_action_->setEnabled(false);
  file->addSeparator();
  QMenu* inspector_view_menu = new QMenu(this);  // filled below, after the View menu's own entries
  createInspectorActions(file, inspector_view_menu);
  QAction* screenshot = file->addAction(tr("Save &Screenshot..."), this, &MainWindow::chooseScreenshotFile);
  screenshot->setShortcut(Qt::Key_F12);
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  QAction* reset = view->addAction(tr("&Reset Camera"), view_, &MeshView::resetCamera);
  reset->setShortcut(Qt::Key_R);
  QAction* edges = edges_action_ = view->addAction(tr("Show &Edges"));
  edges->setCheckable(true);
  edges->setChecked(view_->edgesVisible());
  edges->setShortcut(Qt::Key_E);
  connect(edges, &QAction::toggled, view_, &MeshView::setEdgesVisible);
  QAction* borders = borders_action_ = view->addAction(tr("Show &Borders"));
  borders->setCheckable(true);
  borders->setChecked(view_->bordersVisible());
  borders->setShortcut(Qt::Key_B);
  borders->setStatusTip(tr("Border edges (the rims of holes) in pink"));
  connect(borders, &QAction::toggled, view_, &MeshView::setBordersVisible);
  view->addSeparator();

  QMenu* colouring = view->addMenu(tr("&Colouring"));
  colouring_group_ = new QActionGroup(this);
  const struct {
    const char* text;
    FaceColouring colouring;
    Qt::Key key;
  } kColourings[] = {
      {QT_TR_NOOP("By Face &Degree"), FaceColouring::degree, Qt::Key_1},
      {QT_TR_NOOP("By Face &Order (layout)"), FaceColouring::order, Qt::Key_2},
      {QT_TR_NOOP("&Uniform"), FaceColouring::uniform, Qt::Key_3},
      {QT_TR_NOOP("By &Vertex Order"), FaceColouring::vertex_order, Qt::Key_4},
      {QT_TR_NOOP("By Vertex &Span"), FaceColouring::vertex_span, Qt::Key_5},
  };
  for (const auto& entry : kColourings) {
    QAction* action = colouring->addAction(tr(entry.text));
    // The toolbar's buttons say it shorter ("By Face &Order (layout)" -> "Face Order").
    action->setIconText(action->text().remove(QLatin1Char('&')).remove(QStringLiteral("By ")).remove(QStringLiteral(" (layout)")));
    action->setCheckable(true);
    action->setShortcut(entry.key);
    action->setData(int(entry.colouring));
    action->setChecked(entry.colouring == view_->colouring());
    colouring_group_->addAction(action);
    connect(action, &QAction::triggered, this, [this, c = entry.colouring] { setColouring(c); });
  }
  view->addSeparator();
  view->addAction(stats_dock_->toggleViewAction());
  view->addAction(traversal_dock_->toggleViewAction());
  view->addAction(layout_->dock()->toggleViewAction());
  view->addSeparator();
  view_group_ = new QActionGroup(this);
  const struct {
    const char* text;
    InspectorView view;
    int key;
  } kViews[] = {{QT_TR_NOOP("&Mesh View"), InspectorView::mesh, int(Qt::CTRL) | int(Qt::Key_1)},
                {QT_TR_NOOP("&Traversal View"), InspectorView::traversal, int(Qt::CTRL) | int(Qt::Key_2)},
                {QT_TR_NOOP("&Layout View"), InspectorView::layout, int(Qt::CTRL) | int(Qt::Key_3)},
                {QT_TR_NOOP("Re&order View"), InspectorView::reorder, int(Qt::CTRL) | int(Qt::Key_4)},
                {QT_TR_NOOP("&Compression View"), InspectorView::compression, int(Qt::CTRL) | int(Qt::Key_5)}};
  for (const auto& entry : kViews) {
    QAction* action = view->addAction(tr(entry.text));
    action->setIconText(action->text().remove(QLatin1Char('&')).remove(QStringLiteral(" View")));
    action->setCheckable(true);
    action->setShortcut(QKeySequence(entry.key));
    action->setToolTip(QStringLiteral("%1 (%2)").arg(action->text().remove(QLatin1Char('&')),
                                                     action->shortcut().toString(QKeySequence::NativeText)));
    action->setData(int(entry.view));
    action->setChecked(entry.view == view_mode_);
    view_group_->addAction(action);
    connect(action, &QAction::triggered, this, [this, v = entry.view] { setView(v); });
  }

  view->addActions(inspector_view_menu->actions());

  traversal_menu_ = menuBar()->addMenu(tr("&Traversal"));
  traversal_menu_->addActions(traversal_panel_->shortcutActions());
  for (QAction* action : traversal_panel_->shortcutActions()) action->setEnabled(false);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About Polystream"), this, [this] {
    QMessageBox::about(this, tr("About Polystream"),
                       tr("<b>Polystream</b><p>Compressing, streaming and re-ordering polygon meshes, after "
                          "Martin Isenburg's dissertation.</p><p>Left drag rotates, right drag or the wheel "
                          "zooms, middle drag pans, R resets the camera, F12 saves a screenshot.</p>"));
  });

  QToolBar* tools = addToolBar(tr("Main"));
  tools->setObjectName(QStringLiteral("main toolbar"));
  tools->setMovable(false);
  tools->addAction(open);
  tools->addAction(reload_action_);
  tools->addSeparator();
  tools->addAction(reset);
  tools->addAction(edges);
  tools->addAction(borders);
  tools->addSeparator();
  for (QAction* action : colouring_group_->actions()) tools->addAction(action);
  // The view switches on a row of their own, like tabs: all five visible at 1280 pixels,
  // beside the eleven buttons above (one row of all of them overflowed into the "»" menu).
  addToolBarBreak(Qt::TopToolBarArea);
  QToolBar* views = addToolBar(tr("Views"));
  views->setObjectName(QStringLiteral("views toolbar"));
  views->setMovable(false);
  views->addWidget(new QLabel(tr("  View: "), views));
  for (QAction* action : view_group_->actions()) views->addAction(action);
  rebuildRecentMenu();
}

void MainWindow::openFile(const QString& path) { loader_->load(path); }

void MainWindow::showEdgesFor(const IndexedMesh& mesh) {
  // Cleared first, so switching the edges renders nothing; setMesh then renders once. It also
  // lets the old geometry go before the new is uploaded.
  view_->clearMesh();
  edges_action_->setChecked(mesh.face_count() <= kEdgesByDefaultMaxFaces);
}

void MainWindow::showMesh(std::shared_ptr<const IndexedMesh> mesh, const QString& name) {
  stats_->setMesh(*mesh, name, QString(), {});
  showEdgesFor(*mesh);
  statistics_->start(mesh);
  view_->setMesh(mesh);
  history_.clear();
  meshChanged(std::move(mesh), name, nullptr);
  current_file_.clear();
  shown_name_ = name;
  reload_action_->setEnabled(false);
  updateTitle();
  emit meshShown(name);
}

void MainWindow::reload() {
  if (!current_file_.isEmpty()) openFile(current_file_);
}

void MainWindow::setColouring(FaceColouring colouring) {
  // A colouring is the mesh view's: choosing one leaves the traversal view.
  if (view_mode_ == InspectorView::traversal && colouring != FaceColouring::external) {
    mesh_colouring_ = colouring;
    setView(InspectorView::mesh);
  }
  view_->setColouring(colouring);
  for (QAction* action : colouring_group_->actions())
    if (action->data().toInt() == int(colouring)) action->setChecked(true);
}

void MainWindow::meshChanged(std::shared_ptr<const IndexedMesh> mesh, const QString& name,
                             std::shared_ptr<const CodedMesh> coded) {
  scene_->clear();
  shown_mesh_ = std::move(mesh);
  shown_coded_ = std::move(coded);
  shown_mesh_name_ = name;
  layout_->setMesh(shown_mesh_);
  // The traversal runs when it is looked at: now, or when the view is switched to.
  if (view_mode_ == InspectorView::traversal) traversal_->setMesh(shown_mesh_, shown_mesh_name_, shown_coded_);
  showInspectorDocks();
}

void MainWindow::setView(InspectorView view) {
  for (QAction* action : view_group_->actions())
    if (action->data().toInt() == int(view)) action->setChecked(true);
  if (view == view_mode_) return;
  const InspectorView previous = view_mode_;
  view_mode_ = view;
  // The layout view's highlights go first, before another view writes the colours.
  if (previous == InspectorView::layout) layout_->setActive(false);
  const bool traversal = view == InspectorView::traversal;
  for (QAction* action : traversal_panel_->shortcutActions()) action->setEnabled(traversal);
  if (traversal) {
    mesh_colouring_ = view_->colouring();
    mesh_borders_ = view_->bordersVisible();
    stats_dock_->hide();
    traversal_dock_->show();
    traversal_dock_->raise();
    borders_action_->setChecked(false);  // the boundaries are drawn instead
    view_->setColouring(FaceColouring::external);
    scene_->setVisible(true);
    if (shown_mesh_ && traversal_->mesh() != shown_mesh_.get()) {
      traversal_->setMesh(shown_mesh_, shown_mesh_name_, shown_coded_);
    } else {
      showTraversalPosition();
    }
  } else {
    if (previous != InspectorView::traversal) {  // between mesh-coloured views: nothing to restore
      mesh_colouring_ = view_->colouring();
      mesh_borders_ = view_->bordersVisible();
    }
    traversal_->setPlaying(false);
    scene_->setVisible(false);
    traversal_dock_->hide();
    stats_dock_->show();
    borders_action_->setChecked(mesh_borders_);
    // The face colours were the traversal's: write the mesh colouring again.
    view_->setColouring(mesh_colouring_);
    view_->refresh();
  }
  // The layout view has its own dock instead of the statistics, over the mesh colourings.
  if (view == InspectorView::layout) stats_dock_->hide();
  layout_->setActive(view == InspectorView::layout);
  for (QAction* action : colouring_group_->actions())
    if (action->data().toInt() == int(mesh_colouring_)) action->setChecked(!traversal);
  showInspectorDocks();
}

void MainWindow::onTraversalReady() {
  const std::shared_ptr<const TraversalRun> run = traversal_->sharedRun();
  // A decoded file's mesh is the decoder's own: show it.
  if (run->mesh.get() != view_->mesh()) view_->setMesh(run->mesh);
  scene_->setRun(run, view_->polyData());
  scene_->setVisible(view_mode_ == InspectorView::traversal);
  showTraversalPosition();
  statusBar()->showMessage(tr("%1: %2 steps of %3 (%4), %5 label bits")
                               .arg(shown_mesh_name_)
                               .arg(run->trace.step_count())
                               .arg(QString::fromStdString(run->trace.header().coder))
                               .arg(run->settings.direction == TraceHeader::Direction::decode ? tr("decoding") : tr("encoding"))
                               .arg(run->trace.step_count() ? run->trace.step_at(run->trace.step_count() - 1).bits : 0.0, 0,
                                    'f', 1));
  emit traversalShown();
}

void MainWindow::onTraversalFailed(const QString& message) {
  scene_->clear();
  if (view_mode_ == InspectorView::traversal) {
    // Whatever the coder drew is gone: plain faces.
    if (view_->polyData() != nullptr) {
      view_->setColouring(FaceColouring::uniform);
      view_->setColouring(FaceColouring::external);
    }
    view_->refresh();
  }
  statusBar()->showMessage(tr("Traversal failed: %1").arg(message));
  if (interactive_) {
    auto* box = new QMessageBox(QMessageBox::Warning, tr("Traversal failed"), message, QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
  }
  emit traversalFailed(message);
}

void MainWindow::showTraversalPosition() {
  if (view_mode_ != InspectorView::traversal || !scene_->hasRun()) return;
  scene_->show(traversal_->position(), traversal_->state());
  // One frame for all the steps taken before the event loop comes back (held keys, fast
  // play, a dragged slider): on a large mesh the frame costs far more than the step.
  if (render_pending_) return;
  render_pending_ = true;
  QTimer::singleShot(0, this, [this] {
    render_pending_ = false;
    view_->refresh();
  });
}

QImage MainWindow::screenshot() {
  view_->renderWindow()->Render();  // grab() repaints the view from VTK's last frame
  return grab().toImage();
}

bool MainWindow::saveScreenshot(const QString& path) {
  const bool saved = screenshot().save(path);
  statusBar()->showMessage(saved ? tr("Saved screenshot %1").arg(path) : tr("Could not write %1").arg(path));
  return saved;
}

void MainWindow::chooseFile() {
  const QString start = current_file_.isEmpty() ? QString() : QFileInfo(current_file_).absolutePath();
  QStringList patterns;
  for (const QString& extension : meshFileExtensions()) patterns << QStringLiteral("*.") + extension;
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open Mesh"), start, tr("Meshes (%1);;All files (*)").arg(patterns.join(QLatin1Char(' '))));
  if (!path.isEmpty()) openFile(path);
}

void MainWindow::chooseScreenshotFile() {
  const QString name = QStringLiteral("polystream-%1.png").arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss")));
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::PicturesLocation);
  const QString path = QFileDialog::getSaveFileName(this, tr("Save Screenshot"), dir + QLatin1Char('/') + name,
                                                    tr("PNG images (*.png)"));
  if (!path.isEmpty() && !saveScreenshot(path) && interactive_)
    QMessageBox::warning(this, tr("Screenshot"), tr("Could not write %1").arg(path));
}

void MainWindow::onStarted(const QString& path) {
  loading_path_ = path;
  statusBar()->showMessage(tr("Loading %1...").arg(path));
  if (!interactive_) return;
  closeProgress();
  progress_ = new QProgressDialog(tr("Reading %1").arg(QFileInfo(path).fileName()), tr("Cancel"), 0, 1000, this);
  progress_->setWindowTitle(tr("Loading"));
  progress_->setWindowModality(Qt::WindowModal);
  progress_->setMinimumDuration(400);
  progress_->setAutoClose(false);
  progress_->setAutoReset(false);
  progress_->setValue(0);
  connect(progress_, &QProgressDialog::canceled, loader_, &MeshLoader::cancel);
}

void MainWindow::onProgress(double fraction, const QString& text) {
  if (progress_ == nullptr) return;
  if (fraction < 0) {
    progress_->setRange(0, 0);  // no counts declared: a busy indicator
    progress_->setValue(0);
  } else {
    progress_->setRange(0, 1000);
    progress_->setValue(int(fraction * 1000));
  }
  progress_->setLabelText(tr("Reading %1\n%2").arg(QFileInfo(loading_path_).fileName(), text));
}

void MainWindow::closeProgress() {
  if (progress_ != nullptr) {
    progress_->hide();
    progress_->deleteLater();
  }
  progress_ = nullptr;
}

void MainWindow::onLoaded(const LoadedModel& model) {
  closeProgress();
  stats_->setMesh(*model.mesh, model.path, model.format, model.warnings);
  showEdgesFor(*model.mesh);
  statistics_->start(model.mesh);
  view_->setMesh(model.mesh, model.geometry);
  history_.clear();
  meshChanged(model.mesh, QFileInfo(model.path).fileName(), model.coded);
  current_file_ = model.path;
  shown_name_ = QFileInfo(model.path).fileName();
  reload_action_->setEnabled(true);
  addRecentFile(QFileInfo(model.path).absoluteFilePath());
  updateTitle();
  QString message = tr("%1: %2 vertices, %3 faces (%4), read in %5 ms")
                        .arg(shown_name_, count_text(model.mesh->vertex_count()), count_text(model.mesh->face_count()),
                             model.format)
                        .arg(model.elapsed_ms);
  if (!model.warnings.isEmpty()) message += tr(", %n warning(s) (see Statistics)", nullptr, int(model.warnings.size()));
  statusBar()->showMessage(message);
  emit meshShown(model.path);
}

void MainWindow::onFailed(const QString& path, const QString& message) {
  closeProgress();
  statusBar()->showMessage(message);
  if (interactive_) {
    auto* box = new QMessageBox(QMessageBox::Warning, tr("Cannot open %1").arg(QFileInfo(path).fileName()), message,
                                QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
  }
  emit loadFailed(path, message);
}

void MainWindow::onCancelled(const QString& path) {
  closeProgress();
  statusBar()->showMessage(tr("Loading %1 cancelled").arg(path));
}

QStringList MainWindow::recentFiles() const { return QSettings().value(kRecentFilesKey).toStringList(); }

void MainWindow::addRecentFile(const QString& path) {
  QStringList files = recentFiles();
  files.removeAll(path);
  files.prepend(path);
  while (files.size() > kMaxRecentFiles) files.removeLast();
  QSettings().setValue(kRecentFilesKey, files);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  recent_menu_->clear();
  const QStringList files = recentFiles();
  for (int i = 0; i < files.size(); ++i) {
    const QString& path = files[i];
    QAction* action = recent_menu_->addAction(QStringLiteral("&%1 %2").arg((i + 1) % 10).arg(QFileInfo(path).fileName()),
                                              this, [this, path] { openFile(path); });
    action->setToolTip(path);
    action->setStatusTip(path);
  }
  if (!files.isEmpty()) recent_menu_->addSeparator();
  QAction* clear = recent_menu_->addAction(tr("&Clear List"), this, [this] {
    QSettings().remove(kRecentFilesKey);
    rebuildRecentMenu();
  });
  clear->setEnabled(!files.isEmpty());
}

void MainWindow::updateTitle() {
  setWindowTitle(shown_name_.isEmpty() ? tr("Polystream") : tr("%1 - Polystream").arg(shown_name_));
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (!event->mimeData()->hasUrls()) return;
  for (const QUrl& url : event->mimeData()->urls())
    if (url.isLocalFile() && meshFileExtensions().contains(QFileInfo(url.toLocalFile()).suffix().toLower())) {
      event->acceptProposedAction();
      return;
    }
}

void MainWindow::dropEvent(QDropEvent* event) {
  for (const QUrl& url : event->mimeData()->urls())
    if (url.isLocalFile() && meshFileExtensions().contains(QFileInfo(url.toLocalFile()).suffix().toLower())) {
      event->acceptProposedAction();
      openFile(url.toLocalFile());
      return;
    }
}

}  // namespace ps::gui
