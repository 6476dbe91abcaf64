#include "number_format.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace armtune {

std::string formatExact(double x) {
    if (std::isnan(x)) {
        return "nan";
    }
    if (std::isinf(x)) {
        return x > 0 ? "inf" : "-inf";
    }
    std::array<char, 64> buf{};
    const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), x);
    return std::string(buf.data(), res.ptr);
}

std::string formatNumber(double x, int significantDigits) {
    if (!std::isfinite(x)) {
        return formatExact(x);
    }
    std::array<char, 64> buf{};
    const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), x,
                                   std::chars_format::general, significantDigits);
    return std::string(buf.data(), res.ptr);
}

std::string formatCondition(double condition, int significantDigits) {
    return std::isfinite(condition) ? formatNumber(condition, significantDigits)
                                    : std::string("too large to estimate");
}

std::string formatToAccuracy(double x, double accuracy, int significantDigits) {
    if (!std::isfinite(x)) {
        return "-";
    }
    if (!(accuracy > 0.0) || !std::isfinite(accuracy)) {
        return formatNumber(x, significantDigits);
    }
    if (std::abs(x) <= accuracy) {
        return "0";
    }
    // The digits down to the first place whose unit is at least the accuracy.
    const double known =
        std::floor(std::log10(std::abs(x))) - std::ceil(std::log10(accuracy)) + 1.0;
    return formatNumber(x, static_cast<int>(std::clamp(known, 1.0, double(significantDigits))));
}

std::string formatComplexToAccuracy(std::complex<double> z, double accuracy,
                                    int significantDigits) {
    const std::string re = formatToAccuracy(z.real(), accuracy, significantDigits);
    const std::string im = formatToAccuracy(std::abs(z.imag()), accuracy, significantDigits);
    if (im == "0") {
        return re;
    }
    return re + (z.imag() < 0.0 ? " - " : " + ") + im + "i";
}

std::array<std::string, 2> formatPolePair(const std::array<std::complex<double>, 2>& poles,
                                          double accuracy, int significantDigits) {
    if (std::abs(poles[0] - poles[1]) <= 2.0 * accuracy) {
        const std::string both =
            formatComplexToAccuracy(0.5 * (poles[0] + poles[1]), accuracy, significantDigits) +
            " (double)";
        return {both, both};
    }
    return {formatComplexToAccuracy(poles[0], accuracy, significantDigits),
            formatComplexToAccuracy(poles[1], accuracy, significantDigits)};
}

} // namespace armtune
