// The compression view under Xvfb (QtTest): every coder's numbers for a teaching mesh equal
// `polystream encode --json` for the same coder and precision; every round trip passes; a
// failing round trip (a decoder that damages the result, one that throws) is shown in the
// window with its message, no crash; Save writes the coder's container atomically and an
// unwritable path is an error in the panel; Cancel; `--view compression --screenshot` waits
// for the results.
#include <QtTest>

#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QPainter>
#include <QProcess>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>

#include <memory>

#include "core/common/error.h"
#include "core/io/io.h"
#include "widgets/compression_panel.h"
#include "widgets/compression_run.h"
#include "widgets/main_window.h"
#include "tests/gui/gui_test_case.h"
#include "tests/gui/render_compare.h"

namespace {

QString teaching(const char* name) { return QStringLiteral(POLYSTREAM_RESOURCES "/meshes/") + QLatin1String(name); }

std::shared_ptr<const ps::IndexedMesh> load(const QString& path) {
  return std::make_shared<ps::IndexedMesh>(ps::load_mesh(path.toStdString()).mesh);
}

QJsonObject cli_json(const QStringList& arguments) {
  QProcess cli;
  cli.start(QStringLiteral(POLYSTREAM_CLI_BINARY), arguments);
  if (!cli.waitForFinished(60000) || cli.exitCode() != 0) {
    qWarning("%s", cli.readAllStandardError().constData());
    return {};
  }
  return QJsonDocument::fromJson(cli.readAllStandardOutput()).object();
}

bool wait_results(ps::gui::CompressionPanel& panel) {
  QSignalSpy shown(&panel, &ps::gui::CompressionPanel::resultsShown);
  return shown.wait(120000);
}

qint64 integer(const QJsonObject& object, const char* key) { return object.value(QLatin1String(key)).toVariant().toLongLong(); }

}  // namespace

