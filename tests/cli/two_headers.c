/* Three designs' headers in one C translation unit (issue 19.13): distinct prefixes and guards,
 * and no warning under -Wall -Wextra -Werror although the finite-horizon tables go unused. */
#include "beyond_gains.h"
#include "heavy_gains.h"
#include "paper_gains.h"

#include <math.h>
#include <stdio.h>

/* The delay-compensated deadbeat of the third header run as firmware would, on the sampled
 * model the header carries (BEYOND_LQI_G, _H), with its one sample of delay: from rest at 0
 * the arm is at the setpoint at rest from sample 2 + 1 on (docs/method.md section 11.1). */
static int compensatedDeadbeatArrives(void) {
    const double t0 = BEYOND_LQI_THETA0, u0 = BEYOND_LQI_U0;
    /* The torque that held the arm at 0 on the model before t_0. */
    const double held = u0 + (BEYOND_LQI_G[0] - 1.0) * t0 / BEYOND_LQI_H[0];
    double theta = 0.0, omega = 0.0, past = held, acting = held;
    int k;
    for (k = 0; k < 8; ++k) {
        const double u = BEYOND_DEADBEAT_DELAY_UFF - BEYOND_DEADBEAT_DELAY_K1 * theta -
                         BEYOND_DEADBEAT_DELAY_K2 * omega - BEYOND_DEADBEAT_DELAY_KU[0] * past;
        const double d = theta - t0;
        if (k >= 3 && (fabs(theta - BEYOND_SETPOINT) > 1e-9 || fabs(omega) > 1e-9)) {
            printf("FAIL: sample %d: theta %.17g, omega %.17g\n", k, theta, omega);
            return 0;
        }
        acting = past; /* one sample late: u(k-1) acts over [t_k, t_k+1) */
        theta =
            BEYOND_LQI_G[0] * d + BEYOND_LQI_G[1] * omega + BEYOND_LQI_H[0] * (acting - u0) + t0;
        omega = BEYOND_LQI_G[2] * d + BEYOND_LQI_G[3] * omega + BEYOND_LQI_H[1] * (acting - u0);
        past = u;
    }
    return BEYOND_DEADBEAT_DELAY_MEMORY == 1 && BEYOND_SCHEDULE_POINTS == 9 &&
           BEYOND_MIN_TIME_SAMPLES > 2 &&
           sizeof(BEYOND_MIN_TIME_U) == sizeof(double) * BEYOND_MIN_TIME_SAMPLES;
}

int main(void) {
    /* The heavier arm (0.2 kg) needs the larger holding torque. */
    if (!(ARM2_HOLDING_TORQUE > ARMTUNE_HOLDING_TORQUE) || ARM2_LQR_HORIZON != 100) {
        printf("FAIL: ARM2_HOLDING_TORQUE %.17g, ARMTUNE_HOLDING_TORQUE %.17g\n",
               ARM2_HOLDING_TORQUE, ARMTUNE_HOLDING_TORQUE);
        return 1;
    }
    if (!compensatedDeadbeatArrives()) {
        printf("FAIL: the delay-compensated deadbeat of beyond_gains.h\n");
        return 1;
    }
    printf("two headers: passed\n");
    return 0;
}
