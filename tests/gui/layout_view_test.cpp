// The layout view under Xvfb (QtTest): the metrics table against `polystream metrics --json`;
// picking a face in 3D marks its column and rows in the diagram, through a locator built once;
// hovering a column highlights its faces in 3D (in place, restored exactly); zooming re-renders
// exactly the LayoutRaster of the new range; the vertex span and vertex order colourings on
// hand-made meshes; a named layout state against a baseline image with a tolerance, in
// process and by `polystream-gui FILE --view layout --faces B:E --vertices B:E --screenshot`.
#include <QtTest>

#include <QCursor>
#include <QDockWidget>
#include <QGuiApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QProgressBar>
#include <QScreen>
#include <QTableWidget>
#include <QTemporaryDir>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <memory>

#include "core/io/io.h"
#include "core/stream/stream.h"
#include "widgets/face_colouring.h"
#include "widgets/layout_controller.h"
#include "widgets/layout_diagram.h"
#include "widgets/layout_inspector.h"
#include "widgets/layout_measure.h"
#include "widgets/layout_panel.h"
#include "widgets/layout_render_job.h"
#include "widgets/layout_scene.h"
#include "widgets/main_window.h"
#include "widgets/mesh_polydata.h"
#include "widgets/mesh_view.h"
#include "widgets/metrics_job.h"
#include "widgets/metrics_panel.h"
#include "widgets/width_plot.h"
#include "tests/gui/gui_test_case.h"
#include "tests/gui/render_compare.h"

using ps::gui::FaceSpan;
using ps::gui::LayoutRange;
using ps::gui::Rgb;

using ps::gui::testing::differing_fraction;
using ps::gui::testing::save_for_inspection;
using ps::gui::testing::kMaxDifferingFraction;
using ps::gui::testing::kPixelTolerance;

namespace {

QString teaching(const char* name) { return QStringLiteral(POLYSTREAM_RESOURCES "/meshes/") + QLatin1String(name); }

std::shared_ptr<const ps::IndexedMesh> load(const QString& path) {
  return std::make_shared<ps::IndexedMesh>(ps::load_mesh(path.toStdString()).mesh);
}

// An nx x ny grid of quads, vertices row by row, faces row by row.
std::shared_ptr<const ps::IndexedMesh> grid(std::uint32_t nx, std::uint32_t ny) {
  auto mesh = std::make_shared<ps::IndexedMesh>();
  for (std::uint32_t y = 0; y <= ny; ++y)
    for (std::uint32_t x = 0; x <= nx; ++x) mesh->positions.push_back({double(x), double(y), 0.0});
  for (std::uint32_t y = 0; y < ny; ++y)
    for (std::uint32_t x = 0; x < nx; ++x) {
      const std::uint32_t v = y * (nx + 1) + x;
      const std::uint32_t quad[] = {v, v + 1, v + nx + 2, v + nx + 1};
      mesh->add_face(quad);
    }
  return mesh;
}

Rgb colour_of(vtkUnsignedCharArray* colours, std::uint64_t f) {
  return Rgb{colours->GetValue(vtkIdType(3 * f)), colours->GetValue(vtkIdType(3 * f + 1)), colours->GetValue(vtkIdType(3 * f + 2))};
}

// The ramp colour a face with ramp position t gets (the colourings quantise to 256 entries).
Rgb ramp_colour(double t) { return ps::gui::order_ramp(std::lround(t * 255) / 255.0); }

// What core/stream draws for `range` at `size`, independently of the GUI's job.
QImage raster(const ps::IndexedMesh& mesh, const LayoutRange& range, QSize size) {
  ps::LayoutOptions options;
  options.width = std::uint32_t(size.width());
  options.height = std::uint32_t(size.height());
  options.face_begin = range.face_begin;
  options.face_end = range.face_end;
  options.vertex_begin = range.vertex_begin;
  options.vertex_end = range.vertex_end;
  ps::LayoutRaster raster(options);
  ps::stream_indexed_mesh_as_stored(mesh, raster);
  return ps::gui::to_qimage(raster.image());
}

bool wait_current(ps::gui::LayoutController& controller) {
  if (controller.isCurrent()) return true;
  QSignalSpy changed(&controller, &ps::gui::LayoutController::imageChanged);
  for (int i = 0; i < 200 && !controller.isCurrent(); ++i) changed.wait(300);
  return controller.isCurrent();
}


// The named state of the baseline: the torus, faces 10:30, vertices 5:35, face 20 selected,
// the diagram's plot (the raster and the marks: no text, so no fonts) at a fixed size.
constexpr const char* kBaselineMesh = "teaching-torus.obj";
const LayoutRange kBaselineRange{10, 30, 5, 35};
constexpr std::uint64_t kBaselineFace = 20;
const QSize kBaselineWindow(1100, 720);
const QSize kBaselineDiagram(420, 320);
QString baseline_path() { return QStringLiteral(POLYSTREAM_TEST_DATA "/gui/layout-torus-10-30.png"); }

// A window in the layout view showing `path`, its layout diagram drawn (and measured).
bool open_layout(ps::gui::MainWindow& window, const QString& path, QSize size = QSize(1100, 720)) {
  window.setInteractive(false);
  window.resize(size);
  // The X server's pointer off the window's way: a window shown under it gets pointer events
  // whenever the server sends them, and the diagram's leave event clears a requested hover
  // (seen once, on a loaded machine, as a hover of (0, 0) in commandLineSelectsAFace).
  QCursor::setPos(QGuiApplication::primaryScreen()->geometry().bottomRight());
  window.show();
  if (!QTest::qWaitForWindowExposed(&window)) return false;
  window.setView(ps::gui::InspectorView::layout);
  QSignalSpy shown(window.layout(), &ps::gui::LayoutInspector::shown);
  window.openFile(path);
  return shown.wait(60000) || window.layout()->isComplete();
}

QImage plot_of(ps::gui::LayoutDiagram* diagram) { return diagram->grab(diagram->plotRect()).toImage().convertToFormat(QImage::Format_RGB32); }

}  // namespace

