#pragma once

#include <array>
#include <complex>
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

/// x for people, to its accuracy (absolute, e.g. from accuracy.h): "0" where |x| <= accuracy
/// (the computed value is rounding noise), otherwise x with significantDigits, or fewer where
/// the accuracy leaves fewer: the digits down to the first decimal place whose unit is at
/// least the accuracy (at least 1; "0.5" for 0.5000000123 known to 1.5e-8). An accuracy of 0, or
/// one that is not a number or infinite (not estimated), leaves formatNumber(x). "-" for a
/// non-finite x.
std::string formatToAccuracy(double x, double accuracy, int significantDigits = 10);

/// z for people, to its accuracy: both parts through formatToAccuracy(), "a + bi" / "a - bi",
/// and "a" alone where the imaginary part reads 0 (a complex pair whose imaginary part is
/// rounding noise is a real double pole).
std::string formatComplexToAccuracy(std::complex<double> z, double accuracy,
                                    int significantDigits = 10);

/// The two closed-loop poles of a 2 x 2 loop for people: each formatComplexToAccuracy(), or,
/// where they lie within 2 accuracy of each other (one double pole to the accuracy known),
/// their mean followed by " (double)" for both: "0 (double)" for the deadbeat's.
std::array<std::string, 2> formatPolePair(const std::array<std::complex<double>, 2>& poles,
                                          double accuracy, int significantDigits = 10);

} // namespace armtune
