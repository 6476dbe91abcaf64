#pragma once

#include "arm_model.h"
#include "discretization.h"

#include <cstddef>
#include <vector>

/// @file
/// The sampled linear model between the samples: its exact ZOH solution at every substep of
/// a sampling period, for the fine trace of the linear plant.

namespace armtune {

/// x(t_k + (i + 1) h) = Gi x(t_k) + Hi v(k) for i = 0 ... substeps - 1, by rows: g00[i] ...
/// h1[i] are the entries of Gi and Hi.
struct LinearSubsteps {
    std::vector<double> g00, g01, h0, g10, g11, h1;
};

/// Fills `table` for `substeps` substeps of h (the sampling period / substeps), reusing its
/// arrays: powers of the exact ZOH of `model` over one substep, and `sampled` (G, H over the
/// full period) last, so that the samples themselves are exact.
void fillLinearSubsteps(const LinearModel& model, const DiscreteModel& sampled, int substeps,
                        double h, LinearSubsteps& table);

/// The first `points` substeps of `table` from the deviation state (x0, x1) under the held
/// deviation torque v, written as angles (theta0 added) to fa and velocities to fv, and the
/// times t + offset[i] to ft. Returns whether every state is withinSimulationBounds().
bool linearSubstepTrace(const LinearSubsteps& table, std::size_t points, double t, double x0,
                        double x1, double v, double theta0, const double* offset, double* ft,
                        double* fa, double* fv);

} // namespace armtune
