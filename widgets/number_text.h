#pragma once
// Numbers as the panels show them: counts with thousands separators ("348,013"), measured
// quantities with a fixed number of decimals ("6,144.0"), always in English notation so the
// screenshots and the tests read the same on every machine. The exact value stays beside the
// text where a test or a tooltip needs it.

#include <QLocale>
#include <QString>

#include <cstdint>

namespace ps::gui {

inline QString count_text(std::uint64_t n) { return QLocale(QLocale::English).toString(qulonglong(n)); }

inline QString signed_count_text(std::int64_t n) { return QLocale(QLocale::English).toString(qlonglong(n)); }

inline QString decimal_text(double value, int decimals) {
  return QLocale(QLocale::English).toString(value, 'f', decimals);
}

// The shortest text that reads back as exactly `value` (for tooltips).
inline QString exact_text(double value) { return QString::number(value, 'g', QLocale::FloatingPointShortest); }

}  // namespace ps::gui
