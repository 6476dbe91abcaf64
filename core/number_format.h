#pragma once

#include <string>

/// @file
/// Number-to-text conversion shared by error messages and reports. Locale-independent.

namespace armtune {

/// Shortest round-trip decimal form of x ("0.1", "-0.07196384809178", "1e-06").
/// Non-finite values are written "nan", "inf" or "-inf".
std::string formatExact(double x);

/// x with the given number of significant digits (printf %.*g), locale-independent.
/// Non-finite values as formatExact(); text for people uses the functions below instead.
std::string formatNumber(double x, int significantDigits = 10);

/// A condition number (>= 1) for people: formatNumber(condition, significantDigits), or "too
/// large to estimate" where it is not finite (a matrix singular to working precision: its
/// smallest singular value is rounding noise, so the true condition is beyond 1/eps and
/// unknown).
std::string formatCondition(double condition, int significantDigits = 10);

} // namespace armtune