class CompressionViewTest : public ps::gui::testing::GuiTestCase {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(useThrowawaySettings("compression_view_test"));
    QVERIFY(temp_.isValid());
  }

  void everyCoderIsListed() {
    const std::vector<ps::gui::CoderSetup> setups = ps::gui::compression_coders();
    QCOMPARE(setups.size(), std::size_t(8));  // degree x 4 foci, facefixer x 3, edgebreaker
    QCOMPARE(setups.front().name, QStringLiteral("degree (zero-or-one)"));
    QCOMPARE(setups.back().name, QStringLiteral("edgebreaker"));
  }

  // The panel's numbers are the command line's, for every coder it can name.
  void numbersMatchTheCommandLine_data() {
    QTest::addColumn<QString>("mesh");
    QTest::addColumn<int>("bits");  // 0: lossless
    QTest::newRow("torus-12") << QStringLiteral("teaching-torus.obj") << 12;
    QTest::newRow("polygons-8") << QStringLiteral("teaching-polygons.obj") << 8;
    QTest::newRow("hole-20") << QStringLiteral("teaching-hole.obj") << 20;
    QTest::newRow("hole-lossless") << QStringLiteral("teaching-hole.obj") << 0;
  }
  void numbersMatchTheCommandLine() {
    QFETCH(QString, mesh);
    QFETCH(int, bits);
    const QString input = teaching(mesh.toLatin1().constData());
    ps::gui::CompressionPanel panel;
    panel.setPrecision(bits == 0 ? 12u : unsigned(bits), bits == 0);
    panel.setMesh(load(input), mesh);
    QVERIFY(panel.isBusy());
    QVERIFY(wait_results(panel));
    const std::vector<ps::gui::CoderResult>& results = panel.results();
    QCOMPARE(results.size(), ps::gui::compression_coders().size());
    QCOMPARE(panel.table()->rowCount(), int(results.size()));
    int compared = 0;
    for (std::size_t r = 0; r < results.size(); ++r) {
      const ps::gui::CoderResult& result = results[r];
      QVERIFY2(result.round_trip, qPrintable(result.message));
      QCOMPARE(panel.table()->item(int(r), ps::gui::kRoundTripColumn)->text(), QStringLiteral("pass"));
      // The command line encodes with the default focus only.
      if (result.setup.coder == ps::ConnectivityCoder::degree &&
          result.setup.focus != ps::ConnectivityOptions::Focus::zero_or_one_slot)
        continue;
      const QString out = temp_.filePath(QStringLiteral("%1-%2-%3.psc").arg(mesh).arg(bits).arg(r));
      const QString coder = QString::fromLatin1(ps::connectivity_coder_name(result.setup.coder).data());
      QStringList arguments{QStringLiteral("encode"), input, out, QStringLiteral("--coder"), coder, QStringLiteral("--json")};
      if (bits == 0) arguments << QStringLiteral("--lossless");
      else arguments << QStringLiteral("--bits") << QString::number(bits);
      const QJsonObject cli = cli_json(arguments);
      QVERIFY(!cli.isEmpty());
      QCOMPARE(cli.value(QStringLiteral("coder")).toString(), coder);
      QCOMPARE(qint64(result.vertices), integer(cli, "vertices"));
      QCOMPARE(result.connectivity_bits, cli.value(QStringLiteral("connectivity_bits")).toDouble());
      QCOMPARE(result.label_bits, cli.value(QStringLiteral("label_bits")).toDouble());
      QCOMPARE(result.geometry_bits, cli.value(QStringLiteral("geometry_bits")).toDouble());
      QCOMPARE(qint64(result.total_bytes), integer(cli, "total_bytes"));
      QCOMPARE(qint64(result.attribute_bytes), integer(cli, "attribute_bytes"));
      QCOMPARE(result.bpv_connectivity, cli.value(QStringLiteral("bpv_connectivity")).toDouble());
      QCOMPARE(result.bpv_geometry, cli.value(QStringLiteral("bpv_geometry")).toDouble());
      QCOMPARE(result.bpv_total, cli.value(QStringLiteral("bpv_total")).toDouble());
      QCOMPARE(qint64(result.splits), integer(cli, "splits"));
      QCOMPARE(qint64(result.merges), integer(cli, "merges"));
      // The file the command line wrote is the container the panel holds, byte for byte.
      QFile file(out);
      QVERIFY(file.open(QIODevice::ReadOnly));
      const QByteArray bytes = file.readAll();
      QCOMPARE(std::vector<std::uint8_t>(bytes.begin(), bytes.end()), *result.bytes);
      // And the table shows these numbers.
      const QLocale english(QLocale::English);
      QCOMPARE(panel.table()->item(int(r), ps::gui::kConnectivityColumn)->text(), QString::number(result.bpv_connectivity, 'f', 3));
      QCOMPARE(panel.table()->item(int(r), ps::gui::kAttributesColumn)->text(), english.toString(qulonglong(result.attribute_bytes)));
      QCOMPARE(panel.table()->item(int(r), ps::gui::kBytesColumn)->text(), english.toString(qulonglong(result.total_bytes)));
      ++compared;
    }
    QCOMPARE(compared, 5);
    QVERIFY(panel.messageLabel()->text().contains(QStringLiteral("all round trips pass")));
  }

  // A mesh with every kind of attribute: its raw attribute section is the CLI's attribute_bytes,
  // in its own column and named in the status line.
  void attributeBytesAreShownApart() {
    const QString input = QStringLiteral(POLYSTREAM_TEST_DATA "/compress/decorated.ply");
    ps::gui::CompressionPanel panel;
    panel.setMesh(load(input), QStringLiteral("decorated.ply"));
    QVERIFY(wait_results(panel));
    const QJsonObject cli = cli_json({QStringLiteral("encode"), input, temp_.filePath(QStringLiteral("decorated.psc")),
                                      QStringLiteral("--bits"), QStringLiteral("12"), QStringLiteral("--json")});
    QVERIFY(!cli.isEmpty());
    const qint64 attributes = integer(cli, "attribute_bytes");
    QVERIFY(attributes > 100);
    for (int r = 0; r < panel.table()->rowCount(); ++r) {
      QCOMPARE(qint64(panel.results()[std::size_t(r)].attribute_bytes), attributes);
      QCOMPARE(panel.table()->item(r, ps::gui::kAttributesColumn)->text(), QLocale(QLocale::English).toString(attributes));
      QVERIFY(panel.results()[std::size_t(r)].total_bytes > std::uint64_t(attributes));
    }
    const QString text = panel.messageLabel()->text();
    QVERIFY2(text.contains(QStringLiteral("Bytes include %1 bytes of raw attributes (nx, ny, nz, red, green, blue, ...)")
                               .arg(QLocale(QLocale::English).toString(attributes))),
             qPrintable(text));

    ps::gui::CompressionPanel plain;
    plain.setMesh(load(teaching("teaching-cube.obj")), QStringLiteral("cube"));
    QVERIFY(wait_results(plain));
    // The cube file's only attributes are its comment lines.
    const std::uint64_t comments = plain.results().front().attribute_bytes;
    QVERIFY(comments > 0 && comments < 200);
    QVERIFY2(plain.messageLabel()->text().endsWith(QStringLiteral(" Bytes include %1 bytes of raw attributes (comments), stored uncoded by every coder.").arg(comments)),
             qPrintable(plain.messageLabel()->text()));
  }

  // The torus has a handle: every coder reports its merge.
  void theTorusHasAMerge() {
    ps::gui::CompressionPanel panel;
    panel.setMesh(load(teaching("teaching-torus.obj")), QStringLiteral("torus"));
    QVERIFY(wait_results(panel));
    for (const ps::gui::CoderResult& result : panel.results()) QCOMPARE(result.merges, std::uint64_t(1));
  }

  // A decoder that damages the mesh, and one that throws: FAIL with the message, in the window.
  void aFailingRoundTripIsShown() {
    ps::gui::MainWindow window;
    window.setInteractive(false);
    window.resize(1280, 800);
    window.show();
    window.setView(ps::gui::InspectorView::compression);
    ps::gui::CompressionPanel* panel = window.compressionPanel();
    panel->setDecoder([](const ps::CodedMesh& coded, const std::string& source) {
      ps::IndexedMesh mesh = ps::decode_mesh(coded, source);
      mesh.positions[0][0] += 1.0;
      return mesh;
    });
    window.openFile(teaching("teaching-cube.obj"));
    QVERIFY(wait_results(*panel));
    for (int r = 0; r < panel->table()->rowCount(); ++r) {
      QCOMPARE(panel->table()->item(r, ps::gui::kRoundTripColumn)->text(), QStringLiteral("FAIL"));
      QVERIFY(panel->table()->item(r, ps::gui::kRoundTripColumn)->toolTip().startsWith(QStringLiteral("the decoded mesh differs: ")));
    }
    QVERIFY(!panel->results().front().round_trip);
    const QString text = panel->messageLabel()->text();
    QVERIFY2(text.contains(QStringLiteral("Round trip failed: degree (zero-or-one): the decoded mesh differs: ")), qPrintable(text));

    panel->setDecoder([](const ps::CodedMesh&, const std::string& source) -> ps::IndexedMesh {
      throw ps::Error(source, ps::Location::byte(7), "a damaged stream");
    });
    panel->run();
    QVERIFY(wait_results(*panel));
    QCOMPARE(panel->results().back().message, QStringLiteral("teaching-cube.obj: byte 7: a damaged stream"));
    QVERIFY(panel->messageLabel()->text().contains(QStringLiteral("edgebreaker: teaching-cube.obj: byte 7: a damaged stream")));
    QVERIFY(window.isVisible());
  }

  void saveTheChosenCodersFile() {
    ps::gui::CompressionPanel panel;
    panel.setMesh(load(teaching("teaching-polygons.obj")), QStringLiteral("polygons"));
    QVERIFY(wait_results(panel));
    const QString path = temp_.filePath(QStringLiteral("saved.psc"));
    QVERIFY(panel.saveCoded(4, path));
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray bytes = file.readAll();
    QCOMPARE(std::vector<std::uint8_t>(bytes.begin(), bytes.end()), *panel.results()[4].bytes);
    QVERIFY(panel.messageLabel()->text().startsWith(QStringLiteral("Saved ")));
    // It opens as a compressed file of that coder.
    const ps::CodedMesh coded = ps::read_coded_mesh(*panel.results()[4].bytes, "saved.psc");
    QVERIFY(coded.coder == panel.results()[4].setup.coder);

    const QString bad = temp_.filePath(QStringLiteral("missing/dir/saved.psc"));
    QVERIFY(!panel.saveCoded(0, bad));
    QVERIFY2(panel.messageLabel()->text().contains(QStringLiteral("missing/dir/saved.psc")), qPrintable(panel.messageLabel()->text()));
    QVERIFY(!QFileInfo::exists(bad));
    QVERIFY(!panel.saveCoded(99, path));
  }

  void cancelStopsTheRun() {
    ps::gui::CompressionPanel panel;
    QSignalSpy shown(&panel, &ps::gui::CompressionPanel::resultsShown);
    panel.setMesh(load(teaching("teaching-hole.obj")), QStringLiteral("hole"));
    QVERIFY(panel.isBusy());
    panel.cancel();
    QTRY_VERIFY_WITH_TIMEOUT(!panel.isBusy(), 60000);
    QVERIFY(panel.results().empty());
    QCOMPARE(panel.messageLabel()->text(), QStringLiteral("Cancelled."));
    QVERIFY(shown.isEmpty());
    // Changing the bits runs again.
    panel.bitsBox()->setValue(10);
    QVERIFY(wait_results(panel));
    QCOMPARE(panel.results().size(), ps::gui::compression_coders().size());
  }

  // Each coder's row appears when it is done, before the others have run.
  void rowsAppearAsCodersFinish() {
    ps::gui::CompressionPanel panel;
    panel.setDecoder([](const ps::CodedMesh& coded, const std::string& source) {
      QThread::msleep(400);  // every coder takes at least this long: the run lasts > 3 s
      return ps::decode_mesh(coded, source);
    });
    panel.setMesh(load(teaching("teaching-cube.obj")), QStringLiteral("cube"));
    QTRY_VERIFY_WITH_TIMEOUT(panel.table()->rowCount() > 0, 30000);
    QVERIFY(panel.isBusy());
    QVERIFY(panel.table()->rowCount() < int(ps::gui::compression_coders().size()));
    QCOMPARE(panel.table()->item(0, 0)->text(), QStringLiteral("degree (zero-or-one)"));
    QVERIFY(panel.results().empty());  // results() is the finished run only
    QVERIFY(wait_results(panel));
    QCOMPARE(panel.table()->rowCount(), int(ps::gui::compression_coders().size()));
  }

  // A named state against a baseline: the panel alone at a fixed size, the torus at 12 bits;
  // the encode and decode times vary and are masked. The same mesh at 9 bits must fail.
  void namedStateMatchesTheBaseline() {
    using ps::gui::testing::differing_fraction;
    const QString path = QStringLiteral(POLYSTREAM_TEST_DATA "/gui/compression-torus-12.png");
    ps::gui::CompressionPanel panel;
    panel.setFixedSize(760, 360);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    panel.setPrecision(12, false);
    panel.setMesh(load(teaching("teaching-torus.obj")), QStringLiteral("teaching-torus.obj"));
    QVERIFY(wait_results(panel));
    const auto grab = [&panel] {
      QCoreApplication::processEvents();
      QImage image = panel.grab().toImage().convertToFormat(QImage::Format_RGB32);
      QTableWidget* table = panel.table();
      QPainter painter(&image);
      for (const int column : {ps::gui::kEncodeColumn, ps::gui::kDecodeColumn}) {
        const QPoint top = table->viewport()->mapTo(&panel, QPoint(table->columnViewportPosition(column), 0));
        painter.fillRect(QRect(top, QSize(table->columnWidth(column), table->viewport()->height())), Qt::magenta);
      }
      return image;
    };
    const QImage image = grab();
    ps::gui::testing::save_for_inspection(image, QStringLiteral("compression-baseline-actual.png"));
    const QImage baseline = ps::gui::testing::baseline_image(image, path);
    QVERIFY2(!baseline.isNull(), qPrintable(path));
    const double same = differing_fraction(image, baseline, ps::gui::testing::kPixelTolerance);
    QVERIFY2(same <= ps::gui::testing::kMaxDifferingWidgetFraction, qPrintable(QStringLiteral("%1 of the pixels differ").arg(same)));
    panel.setPrecision(9, false);
    QVERIFY(wait_results(panel));
    const double wrong = differing_fraction(grab(), baseline, ps::gui::testing::kPixelTolerance);
    qInfo("the baseline state differs from it in %g of the pixels, 9 bits instead of 12 in %g", same, wrong);
    QVERIFY2(wrong > 2 * ps::gui::testing::kMaxDifferingWidgetFraction, qPrintable(QStringLiteral("9 bits change only %1").arg(wrong)));
  }

  void commandLineScreenshotWaitsForTheResults() {
    const QString out = temp_.filePath(QStringLiteral("compression.png"));
    QProcess gui;
    gui.start(QStringLiteral(POLYSTREAM_GUI_BINARY), {teaching("teaching-torus.obj"), QStringLiteral("--view"), QStringLiteral("compression"),
                                                       QStringLiteral("--bits"), QStringLiteral("14"), QStringLiteral("--screenshot"), out,
                                                       QStringLiteral("--size"), QStringLiteral("1000x700")});
    QVERIFY(gui.waitForFinished(120000));
    QVERIFY2(gui.exitCode() == 0, gui.readAllStandardError().constData());
    QCOMPARE(QImage(out).size(), QSize(1000, 700));
    gui.start(QStringLiteral(POLYSTREAM_GUI_BINARY), {teaching("teaching-torus.obj"), QStringLiteral("--view"), QStringLiteral("compression"),
                                                       QStringLiteral("--bits"), QStringLiteral("30"), QStringLiteral("--screenshot"), out});
    QVERIFY(gui.waitForFinished(60000));
    QCOMPARE(gui.exitCode(), 1);
    QVERIFY(QString::fromUtf8(gui.readAllStandardError()).contains(QStringLiteral("--bits: expected 8 to 24, got \"30\"")));
  }

 private:
  QTemporaryDir temp_;
};

QTEST_MAIN(CompressionViewTest)
#include "compression_view_test.moc"
