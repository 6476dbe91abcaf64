/* Compiles the header armtune-cli generates for the paper's example (as C) and checks its
 * gains against docs/method.md section 4 and its margins against section 8.3 (relative 1e-9).
 * Prints "N passed, N failed". */
#include "paper_gains.h"

#include <math.h>
#include <stdio.h>

static int passed, failed;

static void check(const char* name, double actual, double expected) {
    if (fabs(actual - expected) <= 1e-9 * fabs(expected)) {
        ++passed;
    } else {
        ++failed;
        printf("FAIL %s: %.17g, expected %.17g\n", name, actual, expected);
    }
}

int main(void) {
    check("ARMTUNE_DEADBEAT_K1", ARMTUNE_DEADBEAT_K1, 0.1853829893);
    check("ARMTUNE_DEADBEAT_K2", ARMTUNE_DEADBEAT_K2, 0.04250701642);
    check("ARMTUNE_DEADBEAT_UFF", ARMTUNE_DEADBEAT_UFF, 0.1646053254);
    check("ARMTUNE_LQR_K1", ARMTUNE_LQR_K1, -0.07196384809);
    check("ARMTUNE_LQR_K2", ARMTUNE_LQR_K2, 0.02912818067);
    check("ARMTUNE_LQR_UFF", ARMTUNE_LQR_UFF, 0.03593190675);
    check("ARMTUNE_HOLDING_TORQUE", ARMTUNE_HOLDING_TORQUE, 0.07191383079);
    check("ARMTUNE_PERIOD", ARMTUNE_PERIOD, 0.1);
    /* The margins (no delay); neither law has a lower gain margin. */
    check("ARMTUNE_DEADBEAT_GAIN_MARGIN", ARMTUNE_DEADBEAT_GAIN_MARGIN, 1.386882097);
    check("ARMTUNE_DEADBEAT_PHASE_MARGIN", ARMTUNE_DEADBEAT_PHASE_MARGIN, 27.97953772);
    check("ARMTUNE_DEADBEAT_DELAY_MARGIN", ARMTUNE_DEADBEAT_DELAY_MARGIN, 0.02690604857);
    check("ARMTUNE_DEADBEAT_SENSITIVITY_PEAK", ARMTUNE_DEADBEAT_SENSITIVITY_PEAK, 3.584766800);
    check("ARMTUNE_LQR_GAIN_MARGIN", ARMTUNE_LQR_GAIN_MARGIN, 1.829215471);
    check("ARMTUNE_LQR_PHASE_MARGIN", ARMTUNE_LQR_PHASE_MARGIN, -56.09451204);
    check("ARMTUNE_LQR_DELAY_MARGIN", ARMTUNE_LQR_DELAY_MARGIN, 0.08031745219);
    check("ARMTUNE_LQR_SENSITIVITY_PEAK", ARMTUNE_LQR_SENSITIVITY_PEAK, 2.205959169);
#if defined(ARMTUNE_DEADBEAT_LOWER_GAIN_MARGIN) || defined(ARMTUNE_LQR_LOWER_GAIN_MARGIN)
    ++failed;
    printf("FAIL: a lower gain margin is defined\n");
#endif
    /* The finite horizon's first gain is the steady state's at N = 100. */
    check("ARMTUNE_LQR_FINITE_K1[0]", ARMTUNE_LQR_FINITE_K1[0], -0.07196384809);
    check("ARMTUNE_LQR_FINITE_K2[N-1] + 1", ARMTUNE_LQR_FINITE_K2[ARMTUNE_LQR_HORIZON - 1] + 1.0,
          1.0);
    printf("%d passed, %d failed\n", passed, failed);
    return failed == 0 ? 0 : 1;
}
