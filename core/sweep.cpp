#include "sweep.h"

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "deadbeat.h"
#include "design.h"
#include "diagnostics.h"
#include "lqr.h"
#include "number_format.h"
#include "validation.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace armtune {

GridSpec parseGrid(const std::string& text) {
    const auto a = text.find(':');
    const auto b = a == std::string::npos ? a : text.find(':', a + 1);
    if (b == std::string::npos || text.find(':', b + 1) != std::string::npos) {
        throw std::invalid_argument("'" + text + "' must be FROM:TO:COUNT, e.g. 0:1.5:31");
    }
    auto number = [&](const std::string& part, const char* what) {
        double out = 0.0;
        const char* begin = part.data();
        const char* end = begin + part.size();
        const auto r = std::from_chars(begin, end, out);
        if (part.empty() || r.ec != std::errc() || r.ptr != end || !std::isfinite(out)) {
            throw std::invalid_argument(std::string(what) + " '" + part + "' in '" + text +
                                        "' is not a finite number");
        }
        return out;
    };
    GridSpec g;
    g.from = number(text.substr(0, a), "FROM");
    g.to = number(text.substr(a + 1, b - a - 1), "TO");
    const std::string countText = text.substr(b + 1);
    const double count = number(countText, "COUNT");
    if (count < 1 || count != std::floor(count) || count > kMaxSweepPoints) {
        throw std::invalid_argument("COUNT '" + countText + "' in '" + text +
                                    "' must be a whole number in [1, " +
                                    formatNumber(kMaxSweepPoints) + "]");
    }
    g.count = static_cast<int>(count);
    if (g.count == 1 && g.from != g.to) {
        throw std::invalid_argument("'" + text + "' has one point, so FROM and TO must be equal (" +
                                    formatNumber(g.from) + ":" + formatNumber(g.from) +
                                    ":1), or give COUNT >= 2 to include TO");
    }
    return g;
}

namespace {

/// Asks Linux for transparent huge pages on a large result before it is first written: 10^6
/// rows are 176 MB, and faulting them in 4 KiB at a time cost a fifth of a sweep on this VM.
/// Only advice; elsewhere (or when refused) nothing changes.
void adviseHugePages(void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    constexpr std::uintptr_t huge = 2u << 20;
    const auto begin = (reinterpret_cast<std::uintptr_t>(data) + huge - 1) & ~(huge - 1);
    const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(huge - 1);
    if (end > begin) {
        madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
    }
#else
    (void)data;
    (void)bytes;
#endif
}

} // namespace

GainRow designGains(const DesignInput& in) {
    GainRow row;
    row.theta0 = in.operatingPoint();
    row.setpoint = in.setpoint;
    row.period = in.period;
    Design d; // the parts diagnose() reads: the models and the two steady-state laws
    d.operatingPoint = row.theta0;
    d.model = linearize(in.arm, row.theta0);
    d.discrete = discretize(d.model, in.period);
    row.C1 = d.model.C1;
    row.holdingTorque = holdingTorque(in.arm, d.model, in.setpoint, in.holdingTorque);
    d.holdingTorque = row.holdingTorque;
    try {
        d.deadbeat.value = designDeadbeat(d.model, d.discrete, in.setpoint, row.holdingTorque);
        row.deadbeatOk = true;
        row.deadbeatK = d.deadbeat.value->K;
        row.deadbeatFeedForward = d.deadbeat.value->feedForward;
    } catch (const std::exception& e) {
        row.deadbeatError = d.deadbeat.error = e.what();
    }
    try {
        d.lqr.value = designLqr(d.discrete, in.q1, in.q2, in.r, in.setpoint, row.holdingTorque);
        row.lqrOk = true;
        row.lqrK = d.lqr.value->K;
        row.lqrFeedForward = d.lqr.value->feedForward;
        row.lqrResidual = d.lqr.value->residual;
    } catch (const std::exception& e) {
        row.lqrError = d.lqr.error = e.what();
    }
    Diagnostics diagnostics = diagnose(in, d);
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    row.deadbeatCondition = diagnostics.deadbeat ? diagnostics.deadbeat->condition : nan;
    row.lqrStabilityMargin = diagnostics.lqr ? diagnostics.lqr->stabilityMargin : nan;
    row.warnings = std::move(diagnostics.warnings);
    return row;
}

void checkSweep(const DesignInput& base, const SweepSpec& spec) {
    const GridSpec& theta0 = spec.theta0;
    const GridSpec& period = spec.period;
    if (theta0.count < 1 || period.count < 1) {
        throw std::invalid_argument("every grid needs at least one point");
    }
    const double points = static_cast<double>(theta0.count) * period.count;
    if (points > kMaxSweepPoints) {
        throw std::invalid_argument(formatNumber(points) + " grid points; at most " +
                                    formatNumber(kMaxSweepPoints));
    }
    for (double x : {theta0.from, theta0.to}) {
        if (const FieldRange& r = findField("theta0")->range; !r.contains(x)) {
            throw std::invalid_argument("--theta0 " + rangeMessage(r, x));
        }
    }
    for (double x : {period.from, period.to}) {
        if (const FieldRange& r = findField("period")->range; !r.contains(x)) {
            throw std::invalid_argument("--period " + rangeMessage(r, x));
        }
    }
    DesignInput probe = base;
    probe.linearization = Linearization::AtTheta0;
    const std::vector<ValidationIssue> issues = validate(probe);
    if (!issues.empty()) {
        throw std::invalid_argument(describe(issues));
    }
}

