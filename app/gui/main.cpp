// polystream-gui [FILE] [--view mesh|traversal|layout|reorder|compression] [--coder C] [--focus F]
//                [--direction D] [--step K] [--faces B:E] [--vertices B:E] [--order stored|compact]
//                [--select-face F] [--hover-faces B:E]
//                [--method M [--apply]] [--bits B | --lossless]
//                [--colouring degree|order|uniform|vertex-order|vertex-span] [--screenshot OUT.png] [--size WxH]
//
// Opens FILE (by default a teaching mesh shipped in resources/meshes) in the main window, in
// the mesh view or the traversal view (coder C, the degree coder's focus strategy F, encoding
// or decoding, K steps applied), the layout view (the diagram zoomed to faces B:E and vertices
// B:E, "B:" for the rest; rows as stored or in first-use order; face F picked as a click in 3D
// picks it, faces B:E hovered), the reorder view (method M previewed) or the compression view
// (every coder at B bits). Interactively, what --view and --colouring do not say comes from the
// last session's settings. With --screenshot it renders that state at --size (default
// 1280x800) into OUT.png and exits: 0 when the image was written, 1 with a message on stderr
// when the file cannot be read, the coder fails, K is beyond the trace, F beyond the faces or
// the image cannot be written. That batch mode is how the GUI is tested without a person.

#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>

#include <cstdio>
#include <limits>
#include <optional>

#include "core/reorder/reorder.h"
#include "widgets/compression_panel.h"
#include "widgets/layout_controller.h"
#include "widgets/layout_inspector.h"
#include "widgets/main_window.h"
#include "widgets/reorder_panel.h"
#include "widgets/traversal_controller.h"

namespace {

std::optional<QSize> parse_size(const QString& text) {
  const QStringList parts = text.toLower().split(QLatin1Char('x'));
  if (parts.size() != 2) return std::nullopt;
  bool width_ok = false, height_ok = false;
  const int width = parts[0].toInt(&width_ok), height = parts[1].toInt(&height_ok);
  if (!width_ok || !height_ok || width < 64 || height < 64 || width > 8192 || height > 8192) return std::nullopt;
  return QSize(width, height);
}

std::optional<ps::gui::FaceColouring> parse_colouring(const QString& name) {
  if (name == QLatin1String("degree")) return ps::gui::FaceColouring::degree;
  if (name == QLatin1String("order")) return ps::gui::FaceColouring::order;
  if (name == QLatin1String("uniform")) return ps::gui::FaceColouring::uniform;
  if (name == QLatin1String("vertex-order")) return ps::gui::FaceColouring::vertex_order;
  if (name == QLatin1String("vertex-span")) return ps::gui::FaceColouring::vertex_span;
  return std::nullopt;
}

// The default mesh next to an installed binary, else the one in the source tree it was built
// from: the polygon teaching mesh in the traversal view, the sample house in the mesh view.
QString default_mesh(ps::gui::InspectorView view) {
  const QString name = view == ps::gui::InspectorView::traversal ? QStringLiteral("teaching-polygons.obj")
                                                                  : QStringLiteral("sample.obj");
  const QString candidates[] = {
      QCoreApplication::applicationDirPath() + QStringLiteral("/../share/polystream/meshes/") + name,
      QStringLiteral(POLYSTREAM_RESOURCES "/meshes/") + name,
  };
  for (const QString& candidate : candidates)
    if (QFileInfo::exists(candidate)) return QFileInfo(candidate).canonicalFilePath();
  return {};
}

void fail(const QString& message) { std::fprintf(stderr, "polystream-gui: %s\n", qUtf8Printable(message)); }

// "B:E" (E > B) or "B:" (to the end) as [B, E); nullopt when malformed.
std::optional<ps::gui::FaceSpan> parse_span(const QString& text) {
  const QStringList parts = text.split(QLatin1Char(':'));
  if (parts.size() != 2) return std::nullopt;
  bool begin_ok = false, end_ok = true;
  const qulonglong begin = parts[0].toULongLong(&begin_ok);
  const qulonglong end = parts[1].isEmpty() ? std::numeric_limits<qulonglong>::max() : parts[1].toULongLong(&end_ok);
  if (!begin_ok || !end_ok || end <= begin) return std::nullopt;
  return ps::gui::FaceSpan{begin, end};
}

}  // namespace

