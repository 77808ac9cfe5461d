// The traversal view under Xvfb (QtTest): the controller against an independent
// TraceRecorder and against `polystream trace --json`; the 3D view's face colours after every
// step (exactly the faces the steps so far added, written in place); the boundary, stack and
// gate overlays; jumps to the next label of a kind; the keyboard shortcuts; failures shown in
// the window; a named state rendered against a baseline image with a tolerance, in process
// and by `polystream-gui FILE --view traversal --coder C --step K --screenshot OUT.png`.
#include <QtTest>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QProcess>
#include <QSlider>
#include <QSpinBox>
#include <QTableView>
#include <QTemporaryDir>
#include <vtkCellArray.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <cctype>
#include <memory>
#include <set>

#include "core/connectivity/connectivity.h"
#include "core/io/io.h"
#include "core/trace/trace.h"
#include "widgets/bits_plot.h"
#include "widgets/main_window.h"
#include "widgets/mesh_view.h"
#include "widgets/trace_step_model.h"
#include "widgets/traversal_controller.h"
#include "widgets/traversal_panel.h"
#include "widgets/traversal_scene.h"
#include "tests/gui/gui_test_case.h"
#include "tests/gui/render_compare.h"

using ps::gui::Rgb;

using ps::gui::testing::differing_fraction;
using ps::gui::testing::save_for_inspection;
using ps::gui::testing::kMaxDifferingFraction;
using ps::gui::testing::kPixelTolerance;

namespace {

QString teaching(const char* name) { return QStringLiteral(POLYSTREAM_RESOURCES "/meshes/") + QLatin1String(name); }

std::shared_ptr<const ps::IndexedMesh> load(const char* name) {
  return std::make_shared<ps::IndexedMesh>(ps::load_mesh(teaching(name).toStdString()).mesh);
}

ps::TraceRecorder reference_trace(const ps::IndexedMesh& mesh, ps::ConnectivityCoder coder,
                                  ps::ConnectivityOptions::Focus focus = ps::ConnectivityOptions::Focus::zero_or_one_slot) {
  ps::ConnectivityOptions options;
  options.coder = coder;
  options.focus = focus;
  ps::TraceRecorder recorder;
  ps::encode_mesh(mesh, options, &recorder);
  return recorder;
}

bool wait_ready(ps::gui::TraversalController& controller) {
  QSignalSpy ready(&controller, &ps::gui::TraversalController::ready);
  QSignalSpy failed(&controller, &ps::gui::TraversalController::failed);
  return (controller.run() != nullptr && !controller.isBusy()) || (ready.wait(60000) && failed.isEmpty());
}

Rgb colour_of(vtkUnsignedCharArray* colours, vtkIdType f) {
  return Rgb{colours->GetValue(3 * f), colours->GetValue(3 * f + 1), colours->GetValue(3 * f + 2)};
}


// The named state of the baseline: the polygon tower, degree coder, 9 steps applied.
constexpr const char* kBaselineMesh = "teaching-polygons.obj";
constexpr std::size_t kBaselineStep = 9;
const QSize kBaselineWindow(960, 640);
// The baseline is the 3D view alone at this size (independent of the fonts that size the
// window's other widgets).
const QSize kBaselineView(520, 480);
QString baseline_path() { return QStringLiteral(POLYSTREAM_TEST_DATA "/gui/traversal-polygons-degree-9.png"); }

// Opens the baseline's mesh in a window of the baseline's size, traversal view, and returns
// where its 3D view is (the state is then at position 0).
QRect open_named_state(ps::gui::MainWindow& window) {
  window.setInteractive(false);
  window.resize(kBaselineWindow);
  window.show();
  if (!QTest::qWaitForWindowExposed(&window)) return {};
  window.setView(ps::gui::InspectorView::traversal);
  QSignalSpy shown(&window, &ps::gui::MainWindow::traversalShown);
  window.openFile(teaching(kBaselineMesh));
  if (!shown.wait(60000)) return {};
  return QRect(window.view()->mapTo(&window, QPoint(0, 0)), window.view()->size());
}

}  // namespace

