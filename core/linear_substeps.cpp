#include "linear_substeps.h"

#include "simulation_limits.h"

namespace armtune {

void fillLinearSubsteps(const LinearModel& model, const DiscreteModel& sampled, int substeps,
                        double h, LinearSubsteps& table) {
    const auto points = static_cast<std::size_t>(substeps);
    for (std::vector<double>* v :
         {&table.g00, &table.g01, &table.h0, &table.g10, &table.g11, &table.h1}) {
        v->resize(points);
    }
    // Each row from the one-substep model's powers, not from the row before, so that the
    // substeps of a sample are no chain of dependent products.
    const DiscreteModel sub = substeps > 1 ? discretize(model, h) : DiscreteModel{};
    Eigen::Matrix2d Gi = sub.G;
    Eigen::Vector2d Hi = sub.H;
    for (std::size_t i = 0; i < points; ++i) {
        if (i + 1 == points) {
            Gi = sampled.G;
            Hi = sampled.H;
        } else if (i > 0) {
            Hi = sub.G * Hi + sub.H;
            Gi = sub.G * Gi;
        }
        table.g00[i] = Gi(0, 0);
        table.g01[i] = Gi(0, 1);
        table.h0[i] = Hi(0);
        table.g10[i] = Gi(1, 0);
        table.g11[i] = Gi(1, 1);
        table.h1[i] = Hi(1);
    }
}

// A function of its own so that the compiler may take the restrict qualifiers (and vectorize).
bool linearSubstepTrace(const LinearSubsteps& table, std::size_t points, double t, double x0,
                        double x1, double v, double theta0, const double* __restrict offset,
                        double* __restrict ft, double* __restrict fa, double* __restrict fv) {
    const double* __restrict g00 = table.g00.data(), * __restrict g01 = table.g01.data();
    const double* __restrict h0 = table.h0.data(), * __restrict g10 = table.g10.data();
    const double* __restrict g11 = table.g11.data(), * __restrict h1 = table.h1.data();
    double outside = 0.0; // a count, so the loop vectorizes
    for (std::size_t i = 0; i < points; ++i) {
        ft[i] = t + offset[i];
        const double angle = g00[i] * x0 + g01[i] * x1 + h0[i] * v + theta0;
        const double velocity = g10[i] * x0 + g11[i] * x1 + h1[i] * v;
        fa[i] = angle;
        fv[i] = velocity;
        outside += withinSimulationBounds(angle, velocity) ? 0.0 : 1.0;
    }
    return outside == 0.0;
}

} // namespace armtune
