#pragma once

#include "design.h"
#include "robustness.h"
#include "simulation.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <exception>
#include <thread>
#include <vector>

/// @file
/// What the robustness studies share (docs/method.md section 9): the Monte Carlo draw of real
/// arms, the input of one real arm, and the responses on it. Used by monteCarlo(),
/// mismatchMap() and monteCarloBand(), so that the band is drawn from the very arms whose
/// metrics monteCarlo() reports.

namespace armtune {

/// `count` real arms (only their ratios, friction and delay set): mass, length and payload
/// ratios uniform in [1 - spread, 1 + spread], friction uniform in [0, F] and delay in
/// [0, tau] of `input`, drawn in this order, arm after arm, by std::mt19937_64 from `seed`.
/// Throws std::invalid_argument unless 1 <= count <= 1e6 and 0 <= spread < 1.
std::vector<RobustnessRow> drawRealArms(const DesignInput& input, int count, double spread,
                                        std::uint64_t seed);

/// `input` with its real arm at the row's ratios of the model (the mass, length and payload
/// switches turned off), the row's friction and the row's delay.
DesignInput realArmAt(const DesignInput& input, const RobustnessRow& row);

/// The responses of `controllers` (count <= 2, each available in `design`) on the real arm
/// of `real` (realArmAt()), integrated together: on the nonlinear plant the real arm itself;
/// on the linear plant `realModel` sampled as `realSampled` (the real arm's linearization at
/// the model's operating point) under the model's gains.
void simulateOnRealArm(const DesignInput& real, const Design& design, const LinearModel& realModel,
                       const DiscreteModel& realSampled, Plant plant, const Controller* controllers,
                       SimulationResult* const* results, std::size_t count,
                       SimulationScratch& scratch);

/// The controllers of `design` a study runs, in the order deadbeat, LQR: those that could be
/// designed. Returns how many there are in out[0 ... 2).
std::size_t studyControllers(const Design& design, Controller out[2]);

/// How many threads a study of `count` jobs runs on: `threads`, or all cores for 0, at most
/// one a job and at least one.
inline unsigned studyThreads(std::size_t count, unsigned threads) {
    if (threads == 0) {
        threads = std::max(1u, std::thread::hardware_concurrency());
    }
    return static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(1, count)));
}

/// Runs work(t, j) for every job j < count on studyThreads(count, threads) threads, t being
/// the thread's index (for its own scratch). The jobs are handed out one at a time: a diverging
/// arm stops early, a settling one runs the whole response, so equal shares would leave a
/// thread idle. When `stop` is given and becomes true, no further job starts. Returns false
/// when a job was skipped so (what happened, not the flag: a flag lowered again after a
/// thread saw it leaves jobs undone all the same); the caller throws StudyStopped. A job that
/// throws stops the others likewise, and its exception is rethrown here once every thread
/// has ended.
template <class F>
bool runStudy(std::size_t count, unsigned threads, F&& work,
              const std::atomic<bool>* stop = nullptr) {
    threads = studyThreads(count, threads);
    std::atomic<std::size_t> next{0};
    std::atomic<bool> skipped{false}, failed{false};
    std::exception_ptr error;
    auto run = [&](unsigned t) {
        for (std::size_t j = next++; j < count; j = next++) {
            if (failed.load(std::memory_order_relaxed) ||
                (stop && stop->load(std::memory_order_relaxed))) {
                skipped = true;
                return;
            }
            try {
                work(t, j);
            } catch (...) {
                if (!failed.exchange(true)) {
                    error = std::current_exception(); // the first failure only
                }
                return;
            }
        }
    };
    std::vector<std::thread> pool;
    try {
        for (unsigned t = 1; t < threads; ++t) {
            pool.emplace_back(run, t);
        }
    } catch (...) { // no thread to be had: the ones started and this one do the work
    }
    run(0);
    for (std::thread& t : pool) {
        t.join();
    }
    if (error) {
        std::rethrow_exception(error);
    }
    return !skipped;
}

} // namespace armtune
