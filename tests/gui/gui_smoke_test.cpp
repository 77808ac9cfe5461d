// Headless smoke test of the GUI shell (QtTest under Xvfb, default xcb platform): the mesh
// view draws polygons as polygons and recolours them in place, the statistics panel shows the
// mesh's numbers, the background loader reports progress, cancels and reports errors, the
// main window opens files (dialog-free paths: openFile, drag and drop, recent files, reload),
// screenshots are not blank, and `polystream-gui FILE --screenshot OUT.png` works as a batch
// renderer with exit code 1 on a bad file.
#include <QtTest>

#include <QLabel>
#include <QMimeData>
#include <QToolBar>
#include <QProcess>
#include <QTemporaryDir>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkUnsignedCharArray.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <set>
#include <thread>

#include "core/analysis/analysis.h"
#include "core/common/error.h"
#include "core/mesh/mesh.h"
#include "widgets/face_colouring.h"
#include "widgets/main_window.h"
#include "widgets/mesh_loader.h"
#include "widgets/mesh_polydata.h"
#include "widgets/mesh_view.h"
#include "widgets/stats_panel.h"
#include "tests/gui/gui_test_case.h"

using ps::gui::FaceColouring;

namespace {

ps::IndexedMesh::Index idx(std::uint32_t i) { return i; }

// A closed ten-sided cylinder with every degree class: a fan of 10 triangles at the bottom,
// 10 quads, 5 hexagons (pairs of quads merged), and a top cap cut by one chord into a
// pentagon and a heptagon. V = 31, E = 56, F = 27, genus 0.
ps::IndexedMesh mixed_cylinder() {
  constexpr std::uint32_t n = 10;
  ps::IndexedMesh mesh;
  for (std::uint32_t ring = 0; ring < 3; ++ring)
    for (std::uint32_t i = 0; i < n; ++i) {
      const double angle = 2 * std::numbers::pi * i / n;
      mesh.positions.push_back({std::cos(angle), std::sin(angle), double(ring)});
    }
  mesh.positions.push_back({0, 0, 0});
  auto v = [](std::uint32_t ring, std::uint32_t i) { return idx(ring * n + i % n); };
  const auto centre = idx(3 * n);
  using Face = std::vector<ps::IndexedMesh::Index>;
  for (std::uint32_t i = 0; i < n; ++i) mesh.add_face(Face{centre, v(0, i + 1), v(0, i)});
  for (std::uint32_t i = 0; i < n; ++i) mesh.add_face(Face{v(0, i), v(0, i + 1), v(1, i + 1), v(1, i)});
  for (std::uint32_t i = 0; i < n; i += 2)
    mesh.add_face(Face{v(1, i), v(1, i + 1), v(1, i + 2), v(2, i + 2), v(2, i + 1), v(2, i)});
  mesh.add_face(Face{v(2, 0), v(2, 1), v(2, 2), v(2, 3), v(2, 4)});
  mesh.add_face(Face{v(2, 4), v(2, 5), v(2, 6), v(2, 7), v(2, 8), v(2, 9), v(2, 0)});
  return mesh;
}

// One flat regular hexagon in the z = 0 plane, facing +z.
ps::IndexedMesh hexagon() {
  ps::IndexedMesh mesh;
  for (int i = 0; i < 6; ++i) {
    const double angle = 2 * std::numbers::pi * i / 6;
    mesh.positions.push_back({std::cos(angle), std::sin(angle), 0.0});
  }
  mesh.add_face(std::vector<ps::IndexedMesh::Index>{0, 1, 2, 3, 4, 5});
  return mesh;
}

int distinct_colours(const QImage& image) {
  std::set<QRgb> colours;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) colours.insert(image.pixel(x, y));
  return int(colours.size());
}

int difference(QRgb a, QRgb b) {
  return std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) + std::abs(qBlue(a) - qBlue(b));
}

// Pixels of `region` that differ from the background: the view's background is a vertical
// gradient, so a row's background colour is the region's leftmost pixel in that row.
double mesh_pixel_share(const QImage& image, QRect region) {
  region &= image.rect();
  int differing = 0;
  for (int y = region.top(); y <= region.bottom(); ++y) {
    const QRgb background = image.pixel(region.left(), y);
    for (int x = region.left(); x <= region.right(); ++x)
      if (difference(image.pixel(x, y), background) > 24) ++differing;
  }
  return double(differing) / double(region.width() * region.height());
}

