/* Two designs' headers in one C translation unit (issue 19.13): distinct prefixes and guards,
 * and no warning under -Wall -Wextra -Werror although the finite-horizon tables go unused. */
#include "heavy_gains.h"
#include "paper_gains.h"

#include <stdio.h>

int main(void) {
    /* The heavier arm (0.2 kg) needs the larger holding torque. */
    if (!(ARM2_HOLDING_TORQUE > ARMTUNE_HOLDING_TORQUE) || ARM2_LQR_HORIZON != 100) {
        printf("FAIL: ARM2_HOLDING_TORQUE %.17g, ARMTUNE_HOLDING_TORQUE %.17g\n",
               ARM2_HOLDING_TORQUE, ARMTUNE_HOLDING_TORQUE);
        return 1;
    }
    printf("two headers: passed\n");
    return 0;
}
