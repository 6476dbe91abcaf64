// The fuzz targets' property check: a violated property is a trap, which libFuzzer reports
// as a crash and saves the input for (scripts/fuzz then fails).

#pragma once

namespace armtune::fuzz {

inline void check(bool property) {
    if (!property) {
        __builtin_trap();
    }
}

} // namespace armtune::fuzz