class TraversalViewTest : public ps::gui::testing::GuiTestCase {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(useThrowawaySettings("traversal_view_test"));
  }

  void labelKinds() {
    QCOMPARE(ps::gui::label_kind("F4"), QStringLiteral("F"));
    QCOMPARE(ps::gui::label_kind("h12"), QStringLiteral("H"));
    QCOMPARE(ps::gui::label_kind("QG"), QStringLiteral("QG"));
    QCOMPARE(ps::gui::label_kind("S"), QStringLiteral("S"));
    QVERIFY(ps::gui::focus_from_name("breadth-first") == ps::ConnectivityOptions::Focus::breadth_first);
    QVERIFY(!ps::gui::focus_from_name("nearest"));
  }

  // Every coder, both directions, on every teaching mesh: the controller's states are the
  // recorder's (encoding: an independent encode; decoding: the decoder's own trace).
  void controllerStatesMatchTheRecorder_data() {
    QTest::addColumn<QString>("mesh");
    QTest::addColumn<int>("coder");
    QTest::addColumn<bool>("decode");
    for (const char* mesh : {"teaching-cube.obj", "teaching-hole.obj", "teaching-torus.obj", "teaching-polygons.obj"})
      for (const ps::ConnectivityCoder coder : ps::gui::traversal_coders())
        for (const bool decode : {false, true})
          QTest::addRow("%s %s %s", mesh, ps::connectivity_coder_name(coder).data(), decode ? "decode" : "encode")
              << QString::fromLatin1(mesh) << int(coder) << decode;
  }
  void controllerStatesMatchTheRecorder() {
    QFETCH(QString, mesh);
    QFETCH(int, coder);
    QFETCH(bool, decode);
    const auto input = load(mesh.toLatin1().constData());
    ps::gui::TraversalController controller;
    ps::gui::TraversalSettings settings;
    settings.coder = ps::ConnectivityCoder(coder);
    settings.direction = decode ? ps::TraceHeader::Direction::decode : ps::TraceHeader::Direction::encode;
    controller.setSettings(settings);
    QSignalSpy started(&controller, &ps::gui::TraversalController::started);
    controller.setMesh(input, mesh);
    QCOMPARE(started.count(), 1);
    QVERIFY(controller.isBusy());
    QVERIFY(wait_ready(controller));
    const ps::gui::TraversalRun* run = controller.run();
    QVERIFY(run != nullptr);
    QCOMPARE(run->mesh.get(), input.get());
    QCOMPARE(run->trace.header().direction, settings.direction);
    QCOMPARE(QString::fromStdString(run->trace.header().coder),
             QString::fromLatin1(ps::connectivity_coder_name(settings.coder).data()));

    ps::TraceRecorder reference;
    if (decode) {
      ps::ConnectivityOptions options;
      options.coder = settings.coder;
      options.keep_order = true;
      ps::decode_mesh(ps::encode_mesh(*input, options), "x", &reference);
    } else {
      reference = reference_trace(*input, settings.coder);
    }
    QCOMPARE(controller.stepCount(), reference.step_count());
    QVERIFY(controller.stepCount() > 0);
    QCOMPARE(controller.position(), std::size_t(0));
    // Every face is included by exactly one step: the per-face step index covers the mesh.
    for (std::size_t f = 0; f < input->face_count(); ++f) {
      QVERIFY(run->face_step[f] != ps::kNoTraceId);
      QCOMPARE(run->face_step[f], reference.step_of_face(std::uint32_t(f)));
    }
    for (std::size_t k = 0; k <= controller.stepCount(); ++k) {
      controller.setPosition(k);
      QCOMPARE(controller.position(), k);
      const ps::TraceState expected = reference.state_at(k);
      QCOMPARE(controller.state().active, expected.active);
      QCOMPARE(controller.state().stacked, expected.stacked);
      QCOMPARE(controller.state().gate_from, expected.gate_from);
      QCOMPARE(controller.state().processed_faces.size(), expected.processed_faces.size());
    }
    controller.setPosition(controller.stepCount() + 10);  // clamped
    QCOMPARE(controller.position(), controller.stepCount());
    QCOMPARE(controller.state().processed_faces.size(), input->face_count());
  }

  // The same numbers `polystream trace --json` prints: entry i is the state after i + 1 steps.
  void controllerMatchesTraceJson_data() {
    QTest::addColumn<QString>("mesh");
    QTest::addColumn<QString>("coder");
    for (const char* mesh : {"teaching-hole.obj", "teaching-torus.obj", "teaching-polygons.obj"})
      for (const char* coder : {"degree", "facefixer", "edgebreaker"})
        QTest::addRow("%s %s", mesh, coder) << QString::fromLatin1(mesh) << QString::fromLatin1(coder);
  }
  void controllerMatchesTraceJson() {
    QFETCH(QString, mesh);
    QFETCH(QString, coder);
    QProcess cli;
    cli.start(QStringLiteral(POLYSTREAM_CLI_BINARY),
              {QStringLiteral("trace"), teaching(mesh.toLatin1().constData()), QStringLiteral("--coder"), coder, QStringLiteral("--json")});
    QVERIFY(cli.waitForFinished(60000));
    QCOMPARE(cli.exitCode(), 0);
    const QJsonArray steps = QJsonDocument::fromJson(cli.readAllStandardOutput()).array();
    QVERIFY(!steps.isEmpty());

    ps::gui::TraversalController controller;
    ps::gui::TraversalSettings settings;
    settings.coder = *ps::connectivity_coder_from_name(coder.toStdString());
    controller.setSettings(settings);
    controller.setMesh(load(mesh.toLatin1().constData()), mesh);
    QVERIFY(wait_ready(controller));
    QCOMPARE(controller.stepCount(), std::size_t(steps.size()));
    for (int i = 0; i < steps.size(); ++i) {
      const QJsonObject step = steps[i].toObject();
      controller.setPosition(std::size_t(i) + 1);
      QCOMPARE(step[QStringLiteral("step")].toInt(), i);
      QCOMPARE(QString::fromUtf8(controller.run()->trace.label_at(std::size_t(i)).data()),
               step[QStringLiteral("label")].toString());
      QCOMPARE(qint64(controller.state().active.size()), qint64(step[QStringLiteral("boundary_length")].toInt()));
      QCOMPARE(qint64(controller.state().stacked.size()), qint64(step[QStringLiteral("stack_depth")].toInt()));
      QCOMPARE(controller.state().bits, step[QStringLiteral("bits")].toDouble());
    }
  }

  // Stepping colours exactly the faces the steps so far added, in the view's own colour
  // array (in place: the same poly data, cells and array), and draws the boundaries.
  void steppingColoursTheFacesAddedSoFar() {
    ps::gui::MainWindow window;
    window.setInteractive(false);
    window.resize(900, 600);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.setView(ps::gui::InspectorView::traversal);
    QSignalSpy shown(&window, &ps::gui::MainWindow::traversalShown);
    const auto mesh = load("teaching-hole.obj");
    window.showMesh(mesh, QStringLiteral("hole"));
    QVERIFY(shown.wait(60000));
    ps::gui::TraversalController* controller = window.traversal();
    const ps::TraceRecorder reference = reference_trace(*mesh, ps::ConnectivityCoder::degree);
    QCOMPARE(controller->stepCount(), reference.step_count());

    vtkPolyData* polydata = window.view()->polyData();
    vtkCellArray* cells = polydata->GetPolys();
    vtkUnsignedCharArray* colours = ps::gui::face_colours(polydata);
    ps::gui::TraversalScene* scene = window.traversalScene();
    for (std::size_t k = 0; k <= controller->stepCount(); ++k) {
      controller->setPosition(k);
      std::set<vtkIdType> added, current;
      for (std::size_t i = 0; i < k; ++i)
        for (const std::uint32_t f : reference.step_at(i).faces) (i + 1 == k ? current : added).insert(f);
      for (vtkIdType f = 0; f < vtkIdType(mesh->face_count()); ++f) {
        const Rgb expected = current.count(f) ? ps::gui::kCurrentColour
                             : added.count(f) ? ps::gui::kProcessedColour
                                              : ps::gui::kUnprocessedColour;
        if (colour_of(colours, f) != expected)
          QFAIL(qPrintable(QStringLiteral("position %1: face %2 has the wrong colour").arg(k).arg(f)));
      }
      // The active loop is one closed polyline over the boundary's vertices.
      const ps::TraceState state = reference.state_at(k);
      vtkPolyData* active = scene->activeBoundary();
      QCOMPARE(active->GetNumberOfLines(), vtkIdType(state.active.size() > 1 ? 1 : 0));
      if (state.active.size() > 1)
        QCOMPARE(active->GetLines()->GetNumberOfConnectivityIds(), vtkIdType(state.active.size() + 1));
      std::size_t stacked_lines = 0;
      for (const auto& boundary : state.stacked) stacked_lines += boundary.size() > 1 ? 1 : 0;
      QCOMPARE(scene->stackedBoundaries()->GetNumberOfLines(), vtkIdType(stacked_lines));
      // Free vertices: on no processed face and no boundary.
      std::set<std::uint32_t> reached(state.active.begin(), state.active.end());
      for (const auto& boundary : state.stacked) reached.insert(boundary.begin(), boundary.end());
      for (std::size_t i = 0; i < k; ++i)
        for (const std::uint32_t f : reference.step_at(i).faces)
          for (const auto v : mesh->face(f)) reached.insert(v);
      QCOMPARE(scene->freeVertices()->GetNumberOfVerts(), vtkIdType(mesh->vertex_count() - reached.size()));
      // The arrow starts at the focus vertex the next step names; it has one when that step
      // chooses a face (F, H), and then the widened focus is drawn too.
      if (k < reference.step_count()) {
        const ps::TraceStep next = reference.step_at(k);
        const bool face = next.label[0] == 'F' || next.label[0] == 'H' || next.label[0] == 'f' || next.label[0] == 'h';
        QCOMPARE(scene->gate()->GetNumberOfLines(), vtkIdType(face ? 1 : 0));
        if (face) {
          vtkIdType n = 0;
          const vtkIdType* ids = nullptr;
          scene->gate()->GetLines()->InitTraversal();
          QVERIFY(scene->gate()->GetLines()->GetNextCell(n, ids));
          QCOMPARE(n, vtkIdType(2));
          QCOMPARE(ids[0], vtkIdType(next.gate_from));
          QCOMPARE(scene->focusWidth()->GetLines()->GetNumberOfConnectivityIds(), vtkIdType(next.values[2]));
        }
      } else {
        QCOMPARE(scene->gate()->GetNumberOfLines(), vtkIdType(0));
      }
    }
    QCOMPARE(window.view()->polyData(), polydata);
    QCOMPARE(polydata->GetPolys(), cells);
    QCOMPARE(ps::gui::face_colours(polydata), colours);

    // The panel follows: slider, spin box, the current symbol selected, the state in words.
    ps::gui::TraversalPanel* panel = window.traversalPanel();
    controller->setPosition(5);
    QCOMPARE(panel->slider()->value(), 5);
    QCOMPARE(panel->stepBox()->value(), 5);
    QCOMPARE(panel->symbols()->currentIndex().row(), 4);
    QCOMPARE(panel->symbolModel()->rowCount(), int(reference.step_count()));
    QCOMPARE(panel->symbolModel()->text(4, ps::gui::TraceStepModel::label),
             QString::fromUtf8(reference.label_at(4).data()));
    QVERIFY2(panel->stateLabel()->text().contains(QStringLiteral("Active boundary: %1").arg(reference.state_at(5).active.size())),
             qPrintable(panel->stateLabel()->text()));
    QCOMPARE(panel->plot()->totalBits().back(), reference.step_at(reference.step_count() - 1).bits);
    panel->stepBox()->setValue(12);
    QCOMPARE(controller->position(), std::size_t(12));
    panel->slider()->setValue(3);
    QCOMPARE(controller->position(), std::size_t(3));

    // Text on a small mesh: a label per processed face, slot counts on the boundary vertices.
    controller->setPosition(20);
    const auto texts = scene->texts();
    std::size_t labels = 0, counts = 0;
    for (const auto& [text, anchor] : texts) (std::isdigit(static_cast<unsigned char>(text[0])) ? counts : labels) += 1;
    QCOMPARE(labels, controller->state().processed_faces.size());
    QVERIFY(counts > 0);

    // Leaving the view restores the mesh colouring and hides the overlays' text.
    window.setView(ps::gui::InspectorView::mesh);
    QCOMPARE(window.view()->colouring(), ps::gui::FaceColouring::degree);
    QVERIFY(colour_of(colours, 0) != ps::gui::kProcessedColour);
  }

  void jumpsToTheNextLabelOfAKind() {
    // Face Fixer on the torus: one handle (an M) and splits (#E = #S - #M + 1 >= 1).
    const auto torus = load("teaching-torus.obj");
    ps::gui::TraversalController controller;
    ps::gui::TraversalSettings settings;
    settings.coder = ps::ConnectivityCoder::face_fixer;
    controller.setSettings(settings);
    controller.setMesh(torus, QStringLiteral("torus"));
    QVERIFY(wait_ready(controller));
    QVERIFY(controller.labelKinds().contains(QStringLiteral("S")));
    QCOMPARE(controller.labelCount(QStringLiteral("M")), std::size_t(1));
    const ps::TraceRecorder& trace = controller.run()->trace;
    std::size_t splits = 0, from = 0;
    while (controller.jumpToNext(QStringLiteral("S"))) {
      const std::size_t k = controller.position();
      QCOMPARE(trace.label_at(k - 1), std::string_view("S"));
      for (std::size_t i = from; i + 1 < k; ++i) QVERIFY(trace.label_at(i) != std::string_view("S"));
      from = k;
      ++splits;
    }
    QCOMPARE(splits, controller.labelCount(QStringLiteral("S")));
    const std::size_t end = controller.position();
    QVERIFY(!controller.jumpToNext(QStringLiteral("S")));  // none left: no move
    QCOMPARE(controller.position(), end);
    controller.last();
    QVERIFY(controller.jumpToPrevious(QStringLiteral("M")));
    QCOMPARE(trace.label_at(controller.position() - 1), std::string_view("M"));
    QVERIFY(!controller.jumpToNext(QStringLiteral("XYZ")));
  }

  void keyboardShortcutsDriveTheWindow() {
    ps::gui::MainWindow window;
    window.setInteractive(false);
    window.resize(900, 600);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    ps::gui::TraversalSettings settings;
    settings.coder = ps::ConnectivityCoder::face_fixer;
    window.traversal()->setSettings(settings);
    window.setView(ps::gui::InspectorView::traversal);
    QSignalSpy shown(&window, &ps::gui::MainWindow::traversalShown);
    window.showMesh(load("teaching-torus.obj"), QStringLiteral("torus"));
    QVERIFY(shown.wait(60000));
    ps::gui::TraversalController* controller = window.traversal();
    window.activateWindow();
    window.view()->setFocus();
    QVERIFY(QTest::qWaitForWindowActive(&window));
    QWidget* target = window.view();
    QTest::keyClick(target, Qt::Key_Right);
    QTest::keyClick(target, Qt::Key_Right);
    QCOMPARE(controller->position(), std::size_t(2));
    QTest::keyClick(target, Qt::Key_Left);
    QCOMPARE(controller->position(), std::size_t(1));
    QTest::keyClick(target, Qt::Key_End);
    QCOMPARE(controller->position(), controller->stepCount());
    QTest::keyClick(target, Qt::Key_Home);
    QCOMPARE(controller->position(), std::size_t(0));
    QTest::keyClick(target, Qt::Key_N);
    QCOMPARE(controller->run()->trace.label_at(controller->position() - 1), std::string_view("S"));
    QTest::keyClick(target, Qt::Key_M);
    QCOMPARE(controller->run()->trace.label_at(controller->position() - 1), std::string_view("M"));
    // Space plays (fast), Space pauses.
    controller->first();
    window.traversalPanel()->findChild<QDoubleSpinBox*>()->setValue(500);
    QTest::keyClick(target, Qt::Key_Space);
    QVERIFY(controller->isPlaying());
    QTRY_VERIFY_WITH_TIMEOUT(controller->position() > 3, 10000);
    QTest::keyClick(target, Qt::Key_Space);
    QVERIFY(!controller->isPlaying());
    const std::size_t paused = controller->position();
    QTest::qWait(100);
    QCOMPARE(controller->position(), paused);
    // Playing runs to the end and stops there.
    controller->setSpeed(100000);
    controller->setPlaying(true);
    QTRY_VERIFY_WITH_TIMEOUT(!controller->isPlaying(), 10000);
    QCOMPARE(controller->position(), controller->stepCount());

    // Changing the coder in the combo re-runs.
    QComboBox* coders = window.traversalPanel()->coderBox();
    coders->setCurrentIndex(coders->findData(int(ps::ConnectivityCoder::edgebreaker)));
    emit coders->activated(coders->currentIndex());
    QVERIFY(shown.wait(60000));
    QCOMPARE(controller->run()->settings.coder, ps::ConnectivityCoder::edgebreaker);
    QCOMPARE(controller->position(), std::size_t(0));
    // In the mesh view the traversal keys do nothing.
    window.setView(ps::gui::InspectorView::mesh);
    QTest::keyClick(target, Qt::Key_Right);
    QCOMPARE(controller->position(), std::size_t(0));
  }

  // A decode that fails (a truncated stream) is shown in the window; the window stays usable.
  void failedDecodeIsShownInTheWindow() {
    ps::gui::MainWindow window;
    window.setInteractive(false);
    window.resize(900, 600);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.setView(ps::gui::InspectorView::traversal);
    QSignalSpy shown(&window, &ps::gui::MainWindow::traversalShown);
    QSignalSpy failed(&window, &ps::gui::MainWindow::traversalFailed);
    const auto mesh = load("teaching-polygons.obj");
    window.showMesh(mesh, QStringLiteral("tower"));
    QVERIFY(shown.wait(60000));

    ps::ConnectivityOptions options;
    auto coded = std::make_shared<ps::CodedMesh>(ps::encode_mesh(*mesh, options));
    coded->connectivity.resize(3);
    window.traversal()->decodeCoded(coded, QStringLiteral("broken.psc"));
    QVERIFY(failed.wait(60000));
    const QString message = failed.front().front().toString();
    QVERIFY2(message.startsWith(QStringLiteral("broken.psc")), qPrintable(message));
    QLabel* label = window.traversalPanel()->messageLabel();
    QVERIFY(label->isVisible());
    QCOMPARE(label->text(), message);
    QVERIFY(window.traversal()->run() == nullptr);
    QVERIFY(!window.traversalScene()->hasRun());

    // The intact stream decodes, and its mesh (the decoder's) is shown.
    window.traversal()->decodeCoded(std::make_shared<ps::CodedMesh>(ps::encode_mesh(*mesh, options)), QStringLiteral("good.psc"));
    QVERIFY(shown.wait(60000));
    QVERIFY(!label->isVisible());
    QCOMPARE(window.traversal()->run()->trace.header().direction, ps::TraceHeader::Direction::decode);
    QCOMPARE(window.view()->mesh(), window.traversal()->run()->mesh.get());
    QCOMPARE(window.view()->mesh()->face_count(), mesh->face_count());

    // A file that cannot be read leaves the view as it was and says why.
    QSignalSpy load_failed(&window, &ps::gui::MainWindow::loadFailed);
    window.openFile(QStringLiteral(POLYSTREAM_TEST_DATA "/no-such-file.obj"));
    QVERIFY(load_failed.wait(10000));
    QVERIFY(window.traversal()->run() != nullptr);
  }

  // A compressed file opens as a mesh; the decoding direction replays the file's own stream
  // (the trace is the decoder's on those bytes); a damaged file is a load error naming it.
  void compressedFilesReplayTheirOwnStream() {
    const auto mesh = load("teaching-torus.obj");
    ps::ConnectivityOptions options;
    options.coder = ps::ConnectivityCoder::edgebreaker;
    const std::vector<std::uint8_t> bytes = ps::write_coded_mesh(ps::encode_mesh(*mesh, options));
    QTemporaryDir dir;
    const QString good = dir.filePath(QStringLiteral("torus.psc"));
    QFile file(good);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(reinterpret_cast<const char*>(bytes.data()), qint64(bytes.size()));
    file.close();

    ps::gui::MainWindow window;
    window.setInteractive(false);
    window.resize(900, 600);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    ps::gui::TraversalSettings settings;
    settings.coder = ps::ConnectivityCoder::edgebreaker;
    settings.direction = ps::TraceHeader::Direction::decode;
    window.traversal()->setSettings(settings);
    window.setView(ps::gui::InspectorView::traversal);
    QSignalSpy shown(&window, &ps::gui::MainWindow::traversalShown);
    window.openFile(good);
    QVERIFY(shown.wait(60000));
    const ps::gui::TraversalRun* run = window.traversal()->run();
    QCOMPARE(run->mesh.get(), window.view()->mesh());  // the file's mesh, not a second decode
    QCOMPARE(run->mesh->face_count(), mesh->face_count());
    QCOMPARE(run->trace.header().direction, ps::TraceHeader::Direction::decode);
    QCOMPARE(run->coded_bytes, std::uint64_t(ps::read_coded_mesh(bytes).connectivity.size()));
    ps::TraceRecorder reference;
    ps::decode_mesh(ps::read_coded_mesh(bytes), "x", &reference);
    QCOMPARE(window.traversal()->stepCount(), reference.step_count());
    window.traversal()->last();
    QCOMPARE(window.traversal()->state().processed_faces.size(), mesh->face_count());

    // Truncated: the loader's error names the file; the window keeps what it showed.
    const QString bad = dir.filePath(QStringLiteral("bad.psc"));
    QFile broken(bad);
    QVERIFY(broken.open(QIODevice::WriteOnly));
    broken.write(reinterpret_cast<const char*>(bytes.data()), qint64(bytes.size() / 2));
    broken.close();
    QSignalSpy failed(&window, &ps::gui::MainWindow::loadFailed);
    window.openFile(bad);
    QVERIFY(failed.wait(10000));
    const QString message = failed.front().at(1).toString();
    QVERIFY2(message.startsWith(bad + QStringLiteral(": ")), qPrintable(message));
    QCOMPARE(window.traversal()->run(), run);
  }

  void cancelStopsARun() {
    ps::gui::TraversalController controller;
    QSignalSpy cancelled(&controller, &ps::gui::TraversalController::cancelled);
    QSignalSpy ready(&controller, &ps::gui::TraversalController::ready);
    controller.setMesh(load("teaching-hole.obj"), QStringLiteral("hole"));
    controller.cancel();
    QVERIFY(cancelled.wait(60000));
    QCOMPARE(ready.count(), 0);
    QVERIFY(controller.run() == nullptr);
    QVERIFY(!controller.isBusy());
    // A new mesh while running supersedes the old run: only the new one is reported.
    controller.setMesh(load("teaching-hole.obj"), QStringLiteral("hole"));
    const auto cube = load("teaching-cube.obj");
    controller.setMesh(cube, QStringLiteral("cube"));
    QVERIFY(ready.wait(60000));
    QTest::qWait(50);
    QCOMPARE(ready.count(), 1);
    QCOMPARE(controller.run()->mesh.get(), cube.get());
  }

  // A named state against the baseline image (tests/data/gui), with a tolerance; the same
  // state with one face coloured wrongly must NOT match it, so the comparison can fail.
  void namedStateMatchesTheBaseline() {
    ps::gui::MainWindow window;
    QVERIFY(!open_named_state(window).isEmpty());
    window.traversal()->setPosition(kBaselineStep);
    ps::gui::MeshView* view = window.view();
    view->setFixedSize(kBaselineView);
    QTRY_COMPARE(view->size(), kBaselineView);
    view->resetCamera();  // the framing follows the view's size
    const auto render = [view] { return view->renderImage().convertToFormat(QImage::Format_RGB32); };
    const QImage image = render();
    QCOMPARE(image.size(), kBaselineView * view->devicePixelRatioF());
    save_for_inspection(image, QStringLiteral("traversal-baseline-actual.png"));
    if (qEnvironmentVariableIsSet("POLYSTREAM_UPDATE_BASELINES")) QVERIFY(image.save(baseline_path()));
    const QImage baseline(baseline_path());
    QVERIFY2(!baseline.isNull(), qPrintable(baseline_path()));
    const double same = differing_fraction(image.convertToFormat(QImage::Format_RGB32), baseline.convertToFormat(QImage::Format_RGB32),
                                           kPixelTolerance);
    QVERIFY2(same <= kMaxDifferingFraction, qPrintable(QStringLiteral("%1 of the pixels differ").arg(same)));

    // One processed face coloured as unprocessed must fail the comparison (the most visible
    // of them: some are seen edge-on or from behind).
    vtkUnsignedCharArray* colours = ps::gui::face_colours(window.view()->polyData());
    double worst = 0;
    for (const std::uint32_t face : window.traversal()->state().processed_faces) {
      const Rgb kept = colour_of(colours, face);
      for (int c = 0; c < 3; ++c) colours->SetValue(3 * vtkIdType(face) + c, ps::gui::kUnprocessedColour[c]);
      colours->Modified();
      const QImage wrong = render();
      worst = std::max(worst, differing_fraction(wrong, baseline.convertToFormat(QImage::Format_RGB32), kPixelTolerance));
      for (int c = 0; c < 3; ++c) colours->SetValue(3 * vtkIdType(face) + c, kept[c]);
      colours->Modified();
    }
    qInfo("the baseline state differs from it in %g of the pixels, with one face wrong in %g", same, worst);
    QVERIFY2(worst > 2 * kMaxDifferingFraction, qPrintable(QStringLiteral("a wrongly coloured face changes only %1 of the pixels").arg(worst)));
  }

  // The same state from the command line: its window's 3D view as the same window shows it
  // in process.
  void commandLineRendersTheNamedState() {
    ps::gui::MainWindow window;
    const QRect view_rect = open_named_state(window);
    QVERIFY(!view_rect.isEmpty());
    window.traversal()->setPosition(kBaselineStep);
    const QImage expected = window.screenshot().copy(view_rect).convertToFormat(QImage::Format_RGB32);

    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("traversal.png"));
    QProcess gui;
    gui.start(QStringLiteral(POLYSTREAM_GUI_BINARY),
              {teaching(kBaselineMesh), QStringLiteral("--view"), QStringLiteral("traversal"), QStringLiteral("--coder"),
               QStringLiteral("degree"), QStringLiteral("--step"), QString::number(kBaselineStep), QStringLiteral("--screenshot"), out,
               QStringLiteral("--size"), QStringLiteral("%1x%2").arg(kBaselineWindow.width()).arg(kBaselineWindow.height())});
    QVERIFY(gui.waitForFinished(60000));
    QVERIFY2(gui.exitStatus() == QProcess::NormalExit && gui.exitCode() == 0, gui.readAllStandardError().constData());
    const QImage image(out);
    QCOMPARE(image.size(), kBaselineWindow);
    save_for_inspection(image, QStringLiteral("traversal-command-line.png"));
    const double same = differing_fraction(image.copy(view_rect).convertToFormat(QImage::Format_RGB32), expected, kPixelTolerance);
    QVERIFY2(same <= kMaxDifferingFraction, qPrintable(QStringLiteral("%1 of the pixels differ").arg(same)));

    // A step beyond the trace, an unknown coder: exit 1 with a message.
    gui.start(QStringLiteral(POLYSTREAM_GUI_BINARY), {teaching("teaching-cube.obj"), QStringLiteral("--view"), QStringLiteral("traversal"),
                                                       QStringLiteral("--step"), QStringLiteral("100000"), QStringLiteral("--screenshot"), out});
    QVERIFY(gui.waitForFinished(60000));
    QCOMPARE(gui.exitCode(), 1);
    const QString error = QString::fromUtf8(gui.readAllStandardError());
    QVERIFY2(error.contains(QStringLiteral("--step 100000: the traversal has ")), qPrintable(error));
    gui.start(QStringLiteral(POLYSTREAM_GUI_BINARY), {teaching("teaching-cube.obj"), QStringLiteral("--coder"), QStringLiteral("huffman"),
                                                       QStringLiteral("--screenshot"), out});
    QVERIFY(gui.waitForFinished(60000));
    QCOMPARE(gui.exitCode(), 1);
    QVERIFY(QString::fromUtf8(gui.readAllStandardError()).contains(QStringLiteral("--coder")));
  }

 private:
};

QTEST_MAIN(TraversalViewTest)
#include "traversal_view_test.moc"