namespace {

/// Rows [begin, end) of the grid, formatted, appended to `text`.
void computeRows(const DesignInput& base, const SweepSpec& spec, std::size_t begin, std::size_t end,
                 const std::function<std::string(const GainRow&, std::size_t)>& format,
                 std::string& text) {
    DesignInput in = base;
    in.linearization = Linearization::AtTheta0;
    const auto n0 = static_cast<std::size_t>(spec.theta0.count);
    for (std::size_t i = begin; i < end; ++i) {
        in.theta0 = spec.theta0.at(static_cast<int>(i % n0));
        in.period = spec.period.at(static_cast<int>(i / n0));
        if (spec.setpointFollows) {
            in.setpoint = in.theta0;
        }
        text += format(designGains(in), i);
    }
}

} // namespace

void streamSweep(const DesignInput& base, const SweepSpec& spec, unsigned threads,
                 const std::function<std::string(const GainRow&, std::size_t)>& format,
                 const std::function<void(const std::string&)>& write, std::size_t blockRows) {
    checkSweep(base, spec);
    const std::size_t total =
        static_cast<std::size_t>(spec.theta0.count) * static_cast<std::size_t>(spec.period.count);
    if (threads == 0) {
        threads = std::max(1u, std::thread::hardware_concurrency());
    }
    blockRows = std::max<std::size_t>(blockRows, 1);
    // Each block is split among the threads; while they compute block k + 1, this thread
    // writes block k (so a slow disk or pipe overlaps the work, and memory stays two blocks).
    auto computeBlock = [&](std::size_t begin, std::vector<std::string>& parts) {
        const std::size_t end = std::min(total, begin + blockRows);
        const unsigned used = static_cast<unsigned>(
            std::min<std::size_t>(threads, std::max<std::size_t>(1, (end - begin) / 64)));
        parts.assign(used, std::string());
        const std::size_t chunk = (end - begin + used - 1) / used;
        std::vector<std::thread> pool;
        std::exception_ptr failure;
        std::mutex failureMutex;
        auto work = [&](unsigned t) {
            try {
                const std::size_t b = std::min(end, begin + t * chunk);
                computeRows(base, spec, b, std::min(end, b + chunk), format, parts[t]);
            } catch (...) {
                const std::lock_guard<std::mutex> lock(failureMutex);
                failure = std::current_exception();
            }
        };
        for (unsigned t = 1; t < used; ++t) {
            pool.emplace_back(work, t);
        }
        work(0);
        for (std::thread& th : pool) {
            th.join();
        }
        if (failure) {
            std::rethrow_exception(failure);
        }
    };
    std::vector<std::string> ready, next;
    computeBlock(0, ready);
    for (std::size_t begin = blockRows;; begin += blockRows) {
        std::exception_ptr computeFailure, writeFailure;
        std::thread computing;
        if (begin < total) {
            computing = std::thread([&, begin] {
                try {
                    computeBlock(begin, next);
                } catch (...) {
                    computeFailure = std::current_exception();
                }
            });
        }
        try {
            for (const std::string& part : ready) {
                write(part);
            }
        } catch (...) {
            writeFailure = std::current_exception();
        }
        if (computing.joinable()) {
            computing.join();
        }
        if (writeFailure) {
            std::rethrow_exception(writeFailure);
        }
        if (computeFailure) {
            std::rethrow_exception(computeFailure);
        }
        if (begin >= total) {
            return;
        }
        std::swap(ready, next);
    }
}

std::vector<GainRow> sweepGains(const DesignInput& base, const GridSpec& theta0,
                                const GridSpec& period, unsigned threads, bool setpointFollows) {
    const SweepSpec spec{theta0, period, setpointFollows};
    checkSweep(base, spec);
    const auto total =
        static_cast<std::size_t>(theta0.count) * static_cast<std::size_t>(period.count);
    std::vector<GainRow> rows;
    rows.reserve(total);
    adviseHugePages(rows.data(), total * sizeof(GainRow));
    rows.resize(total);
    // Each point is stored at its index by the workers; nothing is written as text.
    streamSweep(
        base, spec, threads,
        [&rows](const GainRow& row, std::size_t i) {
            rows[i] = row;
            return std::string();
        },
        [](const std::string&) {}, std::max<std::size_t>(total, 1));
    return rows;
}

} // namespace armtune
