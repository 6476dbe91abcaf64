#pragma once

#include <cctype>
#include <string>

/// @file
/// The scan of every text a user reads for what must not be in it (issue 11, point 24; issue
/// 17): a value that is not finite is null in JSON and said in words elsewhere.

namespace armtune::test {

/// Where `text` holds "nan" or "inf" as a word (case-insensitive; "infinite" and
/// "information" are other words) or a negative count ("-35 of 16"); npos if nowhere. A plain
/// scan: std::regex takes seconds on a header with 10^5 finite-horizon gains.
inline std::size_t badWordAt(const std::string& text) {
    auto letter = [&](std::size_t i) {
        return i < text.size() && std::isalpha(static_cast<unsigned char>(text[i])) != 0;
    };
    auto digit = [&](std::size_t i) {
        return i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])) != 0;
    };
    for (std::size_t i = 0; i < text.size(); ++i) {
        const auto lower = [&](std::size_t k) {
            return static_cast<char>(std::tolower(static_cast<unsigned char>(text[k])));
        };
        if (letter(i) && i + 3 <= text.size() && !(i > 0 && letter(i - 1)) && !letter(i + 3)) {
            const char a = lower(i), b = lower(i + 1), c = lower(i + 2);
            if ((a == 'n' && b == 'a' && c == 'n') || (a == 'i' && b == 'n' && c == 'f')) {
                return i;
            }
        }
        if (text[i] == '-' && digit(i + 1) && !(i > 0 && (letter(i - 1) || digit(i - 1)))) {
            std::size_t j = i + 1;
            while (digit(j) || (j < text.size() && text[j] == '.')) {
                ++j;
            }
            if (text.compare(j, 4, " of ") == 0 && digit(j + 4)) {
                return i;
            }
        }
    }
    return std::string::npos;
}

} // namespace armtune::test
