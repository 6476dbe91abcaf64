/* Runs the generated controller over its test vectors: init, then one step a row of
 * test_vectors.csv (theta,omega,torque), printing the torque returned and the saturated flag.
 * Compiled by test_codegen with the generated code under -std=c99 -Wall -Wextra -Werror
 * -pedantic. */
#include "armtune_controller.h"

#include <stdio.h>

int main(int argc, char** argv) {
    char line[512];
    FILE* vectors;
    armtune_controller_state s;
    if (argc != 2 || (vectors = fopen(argv[1], "r")) == NULL) {
        fprintf(stderr, "usage: codegen_harness test_vectors.csv\n");
        return 2;
    }
    if (fgets(line, sizeof line, vectors) == NULL) { /* the header theta,omega,torque */
        fclose(vectors);
        return 2;
    }
    armtune_controller_init(&s);
    while (fgets(line, sizeof line, vectors) != NULL) {
        double theta, omega, torque;
        armtune_real u;
        if (sscanf(line, "%lf,%lf,%lf", &theta, &omega, &torque) != 3) {
            fprintf(stderr, "codegen_harness: bad row: %s", line);
            fclose(vectors);
            return 2;
        }
        u = armtune_controller_step(&s, (armtune_real)theta, (armtune_real)omega);
        printf("%.17g %d\n", (double)u, s.saturated);
    }
    fclose(vectors);
    return 0;
}
