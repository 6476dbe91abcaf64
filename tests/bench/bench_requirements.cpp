// Benchmarks (reported, never asserted) of the requirements (docs/method.md section 12): a check
// with margins and a robust requirement, a tune of four fields to five requirements on the
// paper's example, and the explorer over 10^4 designs on the nonlinear arm and on the model.
// Prints one line per figure, "name: median unit".

#include "design.h"
#include "explorer.h"
#include "requirements_check.h"
#include "tuner.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

using namespace armtune;

namespace {

template <class F> double medianMilliseconds(int runs, F&& f) {
    std::vector<double> times;
    for (int i = 0; i < runs; ++i) {
        const auto start = std::chrono::steady_clock::now();
        f();
        times.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count());
    }
    std::sort(times.begin(), times.end());
    return times[times.size() / 2];
}

std::vector<Requirement> five() {
    return {parseRequirement("settling<=0.8"), parseRequirement("peak-torque<=0.2"),
            parseRequirement("phase-margin>=30"), parseRequirement("delay-margin>=0.5T"),
            parseRequirement("overshoot<=5")};
}

} // namespace

int main() {
    DesignInput in = presetInput(Preset::Paper);
    in.requirements = five();
    in.requirements.push_back(parseRequirement("robust:gain-margin>=1.6"));
    in.robust = {0.2, 0.1, 0.0, 0.0}; // 9 arms
    const double check = medianMilliseconds(51, [&] {
        const Design d = computeDesign(in);
        checkRequirements(in, d, Controller::Lqr, Plant::Nonlinear, in.requirements);
    });
    std::printf("check, 6 requirements (one robust over 9 arms), design included: %.2f ms\n",
                check);

    DesignInput t = presetInput(Preset::Paper);
    t.requirements = five();
    TuneSpec spec;
    spec.vary = parseTuneVariables("q1,q2,r,period", t, Controller::Lqr);
    int evaluations = 0;
    const double tuneMs = medianMilliseconds(5, [&] { evaluations = tune(t, spec).evaluations; });
    std::printf("tune, 4 fields to 5 requirements, paper, %d evaluations: %.0f ms\n", evaluations,
                tuneMs);

    ExploreSpec grid;
    grid.r = {0.01, 100.0, 100};
    grid.q1 = {0.1, 100.0, 100};
    DesignInput e = presetInput(Preset::Paper);
    e.requirements = {parseRequirement("settling<=1")};
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    for (Plant plant : {Plant::Nonlinear, Plant::Linear}) {
        grid.plant = plant;
        const double ms = medianMilliseconds(5, [&] { explore(e, grid, 0); });
        std::printf("explore, 10^4 LQR designs, %s plant, %u threads: %.0f ms\n", toString(plant),
                    cores, ms);
    }
    return 0;
}
