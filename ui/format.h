#pragma once

#include <QString>

#include <complex>
#include <optional>

namespace armtune::ui {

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
