#pragma once

#include <string>

/// @file
/// Number-to-text conversion shared by error messages and reports. Locale-independent.

namespace armtune {

/// Shortest round-trip decimal form of x ("0.1", "-0.07196384809178", "1e-06").
/// Non-finite values are written "nan", "inf" or "-inf".
std::string formatExact(double x);

/// x with the given number of significant digits (printf %.*g), locale-independent.
std::string formatNumber(double x, int significantDigits = 10);

} // namespace armtune
