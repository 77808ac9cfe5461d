// The reorder view under Xvfb (QtTest): a method previewed and applied on a teaching mesh gives
// the mesh and the metrics `polystream reorder --method M` then `polystream metrics` give;
// Undo restores the original exactly and Redo reapplies (menu actions and Ctrl+Z /
// Ctrl+Shift+Z); Export writes every format and each reads back as the shown mesh; an
// unwritable export path and a failing method are errors in the window; Cancel; the settings
// round trip (view, colouring, method, precision, geometry); `polystream-gui --view reorder
// --method M --screenshot` waits for the preview.
#include <QtTest>

#include <QAction>
#include <QComboBox>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QPainter>
#include <QProcess>
#include <QPushButton>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>

#include <cfloat>
#include <cmath>
#include <memory>
#include <numeric>

#include "core/analysis/analysis.h"
#include "core/common/input.h"
#include "core/connectivity/connectivity.h"
#include "core/io/io.h"
#include "core/reorder/reorder.h"
#include "core/stream/stream.h"
#include "widgets/compression_panel.h"
#include "widgets/main_window.h"
#include "widgets/mesh_export.h"
#include "widgets/mesh_history.h"
#include "widgets/mesh_view.h"
#include "widgets/reorder_panel.h"
#include "tests/gui/gui_test_case.h"
#include "tests/gui/render_compare.h"

namespace {

QString teaching(const char* name) { return QStringLiteral(POLYSTREAM_RESOURCES "/meshes/") + QLatin1String(name); }

ps::IndexedMesh load(const QString& path) { return ps::load_mesh(path.toStdString()).mesh; }

// Runs the CLI; its stdout as JSON (an empty object when it failed).
QJsonObject cli_json(const QStringList& arguments) {
  QProcess cli;
  cli.start(QStringLiteral(POLYSTREAM_CLI_BINARY), arguments);
  if (!cli.waitForFinished(60000) || cli.exitCode() != 0) {
    qWarning("%s", cli.readAllStandardError().constData());
    return {};
  }
  return QJsonDocument::fromJson(cli.readAllStandardOutput()).object();
}

// A window in the reorder view with `method` chosen, showing `file`, its first preview done.
bool open_reorder_view(ps::gui::MainWindow& window, const QString& file, ps::ReorderMethod method) {
  window.setInteractive(false);
  window.resize(1280, 800);
  window.show();
  window.reorderPanel()->setMethod(method);
  window.setView(ps::gui::InspectorView::reorder);
  QSignalSpy ready(window.reorderPanel(), &ps::gui::ReorderPanel::previewReady);
  window.openFile(file);
  while (ready.wait(60000)) {
    const ps::gui::ReorderPreview* preview = window.reorderPanel()->result();
    if (preview != nullptr && preview->options.method == method && preview->source == window.shownMesh()) return true;
  }
  return false;
}

QString cell(const QTableWidget* table, const QString& metric, int column) {
  for (int row = 0; row < table->rowCount(); ++row)
    if (table->item(row, 0)->text() == metric) return table->item(row, column)->text();
  return QStringLiteral("(no row %1)").arg(metric);
}

// A grid of n x n quads: big enough that a spectral order takes a moment.
std::shared_ptr<ps::IndexedMesh> grid(int n) {
  auto mesh = std::make_shared<ps::IndexedMesh>();
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) mesh->positions.push_back({double(x), double(y), 0.0});
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const auto v = std::uint32_t(y * (n + 1) + x);
      for (const std::uint32_t corner : {v, v + 1, v + std::uint32_t(n) + 2, v + std::uint32_t(n) + 1})
        mesh->face_vertices.push_back(corner);
      mesh->face_offsets.push_back(std::uint32_t(mesh->face_vertices.size()));
    }
  return mesh;
}

}  // namespace