int main(int argc, char** argv) {
  // VTK needs its OpenGL core profile requested before any widget exists.
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("Polystream"));
  QApplication::setApplicationName(QStringLiteral("polystream-gui"));

  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral("Polystream mesh inspector."));
  parser.addHelpOption();
  parser.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("Mesh file to open (default: a teaching mesh)."));
  const QCommandLineOption screenshot_option(QStringLiteral("screenshot"),
                                             QStringLiteral("Render FILE into OUT.png and exit."), QStringLiteral("OUT.png"));
  const QCommandLineOption size_option(QStringLiteral("size"), QStringLiteral("Window size (default 1280x800)."),
                                       QStringLiteral("WxH"), QStringLiteral("1280x800"));
  const QCommandLineOption colouring_option(QStringLiteral("colouring"),
                                            QStringLiteral("Face colouring: degree (the default; order in the layout view), order, "
                                                           "uniform, vertex-order or vertex-span."),
                                            QStringLiteral("NAME"));
  const QCommandLineOption view_option(QStringLiteral("view"),
                                       QStringLiteral("View: mesh (default), traversal, layout, reorder or compression."),
                                       QStringLiteral("V"), QStringLiteral("mesh"));
  const QCommandLineOption method_option(QStringLiteral("method"),
                                         QStringLiteral("Reorder view: the method previewed (as `polystream reorder --method`)."),
                                         QStringLiteral("M"));
  const QCommandLineOption bits_option(QStringLiteral("bits"), QStringLiteral("Compression view: quantization bits, 8..24."),
                                       QStringLiteral("B"));
  const QCommandLineOption apply_option(QStringLiteral("apply"),
                                        QStringLiteral("Reorder view: apply the previewed method (the 3D view then shows the new order)."));
  const QCommandLineOption lossless_option(QStringLiteral("lossless"), QStringLiteral("Compression view: lossless positions."));
  const QCommandLineOption coder_option(
      QStringLiteral("coder"),
      QStringLiteral("Traversal coder: degree (default), facefixer, facefixer-reverse, facefixer-grids, edgebreaker."),
      QStringLiteral("C"), QStringLiteral("degree"));
  const QCommandLineOption focus_option(
      QStringLiteral("focus"), QStringLiteral("Degree coder focus: current, zero, zero-or-one (default), breadth-first."),
      QStringLiteral("F"), QStringLiteral("zero-or-one"));
  const QCommandLineOption direction_option(QStringLiteral("direction"),
                                            QStringLiteral("Traversal direction: encode (default) or decode."),
                                            QStringLiteral("D"), QStringLiteral("encode"));
  const QCommandLineOption step_option(QStringLiteral("step"), QStringLiteral("Traversal steps applied (default 0)."),
                                       QStringLiteral("K"), QStringLiteral("0"));
  const QCommandLineOption faces_option(QStringLiteral("faces"),
                                        QStringLiteral("Layout view: show faces B to E-1 (B: for the rest)."), QStringLiteral("B:E"));
  const QCommandLineOption vertices_option(QStringLiteral("vertices"),
                                           QStringLiteral("Layout view: show vertices B to E-1 (B: for the rest)."),
                                           QStringLiteral("B:E"));
  const QCommandLineOption order_option(QStringLiteral("order"),
                                        QStringLiteral("Layout view: rows in the vertex order as stored (default) or compact (first use)."),
                                        QStringLiteral("O"), QStringLiteral("stored"));
  const QCommandLineOption select_option(
      QStringLiteral("select-face"),
      QStringLiteral("Layout view: face F picked, as a click on it in 3D (selected, its column and rows marked)."),
      QStringLiteral("F"));
  const QCommandLineOption hover_option(QStringLiteral("hover-faces"),
                                        QStringLiteral("Layout view: faces B to E-1 hovered, as the cursor on their column."),
                                        QStringLiteral("B:E"));
  for (const QCommandLineOption* option : {&screenshot_option, &size_option, &colouring_option, &view_option, &coder_option,
                                           &focus_option, &direction_option, &step_option, &method_option, &bits_option,
                                           &lossless_option, &apply_option, &faces_option, &vertices_option, &order_option, &select_option, &hover_option})
    parser.addOption(*option);
  parser.process(app);

  const std::optional<ps::gui::InspectorView> view = ps::gui::inspector_view_from_name(parser.value(view_option));
  if (!view) {
    fail(QStringLiteral("--view: expected mesh, traversal, layout, reorder or compression, got \"%1\"").arg(parser.value(view_option)));
    return 1;
  }
  const QString colouring_name = parser.isSet(colouring_option)          ? parser.value(colouring_option)
                                 : *view == ps::gui::InspectorView::layout ? QStringLiteral("order")
                                                                           : QStringLiteral("degree");
  const std::optional<ps::gui::FaceColouring> colouring = parse_colouring(colouring_name);
  if (!colouring) {
    fail(QStringLiteral("--colouring: expected degree, order, uniform, vertex-order or vertex-span, got \"%1\"")
             .arg(colouring_name));
    return 1;
  }
  std::optional<ps::gui::FaceSpan> faces, vertices, hovered;
  for (const auto& [option, span] : {std::pair{&faces_option, &faces}, std::pair{&vertices_option, &vertices},
                                     std::pair{&hover_option, &hovered}}) {
    if (!parser.isSet(*option)) continue;
    *span = parse_span(parser.value(*option));
    if (!*span) {
      fail(QStringLiteral("--%1: expected B:E with E > B, or B:, got \"%2\"").arg(option->names().front(), parser.value(*option)));
      return 1;
    }
  }
  std::optional<std::uint64_t> picked;
  if (parser.isSet(select_option)) {
    bool face_ok = false;
    picked = parser.value(select_option).toULongLong(&face_ok);
    if (!face_ok) {
      fail(QStringLiteral("--select-face: expected a face number, got \"%1\"").arg(parser.value(select_option)));
      return 1;
    }
  }
  const QString order = parser.value(order_option);
  if (order != QLatin1String("stored") && order != QLatin1String("compact")) {
    fail(QStringLiteral("--order: expected stored or compact, got \"%1\"").arg(order));
    return 1;
  }
  std::optional<ps::ReorderMethod> method;
  if (parser.isSet(method_option)) {
    method = ps::reorder_method_from_name(parser.value(method_option).toStdString());
    if (!method) {
      QStringList names;
      for (const ps::ReorderMethod m : ps::all_reorder_methods()) names << QString::fromLatin1(ps::reorder_method_name(m).data());
      fail(QStringLiteral("--method: expected one of %1, got \"%2\"").arg(names.join(QStringLiteral(", ")), parser.value(method_option)));
      return 1;
    }
  }
  std::optional<unsigned> bits;
  if (parser.isSet(bits_option)) {
    bool bits_ok = false;
    const unsigned value = parser.value(bits_option).toUInt(&bits_ok);
    if (!bits_ok || value < ps::Quantization::kMinBits || value > ps::Quantization::kMaxBits) {
      fail(QStringLiteral("--bits: expected 8 to 24, got \"%1\"").arg(parser.value(bits_option)));
      return 1;
    }
    bits = value;
  }
  ps::gui::TraversalSettings settings;
  const std::optional<ps::ConnectivityCoder> coder =
      ps::connectivity_coder_from_name(parser.value(coder_option).toStdString());
  if (!coder) {
    fail(QStringLiteral("--coder: expected degree, facefixer, facefixer-reverse, facefixer-grids or edgebreaker, got \"%1\"")
             .arg(parser.value(coder_option)));
    return 1;
  }
  settings.coder = *coder;
  const auto focus = ps::gui::focus_from_name(parser.value(focus_option).toStdString());
  if (!focus) {
    fail(QStringLiteral("--focus: expected current, zero, zero-or-one or breadth-first, got \"%1\"").arg(parser.value(focus_option)));
    return 1;
  }
  settings.focus = *focus;
  const QString direction = parser.value(direction_option);
  if (direction != QLatin1String("encode") && direction != QLatin1String("decode")) {
    fail(QStringLiteral("--direction: expected encode or decode, got \"%1\"").arg(direction));
    return 1;
  }
  settings.direction = direction == QLatin1String("decode") ? ps::TraceHeader::Direction::decode
                                                            : ps::TraceHeader::Direction::encode;
  bool step_ok = false;
  const qulonglong step = parser.value(step_option).toULongLong(&step_ok);
  if (!step_ok) {
    fail(QStringLiteral("--step: expected a number of steps, got \"%1\"").arg(parser.value(step_option)));
    return 1;
  }

  const std::optional<QSize> size = parse_size(parser.value(size_option));
  if (!size) {
    fail(QStringLiteral("--size: expected WIDTHxHEIGHT between 64x64 and 8192x8192, got \"%1\"").arg(parser.value(size_option)));
    return 1;
  }
  const QStringList positional = parser.positionalArguments();
  if (positional.size() > 1) {
    fail(QStringLiteral("expected at most one FILE, got %1").arg(positional.size()));
    return 1;
  }
  const QString file = positional.isEmpty() ? default_mesh(*view) : positional.front();
  const QString screenshot = parser.value(screenshot_option);
  const bool apply = parser.isSet(apply_option);

  ps::gui::MainWindow window;
  window.resize(*size);
  // A screenshot is of the state the command line names, whatever the last session left.
  if (screenshot.isEmpty()) window.restoreSettings();
  if (!screenshot.isEmpty() || parser.isSet(colouring_option)) window.setColouring(*colouring);
  window.traversal()->setSettings(settings);
  window.layout()->controller()->setRequestedRange(faces, vertices);
  window.layout()->controller()->setRequestedHover(hovered);
  window.layout()->controller()->setRequestedPick(picked);
  // A face the mesh does not have is an error, as a step beyond the trace is.
  QObject::connect(&window, &ps::gui::MainWindow::meshShown, &app, [&, checked = false]() mutable {
    if (checked || !picked) return;
    checked = true;
    const std::size_t count = window.shownMesh() ? window.shownMesh()->face_count() : 0;
    if (*picked >= count) {
      fail(QStringLiteral("--select-face %1: the mesh has %2 faces").arg(*picked).arg(count));
      if (!screenshot.isEmpty()) QApplication::exit(1);
    }
  });
  window.layout()->controller()->setOrder(order == QLatin1String("compact") ? ps::gui::LayoutOrder::compact
                                                                            : ps::gui::LayoutOrder::stored);
  if (method) {
    ps::ReorderOptions reorder = window.reorderPanel()->options();
    reorder.method = *method;
    window.reorderPanel()->setOptions(reorder);
  }
  if (bits || parser.isSet(lossless_option))
    window.compressionPanel()->setPrecision(bits.value_or(window.compressionPanel()->bits()), parser.isSet(lossless_option));
  if (!screenshot.isEmpty() || parser.isSet(view_option)) window.setView(*view);
  bool stepped = false;
  // The requested step once the first run is there (interactive too).
  QObject::connect(&window, &ps::gui::MainWindow::traversalShown, &app, [&] {
    if (stepped) return;
    stepped = true;
    if (step > window.traversal()->stepCount()) {
      fail(QStringLiteral("--step %1: the traversal has %2 steps").arg(step).arg(window.traversal()->stepCount()));
      if (!screenshot.isEmpty()) QApplication::exit(1);
      return;
    }
    window.traversal()->setPosition(std::size_t(step));
  });
  if (screenshot.isEmpty()) {
    if (apply)  // once, on the first preview
      QObject::connect(window.reorderPanel(), &ps::gui::ReorderPanel::previewReady, &app, [&, applied = false]() mutable {
        if (!applied) applied = window.reorderPanel()->apply();
      });
    window.show();
    if (!file.isEmpty()) window.openFile(file);
    return app.exec();
  }

  if (file.isEmpty()) {
    fail(QStringLiteral("no FILE given and no default mesh found"));
    return 1;
  }
  window.setInteractive(false);
  window.show();
  const auto save = [&] {
    // Once the event loop has laid the window out.
    QTimer::singleShot(0, &app, [&] {
      if (!window.saveScreenshot(screenshot)) {
        fail(QStringLiteral("%1: could not write the image").arg(screenshot));
        QApplication::exit(1);
        return;
      }
      QApplication::exit(0);
    });
  };
  if (*view == ps::gui::InspectorView::traversal) {
    QObject::connect(&window, &ps::gui::MainWindow::traversalShown, &app, [&] {
      if (step <= window.traversal()->stepCount()) save();
    });
    QObject::connect(&window, &ps::gui::MainWindow::traversalFailed, &app, [](const QString& message) {
      fail(message);
      QApplication::exit(1);
    });
  } else if (*view == ps::gui::InspectorView::layout) {
    // The diagram of the requested range at the dock's size, and the metrics.
    QObject::connect(window.layout(), &ps::gui::LayoutInspector::shown, &app, save);
  } else if (*view == ps::gui::InspectorView::reorder) {
    // With --apply the picture is of the mesh after Apply: the panel then previews the method
    // again on the reordered mesh, and that second preview is the one shown.
    QObject::connect(window.reorderPanel(), &ps::gui::ReorderPanel::previewReady, &app, [&, applied = false]() mutable {
      if (apply && !applied) {
        applied = true;
        window.reorderPanel()->apply();
        return;
      }
      save();
    });
    QObject::connect(window.reorderPanel(), &ps::gui::ReorderPanel::previewFailed, &app, [](const QString& message) {
      fail(message);
      QApplication::exit(1);
    });
  } else if (*view == ps::gui::InspectorView::compression) {
    QObject::connect(window.compressionPanel(), &ps::gui::CompressionPanel::resultsShown, &app, save);
    QObject::connect(window.compressionPanel(), &ps::gui::CompressionPanel::runFailed, &app, [](const QString& message) {
      fail(message);
      QApplication::exit(1);
    });
  } else {
    // The statistics follow the mesh (they are computed after it is shown): grab the window
    // when both are there.
    QObject::connect(&window, &ps::gui::MainWindow::statisticsShown, &app, save);
  }
  QObject::connect(&window, &ps::gui::MainWindow::loadFailed, &app, [](const QString&, const QString& message) {
    fail(message);
    QApplication::exit(1);
  });
  window.openFile(file);
  return app.exec();
}