class LayoutViewTest : public ps::gui::testing::GuiTestCase {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(useThrowawaySettings("layout_view_test"));
  }

  void pixelRangesAreTheRastersRule() {
    for (const std::uint64_t n : {1u, 2u, 3u, 7u, 100u, 1001u})
      for (const std::uint32_t pixels : {1u, 2u, 5u, 64u, 333u}) {
        std::vector<int> seen(n, 0);
        for (std::uint32_t x = 0; x < pixels; ++x) {
          const auto [first, last] = ps::gui::layout_elements_in_pixel(7, n, pixels, x);
          for (std::uint64_t e = first; e < last; ++e) {
            QCOMPARE(ps::gui::layout_pixel_of(e, 7, n, pixels), x);
            ++seen[e - 7];
          }
        }
        for (const int count : seen) QCOMPARE(count, 1);
      }
  }

  // The table holds exactly what `polystream metrics --json` prints, key by key, and the plot
  // the width series.
  void metricsTableMatchesTheCli_data() {
    QTest::addColumn<QString>("path");
    for (const char* mesh : {"teaching-hole.obj", "teaching-torus.obj", "teaching-polygons.obj", "sample.obj"})
      QTest::addRow("%s", mesh) << teaching(mesh);
  }
  void metricsTableMatchesTheCli() {
    QFETCH(QString, path);
    QProcess cli;
    cli.start(QStringLiteral(POLYSTREAM_CLI_BINARY), {QStringLiteral("metrics"), path, QStringLiteral("--json")});
    QVERIFY(cli.waitForFinished(60000));
    QCOMPARE(cli.exitCode(), 0);
    const QJsonObject json = QJsonDocument::fromJson(cli.readAllStandardOutput()).object();
    QVERIFY(json.contains(QStringLiteral("width")));

    ps::gui::MainWindow window;
    QVERIFY(open_layout(window, path));
    QTableWidget* table = window.layout()->panel()->metrics()->table();
    // Per key: the text shown and the exact value behind it.
    QHash<QString, QString> shown;
    QHash<QString, QVariant> exact;
    QHash<QString, QString> tooltip;
    for (int row = 0; row < table->rowCount(); ++row) {
      const QString key = table->item(row, 0)->data(Qt::UserRole).toString();
      shown.insert(key, table->item(row, 1)->text());
      exact.insert(key, table->item(row, 1)->data(ps::gui::kExactValueRole));
      tooltip.insert(key, table->item(row, 1)->toolTip());
    }
    const QLocale english(QLocale::English);
    int compared = 0;
    for (auto it = json.begin(); it != json.end(); ++it) {
      const QString key = it.key();
      if (key == QLatin1String("file") || key == QLatin1String("width_series")) continue;
      if (key == QLatin1String("lifetime_histogram")) {
        const QJsonArray buckets = it.value().toArray();
        for (int k = 0; k < buckets.size(); ++k) {
          const QString bucket = QStringLiteral("lifetime_histogram[%1]").arg(k);
          QVERIFY2(shown.contains(bucket), qPrintable(bucket));
          QCOMPARE(exact[bucket].toULongLong(), qulonglong(buckets[k].toDouble()));
          QCOMPARE(shown[bucket], english.toString(qulonglong(buckets[k].toDouble())));
          ++compared;
        }
        QVERIFY(!shown.contains(QStringLiteral("lifetime_histogram[%1]").arg(buckets.size())));
        continue;
      }
      QVERIFY2(shown.contains(key), qPrintable(key));
      const QString text = shown[key];
      if (it.value().isBool()) {
        QCOMPARE(text, it.value().toBool() ? QStringLiteral("true") : QStringLiteral("false"));
        QCOMPARE(exact[key].toBool(), it.value().toBool());
      } else if (it.value().isString()) {
        QCOMPARE(text, it.value().toString());
      } else {
        const double value = it.value().toDouble();
        QCOMPARE(exact[key].toDouble(), value);  // exact, whatever the text rounds to
        if (key.endsWith(QLatin1String("_avg"))) {
          QCOMPARE(text, english.toString(value, 'f', 1));  // averages: one decimal
          QCOMPARE(tooltip[key].toDouble(), value);  // and the exact value in the tooltip
        } else {
          QCOMPARE(exact[key].userType(), int(QMetaType::ULongLong));  // counts stay integers
          QCOMPARE(text, english.toString(qulonglong(value)));
        }
      }
      ++compared;
    }
    QCOMPARE(compared, table->rowCount());
    const QJsonArray series = json[QStringLiteral("width_series")].toArray();
    const std::vector<ps::WidthSample>& plotted = window.layout()->panel()->metrics()->plot()->series();
    QCOMPARE(qsizetype(plotted.size()), qsizetype(series.size()));
    for (int i = 0; i < series.size(); ++i) {
      const QJsonObject sample = series[i].toObject();
      QCOMPARE(qint64(plotted[std::size_t(i)].first_face), qint64(sample[QStringLiteral("first_face")].toDouble()));
      QCOMPARE(qint64(plotted[std::size_t(i)].faces), qint64(sample[QStringLiteral("faces")].toDouble()));
      QCOMPARE(qint64(plotted[std::size_t(i)].width_max), qint64(sample[QStringLiteral("width")].toDouble()));
      QCOMPARE(qint64(plotted[std::size_t(i)].front_span_max), qint64(sample[QStringLiteral("front_span")].toDouble()));
    }
  }

  // The metrics pass shows its progress and stops on Cancel without a result.
  void metricsCancelStopsThePass() {
    ps::gui::MetricsJob job;
    QSignalSpy finished(&job, &ps::gui::MetricsJob::finished);
    QSignalSpy cancelled(&job, &ps::gui::MetricsJob::cancelled);
    QSignalSpy progress(&job, &ps::gui::MetricsJob::progressChanged);
    job.start(grid(600, 600));
    QVERIFY(!progress.isEmpty());
    QCOMPARE(progress.first().at(1).value<std::uint64_t>(), std::uint64_t(360000));
    QVERIFY(job.isRunning());
    job.cancel();
    QVERIFY(cancelled.wait(30000));  // once the pass has stopped
    QCOMPARE(cancelled.count(), 1);
    QVERIFY(!job.isRunning());
    QTest::qWait(1500);
    QCOMPARE(finished.count(), 0);
    // And measured again, it finishes with the core's numbers.
    const auto small = grid(20, 10);
    job.start(small);
    QVERIFY(finished.wait(30000));
    const ps::StreamMetrics expected = ps::measure_indexed_layout(*small);
    const ps::StreamMetrics got = finished.last().at(0).value<ps::StreamMetrics>();
    QCOMPARE(got.width, expected.width);
    QCOMPARE(got.front_span, expected.front_span);
    QCOMPARE(got.lifetime_histogram, expected.lifetime_histogram);
    QCOMPARE(got.width_series, expected.width_series);
  }

  // A render whose cancel was requested stops with TaskCancelled at its first checkpoint
  // (what makes a stale render stop early), having reported the faces it streamed.
  void cancelledRenderStops() {
    const auto mesh = grid(300, 300);
    ps::gui::TaskControl cancelled;
    cancelled.requestCancel();
    QVERIFY_EXCEPTION_THROWN(ps::gui::render_layout(*mesh, {0, 90000, 0, 90601}, QSize(64, 64), &cancelled), ps::gui::TaskCancelled);
    QCOMPARE(cancelled.fraction(), 4096.0 / 90000.0);
    ps::gui::TaskControl running;
    QCOMPARE(ps::gui::render_layout(*mesh, {0, 90000, 0, 90601}, QSize(64, 64), &running), raster(*mesh, {0, 90000, 0, 90601}, QSize(64, 64)));
    QCOMPARE(running.fraction(), 1.0);
  }

  // A face picked in 3D (a click on it) is selected: its column and its vertices' rows are
  // marked in the diagram, it is white in 3D, and the locator was built once (on a worker,
  // before the first click) for all clicks.
  void pickingAFaceMarksItsColumn() {
    ps::gui::MainWindow window;
    QVERIFY(open_layout(window, teaching("teaching-hole.obj")));
    ps::gui::MeshView* view = window.view();
    ps::gui::LayoutController* controller = window.layout()->controller();
    ps::gui::LayoutScene* scene = window.layout()->scene();
    const ps::IndexedMesh& mesh = *view->mesh();
    vtkRenderer* renderer = view->renderer();
    view->renderImage();
    // The locator is built on a worker once the view is active, before any click.
    QTRY_VERIFY(scene->locatorReady());
    QCOMPARE(scene->locatorBuilds(), 1);
    // Faces whose centre is visible: picking there finds them.
    std::vector<std::pair<std::uint64_t, QPoint>> visible;
    const double ratio = view->devicePixelRatioF();
    for (std::uint64_t f = 0; f < mesh.face_count(); ++f) {
      std::array<double, 3> centre{};
      for (const auto v : mesh.face(f))
        for (int k = 0; k < 3; ++k) centre[k] += mesh.positions[v][k] / double(mesh.degree(f));
      renderer->SetWorldPoint(centre[0], centre[1], centre[2], 1.0);
      renderer->WorldToDisplay();
      const double* display = renderer->GetDisplayPoint();
      const QPoint at(int(std::lround(display[0] / ratio)), int(std::lround((view->height() * ratio - 1 - display[1]) / ratio)));
      if (scene->pickAt(at) == f) visible.push_back({f, at});
    }
    QVERIFY2(visible.size() >= 4, "at least four faces are visible from the default camera");
    QCOMPARE(scene->locatorBuilds(), 1);
    for (const auto& [face, at] : {visible.front(), visible.back()}) {
      QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, at);
      QCOMPARE(controller->selected(), (FaceSpan{face, face + 1}));
      QCOMPARE(colour_of(ps::gui::face_colours(view->polyData()), face), ps::gui::kSelectedFaceColour);
      ps::gui::LayoutDiagram* diagram = window.layout()->panel()->diagram();
      const QImage image = diagram->grab().toImage();
      const int x = diagram->columnOf(face);
      QVERIFY(x >= 0);
      // The mark over the column (below the top, away from the vertex rows' dots) is magenta-ish.
      bool column_marked = false;
      for (int y = diagram->plotRect().top() + 1; y < diagram->plotRect().bottom(); ++y) {
        const QColor c = image.pixelColor(x, y);
        column_marked |= c.red() > 150 && c.blue() > 120 && c.green() < 130;
      }
      QVERIFY(column_marked);
      for (const auto v : mesh.face(face)) {
        const int y = diagram->rowOf(v);
        QVERIFY(y >= 0);
        // The row's band, where it crosses white (past the vertex's green segment somewhere).
        bool row_marked = false;
        for (int x2 = diagram->plotRect().left() + 1; x2 < diagram->plotRect().right(); ++x2) {
          const QColor c = image.pixelColor(x2, y);
          row_marked |= c.red() > c.green() + 40 && c.blue() > c.green() + 20;
        }
        QVERIFY(row_marked);
      }
    }
    QCOMPARE(scene->locatorBuilds(), 1);
    // Zoomed away from the face, a pick brings its column and a row of it into the diagram.
    const auto [far_face, far_at] = visible.front();
    const LayoutRange elsewhere = far_face < mesh.face_count() / 2 ? LayoutRange{mesh.face_count() - 4, mesh.face_count(), 0, 3}
                                                                    : LayoutRange{0, 4, 0, 3};
    controller->setRange(elsewhere);
    QVERIFY(far_face < controller->range().face_begin || far_face >= controller->range().face_end);
    QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, far_at);
    QCOMPARE(controller->selected(), (FaceSpan{far_face, far_face + 1}));
    QCOMPARE(controller->range().faces(), std::uint64_t(4));
    QCOMPARE(controller->range().vertices(), std::uint64_t(3));
    QVERIFY(far_face >= controller->range().face_begin && far_face < controller->range().face_end);
    bool row_in = false;
    for (const auto v : mesh.face(far_face)) row_in |= v >= controller->range().vertex_begin && v < controller->range().vertex_end;
    QVERIFY(row_in);
    QCOMPARE(scene->locatorBuilds(), 1);
    // A click beside the mesh clears the selection and every colour is the colouring's again.
    QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, QPoint(2, 2));
    QCOMPARE(controller->selected(), (FaceSpan{0, 0}));
    auto expected = ps::gui::make_polydata(mesh);
    ps::gui::apply_colouring(mesh, view->colouring(), ps::gui::face_colours(expected));
    for (std::uint64_t f = 0; f < mesh.face_count(); ++f)
      QCOMPARE(colour_of(ps::gui::face_colours(view->polyData()), f), colour_of(ps::gui::face_colours(expected), f));
  }

  // Hovering a column highlights the faces it covers in 3D (only them), leaving restores the
  // colours exactly; a click selects them.
  void hoveringAColumnHighlightsItsFaces() {
    ps::gui::MainWindow window;
    QVERIFY(open_layout(window, teaching("teaching-torus.obj")));
    window.setColouring(ps::gui::FaceColouring::order);
    ps::gui::LayoutDiagram* diagram = window.layout()->panel()->diagram();
    ps::gui::LayoutController* controller = window.layout()->controller();
    vtkUnsignedCharArray* colours = ps::gui::face_colours(window.view()->polyData());
    const ps::IndexedMesh& mesh = *window.view()->mesh();
    auto expected = ps::gui::make_polydata(mesh);
    ps::gui::apply_colouring(mesh, ps::gui::FaceColouring::order, ps::gui::face_colours(expected));
    const auto move_to = [diagram](QPoint at) {
      QMouseEvent move(QEvent::MouseMove, at, Qt::NoButton, Qt::NoButton, Qt::NoModifier);
      QApplication::sendEvent(diagram, &move);
    };
    for (const std::uint64_t face : {std::uint64_t(0), std::uint64_t(17), mesh.face_count() - 1}) {
      const int x = diagram->columnOf(face);
      move_to(QPoint(x, diagram->plotRect().center().y()));
      QCOMPARE(controller->hovered(), (FaceSpan{face, face + 1}));
      for (std::uint64_t f = 0; f < mesh.face_count(); ++f)
        QCOMPARE(colour_of(colours, f), f == face ? ps::gui::kHoveredFaceColour : colour_of(ps::gui::face_colours(expected), f));
    }
    // Zoomed out so a column covers several faces: all of them light up.
    controller->setImageSize(QSize(10, 100));
    const FaceSpan several = controller->facesInColumn(3);
    QVERIFY(several.second - several.first >= 3);
    controller->setHovered(several);
    for (std::uint64_t f = several.first; f < several.second; ++f) QCOMPARE(colour_of(colours, f), ps::gui::kHoveredFaceColour);
    controller->setImageSize(diagram->plotRect().size());
    move_to(QPoint(1, 1));  // off the plot
    QCOMPARE(controller->hovered(), (FaceSpan{0, 0}));
    for (std::uint64_t f = 0; f < mesh.face_count(); ++f) QCOMPARE(colour_of(colours, f), colour_of(ps::gui::face_colours(expected), f));
    // A click on a column selects its faces.
    QTest::mouseClick(diagram, Qt::LeftButton, Qt::NoModifier, QPoint(diagram->columnOf(9), diagram->plotRect().center().y()));
    QCOMPARE(controller->selected(), (FaceSpan{9, 10}));
    QCOMPARE(colour_of(colours, 9), ps::gui::kSelectedFaceColour);
    // A colouring chosen now keeps the highlight on top of the new colours.
    window.setColouring(ps::gui::FaceColouring::vertex_span);
    QCOMPARE(colour_of(colours, 9), ps::gui::kSelectedFaceColour);
    ps::gui::apply_colouring(mesh, ps::gui::FaceColouring::vertex_span, ps::gui::face_colours(expected));
    QCOMPARE(colour_of(colours, 10), colour_of(ps::gui::face_colours(expected), 10));
  }

  // Zooming re-renders the new range at the diagram's full resolution: the image is exactly
  // core/stream's raster of that range; a stale render's result never replaces a newer one.
  void zoomRendersTheVisibleRange() {
    ps::gui::LayoutController controller;
    const auto mesh = grid(120, 80);
    controller.setImageSize(QSize(300, 200));
    controller.setMesh(mesh);
    QVERIFY(wait_current(controller));
    QCOMPARE(controller.range(), controller.fullRange());
    QCOMPARE(controller.image(), raster(*mesh, controller.fullRange(), QSize(300, 200)));
    // Many ranges in a row (a wheel spun fast): only the last one ends up shown.
    for (int i = 1; i <= 10; ++i) controller.setRange({std::uint64_t(100 * i), std::uint64_t(100 * i + 2000), 0, 9000});
    const LayoutRange last{1000, 3000, 0, 9000};
    QCOMPARE(controller.range(), last);
    QVERIFY(wait_current(controller));
    QCOMPARE(controller.imageRange(), last);
    QCOMPARE(controller.image(), raster(*mesh, last, QSize(300, 200)));
    // Zoom about a point keeps the element under it in place.
    controller.zoom(0.5, 0.5, 0.25);
    const LayoutRange zoomed{1500, 2500, 1125, 5625};
    QCOMPARE(controller.range(), zoomed);
    QVERIFY(wait_current(controller));
    QCOMPARE(controller.image(), raster(*mesh, zoomed, QSize(300, 200)));
    // Ranges are clamped to the mesh.
    controller.setRange({9000, 20000, 9000, 9500});
    QCOMPARE(controller.range(), (LayoutRange{0, mesh->face_count(), 9000, 9500}));
  }

  // Rows in the compact order: the image is core/stream's raster of the compact pre-order
  // stream, and a picked face's rows are its vertices' stream indices (known after the
  // metrics pass, which streams that order).
  void compactOrderRows() {
    auto shuffled = std::make_shared<ps::IndexedMesh>(*grid(40, 30));
    const std::uint32_t vertices = std::uint32_t(shuffled->vertex_count());  // 41 * 31 = 1271, prime to 97
    for (auto& v : shuffled->face_vertices) v = std::uint32_t(std::uint64_t(v) * 97 % vertices);
    ps::gui::LayoutController controller;
    controller.setImageSize(QSize(200, 150));
    QSignalSpy measured(&controller, &ps::gui::LayoutController::metricsReady);
    controller.setMesh(shuffled);
    QVERIFY(wait_current(controller));
    QCOMPARE(controller.rowOfVertex(17), std::optional<std::uint64_t>(17));
    controller.setOrder(ps::gui::LayoutOrder::compact);
    QVERIFY(!controller.isCurrent());
    QVERIFY(wait_current(controller));
    ps::LayoutOptions options;
    options.width = 200;
    options.height = 150;
    ps::LayoutRaster compact(options);
    std::vector<ps::StreamIndex> original;
    ps::stream_indexed_mesh(*shuffled, compact, &original);
    QCOMPARE(controller.image(), ps::gui::to_qimage(compact.image()));
    QVERIFY(controller.image() != raster(*shuffled, controller.fullRange(), QSize(200, 150)));
    QVERIFY(measured.count() == 1 || measured.wait(30000));
    for (std::size_t s2 = 0; s2 < original.size(); ++s2) QCOMPARE(controller.rowOfVertex(original[s2]), std::optional<std::uint64_t>(s2));
  }

  // The diagram widget's wheel, drag and rubber band drive the range.
  void diagramMouseZoomsAndPans() {
    ps::gui::LayoutController controller;
    const auto mesh = grid(100, 100);
    controller.setMesh(mesh);
    ps::gui::LayoutDiagram diagram(&controller);
    diagram.resize(472, 346);  // a 400 x 300 plot
    diagram.show();
    QVERIFY(QTest::qWaitForWindowExposed(&diagram));
    QCOMPARE(controller.imageSize(), QSize(400, 300));
    QVERIFY(wait_current(controller));
    const QRect plot = diagram.plotRect();
    // Rubber band (right drag) over the left half and top third.
    QTest::mousePress(&diagram, Qt::RightButton, Qt::NoModifier, plot.topLeft());
    QMouseEvent move(QEvent::MouseMove, plot.topLeft() + QPoint(200, 100), Qt::RightButton, Qt::RightButton, Qt::NoModifier);
    QApplication::sendEvent(&diagram, &move);
    QTest::mouseRelease(&diagram, Qt::RightButton, Qt::NoModifier, plot.topLeft() + QPoint(199, 99));
    QCOMPARE(controller.range(), (LayoutRange{0, 5000, 0, 3401}));
    QVERIFY(wait_current(controller));
    QCOMPARE(controller.image(), raster(*mesh, controller.range(), QSize(400, 300)));
    // Drag 100 pixels left: a quarter of the range to the right.
    QTest::mousePress(&diagram, Qt::LeftButton, Qt::NoModifier, plot.center());
    QMouseEvent drag(QEvent::MouseMove, plot.center() - QPoint(100, 0), Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&diagram, &drag);
    QTest::mouseRelease(&diagram, Qt::LeftButton, Qt::NoModifier, plot.center() - QPoint(100, 0));
    QCOMPARE(controller.range(), (LayoutRange{1250, 6250, 0, 3401}));
    // The wheel zooms in about the cursor.
    QWheelEvent wheel(QPointF(plot.left(), plot.top()), diagram.mapToGlobal(plot.topLeft()), QPoint(), QPoint(0, 120), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(&diagram, &wheel);
    QCOMPARE(controller.range(), (LayoutRange{1250, 5250, 0, 2721}));
    QVERIFY(wait_current(controller));
    QCOMPARE(controller.image(), raster(*mesh, controller.range(), QSize(400, 300)));
    // Double click shows everything.
    QTest::mouseDClick(&diagram, Qt::LeftButton, Qt::NoModifier, plot.center());
    QCOMPARE(controller.range(), controller.fullRange());
  }

  // Vertex span: per face max - min + 1 of its vertex indices; linear when the spans are
  // close, log when they range widely; the largest is core/stream's triangle span of the
  // mesh as stored. Vertex order: the mean of the corners' v / (V - 1).
  void vertexColouringsOnAHandMadeMesh() {
    auto mesh = std::make_shared<ps::IndexedMesh>();
    for (int v = 0; v < 8; ++v) mesh->positions.push_back({double(v % 4), double(v / 4), 0.0});
    const std::vector<std::vector<std::uint32_t>> faces = {{0, 1, 5, 4}, {1, 2, 6}, {2, 7, 6}, {0, 7, 3}, {3, 2, 1}};
    for (const auto& face : faces) mesh->add_face(face);
    const std::uint64_t spans[] = {6, 6, 6, 8, 3};
    for (std::size_t f = 0; f < faces.size(); ++f) QCOMPARE(ps::gui::face_vertex_span(*mesh, f), spans[f]);
    const ps::gui::SpanScale scale = ps::gui::span_scale(*mesh);
    QCOMPARE(scale.low, std::uint64_t(3));
    QCOMPARE(scale.high, std::uint64_t(8));
    QVERIFY(!scale.log);
    ps::StreamMetricsSink metrics;
    ps::stream_indexed_mesh_as_stored(*mesh, metrics);
    QCOMPARE(metrics.metrics().triangle_span_max, scale.high);

    ps::gui::MeshView view;
    view.resize(300, 200);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setColouring(ps::gui::FaceColouring::vertex_span);
    view.setMesh(mesh);
    vtkUnsignedCharArray* colours = ps::gui::face_colours(view.polyData());
    for (std::size_t f = 0; f < faces.size(); ++f) QCOMPARE(colour_of(colours, f), ramp_colour(double(spans[f] - 3) / 5.0));
    QCOMPARE(colour_of(colours, 4), ps::gui::order_ramp(0.0));
    QCOMPARE(colour_of(colours, 3), ps::gui::order_ramp(1.0));

    view.setColouring(ps::gui::FaceColouring::vertex_order);
    const double means[] = {10.0 / 4 / 7, 9.0 / 3 / 7, 15.0 / 3 / 7, 10.0 / 3 / 7, 6.0 / 3 / 7};
    for (std::size_t f = 0; f < faces.size(); ++f) {
      QCOMPARE(ps::gui::vertex_order_value(*mesh, f), means[f]);
      QCOMPARE(colour_of(colours, f), ramp_colour(means[f]));
    }

    // Spans 3 and 1000: a log scale, the geometric middle in the middle of the ramp.
    auto wide = std::make_shared<ps::IndexedMesh>();
    for (int v = 0; v < 1000; ++v) wide->positions.push_back({double(v), double(v % 7), 0.0});
    const std::vector<std::vector<std::uint32_t>> wide_faces = {{0, 1, 2}, {0, 500, 999}, {10, 11, 64}};
    for (const auto& face : wide_faces) wide->add_face(face);
    const ps::gui::SpanScale log_scale = ps::gui::span_scale(*wide);
    QVERIFY(log_scale.log);
    QCOMPARE(log_scale.low, std::uint64_t(3));
    QCOMPARE(log_scale.high, std::uint64_t(1000));
    view.setColouring(ps::gui::FaceColouring::vertex_span);
    view.setMesh(wide);
    colours = ps::gui::face_colours(view.polyData());
    QCOMPARE(colour_of(colours, 0), ps::gui::order_ramp(0.0));
    QCOMPARE(colour_of(colours, 1), ps::gui::order_ramp(1.0));
    QCOMPARE(colour_of(colours, 2), ramp_colour(std::log(55.0 / 3.0) / std::log(1000.0 / 3.0)));
  }

  // The named state against the baseline (the plot only, at a fixed size, with a tolerance);
  // the same state with the selected face's marks moved must NOT match, so it can fail.
  void namedStateMatchesTheBaseline() {
    ps::gui::LayoutController controller;
    controller.setMesh(load(teaching(kBaselineMesh)));
    ps::gui::LayoutDiagram diagram(&controller);
    diagram.setFixedSize(kBaselineDiagram);
    diagram.show();
    QVERIFY(QTest::qWaitForWindowExposed(&diagram));
    controller.setRange(kBaselineRange);
    controller.setSelected({kBaselineFace, kBaselineFace + 1});
    QVERIFY(wait_current(controller));
    const QImage image = plot_of(&diagram);
    save_for_inspection(image, QStringLiteral("layout-baseline-actual.png"));
    if (qEnvironmentVariableIsSet("POLYSTREAM_UPDATE_BASELINES")) QVERIFY(image.save(baseline_path()));
    const QImage baseline = QImage(baseline_path()).convertToFormat(QImage::Format_RGB32);
    QVERIFY2(!baseline.isNull(), qPrintable(baseline_path()));
    const double same = differing_fraction(image, baseline, kPixelTolerance);
    QVERIFY2(same <= kMaxDifferingFraction, qPrintable(QStringLiteral("%1 of the pixels differ").arg(same)));
    controller.setSelected({kBaselineFace + 3, kBaselineFace + 4});
    const double wrong = differing_fraction(plot_of(&diagram), baseline, kPixelTolerance);
    qInfo("the baseline state differs from it in %g of the pixels, with another face selected in %g", same, wrong);
    QVERIFY2(wrong > 2 * kMaxDifferingFraction, qPrintable(QStringLiteral("another selection changes only %1").arg(wrong)));
  }

  // --select-face F is a click on F: in process the requested pick selects F and moves the
  // zoomed diagram to it (as a click does), the 3D view paints it white; from the command line
  // the diagram's plot (marks, hover band) matches that window's; a face the mesh lacks is an
  // error.
  void commandLineSelectsAFace() {
    constexpr std::uint64_t kFace = 33;
    ps::gui::MainWindow window;
    window.layout()->controller()->setRequestedRange(FaceSpan{0, 10}, std::nullopt);
    window.layout()->controller()->setRequestedHover(FaceSpan{4, 6});
    window.layout()->controller()->setRequestedPick(kFace);
    window.setColouring(ps::gui::FaceColouring::order);
    QVERIFY(open_layout(window, teaching(kBaselineMesh), kBaselineWindow));
    ps::gui::LayoutController* controller = window.layout()->controller();
    QCOMPARE(controller->selected(), (FaceSpan{kFace, kFace + 1}));
    QCOMPARE(controller->hovered(), (FaceSpan{4, 6}));
    QVERIFY(controller->range().face_begin <= kFace && kFace < controller->range().face_end);  // revealed
    QCOMPARE(controller->range().faces(), std::uint64_t(10));
    // The 3D view shows the pick white.
    vtkUnsignedCharArray* colours = ps::gui::face_colours(window.view()->polyData());
    for (int k = 0; k < 3; ++k) QCOMPARE(int(colours->GetValue(vtkIdType(3 * kFace + k))), int(ps::gui::kSelectedFaceColour[k]));
    ps::gui::LayoutDiagram* diagram = window.layout()->panel()->diagram();
    const QRect plot(diagram->mapTo(&window, diagram->plotRect().topLeft()), diagram->plotRect().size());
    const QImage expected = window.screenshot().copy(plot).convertToFormat(QImage::Format_RGB32);

    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("picked.png"));
    QProcess gui;
    gui.start(QStringLiteral(POLYSTREAM_GUI_BINARY),
              {teaching(kBaselineMesh), QStringLiteral("--view"), QStringLiteral("layout"), QStringLiteral("--faces"),
               QStringLiteral("0:10"), QStringLiteral("--hover-faces"), QStringLiteral("4:6"), QStringLiteral("--select-face"),
               QString::number(kFace), QStringLiteral("--screenshot"), out, QStringLiteral("--size"),
               QStringLiteral("%1x%2").arg(kBaselineWindow.width()).arg(kBaselineWindow.height())});
    QVERIFY(gui.waitForFinished(60000));
    QVERIFY2(gui.exitStatus() == QProcess::NormalExit && gui.exitCode() == 0, gui.readAllStandardError().constData());
    const QImage image(out);
    QCOMPARE(image.size(), kBaselineWindow);
    const double same = differing_fraction(image.copy(plot).convertToFormat(QImage::Format_RGB32), expected, kPixelTolerance);
    QVERIFY2(same <= kMaxDifferingFraction, qPrintable(QStringLiteral("%1 of the pixels differ").arg(same)));
    // Without the pick the plot differs (the test can fail).
    controller->setSelected({0, 0});
    QCoreApplication::processEvents();
    const double unpicked =
        differing_fraction(window.screenshot().copy(plot).convertToFormat(QImage::Format_RGB32), expected, kPixelTolerance);
    QVERIFY2(unpicked > 2 * kMaxDifferingFraction, qPrintable(QStringLiteral("unpicked differs in %1 only").arg(unpicked)));

    gui.start(QStringLiteral(POLYSTREAM_GUI_BINARY), {teaching(kBaselineMesh), QStringLiteral("--view"), QStringLiteral("layout"),
                                                       QStringLiteral("--select-face"), QStringLiteral("40"), QStringLiteral("--screenshot"), out});
    QVERIFY(gui.waitForFinished(60000));
    QCOMPARE(gui.exitCode(), 1);
    QString error = QString::fromUtf8(gui.readAllStandardError());
    QVERIFY2(error.contains(QStringLiteral("polystream-gui: --select-face 40: the mesh has 40 faces")), qPrintable(error));
    gui.start(QStringLiteral(POLYSTREAM_GUI_BINARY), {teaching(kBaselineMesh), QStringLiteral("--select-face"), QStringLiteral("x"),
                                                       QStringLiteral("--screenshot"), out});
    QVERIFY(gui.waitForFinished(60000));
    QCOMPARE(gui.exitCode(), 1);
    error = QString::fromUtf8(gui.readAllStandardError());
    QVERIFY2(error.contains(QStringLiteral("--select-face: expected a face number, got \"x\"")), qPrintable(error));
  }

  // The same range from the command line: its window's diagram as the same window shows it in
  // process; bad ranges are refused with a message.
  void commandLineOpensZoomed() {
    ps::gui::MainWindow window;
    window.layout()->controller()->setRequestedRange(FaceSpan{kBaselineRange.face_begin, kBaselineRange.face_end},
                                                     FaceSpan{kBaselineRange.vertex_begin, kBaselineRange.vertex_end});
    window.setColouring(ps::gui::FaceColouring::order);
    QVERIFY(open_layout(window, teaching(kBaselineMesh), kBaselineWindow));
    ps::gui::LayoutDiagram* diagram = window.layout()->panel()->diagram();
    QCOMPARE(window.layout()->controller()->range(), kBaselineRange);
    const QRect plot(diagram->mapTo(&window, diagram->plotRect().topLeft()), diagram->plotRect().size());
    const QImage expected = window.screenshot().copy(plot).convertToFormat(QImage::Format_RGB32);

    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("layout.png"));
    QProcess gui;
    gui.start(QStringLiteral(POLYSTREAM_GUI_BINARY),
              {teaching(kBaselineMesh), QStringLiteral("--view"), QStringLiteral("layout"), QStringLiteral("--faces"),
               QStringLiteral("10:30"), QStringLiteral("--vertices"), QStringLiteral("5:35"), QStringLiteral("--screenshot"), out,
               QStringLiteral("--size"), QStringLiteral("%1x%2").arg(kBaselineWindow.width()).arg(kBaselineWindow.height())});
    QVERIFY(gui.waitForFinished(60000));
    QVERIFY2(gui.exitStatus() == QProcess::NormalExit && gui.exitCode() == 0, gui.readAllStandardError().constData());
    const QImage image(out);
    QCOMPARE(image.size(), kBaselineWindow);
    save_for_inspection(image, QStringLiteral("layout-command-line.png"));
    const double same = differing_fraction(image.copy(plot).convertToFormat(QImage::Format_RGB32), expected, kPixelTolerance);
    QVERIFY2(same <= kMaxDifferingFraction, qPrintable(QStringLiteral("%1 of the pixels differ").arg(same)));

    gui.start(QStringLiteral(POLYSTREAM_GUI_BINARY), {teaching("teaching-cube.obj"), QStringLiteral("--view"), QStringLiteral("layout"),
                                                       QStringLiteral("--faces"), QStringLiteral("5:2"), QStringLiteral("--screenshot"), out});
    QVERIFY(gui.waitForFinished(60000));
    QCOMPARE(gui.exitCode(), 1);
    const QString error = QString::fromUtf8(gui.readAllStandardError());
    QVERIFY2(error.contains(QStringLiteral("--faces: expected B:E with E > B, or B:, got \"5:2\"")), qPrintable(error));
    gui.start(QStringLiteral(POLYSTREAM_GUI_BINARY), {teaching("teaching-cube.obj"), QStringLiteral("--colouring"), QStringLiteral("span"),
                                                       QStringLiteral("--screenshot"), out});
    QVERIFY(gui.waitForFinished(60000));
    QCOMPARE(gui.exitCode(), 1);
    QVERIFY(QString::fromUtf8(gui.readAllStandardError()).contains(QStringLiteral("vertex-span")));
    gui.start(QStringLiteral(POLYSTREAM_GUI_BINARY), {teaching("teaching-cube.obj"), QStringLiteral("--view"), QStringLiteral("layout"),
                                                       QStringLiteral("--order"), QStringLiteral("random"), QStringLiteral("--screenshot"), out});
    QVERIFY(gui.waitForFinished(60000));
    QCOMPARE(gui.exitCode(), 1);
    QVERIFY(QString::fromUtf8(gui.readAllStandardError()).contains(QStringLiteral("--order: expected stored or compact, got \"random\"")));
  }

  // Out of the layout view, a new mesh replaces the old one at once (nothing keeps the old
  // mesh alive); back in it, the new mesh is drawn and measured.
  void inactiveViewLetsTheOldMeshGo() {
    ps::gui::MainWindow window;
    QVERIFY(open_layout(window, teaching("teaching-cube.obj")));
    std::weak_ptr<const ps::IndexedMesh> old = window.layout()->controller()->sharedMesh();
    QVERIFY(!old.expired());
    window.setView(ps::gui::InspectorView::mesh);
    QSignalSpy shown(&window, &ps::gui::MainWindow::meshShown);
    window.openFile(teaching("teaching-torus.obj"));
    QVERIFY(shown.wait(30000));
    QCOMPARE(window.layout()->controller()->mesh(), nullptr);
    QVERIFY(old.expired());
    QSignalSpy layout_shown(window.layout(), &ps::gui::LayoutInspector::shown);
    window.setView(ps::gui::InspectorView::layout);
    QVERIFY(layout_shown.wait(30000) || window.layout()->isComplete());
    QCOMPARE(window.layout()->controller()->mesh(), window.view()->mesh());
    QCOMPARE(window.layout()->controller()->metrics()->faces, std::uint64_t(40));
  }

  // Ctrl+3 and the keys 4 and 5 reach the layout view and the new colourings.
  void shortcutsSwitchViewAndColouring() {
    ps::gui::MainWindow window;
    QVERIFY(open_layout(window, teaching("teaching-cube.obj")));
    window.setView(ps::gui::InspectorView::mesh);
    QVERIFY(!window.layout()->dock()->isVisible());
    window.activateWindow();
    window.view()->setFocus();
    QVERIFY(QTest::qWaitForWindowActive(&window));
    QWidget* target = window.view();
    QTest::keyClick(target, Qt::Key_3, Qt::ControlModifier);
    QCOMPARE(window.currentView(), ps::gui::InspectorView::layout);
    QVERIFY(window.layout()->dock()->isVisible());
    QTest::keyClick(target, Qt::Key_5);
    QCOMPARE(window.view()->colouring(), ps::gui::FaceColouring::vertex_span);
    QTest::keyClick(target, Qt::Key_4);
    QCOMPARE(window.view()->colouring(), ps::gui::FaceColouring::vertex_order);
    QCOMPARE(window.currentView(), ps::gui::InspectorView::layout);
    QCOMPARE(ps::gui::inspector_view_from_name(QStringLiteral("layout")), std::optional(ps::gui::InspectorView::layout));
  }

 private:
};

QTEST_MAIN(LayoutViewTest)
#include "layout_view_test.moc"
