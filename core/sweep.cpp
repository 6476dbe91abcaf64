#include "sweep.h"

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "deadbeat.h"
#include "lqr.h"
#include "number_format.h"
#include "validation.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace armtune {

GridSpec parseGrid(const std::string& text) {
    auto bad = [&text]() {
        return std::invalid_argument("'" + text +
                                     "' must be FROM:TO:COUNT with numbers and COUNT >= 1");
    };
    const auto a = text.find(':');
    const auto b = a == std::string::npos ? a : text.find(':', a + 1);
    if (b == std::string::npos) {
        throw bad();
    }
    auto number = [&](const std::string& part, double& out) {
        const char* begin = part.data();
        const char* end = begin + part.size();
        const auto r = std::from_chars(begin, end, out);
        if (part.empty() || r.ec != std::errc() || r.ptr != end || !std::isfinite(out)) {
            throw bad();
        }
    };
    GridSpec g;
    number(text.substr(0, a), g.from);
    number(text.substr(a + 1, b - a - 1), g.to);
    double count = 0;
    number(text.substr(b + 1), count);
    if (count < 1 || count != std::floor(count) || count > kMaxSweepPoints) {
        throw bad();
    }
    g.count = static_cast<int>(count);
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
    row.period = in.period;
    const LinearModel model = linearize(in.arm, row.theta0);
    const DiscreteModel d = discretize(model, in.period);
    row.C1 = model.C1;
    row.holdingTorque = holdingTorque(in.arm, model, in.setpoint, in.holdingTorque);
    try {
        const DeadbeatDesign db = designDeadbeat(model, d, in.setpoint, row.holdingTorque);
        row.deadbeatOk = true;
        row.deadbeatK = db.K;
        row.deadbeatFeedForward = db.feedForward;
    } catch (const std::exception& e) {
        row.deadbeatError = e.what();
    }
    try {
        const LqrDesign l = designLqr(d, in.q1, in.q2, in.r, in.setpoint, row.holdingTorque);
        row.lqrOk = true;
        row.lqrK = l.K;
        row.lqrFeedForward = l.feedForward;
        row.lqrResidual = l.residual;
    } catch (const std::exception& e) {
        row.lqrError = e.what();
    }
    return row;
}

std::vector<GainRow> sweepGains(const DesignInput& base, const GridSpec& theta0,
                                const GridSpec& period, unsigned threads) {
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

    const auto total = static_cast<std::size_t>(points);
    std::vector<GainRow> rows;
    rows.reserve(total);
    adviseHugePages(rows.data(), total * sizeof(GainRow));
    rows.resize(total);
    if (threads == 0) {
        threads = std::max(1u, std::thread::hardware_concurrency());
    }
    threads =
        static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(1, total / 64)));
    auto work = [&](std::size_t begin, std::size_t end) {
        DesignInput in = probe;
        for (std::size_t i = begin; i < end; ++i) {
            in.theta0 = theta0.at(static_cast<int>(i % static_cast<std::size_t>(theta0.count)));
            in.period = period.at(static_cast<int>(i / static_cast<std::size_t>(theta0.count)));
            rows[i] = designGains(in);
        }
    };
    std::vector<std::thread> pool;
    const std::size_t chunk = (total + threads - 1) / threads;
    for (unsigned t = 1; t < threads; ++t) {
        const std::size_t begin = std::min(total, t * chunk);
        pool.emplace_back(work, begin, std::min(total, begin + chunk));
    }
    work(0, std::min(total, chunk));
    for (std::thread& t : pool) {
        t.join();
    }
    return rows;
}

} // namespace armtune
