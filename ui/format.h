#pragma once

#include <QString>

#include <complex>
#include <optional>

namespace armtune::ui {

/// Makes every number this process writes and shows use '.' as its decimal point, whatever the
/// locale (issue 19.1): QApplication calls setlocale(LC_ALL, ""), which gives C's printf and
/// strtod the user's decimal comma (de_DE: "0,75"), and QLocale() (spin boxes, the plots'
/// tick labels) follows the system. This puts LC_NUMERIC back to "C" and makes QLocale::c()
/// the default; the other categories (messages, character set) stay the user's. Call right
/// after constructing the QApplication, before any widget (app/main.cpp, app/plot_main.cpp).
void useDecimalPoint();

/// x with `digits` significant digits; "–" for a non-finite value, so no NaN or infinity
/// ever reaches a label.
QString formatValue(double x, int digits = 10);

/// "–" for an empty optional (not reached).
QString formatOptional(const std::optional<double>& x, int digits = 6);

/// An angle in degrees with one decimal and "°" ("-56.1°"); with `sign`, "+" before a
/// positive one.
QString formatDegrees(double degrees, bool sign = false);

/// x with `digits` significant digits, or all of its whole digits when it has more (below
/// 10^15): "26.9", "1196" (not "1.2e+03"); "–" for a non-finite value.
QString formatWhole(double x, int digits = 3);

/// "a ± bi".
QString formatComplex(const std::complex<double>& z, int digits = 10);

} // namespace armtune::ui
