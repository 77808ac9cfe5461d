#pragma once
// What the GUI render tests share: comparing a render with a baseline within a tolerance, and
// saving renders for a person to look at. Header-only (tests/gui/*.cpp are one test each).

#include <QImage>
#include <QtGlobal>
#include <QString>

#include <algorithm>
#include <cstdlib>

namespace ps::gui::testing {

// The render tests' tolerance: a channel may differ by this much, and this share of the
// pixels may match nothing (the command line's window lays its 3D view out a pixel
// differently from the test's, text labels then land on other pixels; a face's worth of
// pixels is several percent).
constexpr int kPixelTolerance = 24;
constexpr double kMaxDifferingFraction = 0.01;
// Panels grabbed as widgets (QPainter only: tables, text, diagrams; no 3D rendering) have no
// renderer noise and no layout shift, so their bound is tighter: a table's changed digits are
// well under 1% of a panel's pixels.
constexpr double kMaxDifferingWidgetFraction = 0.002;

// Compares two renders: a pixel of `a` matches when a pixel of `b` at most one pixel away
// has every channel within `tolerance` (llvmpipe's noise and a one-pixel shift of the
// projection pass; a face coloured wrongly does not). differing_fraction returns the larger
// share of unmatched pixels of the two directions (1 when the sizes differ).
inline double one_way(const QImage& a, const QImage& b, int tolerance) {
  std::size_t differing = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const QRgb p = a.pixel(x, y);
      bool matched = false;
      for (int dy = -1; dy <= 1 && !matched; ++dy)
        for (int dx = -1; dx <= 1 && !matched; ++dx) {
          const int u = x + dx, v = y + dy;
          if (u < 0 || v < 0 || u >= b.width() || v >= b.height()) continue;
          const QRgb q = b.pixel(u, v);
          matched = std::abs(qRed(p) - qRed(q)) <= tolerance && std::abs(qGreen(p) - qGreen(q)) <= tolerance &&
                    std::abs(qBlue(p) - qBlue(q)) <= tolerance;
        }
      if (!matched) ++differing;
    }
  return double(differing) / double(a.width() * a.height());
}
inline double differing_fraction(const QImage& a, const QImage& b, int tolerance) {
  if (a.size() != b.size() || a.isNull()) return 1.0;
  return std::max(one_way(a, b, tolerance), one_way(b, a, tolerance));
}

// Saves `image` as `name` in $POLYSTREAM_SCREENSHOT_DIR, when it is set.
inline void save_for_inspection(const QImage& image, const QString& name) {
  const QString dir = qEnvironmentVariable("POLYSTREAM_SCREENSHOT_DIR");
  if (!dir.isEmpty()) image.save(dir + QLatin1Char('/') + name);
}

// The baseline at `path` (rewritten from `image` first when POLYSTREAM_UPDATE_BASELINES is
// set), as RGB32; null when missing.
inline QImage baseline_image(const QImage& image, const QString& path) {
  if (qEnvironmentVariableIsSet("POLYSTREAM_UPDATE_BASELINES")) image.save(path);
  return QImage(path).convertToFormat(QImage::Format_RGB32);
}

}  // namespace ps::gui::testing
