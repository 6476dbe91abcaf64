// Benchmarks (reported, never asserted) of the minimum-time law (docs/method.md section 10):
// the linear search for N up to 200, and the refinement on the nonlinear arm. Prints one line
// per figure, "name: median unit".

#include "design.h"
#include "min_time.h"
#include "min_time_study.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace armtune;

namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

template <class F> double medianMicroseconds(int runs, F&& f) {
    std::vector<double> times;
    for (int i = 0; i < runs; ++i) {
        const auto start = std::chrono::steady_clock::now();
        f();
        times.push_back(
            std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
                .count());
    }
    return median(times);
}

/// The free mass (g = 0) with the limit whose rest-to-rest move of 0.5 rad takes about n
/// samples: umax = 4 d J / (T^2 n^2) (test_min_time's closed form), 1 % above it.
void benchLinear(int n) {
    DesignInput in = presetInput(Preset::Paper);
    in.arm.gravity = 0.0;
    const double J = in.arm.mass * in.arm.length * in.arm.length / 3.0;
    const double umax = 1.01 * 4.0 * 0.5 * J / (in.period * in.period * n * n);
    const MinTimeProblem p = minTimeProblem(in, umax);
    int samples = 0;
    const double us = medianMicroseconds(51, [&] {
        samples = solveMinTime(p, {0.0, 0.0}).samples;
    });
    std::printf("min-time linear solve, free mass, N=%d: %.3f ms\n", samples, us / 1e3);
}

void benchArm(const char* name, double setpoint, double umax, double from) {
    DesignInput in = presetInput(Preset::Paper);
    in.setpoint = setpoint;
    const MinTimeProblem p = minTimeProblem(in, umax);
    const Eigen::Vector2d x0(from, 0.0);
    MinTimeSequence s;
    const double linear = medianMicroseconds(51, [&] { s = solveMinTime(p, x0); });
    MinTimeNonlinear r;
    const double nonlinear = medianMicroseconds(
        51, [&] { r = refineMinTimeNonlinear(p, in.arm, in.simulation.substeps, x0, s); });
    std::printf("min-time linear solve, %s, N=%d: %.3f ms\n", name, s.samples, linear / 1e3);
    std::printf("min-time nonlinear refinement, %s, N=%d, %d iterations%s: %.3f ms\n", name,
                r.samples, r.iterations, r.converged ? "" : " (not converged)", nonlinear / 1e3);
}

void benchFixedHorizon() {
    const DesignInput in = presetInput(Preset::Paper);
    const MinTimeProblem p = minTimeProblem(in, 0.1);
    std::vector<double> u;
    for (int n : {3, 20, 100, 200}) {
        const double us = medianMicroseconds(201, [&] { solveFixedHorizon(p, {0.0, 0.0}, n, u); });
        std::printf("min-time fixed-horizon LP, paper, N=%d: %.1f us\n", n, us);
    }
}

} // namespace

int main() {
    for (int n : {10, 50, 100, 200}) {
        benchLinear(n);
    }
    benchArm("paper 0.1 N m", 0.5, 0.1, 0.0);
    benchArm("1.5 rad 0.2 N m", 1.5, 0.2, 0.0);
    benchArm("2.5 rad 0.5 N m", 2.5, 0.5, 0.0);
    benchFixedHorizon();
    return 0;
}
