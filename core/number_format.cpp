#include "number_format.h"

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

} // namespace armtune