class ReorderViewTest : public ps::gui::testing::GuiTestCase {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(useThrowawaySettings("reorder_view_test"));
    QVERIFY(temp_.isValid());
  }

  void everyCoreMethodIsOffered() {
    ps::gui::ReorderPanel panel;
    QCOMPARE(panel.methodBox()->count(), int(ps::all_reorder_methods().size()));
    for (int i = 0; i < panel.methodBox()->count(); ++i)
      QCOMPARE(panel.methodBox()->itemData(i).toInt(), int(ps::all_reorder_methods()[std::size_t(i)]));
  }

  void historyIsAStackOfMeshes() {
    ps::gui::MeshHistory history(2);
    auto a = std::make_shared<const ps::IndexedMesh>(), b = std::make_shared<const ps::IndexedMesh>(),
         c = std::make_shared<const ps::IndexedMesh>(), d = std::make_shared<const ps::IndexedMesh>();
    QVERIFY(!history.canUndo() && history.undo(a) == nullptr);
    history.push(a);  // a -> b
    history.push(b);  // b -> c
    history.push(c);  // c -> d: a is forgotten (depth 2)
    QCOMPARE(history.undo(d), c);
    QCOMPARE(history.undo(c), b);
    QVERIFY(!history.canUndo());
    QCOMPARE(history.redo(b), c);
    history.push(c);  // a new step forgets the redo
    QVERIFY(!history.canRedo());
  }

  // Apply, then the shown mesh is what `polystream reorder --method M` writes, its metrics what
  // `polystream metrics` prints of that file; Undo and Redo exactly.
  void applyMatchesTheCommandLine_data() {
    QTest::addColumn<QString>("mesh");
    QTest::addColumn<QString>("method");
    for (const char* method : {"spectral", "hilbert", "bfs", "meshopt", "degree", "random"})
      QTest::newRow(method) << QStringLiteral("teaching-hole.obj") << QString::fromLatin1(method);
    QTest::newRow("polygons-dfs") << QStringLiteral("teaching-polygons.obj") << QStringLiteral("dfs");
    QTest::newRow("torus-edgebreaker") << QStringLiteral("teaching-torus.obj") << QStringLiteral("edgebreaker");
  }
  void applyMatchesTheCommandLine() {
    QFETCH(QString, mesh);
    QFETCH(QString, method);
    const auto reorder_method = ps::reorder_method_from_name(method.toStdString());
    QVERIFY(reorder_method);
    const QString input = teaching(mesh.toLatin1().constData());
    ps::gui::MainWindow window;
    QVERIFY(open_reorder_view(window, input, *reorder_method));
    const std::shared_ptr<const ps::IndexedMesh> original = window.shownMesh();
    QVERIFY(*original == load(input));

    const QString out = temp_.filePath(QStringLiteral("cli-%1-%2.obj").arg(method, mesh));
    const QJsonObject reordered = cli_json({QStringLiteral("reorder"), input, out, QStringLiteral("--method"), method, QStringLiteral("--json")});
    QVERIFY(!reordered.isEmpty());
    const QJsonObject metrics = cli_json({QStringLiteral("metrics"), out, QStringLiteral("--json")});
    QVERIFY(!metrics.isEmpty());

    // The preview's "New" column is the command line's "after".
    const QTableWidget* table = window.reorderPanel()->table();
    const QJsonObject after = reordered.value(QStringLiteral("after")).toObject();
    const QJsonObject before = reordered.value(QStringLiteral("before")).toObject();
    const std::pair<const char*, const char*> rows[] = {
        {"width", "width"}, {"front span", "front_span"}, {"vertex span max", "vertex_span_max"},
        {"triangle span max", "triangle_span_max"}, {"triangle width", "triangle_width"}, {"skips", "skips"},
        {"vertex lifetime max", "lifetime_max"}};
    for (const auto& [row, key] : rows) {
      QCOMPARE(cell(table, QLatin1String(row), 1), QLocale(QLocale::English).toString(before.value(QLatin1String(key)).toVariant().toULongLong()));
      QCOMPARE(cell(table, QLatin1String(row), 2), QLocale(QLocale::English).toString(after.value(QLatin1String(key)).toVariant().toULongLong()));
    }
    QCOMPARE(cell(table, QStringLiteral("ACMR"), 2), QString::number(after.value(QStringLiteral("acmr")).toDouble(), 'f', 3));
    QCOMPARE(cell(table, QStringLiteral("compact"), 2), after.value(QStringLiteral("compact")).toBool() ? QStringLiteral("yes") : QStringLiteral("no"));

    // Apply: the shown mesh is the command line's file (same permutation), everywhere.
    QVERIFY(window.reorderPanel()->applyButton()->isEnabled());
    QSignalSpy shown(&window, &ps::gui::MainWindow::meshShown);
    QVERIFY(window.reorderPanel()->apply());
    QCOMPARE(shown.count(), 1);
    const std::shared_ptr<const ps::IndexedMesh> applied = window.shownMesh();
    QVERIFY(applied != original);
    QVERIFY(*applied == load(out));
    QCOMPARE(window.view()->mesh(), applied.get());
    QCOMPARE(window.reorderPanel()->mesh(), applied.get());
    // The shown mesh's metrics are `polystream metrics` of that file.
    const ps::StreamMetrics shown_metrics = ps::measure_indexed_layout(*applied);
    const std::pair<std::uint64_t, const char*> values[] = {
        {shown_metrics.width, "width"}, {shown_metrics.front_span, "front_span"},
        {shown_metrics.vertex_span_max, "vertex_span_max"}, {shown_metrics.triangle_span_max, "triangle_span_max"},
        {shown_metrics.skips, "skips"}, {shown_metrics.lifetime_max, "lifetime_max"}};
    for (const auto& [value, key] : values)
      QCOMPARE(qint64(value), metrics.value(QLatin1String(key)).toVariant().toLongLong());
    QCOMPARE(shown_metrics.width_avg, metrics.value(QStringLiteral("width_avg")).toDouble());
    QCOMPARE(shown_metrics.vertex_span_avg, metrics.value(QStringLiteral("vertex_span_avg")).toDouble());
    // After Apply the panel measures the reordered mesh: its "Current" is the preview's "New".
    QSignalSpy ready(window.reorderPanel(), &ps::gui::ReorderPanel::previewReady);
    QVERIFY(ready.wait(60000));
    QCOMPARE(cell(table, QStringLiteral("width"), 1), QLocale(QLocale::English).toString(metrics.value(QStringLiteral("width")).toVariant().toULongLong()));
    QCOMPARE(cell(table, QStringLiteral("skips"), 1), QLocale(QLocale::English).toString(metrics.value(QStringLiteral("skips")).toVariant().toULongLong()));

    // Undo: the original, exactly; Redo: the reordered mesh again.
    QVERIFY(window.canUndo() && !window.canRedo());
    window.undo();
    QCOMPARE(window.shownMesh(), original);
    QVERIFY(*window.shownMesh() == load(input));
    QCOMPARE(window.view()->mesh(), original.get());
    QVERIFY(!window.canUndo() && window.canRedo());
    window.redo();
    QCOMPARE(window.shownMesh(), applied);
    QVERIFY(*window.shownMesh() == load(out));
    QCOMPARE(window.view()->mesh(), applied.get());
  }

  // The shortcuts: Ctrl+Z and Ctrl+Shift+Z, and the Edit menu's actions follow the history.
  void undoRedoShortcuts() {
    ps::gui::MainWindow window;
    QVERIFY(open_reorder_view(window, teaching("teaching-polygons.obj"), ps::ReorderMethod::hilbert));
    const auto original = window.shownMesh();
    QAction* undo = nullptr;
    QAction* redo = nullptr;
    for (QAction* action : window.findChildren<QAction*>()) {
      if (action->shortcut() == QKeySequence(QStringLiteral("Ctrl+Z"))) undo = action;
      if (action->shortcut() == QKeySequence(QStringLiteral("Ctrl+Shift+Z"))) redo = action;
    }
    QVERIFY(undo != nullptr && redo != nullptr);
    QVERIFY(!undo->isEnabled() && !redo->isEnabled());
    QVERIFY(window.reorderPanel()->apply());
    const auto applied = window.shownMesh();
    QVERIFY(undo->isEnabled() && !redo->isEnabled());
    window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&window));
    QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(window.shownMesh(), original);
    QVERIFY(!undo->isEnabled() && redo->isEnabled());
    QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(window.shownMesh(), applied);
    // Opening another file forgets the history.
    QSignalSpy shown(&window, &ps::gui::MainWindow::meshShown);
    window.openFile(teaching("teaching-cube.obj"));
    QVERIFY(shown.wait(30000));
    QVERIFY(!window.canUndo() && !window.canRedo() && !undo->isEnabled());
  }

  // Export writes each format; each reads back as the shown (reordered) mesh.
  void exportEveryFormat_data() {
    QTest::addColumn<int>("format");
    for (const ps::gui::ExportFormat format : ps::gui::export_formats())
      QTest::newRow(qPrintable(ps::gui::export_filter(format))) << int(format);
  }
  void exportEveryFormat() {
    QFETCH(int, format);
    const auto export_format = ps::gui::ExportFormat(format);
    ps::gui::MainWindow window;
    QVERIFY(open_reorder_view(window, teaching("teaching-hole.obj"), ps::ReorderMethod::spectral));
    QVERIFY(window.reorderPanel()->apply());
    const std::shared_ptr<const ps::IndexedMesh> shown = window.shownMesh();
    const QString path = temp_.filePath(QStringLiteral("export-%1.%2").arg(format).arg(ps::gui::export_extension(export_format)));
    QSignalSpy exported(&window, &ps::gui::MainWindow::exported);
    QSignalSpy failed(&window, &ps::gui::MainWindow::exportFailed);
    window.exportTo(path, export_format);
    QVERIFY(window.isExporting());
    QVERIFY(exported.wait(30000));
    QVERIFY(failed.isEmpty());
    QCOMPARE(exported.front().front().toString(), path);
    const QStringList warnings = exported.front().at(1).toStringList();
    if (export_format == ps::gui::ExportFormat::smb)  // float32 positions: thirds are rounded
      QVERIFY2(warnings.size() == 1 && warnings.front().contains(QStringLiteral("round")), qPrintable(warnings.join(';')));
    else
      QVERIFY2(warnings.isEmpty(), qPrintable(warnings.join(';')));  // the teaching mesh loses nothing
    QVERIFY(window.statusBar()->currentMessage().startsWith(QStringLiteral("Exported ")));

    const std::string file = path.toStdString();
    switch (export_format) {
      case ps::gui::ExportFormat::obj:
      case ps::gui::ExportFormat::off:
      case ps::gui::ExportFormat::ply_ascii:
      case ps::gui::ExportFormat::ply_binary: {
        const ps::LoadedMesh read = ps::load_mesh(file);
        const ps::MeshFormat expected = export_format == ps::gui::ExportFormat::obj         ? ps::MeshFormat::obj
                                        : export_format == ps::gui::ExportFormat::off       ? ps::MeshFormat::off
                                        : export_format == ps::gui::ExportFormat::ply_ascii ? ps::MeshFormat::ply_ascii
                                                                                            : ps::MeshFormat::ply_binary_le;
        QCOMPARE(int(read.format), int(expected));
        const ps::MeshComparison same = ps::compare_meshes(*shown, read.mesh);  // exact: same order
        QVERIFY2(same.equal, same.first_difference.c_str());
        break;
      }
      case ps::gui::ExportFormat::sma:
      case ps::gui::ExportFormat::smb: {
        // A compact pre-order stream in the shown face order: the same faces in the same order,
        // the vertices renumbered by first use.
        std::vector<std::uint32_t> faces(shown->face_count());
        std::iota(faces.begin(), faces.end(), 0u);
        const ps::IndexedMesh compact = ps::apply_order(*shown, ps::order_from_faces(*shown, faces));
        ps::CompareOptions options;
        if (export_format == ps::gui::ExportFormat::smb) options.tolerance = 1e-6;  // float32, |x| <= 2
        const ps::MeshComparison same = ps::compare_meshes(compact, ps::load_stream_mesh(file), options);
        QVERIFY2(same.equal, same.first_difference.c_str());
        break;
      }
      case ps::gui::ExportFormat::psc: {
        const ps::InputBytes bytes = ps::InputBytes::open_file(file);
        const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.bytes().data());
        const ps::CodedMesh coded = ps::read_coded_mesh({data, bytes.bytes().size()}, file);
        QCOMPARE(coded.geometry.quantization.bits, window.compressionPanel()->bits());
        ps::CompareOptions options;
        options.mode = ps::CompareMode::up_to_order;
        options.tolerance = coded.geometry.quantization.step() / 2 + 64 * DBL_EPSILON;
        const ps::MeshComparison same = ps::compare_meshes(*shown, ps::decode_mesh(coded, file), options);
        QVERIFY2(same.equal, same.first_difference.c_str());
        break;
      }
    }
  }

  void exportFormatsByName() {
    QVERIFY(ps::gui::export_format_from_path(QStringLiteral("a/b.PLY")) == ps::gui::ExportFormat::ply_binary);
    QVERIFY(ps::gui::export_format_from_path(QStringLiteral("b.smb")) == ps::gui::ExportFormat::smb);
    QVERIFY(!ps::gui::export_format_from_path(QStringLiteral("b.stl")));
    QVERIFY(ps::gui::export_format_from_filter(QStringLiteral("PLY, ASCII (*.ply)")) == ps::gui::ExportFormat::ply_ascii);
  }

  // An unwritable path: the error in the window (status bar, signal), the old file intact.
  void exportToAnUnwritablePathFails() {
    ps::gui::MainWindow window;
    QVERIFY(open_reorder_view(window, teaching("teaching-cube.obj"), ps::ReorderMethod::breadth_first));
    QSignalSpy failed(&window, &ps::gui::MainWindow::exportFailed);
    const QString path = temp_.filePath(QStringLiteral("no-such-directory/cube.obj"));
    window.exportTo(path, ps::gui::ExportFormat::obj);
    QVERIFY(failed.wait(30000));
    const QString message = failed.front().front().toString();
    QVERIFY2(message.contains(QStringLiteral("no-such-directory/cube.obj")), qPrintable(message));
    QVERIFY(window.statusBar()->currentMessage().startsWith(QStringLiteral("Export failed: ")));
    QVERIFY(!QFileInfo::exists(path));
    // A directory in the way of the file itself.
    QDir(temp_.path()).mkdir(QStringLiteral("a-directory.smb"));
    window.exportTo(temp_.filePath(QStringLiteral("a-directory.smb")), ps::gui::ExportFormat::smb);
    QVERIFY(failed.wait(30000));
    QVERIFY(QFileInfo(temp_.filePath(QStringLiteral("a-directory.smb"))).isDir());
  }

  // A method that fails (a seed face that does not exist): the message in the panel, no crash.
  void aFailingMethodIsShown() {
    ps::gui::MainWindow window;
    QVERIFY(open_reorder_view(window, teaching("teaching-cube.obj"), ps::ReorderMethod::breadth_first));
    QSignalSpy failed(window.reorderPanel(), &ps::gui::ReorderPanel::previewFailed);
    ps::ReorderOptions options = window.reorderPanel()->options();
    options.seed_face = 1000;
    window.reorderPanel()->setOptions(options);
    QVERIFY(failed.wait(30000));
    QVERIFY(window.reorderPanel()->result() == nullptr);
    QVERIFY(!window.reorderPanel()->applyButton()->isEnabled());
    QVERIFY(!window.reorderPanel()->apply());
    const QString shown = window.reorderPanel()->messageLabel()->text();
    QVERIFY2(shown.contains(QStringLiteral("1000")), qPrintable(shown));
  }

  // Cancel: no preview, and the panel says so; a new preview afterwards works.
  void cancelDropsThePreview() {
    ps::gui::ReorderPanel panel;
    panel.setMethod(ps::ReorderMethod::spectral);
    QSignalSpy ready(&panel, &ps::gui::ReorderPanel::previewReady);
    panel.setMesh(grid(150));
    QVERIFY(panel.isBusy());
    panel.cancel();
    QTRY_VERIFY_WITH_TIMEOUT(!panel.isBusy(), 60000);
    QVERIFY(panel.result() == nullptr);
    QCOMPARE(panel.messageLabel()->text(), QStringLiteral("Cancelled."));
    QVERIFY(ready.isEmpty());
    panel.setMethod(ps::ReorderMethod::hilbert);
    QVERIFY2(ready.wait(60000), qPrintable(panel.messageLabel()->text() + QString::number(panel.isBusy())));
    QVERIFY(panel.result() != nullptr && panel.result()->options.method == ps::ReorderMethod::hilbert);
    // The diagrams are there: the current and the new one, and they differ.
    QVERIFY(!panel.currentDiagram()->pixmap(Qt::ReturnByValue).isNull());
    QVERIFY(panel.currentDiagram()->pixmap(Qt::ReturnByValue).toImage() != panel.newDiagram()->pixmap(Qt::ReturnByValue).toImage());
  }

  // A named state against a baseline: the panel alone at a fixed size, the box with a hole,
  // Hilbert order previewed (diagrams, metrics and their change); the message line, which
  // holds the time taken, is masked. The same panel with the bfs order previewed must fail.
  void namedStateMatchesTheBaseline() {
    using ps::gui::testing::differing_fraction;
    const QString path = QStringLiteral(POLYSTREAM_TEST_DATA "/gui/reorder-hole-hilbert.png");
    ps::gui::ReorderPanel panel;
    panel.setFixedSize(420, 720);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QSignalSpy ready(&panel, &ps::gui::ReorderPanel::previewReady);
    panel.setMethod(ps::ReorderMethod::hilbert);
    panel.setMesh(std::make_shared<ps::IndexedMesh>(load(teaching("teaching-hole.obj"))));
    QVERIFY(ready.wait(60000));
    const auto grab = [&panel] {
      QCoreApplication::processEvents();
      QImage image = panel.grab().toImage().convertToFormat(QImage::Format_RGB32);
      const QLabel* message = panel.messageLabel();
      QPainter(&image).fillRect(QRect(message->mapTo(&panel, QPoint(0, 0)), message->size()), Qt::magenta);
      return image;
    };
    const QImage image = grab();
    ps::gui::testing::save_for_inspection(image, QStringLiteral("reorder-baseline-actual.png"));
    const QImage baseline = ps::gui::testing::baseline_image(image, path);
    QVERIFY2(!baseline.isNull(), qPrintable(path));
    const double same = differing_fraction(image, baseline, ps::gui::testing::kPixelTolerance);
    QVERIFY2(same <= ps::gui::testing::kMaxDifferingWidgetFraction, qPrintable(QStringLiteral("%1 of the pixels differ").arg(same)));
    panel.setMethod(ps::ReorderMethod::breadth_first);
    QVERIFY(ready.wait(60000));
    const double wrong = differing_fraction(grab(), baseline, ps::gui::testing::kPixelTolerance);
    qInfo("the baseline state differs from it in %g of the pixels, bfs instead of hilbert in %g", same, wrong);
    QVERIFY2(wrong > 2 * ps::gui::testing::kMaxDifferingWidgetFraction, qPrintable(QStringLiteral("bfs changes only %1").arg(wrong)));
  }

  // The layout diagram is core's LayoutRaster of the mesh as stored, pixel for pixel.
  void diagramIsTheCoreRaster() {
    const ps::IndexedMesh mesh = load(teaching("teaching-torus.obj"));
    const QImage image = ps::gui::layout_diagram(mesh, QSize(64, 48));
    ps::LayoutOptions options;
    options.width = 64;
    options.height = 48;
    ps::LayoutRaster raster(options);
    ps::stream_indexed_mesh_as_stored(mesh, raster);
    const ps::RgbaImage expected = raster.image();
    QCOMPARE(image.size(), QSize(64, 48));
    for (std::uint32_t y = 0; y < 48; ++y)
      for (std::uint32_t x = 0; x < 64; ++x) {
        const ps::Rgba p = expected.at(x, y);
        QCOMPARE(image.pixel(int(x), int(y)), qRgba(p.r, p.g, p.b, p.a));
      }
  }

  // View, colouring, method, precision and geometry survive a new window.
  void settingsRoundTrip() {
    {
      ps::gui::MainWindow window;
      window.setInteractive(false);
      window.resize(1000, 700);
      window.show();
      QVERIFY(QTest::qWaitForWindowExposed(&window));
      window.setColouring(ps::gui::FaceColouring::order);
      window.reorderPanel()->setMethod(ps::ReorderMethod::morton);
      window.compressionPanel()->setPrecision(16, false);
      window.setView(ps::gui::InspectorView::reorder);
      window.saveSettings();
    }
    {
      ps::gui::MainWindow window;
      window.restoreSettings();
      QCOMPARE(window.currentView(), ps::gui::InspectorView::reorder);
      QCOMPARE(int(window.view()->colouring()), int(ps::gui::FaceColouring::order));
      QCOMPARE(int(window.reorderPanel()->options().method), int(ps::ReorderMethod::morton));
      QCOMPARE(window.compressionPanel()->bits(), 16u);
      QVERIFY(!window.compressionPanel()->lossless());
      QCOMPARE(window.size(), QSize(1000, 700));
      window.setView(ps::gui::InspectorView::compression);
      window.compressionPanel()->setPrecision(12, true);
      window.saveSettings();
    }
    ps::gui::MainWindow window;
    window.restoreSettings();
    QCOMPARE(window.currentView(), ps::gui::InspectorView::compression);
    QVERIFY(window.compressionPanel()->lossless());
    // A window that never restores starts in the mesh view (tests and --screenshot rely on it).
    ps::gui::MainWindow fresh;
    QCOMPARE(fresh.currentView(), ps::gui::InspectorView::mesh);
  }

  void commandLineScreenshotWaitsForThePreview() {
    const QString out = temp_.filePath(QStringLiteral("reorder.png"));
    QProcess gui;
    gui.start(QStringLiteral(POLYSTREAM_GUI_BINARY), {teaching("teaching-hole.obj"), QStringLiteral("--view"), QStringLiteral("reorder"),
                                                       QStringLiteral("--method"), QStringLiteral("spectral"), QStringLiteral("--screenshot"),
                                                       out, QStringLiteral("--size"), QStringLiteral("1100x760")});
    QVERIFY(gui.waitForFinished(60000));
    QVERIFY2(gui.exitCode() == 0, gui.readAllStandardError().constData());
    const QImage image(out);
    QCOMPARE(image.size(), QSize(1100, 760));
    // --apply: the picture after Apply (the second preview).
    gui.start(QStringLiteral(POLYSTREAM_GUI_BINARY), {teaching("teaching-hole.obj"), QStringLiteral("--view"), QStringLiteral("reorder"),
                                                       QStringLiteral("--method"), QStringLiteral("bfs"), QStringLiteral("--apply"),
                                                       QStringLiteral("--screenshot"), out});
    QVERIFY(gui.waitForFinished(60000));
    QVERIFY2(gui.exitCode() == 0, gui.readAllStandardError().constData());
    QCOMPARE(QImage(out).size(), QSize(1280, 800));
    gui.start(QStringLiteral(POLYSTREAM_GUI_BINARY), {teaching("teaching-hole.obj"), QStringLiteral("--view"), QStringLiteral("reorder"),
                                                       QStringLiteral("--method"), QStringLiteral("zigzag"), QStringLiteral("--screenshot"), out});
    QVERIFY(gui.waitForFinished(60000));
    QCOMPARE(gui.exitCode(), 1);
    const QString error = QString::fromUtf8(gui.readAllStandardError());
    QVERIFY2(error.contains(QStringLiteral("--method: expected one of compact, ")) && error.contains(QStringLiteral("\"zigzag\"")),
             qPrintable(error));
  }

 private:
  QTemporaryDir temp_;
};

QTEST_MAIN(ReorderViewTest)
#include "reorder_view_test.moc"