void save_for_inspection(const QImage& image, const QString& name) {
  const QString dir = qEnvironmentVariable("POLYSTREAM_SCREENSHOT_DIR");
  if (!dir.isEmpty()) image.save(dir + QLatin1Char('/') + name);
}

// A reader that replays an in-code mesh, declaring its counts as a PLY header would.
ps::gui::MeshLoader::Reader replaying(ps::IndexedMesh mesh) {
  return [mesh = std::move(mesh)](const std::string& path, ps::MeshSink& sink) {
    ps::emit_mesh(mesh, sink, path);
    return ps::ReadResult{ps::MeshFormat::ply_ascii, {}};
  };
}

QString sample_mesh() { return QStringLiteral(POLYSTREAM_RESOURCES "/meshes/sample.obj"); }

}  // namespace

class GuiSmokeTest : public ps::gui::testing::GuiTestCase {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(useThrowawaySettings("gui_smoke_test"));
  }

  void polyDataKeepsPolygons() {
    const ps::IndexedMesh mesh = mixed_cylinder();
    const ps::gui::MeshGeometry geometry = ps::gui::make_geometry(mesh);
    QCOMPARE(geometry.faces->GetNumberOfPoints(), vtkIdType(31));
    QCOMPARE(geometry.faces->GetNumberOfPolys(), vtkIdType(27));
    QCOMPARE(geometry.faces->GetPolys()->GetNumberOfConnectivityIds(), vtkIdType(mesh.corner_count()));
    for (vtkIdType f = 0; f < 27; ++f) {
      QCOMPARE(geometry.faces->GetPolys()->GetCellSize(f), vtkIdType(mesh.degree(std::size_t(f))));
      // Each outline is the polygon closed: its vertices, then the first again.
      QCOMPARE(geometry.outlines->GetLines()->GetCellSize(f), vtkIdType(mesh.degree(std::size_t(f)) + 1));
    }
    QCOMPARE(geometry.faces->GetPoint(30)[2], 0.0);
    QCOMPARE(geometry.borders->GetNumberOfLines(), vtkIdType(0));  // closed
    QCOMPARE(ps::gui::make_geometry(hexagon()).borders->GetNumberOfLines(), vtkIdType(6));

    // Without its top cap the cylinder has a rim of 10 border edges; the view draws exactly
    // the edges core/analysis counts, also when degenerate faces are present (not polygons).
    ps::IndexedMesh open = mesh;
    open.face_offsets.resize(open.face_offsets.size() - 2);
    open.face_vertices.resize(open.face_offsets.back());
    open.add_face(std::vector<ps::IndexedMesh::Index>{20, 21, 21});  // degenerate: ignored
    const vtkIdType rim = ps::gui::make_geometry(open).borders->GetNumberOfLines();
    QCOMPARE(rim, vtkIdType(10));
    QCOMPARE(std::uint64_t(rim), ps::compute_statistics(open).border_edges);
    QVERIFY(ps::gui::face_colours(geometry.faces) != nullptr);

    ps::IndexedMesh broken = hexagon();
    broken.face_vertices[3] = 6;  // only 6 vertices
    try {
      ps::gui::make_geometry(broken);
      QFAIL("an out-of-range vertex index was accepted");
    } catch (const ps::Error& error) {
      QCOMPARE(QString::fromStdString(error.what()), QStringLiteral("element 0: face refers to vertex 6 but the mesh has 6 vertices"));
    }
  }

  void colouringsAreWrittenInPlace() {
    const ps::IndexedMesh mesh = mixed_cylinder();
    ps::gui::MeshView view;
    view.resize(640, 480);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setMesh(std::make_shared<ps::IndexedMesh>(mesh));
    vtkPolyData* polydata = view.polyData();
    vtkCellArray* polys = polydata->GetPolys();
    vtkUnsignedCharArray* colours = ps::gui::face_colours(polydata);
    QCOMPARE(view.colouring(), FaceColouring::degree);
    auto colour_of = [colours](vtkIdType f) {
      return ps::gui::Rgb{colours->GetValue(3 * f), colours->GetValue(3 * f + 1), colours->GetValue(3 * f + 2)};
    };
    const auto classes = ps::gui::degree_classes();
    QCOMPARE(colour_of(0), classes[ps::gui::degree_class(3)].colour);   // bottom fan
    QCOMPARE(colour_of(10), classes[ps::gui::degree_class(4)].colour);  // lower ring
    QCOMPARE(colour_of(20), classes[ps::gui::degree_class(6)].colour);  // hexagons
    QCOMPARE(colour_of(25), classes[ps::gui::degree_class(5)].colour);
    QCOMPARE(colour_of(26), classes[ps::gui::degree_class(7)].colour);
    QCOMPARE(ps::gui::degree_class(12), ps::gui::degree_class(7));  // "7+"
    const QImage by_degree = view.renderImage();

    const vtkMTimeType before = colours->GetMTime();
    view.setColouring(FaceColouring::order);
    // Same poly data, same cells, same colour array: only its values changed.
    QCOMPARE(view.polyData(), polydata);
    QCOMPARE(polydata->GetPolys(), polys);
    QCOMPARE(ps::gui::face_colours(polydata), colours);
    QVERIFY(colours->GetMTime() > before);
    QCOMPARE(colour_of(0), ps::gui::order_ramp(0.0));
    QCOMPARE(colour_of(26), ps::gui::order_ramp(1.0));
    QVERIFY(colour_of(13) != colour_of(0));
    const QImage by_order = view.renderImage();
    save_for_inspection(by_degree, QStringLiteral("view-degree.png"));
    save_for_inspection(by_order, QStringLiteral("view-order.png"));
    QVERIFY(by_degree != by_order);

    view.setColouring(FaceColouring::uniform);
    QCOMPARE(colour_of(5), ps::gui::kUniformColour);
    QCOMPARE(colour_of(26), ps::gui::kUniformColour);
  }

  void viewRendersAtFixedSize() {
    ps::gui::MeshView view;
    view.resize(640, 480);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setMesh(std::make_shared<ps::IndexedMesh>(mixed_cylinder()));
    const QImage image = view.renderImage();
    QCOMPARE(image.size(), QSize(640, 480) * view.devicePixelRatioF());
    QVERIFY2(distinct_colours(image) > 200, qPrintable(QString::number(distinct_colours(image))));
    // The mesh fills a good part of the frame (the legend's margin excluded).
    const double share = mesh_pixel_share(image, QRect(0, 0, image.width() * 3 / 4, image.height()));
    QVERIFY2(share > 0.2 && share < 0.9, qPrintable(QString::number(share)));

    view.clearMesh();
    const QImage empty = view.renderImage();
    QCOMPARE(mesh_pixel_share(empty, empty.rect()), 0.0);
  }

  void trackballRotatesAndKeyRResets() {
    ps::gui::MeshView view;
    view.resize(500, 400);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setMesh(std::make_shared<ps::IndexedMesh>(mixed_cylinder()));
    vtkCamera* camera = view.renderWindow()->GetRenderers()->GetFirstRenderer()->GetActiveCamera();
    auto position = [camera] {
      const double* p = camera->GetPosition();
      return QVector3D(float(p[0]), float(p[1]), float(p[2]));
    };
    const QVector3D home = position();
    const QImage before = view.renderImage();

    // Left drag: the trackball camera orbits. (QTest::mouseMove carries no buttons in Qt 5.)
    auto send = [&view](QEvent::Type type, QPoint at, Qt::MouseButtons buttons) {
      QMouseEvent event(type, at, view.mapToGlobal(at), type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton,
                        buttons, Qt::NoModifier);
      QCoreApplication::sendEvent(&view, &event);
    };
    send(QEvent::MouseButtonPress, QPoint(250, 200), Qt::LeftButton);
    for (int x = 255; x <= 350; x += 5) send(QEvent::MouseMove, QPoint(x, 210), Qt::LeftButton);
    send(QEvent::MouseButtonRelease, QPoint(350, 210), Qt::NoButton);
    QVERIFY2((position() - home).length() > 0.5f, "dragging did not move the camera");
    QVERIFY(view.renderImage() != before);

    // R brings the camera home.
    QTest::keyClick(&view, Qt::Key_R);
    QVERIFY2((position() - home).length() < 1e-6f, "R did not reset the camera");
    QCOMPARE(view.renderImage(), before);
  }

  void polygonInteriorsHaveNoDiagonals() {
    // A hexagon seen face on, uniformly coloured with its edges drawn: the interior must be
    // one colour. VTK's own edge rendering leaves dotted seams along the triangulation's
    // diagonals; the outline actor must not.
    ps::gui::MeshView view;
    view.resize(400, 400);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setColouring(FaceColouring::uniform);
    view.setMesh(std::make_shared<ps::IndexedMesh>(hexagon()));
    QVERIFY(view.edgesVisible());
    QVERIFY(view.bordersVisible());
    vtkCamera* camera = view.renderWindow()->GetRenderers()->GetFirstRenderer()->GetActiveCamera();
    camera->SetPosition(0, 0, 5);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 1, 0);
    view.renderWindow()->GetRenderers()->GetFirstRenderer()->ResetCamera();
    // The hexagon's whole rim is border: pink, thick.
    const QImage with_borders = view.renderImage();
    save_for_inspection(with_borders, QStringLiteral("view-hexagon-borders.png"));
    const QRgb pink = qRgb(ps::gui::kBorderColour[0], ps::gui::kBorderColour[1], ps::gui::kBorderColour[2]);
    int pink_pixels = 0;
    for (int y = 0; y < with_borders.height(); ++y)
      for (int x = 0; x < with_borders.width(); ++x)
        if (difference(with_borders.pixel(x, y), pink) < 30) ++pink_pixels;
    QVERIFY2(pink_pixels > 200, qPrintable(QString::number(pink_pixels)));

    view.setBordersVisible(false);
    const QImage image = view.renderImage();
    save_for_inspection(image, QStringLiteral("view-hexagon.png"));
    const QPoint centre = image.rect().center();
    const QRgb inside = image.pixel(centre);
    const int radius = image.width() / 5;  // well inside the hexagon
    int seams = 0;
    for (int y = centre.y() - radius; y <= centre.y() + radius; ++y)
      for (int x = centre.x() - radius; x <= centre.x() + radius; ++x)
        if (difference(image.pixel(x, y), inside) > 6) ++seams;
    QCOMPARE(seams, 0);
    // ...while the outline is drawn: the centre column crosses the top and bottom edges.
    int dark = 0;
    for (int y = 0; y < image.height(); ++y)
      if (qGray(image.pixel(centre.x(), y)) < 45) ++dark;
    QVERIFY2(dark >= 2, qPrintable(QStringLiteral("%1 outline pixels on the centre column").arg(dark)));
  }

  void statisticsPanelShowsTheMesh() {
    ps::gui::MainWindow window;
    window.setInteractive(false);
    window.showMesh(std::make_shared<ps::IndexedMesh>(mixed_cylinder()), QStringLiteral("cylinder"));
    ps::gui::StatsPanel* stats = window.stats();
    QCOMPARE(stats->value(QStringLiteral("Source")), QStringLiteral("cylinder"));
    QCOMPARE(stats->value(QStringLiteral("Vertices")), QStringLiteral("31"));
    QCOMPARE(stats->value(QStringLiteral("Faces")), QStringLiteral("27"));
    QCOMPARE(stats->value(QStringLiteral("Corners")), QStringLiteral("112"));
    QCOMPARE(stats->value(QStringLiteral("Face degrees")), QStringLiteral("5 distinct"));
    QCOMPARE(stats->value(QStringLiteral("Face degrees/3")), QStringLiteral("10 (37.0%)"));
    QCOMPARE(stats->value(QStringLiteral("Face degrees/4")), QStringLiteral("10 (37.0%)"));
    QCOMPARE(stats->value(QStringLiteral("Face degrees/5")), QStringLiteral("1 (3.7%)"));
    QCOMPARE(stats->value(QStringLiteral("Face degrees/6")), QStringLiteral("5 (18.5%)"));
    QCOMPARE(stats->value(QStringLiteral("Face degrees/7")), QStringLiteral("1 (3.7%)"));
    QCOMPARE(stats->value(QStringLiteral("Face degrees/8")), QString());
    QCOMPARE(window.windowTitle(), QStringLiteral("cylinder - Polystream"));

    // The topology arrives from core/analysis in the background.
    QSignalSpy analysed(&window, &ps::gui::MainWindow::statisticsShown);
    QVERIFY(analysed.wait(30000));
    QCOMPARE(stats->value(QStringLiteral("Edges")), QStringLiteral("56"));
    QCOMPARE(stats->value(QStringLiteral("Vertex degrees")), QStringLiteral("4 distinct"));
    QCOMPARE(stats->value(QStringLiteral("Vertex degrees/2")), QStringLiteral("5 (16.1%)"));
    QCOMPARE(stats->value(QStringLiteral("Vertex degrees/3")), QStringLiteral("8 (25.8%)"));
    QCOMPARE(stats->value(QStringLiteral("Vertex degrees/4")), QStringLiteral("17 (54.8%)"));
    QCOMPARE(stats->value(QStringLiteral("Vertex degrees/10")), QStringLiteral("1 (3.2%)"));
    QCOMPARE(stats->value(QStringLiteral("Border edges")), QStringLiteral("0"));
    QCOMPARE(stats->value(QStringLiteral("Border loops")), QStringLiteral("0"));
    QCOMPARE(stats->value(QStringLiteral("Components")), QStringLiteral("1"));
    QCOMPARE(stats->value(QStringLiteral("Genus")), QStringLiteral("0"));
    QCOMPARE(stats->value(QStringLiteral("Non-manifold edges")), QStringLiteral("0"));
    QCOMPARE(stats->value(QStringLiteral("Non-manifold vertices")), QStringLiteral("0"));
    QCOMPARE(stats->value(QStringLiteral("Degenerate faces")), QStringLiteral("0"));
    QCOMPARE(stats->value(QStringLiteral("Duplicate faces")), QStringLiteral("0"));
    QCOMPARE(stats->value(QStringLiteral("Unreferenced vertices")), QStringLiteral("0"));
  }

  void statisticsPanelShowsDefects() {
    // A hexagon (a disk: one border loop) with a vertex no face uses, a degenerate face and
    // the hexagon again, rotated (a duplicate).
    ps::IndexedMesh mesh = hexagon();
    mesh.positions.push_back({5, 5, 5});
    mesh.add_face(std::vector<ps::IndexedMesh::Index>{0, 0, 1});
    mesh.add_face(std::vector<ps::IndexedMesh::Index>{2, 3, 4, 5, 0, 1});
    ps::gui::MainWindow window;
    window.setInteractive(false);
    QSignalSpy analysed(&window, &ps::gui::MainWindow::statisticsShown);
    window.showMesh(std::make_shared<ps::IndexedMesh>(mesh), QStringLiteral("defects"));
    ps::gui::StatsPanel* stats = window.stats();
    QCOMPARE(stats->value(QStringLiteral("Edges")), QStringLiteral("computing..."));
    QVERIFY(analysed.wait(30000));
    QCOMPARE(stats->value(QStringLiteral("Vertices")), QStringLiteral("7"));
    QCOMPARE(stats->value(QStringLiteral("Faces")), QStringLiteral("3"));
    QCOMPARE(stats->value(QStringLiteral("Edges")), QStringLiteral("6"));
    // The duplicate has the hexagon's orientation, so every side is used twice in the same
    // direction: non-manifold, not a border (analysis.h). The cut mesh sets the duplicate
    // aside and keeps one hexagon with one border loop.
    QCOMPARE(stats->value(QStringLiteral("Border edges")), QStringLiteral("0"));
    QCOMPARE(stats->value(QStringLiteral("Non-manifold edges")), QStringLiteral("6"));
    QCOMPARE(stats->value(QStringLiteral("Non-manifold vertices")), QStringLiteral("6"));
    QCOMPARE(stats->value(QStringLiteral("Border loops")), QStringLiteral("1"));
    QCOMPARE(stats->value(QStringLiteral("Components")), QStringLiteral("1"));
    QCOMPARE(stats->value(QStringLiteral("Genus")), QStringLiteral("0"));
    QCOMPARE(stats->value(QStringLiteral("Degenerate faces")), QStringLiteral("1"));
    QCOMPARE(stats->value(QStringLiteral("Duplicate faces")), QStringLiteral("1"));
    QCOMPARE(stats->value(QStringLiteral("Unreferenced vertices")), QStringLiteral("1"));
    QCOMPARE(stats->value(QStringLiteral("Vertex degrees/0")), QStringLiteral("1 (14.3%)"));
    QCOMPARE(stats->value(QStringLiteral("Vertex degrees/2")), QStringLiteral("6 (85.7%)"));
  }

  void loaderDeliversMeshAndGeometry() {
    ps::gui::MeshLoader loader;
    loader.setReader(replaying(mixed_cylinder()));
    QSignalSpy loaded(&loader, &ps::gui::MeshLoader::loaded);
    QSignalSpy failed(&loader, &ps::gui::MeshLoader::failed);
    loader.load(QStringLiteral("in-code.ply"));
    QVERIFY(loader.isBusy());
    QVERIFY(loaded.wait(10000));
    QCOMPARE(failed.count(), 0);
    const auto model = loaded.front().front().value<ps::gui::LoadedModel>();
    QCOMPARE(model.path, QStringLiteral("in-code.ply"));
    QCOMPARE(model.format, QStringLiteral("ply-ascii"));
    QVERIFY(*model.mesh == mixed_cylinder());
    QCOMPARE(model.geometry.faces->GetNumberOfPolys(), vtkIdType(27));
    QVERIFY(!loader.isBusy());
  }

  void loaderReportsProgressAndCancels() {
    // An endless trickle of vertices behind a header that promises 100000: only Cancel ends it.
    ps::gui::MeshLoader loader;
    loader.setReader([](const std::string& path, ps::MeshSink& sink) {
      ps::MeshHeader header;
      header.source = path;
      header.vertex_count = 100000;
      header.face_count = 0;
      sink.begin(header);
      for (;;) {
        sink.vertex(ps::VertexRecord{{1.0, 2.0, 3.0}, {}});
        std::this_thread::sleep_for(std::chrono::microseconds(200));
      }
      return ps::ReadResult{ps::MeshFormat::ply_ascii, {}};
    });
    QSignalSpy progress(&loader, &ps::gui::MeshLoader::progressChanged);
    QSignalSpy cancelled(&loader, &ps::gui::MeshLoader::cancelled);
    QSignalSpy loaded(&loader, &ps::gui::MeshLoader::loaded);
    loader.load(QStringLiteral("endless.ply"));
    QTRY_VERIFY_WITH_TIMEOUT(!progress.isEmpty() && progress.last().at(0).toDouble() > 0.0, 10000);
    const double fraction = progress.last().at(0).toDouble();
    QVERIFY2(fraction > 0.0 && fraction < 1.0, qPrintable(QString::number(fraction)));
    QVERIFY(progress.last().at(1).toString().contains(QStringLiteral("of 100,000 vertices")));
    loader.cancel();
    QVERIFY(cancelled.wait(10000));
    QCOMPARE(cancelled.front().front().toString(), QStringLiteral("endless.ply"));
    QCOMPARE(loaded.count(), 0);
    QVERIFY(!loader.isBusy());
  }

  void loaderReportsReaderErrors() {
    ps::gui::MeshLoader loader;
    loader.setReader([](const std::string& path, ps::MeshSink&) -> ps::ReadResult {
      throw ps::Error(path, ps::Location::line(3), "expected 3 coordinates after 'v'");
    });
    QSignalSpy failed(&loader, &ps::gui::MeshLoader::failed);
    loader.load(QStringLiteral("bad.obj"));
    QVERIFY(failed.wait(10000));
    QCOMPARE(failed.front().at(0).toString(), QStringLiteral("bad.obj"));
    QCOMPARE(failed.front().at(1).toString(), QStringLiteral("bad.obj: line 3: expected 3 coordinates after 'v'"));
  }

  void mainWindowScreenshotIsNotBlank() {
    ps::gui::MainWindow window;
    window.setInteractive(false);
    window.resize(1024, 640);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.showMesh(std::make_shared<ps::IndexedMesh>(mixed_cylinder()), QStringLiteral("cylinder"));
    window.setColouring(FaceColouring::order);
    QCOMPARE(window.view()->colouring(), FaceColouring::order);
    const QImage image = window.screenshot();
    save_for_inspection(image, QStringLiteral("window.png"));
    QCOMPARE(image.size(), QSize(1024, 640) * window.devicePixelRatioF());
    QVERIFY2(distinct_colours(image) > 200, qPrintable(QString::number(distinct_colours(image))));
    // The 3D view's pixels made it into the window grab (QOpenGLWidget content is easy to lose).
    const QRect view_rect(window.view()->mapTo(&window, QPoint(0, 0)), window.view()->size());
    const double share = mesh_pixel_share(image, QRect(view_rect.topLeft(), QSize(view_rect.width() * 3 / 4, view_rect.height())));
    QVERIFY2(share > 0.1, qPrintable(QString::number(share)));
  }

  // At 1280x800 every toolbar button is on screen: none pushed into the "»" overflow menu
  // (the five view switches once were), and the views have their own toolbar.
  void everyToolbarButtonIsVisibleAt1280() {
    ps::gui::MainWindow window;
    window.setInteractive(false);
    window.resize(1280, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QCoreApplication::processEvents();
    int buttons = 0;
    QStringList views;
    for (QToolBar* bar : window.findChildren<QToolBar*>()) {
      QVERIFY(bar->isVisible());
      for (QAction* action : bar->actions()) {
        QWidget* widget = bar->widgetForAction(action);
        if (action->isSeparator() || widget == nullptr || qobject_cast<QLabel*>(widget)) continue;
        QVERIFY2(widget->isVisible(), qPrintable(action->iconText()));
        QVERIFY2(bar->rect().contains(widget->geometry()), qPrintable(action->iconText()));
        QVERIFY2(window.rect().contains(QRect(widget->mapTo(&window, QPoint(0, 0)), widget->size())),
                 qPrintable(action->iconText()));
        ++buttons;
        if (bar->objectName() == QLatin1String("views toolbar")) views << action->iconText();
      }
    }
    QCOMPARE(views, QStringList({QStringLiteral("Mesh"), QStringLiteral("Traversal"), QStringLiteral("Layout"),
                                 QStringLiteral("Reorder"), QStringLiteral("Compression")}));
    QCOMPARE(buttons, 15);
  }

  void mainWindowOpensFiles() {
    ps::gui::MainWindow window;
    window.setInteractive(false);
    QSignalSpy shown(&window, &ps::gui::MainWindow::meshShown);
    QSignalSpy failed(&window, &ps::gui::MainWindow::loadFailed);
    window.openFile(sample_mesh());
    QVERIFY(shown.wait(10000));
    QCOMPARE(failed.count(), 0);
    QCOMPARE(window.stats()->value(QStringLiteral("Vertices")), QStringLiteral("10"));
    QCOMPARE(window.stats()->value(QStringLiteral("Faces")), QStringLiteral("8"));
    QCOMPARE(window.stats()->value(QStringLiteral("Format")), QStringLiteral("obj"));
    QCOMPARE(window.stats()->value(QStringLiteral("Face degrees/3")), QStringLiteral("2 (25.0%)"));
    QCOMPARE(window.stats()->value(QStringLiteral("Face degrees/4")), QStringLiteral("4 (50.0%)"));
    QCOMPARE(window.stats()->value(QStringLiteral("Face degrees/5")), QStringLiteral("2 (25.0%)"));
    QCOMPARE(window.currentFile(), sample_mesh());
    QCOMPARE(window.recentFiles().value(0), QFileInfo(sample_mesh()).absoluteFilePath());
    QSignalSpy analysed(&window, &ps::gui::MainWindow::statisticsShown);
    QVERIFY(analysed.count() > 0 || analysed.wait(30000));
    QCOMPARE(window.stats()->value(QStringLiteral("Edges")), QStringLiteral("16"));
    QCOMPARE(window.stats()->value(QStringLiteral("Genus")), QStringLiteral("0"));
    QCOMPARE(window.stats()->value(QStringLiteral("Border loops")), QStringLiteral("0"));

    // Reload reads the same file again.
    window.reload();
    QVERIFY(shown.wait(10000));
    QCOMPARE(shown.count(), 2);

    // A bad file: an error naming the file and line, the shown mesh kept.
    QTemporaryDir dir;
    const QString bad = dir.filePath(QStringLiteral("bad.obj"));
    QFile file(bad);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("v 0 0 0\nv 1 0 0\nv 0 1\n");
    file.close();
    window.openFile(bad);
    QVERIFY(failed.wait(10000));
    const QString message = failed.front().at(1).toString();
    QVERIFY2(message.startsWith(bad + QStringLiteral(": line 3: ")), qPrintable(message));
    QCOMPARE(window.currentFile(), sample_mesh());
    QCOMPARE(window.stats()->value(QStringLiteral("Vertices")), QStringLiteral("10"));

    // Drag and drop of a mesh file opens it; other files are refused.
    auto drop = [&window](const QString& path) {
      QMimeData mime;
      mime.setUrls({QUrl::fromLocalFile(path)});
      QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
      QCoreApplication::sendEvent(&window, &enter);
      if (!enter.isAccepted()) return false;
      QDropEvent event(QPointF(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
      QCoreApplication::sendEvent(&window, &event);
      return true;
    };
    QVERIFY(!drop(dir.filePath(QStringLiteral("notes.txt"))));
    const QString copy = dir.filePath(QStringLiteral("house.obj"));
    QVERIFY(QFile::copy(sample_mesh(), copy));
    QVERIFY(drop(copy));
    QVERIFY(shown.wait(10000));
    QCOMPARE(window.currentFile(), copy);
    QCOMPARE(window.recentFiles().mid(0, 2), QStringList({QFileInfo(copy).absoluteFilePath(), QFileInfo(sample_mesh()).absoluteFilePath()}));
  }

  void commandLineRendersScreenshot() {
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("shot.png"));
    QProcess gui;
    gui.start(QStringLiteral(POLYSTREAM_GUI_BINARY), {sample_mesh(), QStringLiteral("--screenshot"), out,
                                                       QStringLiteral("--size"), QStringLiteral("800x600")});
    QVERIFY(gui.waitForFinished(60000));
    QVERIFY2(gui.exitStatus() == QProcess::NormalExit && gui.exitCode() == 0, gui.readAllStandardError().constData());
    const QImage image(out);
    QCOMPARE(image.size(), QSize(800, 600));
    save_for_inspection(image, QStringLiteral("command-line.png"));
    QVERIFY2(distinct_colours(image) > 200, qPrintable(QString::number(distinct_colours(image))));
    QVERIFY(mesh_pixel_share(image, QRect(0, 60, 450, 480)) > 0.05);
  }

  void commandLineFailsOnBadFile() {
    QTemporaryDir dir;
    const QString bad = dir.filePath(QStringLiteral("bad.obj"));
    QFile file(bad);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("v 0 0 0\nf 1 2 3\n");
    file.close();
    const QString out = dir.filePath(QStringLiteral("shot.png"));
    QProcess gui;
    gui.start(QStringLiteral(POLYSTREAM_GUI_BINARY), {bad, QStringLiteral("--screenshot"), out});
    QVERIFY(gui.waitForFinished(60000));
    QCOMPARE(gui.exitStatus(), QProcess::NormalExit);
    QCOMPARE(gui.exitCode(), 1);
    const QString error = QString::fromUtf8(gui.readAllStandardError());
    QVERIFY2(error.contains(QStringLiteral("polystream-gui: ") + bad + QStringLiteral(": line 2: ")), qPrintable(error));
    QVERIFY(!QFileInfo::exists(out));

    gui.start(QStringLiteral(POLYSTREAM_GUI_BINARY), {sample_mesh(), QStringLiteral("--screenshot"), out,
                                                       QStringLiteral("--size"), QStringLiteral("huge")});
    QVERIFY(gui.waitForFinished(60000));
    QCOMPARE(gui.exitCode(), 1);
    QVERIFY(QString::fromUtf8(gui.readAllStandardError()).contains(QStringLiteral("--size")));
  }

 private:
};

QTEST_MAIN(GuiSmokeTest)
#include "gui_smoke_test.moc"
