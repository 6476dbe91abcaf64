// Two designs' headers in one C++17 program (issue 19.13): the tables are inline constexpr,
// so they are used here by reference without a warning or a second copy.
#include "beyond_gains.h"
#include "heavy_gains.h"
#include "paper_gains.h"

#include <cstdio>

int main() {
    static_assert(sizeof(ARM2_LQR_FINITE_K1) == sizeof(double) * ARM2_LQR_HORIZON, "table size");
    static_assert(sizeof(BEYOND_SCHEDULE_K1) == sizeof(double) * BEYOND_SCHEDULE_POINTS,
                  "schedule size");
    if (!(ARM2_HOLDING_TORQUE > ARMTUNE_HOLDING_TORQUE) ||
        ARMTUNE_LQR_FINITE_K1[0] != ARMTUNE_LQR_K1) {
        std::printf("FAIL\n");
        return 1;
    }
    std::printf("two headers (C++): passed\n");
    return 0;
}
