#pragma once
// The polystream-gui main window: the mesh view in the centre, the statistics in a dock, a
// background loader with a progress dialog, and the file handling users expect (open dialog,
// drag and drop, recent files, reload, F12 screenshots). Two views share the 3D view: the
// mesh view (colourings, statistics) and the traversal view (issue #7: a coder's traversal
// step by step, its controls, symbols and bits in a dock). It lives in widgets/ rather than
// app/gui so the GUI tests can drive it; app/gui only parses the command line. The reorder
// and compression views (their docks, Export, Undo/Redo, the settings) are set up in
// main_window_inspector.cpp.

#include <QMainWindow>
#include <QPointer>
#include <QString>

#include <memory>
#include <optional>

#include "core/mesh/mesh.h"
#include "widgets/face_colouring.h"
#include "widgets/mesh_export.h"
#include "widgets/mesh_history.h"
#include "widgets/mesh_loader.h"

class QAction;
class QActionGroup;
class QDockWidget;
class QMenu;
class QProgressDialog;

namespace ps::gui {

class BackgroundTask;
class CompressionPanel;
class LayoutInspector;
class MeshView;
class ReorderPanel;
class StatisticsJob;
class StatsPanel;
class TraversalController;
class TraversalPanel;
class TraversalScene;

enum class InspectorView : std::uint8_t { mesh, traversal, reorder, compression, layout };
// "mesh", "traversal", "reorder", "compression", "layout"
QString inspector_view_name(InspectorView view);
std::optional<InspectorView> inspector_view_from_name(const QString& name);

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Interactive (the default): errors also open a message box and long loads a progress
  // dialog. Batch mode (--screenshot, tests) reports through the status bar and signals only.
  void setInteractive(bool interactive) { interactive_ = interactive; }

  // Starts loading a file in the background; loaded/failed follow.
  void openFile(const QString& path);
  // Shows a mesh made in code (no file); `name` stands in for the file name.
  void showMesh(std::shared_ptr<const IndexedMesh> mesh, const QString& name);
  void reload();
  const QString& currentFile() const { return current_file_; }

  void setColouring(FaceColouring colouring);

  void setView(InspectorView view);
  InspectorView currentView() const { return view_mode_; }
  // The whole window as it is drawn now, at its size.
  QImage screenshot();
  bool saveScreenshot(const QString& path);

  MeshView* view() const { return view_; }
  StatsPanel* stats() const { return stats_; }
  MeshLoader* loader() const { return loader_; }
  QStringList recentFiles() const;
  TraversalController* traversal() const { return traversal_; }
  TraversalPanel* traversalPanel() const { return traversal_panel_; }
  TraversalScene* traversalScene() const { return scene_.get(); }
  LayoutInspector* layout() const { return layout_; }

  // --- the reorder and compression views (main_window_inspector.cpp) ------------------
  ReorderPanel* reorderPanel() const { return reorder_panel_; }
  CompressionPanel* compressionPanel() const { return compression_panel_; }
  // The mesh the views show now (after Apply, Undo, Redo: the reordered one).
  std::shared_ptr<const IndexedMesh> shownMesh() const { return shown_mesh_; }
  // Shows `mesh` in place of the shown one (same name, same file), remembering the shown one
  // for Undo.
  void applyMesh(std::shared_ptr<const IndexedMesh> mesh, const QString& what);
  bool canUndo() const { return history_.canUndo(); }
  bool canRedo() const { return history_.canRedo(); }
  void undo();
  void redo();
  // Writes the shown mesh on a worker thread; exported or exportFailed follow. .psc files use
  // the compression view's precision and the degree coder.
  void exportTo(const QString& path, ExportFormat format);
  bool isExporting() const;
  // Window geometry, dock state, view, colouring, reorder method, compression precision.
  void saveSettings() const;
  void restoreSettings();

  // The file dialog's filter and the extensions drag and drop accepts.
  static QStringList meshFileExtensions();

 signals:
  void meshShown(const QString& source);
  // The statistics panel has the analysis of the mesh shown (or its failure).
  void statisticsShown();
  void loadFailed(const QString& path, const QString& message);
  // The traversal view shows a new run (at position 0), or says why there is none.
  void traversalShown();
  void traversalFailed(const QString& message);
  void exported(const QString& path, const QStringList& warnings);
  void exportFailed(const QString& message);

 protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  void closeEvent(QCloseEvent* event) override;

 private:
  void createActions();
  void onStarted(const QString& path);
  void onProgress(double fraction, const QString& text);
  void onLoaded(const LoadedModel& model);
  void onFailed(const QString& path, const QString& message);
  void onCancelled(const QString& path);
  void closeProgress();
  void addRecentFile(const QString& path);
  void rebuildRecentMenu();
  void chooseFile();
  void chooseScreenshotFile();
  void updateTitle();
  void showEdgesFor(const IndexedMesh& mesh);
  void meshChanged(std::shared_ptr<const IndexedMesh> mesh, const QString& name, std::shared_ptr<const CodedMesh> coded);
  void onTraversalReady();
  void onTraversalFailed(const QString& message);
  void showTraversalPosition();
  // main_window_inspector.cpp
  void createInspectorDocks();
  void createInspectorActions(QMenu* file, QMenu* view);
  void showInspectorDocks();
  void replaceShownMesh(std::shared_ptr<const IndexedMesh> mesh, const QString& message);
  void updateUndoActions();
  void chooseExportFile();

  MeshView* view_;
  StatsPanel* stats_;
  QDockWidget* stats_dock_;
  MeshLoader* loader_;
  StatisticsJob* statistics_;
  QPointer<QProgressDialog> progress_;
  QMenu* recent_menu_ = nullptr;
  QAction* reload_action_ = nullptr;
  QAction* edges_action_ = nullptr;
  QAction* borders_action_ = nullptr;
  QActionGroup* colouring_group_ = nullptr;
  QString current_file_;
  QString shown_name_;
  QString loading_path_;
  bool interactive_ = true;

  // The traversal view.
  TraversalController* traversal_;
  TraversalPanel* traversal_panel_;
  QDockWidget* traversal_dock_;
  std::unique_ptr<TraversalScene> scene_;
  QMenu* traversal_menu_ = nullptr;
  QActionGroup* view_group_ = nullptr;
  std::shared_ptr<const IndexedMesh> shown_mesh_;
  std::shared_ptr<const CodedMesh> shown_coded_;  // the stream of a .psc file shown
  QString shown_mesh_name_;
  InspectorView view_mode_ = InspectorView::mesh;
  FaceColouring mesh_colouring_ = FaceColouring::degree;  // restored when leaving the traversal view
  bool mesh_borders_ = true;
  bool render_pending_ = false;

  // The reorder and compression views, Undo/Redo and Export.
  ReorderPanel* reorder_panel_ = nullptr;
  QDockWidget* reorder_dock_ = nullptr;
  CompressionPanel* compression_panel_ = nullptr;
  QDockWidget* compression_dock_ = nullptr;
  MeshHistory history_;
  QAction* undo_action_ = nullptr;
  QAction* redo_action_ = nullptr;
  QAction* export_action_ = nullptr;
  BackgroundTask* export_task_ = nullptr;

  // The layout view (its diagram, metrics, 3D highlights and picking).
  LayoutInspector* layout_;
};

}  // namespace ps::gui
