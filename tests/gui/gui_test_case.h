#pragma once
// What every GUI test class starts from: VTK's OpenGL surface format set before the
// application exists (QTest calls initMain before QApplication), and settings written to a
// throwaway directory so that a test never reads or changes the user's (recent files, window
// layout, last view). Header-only (tests/gui/*.cpp are one test each).

#include <QCoreApplication>
#include <QObject>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QVTKOpenGLNativeWidget.h>

namespace ps::gui::testing {

class GuiTestCase : public QObject {
 public:
  // Found by QTEST_MAIN through the derived class.
  static void initMain() { QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat()); }

 protected:
  // Call first in initTestCase (inside QVERIFY): settings of `application` go to a temporary
  // directory removed when the test ends. False when that directory could not be made.
  bool useThrowawaySettings(const char* application) {
    if (!settings_dir_.isValid()) return false;
    QCoreApplication::setOrganizationName(QStringLiteral("PolystreamTest"));
    QCoreApplication::setApplicationName(QLatin1String(application));
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settings_dir_.path());
    return true;
  }

 private:
  QTemporaryDir settings_dir_;
};

}  // namespace ps::gui::testing
