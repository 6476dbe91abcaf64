#include "robustness_evaluator.h"

#include <QThread>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace armtune::ui {

namespace {
bool sameGrid(const GridSpec& a, const GridSpec& b) {
    return a.from == b.from && a.to == b.to && a.count == b.count;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
} // namespace

int lowerStudyThread() {
#ifdef __linux__
    // Linux keeps a nice value per thread, and the threads a study starts inherit it. A
    // process started below kStudyNice already (nice -n 19) stays there: raising a
    // priority needs privileges.
    const auto self = static_cast<id_t>(syscall(SYS_gettid)); // gettid() needs glibc 2.30
    if (getpriority(PRIO_PROCESS, self) < kStudyNice) {
        setpriority(PRIO_PROCESS, self, kStudyNice);
    }
    return getpriority(PRIO_PROCESS, self);
#else
    return 0;
#endif
}

bool RobustnessRequest::sameMap(const RobustnessRequest& o) const {
    return input == o.input && sameGrid(massRatio, o.massRatio) && sameGrid(second, o.second) &&
           axis == o.axis && plant == o.plant;
}

bool RobustnessRequest::sameMonteCarlo(const RobustnessRequest& o) const {
    if (monteCarlo != o.monteCarlo) {
        return false;
    }
    return !monteCarlo || (input == o.input && plant == o.plant && arms == o.arms &&
                           spread == o.spread && seed == o.seed);
}

DesignInput robustnessInput(const DesignInput& input) {
    DesignInput in = input;
    const RealArm model;
    in.realArm.sameMass = in.realArm.sameLength = in.realArm.samePayload = true;
    in.realArm.mass = model.mass;
    in.realArm.length = model.length;
    in.realArm.payload = model.payload;
    return in;
}

std::optional<RobustnessRequest> previewOf(const RobustnessRequest& request) {
    const double samples = std::max(1.0, static_cast<double>(responseSamples(request.input)));
    const double cells = static_cast<double>(request.massRatio.count) * request.second.count;
    const double arms = request.monteCarlo ? request.arms : 0.0;
    if ((cells + arms) * samples <= kPreviewAbove) {
        return std::nullopt;
    }
    RobustnessRequest q = request;
    const double share = request.monteCarlo ? 0.5 * kPreviewCost : kPreviewCost;
    const int side = std::max(3, static_cast<int>(std::sqrt(share / samples)));
    q.massRatio.count = std::min(q.massRatio.count, side);
    q.second.count = std::min(q.second.count, side);
    if (request.monteCarlo) {
        q.arms = std::min(q.arms, std::max(10, static_cast<int>(share / samples)));
    }
    if (q == request) {
        return std::nullopt; // nothing to thin: the whole is as quick
    }
    return q;
}

std::shared_ptr<RobustnessResult>
computeRobustness(const RobustnessRequest& request,
                  const std::shared_ptr<const RobustnessResult>& previous, unsigned threads,
                  const std::atomic<bool>* stop) {
    auto result = std::make_shared<RobustnessResult>();
    result->request = result->asked = request;
    if (previous && previous->request.sameMap(request)) {
        result->map = previous->map;
        result->mapError = previous->mapError;
    } else {
        const auto start = std::chrono::steady_clock::now();
        try {
            result->map =
                mismatchMap(request.input, request.massRatio, request.second, request.axis,
                            request.plant, threads, false, stop); // no margins drawn
        } catch (const StudyStopped&) {
            return nullptr;
        } catch (const std::exception& e) {
            result->mapError = QString::fromUtf8(e.what());
        }
        result->mapSeconds = secondsSince(start);
    }
    if (!request.monteCarlo) {
        return result;
    }
    if (previous && previous->request.sameMonteCarlo(request)) {
        result->monteCarlo = previous->monteCarlo;
        result->band = previous->band;
        result->monteCarloError = previous->monteCarloError;
        return result;
    }
    const auto start = std::chrono::steady_clock::now();
    try {
        RobustnessBand band; // from the same responses as the rows
        result->monteCarlo = monteCarlo(request.input, request.arms, request.spread, request.seed,
                                        request.plant, threads, &band, stop);
        result->band = std::move(band);
    } catch (const StudyStopped&) {
        return nullptr;
    } catch (const std::exception& e) {
        result->monteCarlo.reset();
        result->monteCarloError = QString::fromUtf8(e.what());
    }
    result->monteCarloSeconds = secondsSince(start);
    return result;
}

RobustnessEvaluator::RobustnessEvaluator(QObject* parent) : QObject(parent) {
    m_pool.setMaxThreadCount(1); // one study at a time
    m_threads = static_cast<unsigned>(std::max(1, QThread::idealThreadCount()));
}

RobustnessEvaluator::~RobustnessEvaluator() {
    stopWork();
    m_pool.waitForDone();
}

void RobustnessEvaluator::stopWork() {
    m_closing = true;
    m_pending.reset();
    m_superseded = true; // a study under way stops at its next job
}

void RobustnessEvaluator::setRequest(const RobustnessRequest& request) {
    if (m_closing) {
        return;
    }
    if (m_running) {
        // Replaces any older waiting request; the one running is dropped when it ends unless
        // it is this one.
        m_pending.reset();
        if (*m_running != request) {
            m_pending = request;
        }
        m_superseded = m_pending.has_value();
        return;
    }
    if (m_result && m_result->request == request) {
        return;
    }
    start(request);
}

void RobustnessEvaluator::start(const RobustnessRequest& request) {
    if (!m_running) {
        emit busyChanged(true);
    }
    m_running = request;
    ++m_computations;
    m_superseded = false;
    m_pool.start([this, request, previous = m_result, threads = m_threads] {
        m_workerNice = lowerStudyThread(); // each time: the pool may have made a new thread
        std::optional<RobustnessRequest> coarse = previewOf(request);
        if (coarse && previous && previous->request.sameMap(request)) {
            // The whole map is at hand: only the Monte Carlo is previewed, or nothing.
            coarse->massRatio = request.massRatio;
            coarse->second = request.second;
            if (previous->request.sameMonteCarlo(request) || *coarse == request) {
                coarse.reset();
            }
        }
        std::shared_ptr<const RobustnessResult> result; // nullptr: stopped
        if (coarse) {
            // The preview leaves the window's thread a core of its own (it is short, and runs
            // while the window redraws the responses: on both cores it made the first repaint
            // 18-19 ms instead of 13-14 ms at N = 1000).
            const std::shared_ptr<RobustnessResult> preview =
                computeRobustness(*coarse, previous, threads > 1 ? threads - 1 : 1, &m_superseded);
            if (preview) {
                preview->asked = request;
                m_mailbox.post([this, preview] { previewed(preview); });
            }
        }
        if (!coarse || !m_superseded) { // a newer request waits: it gets the worker now
            result = computeRobustness(request, previous, threads, &m_superseded);
        }
        m_mailbox.post([this, result] { finished(result); });
    });
}

void RobustnessEvaluator::previewed(std::shared_ptr<const RobustnessResult> result) {
    if (!m_pending && !m_closing) { // still the newest request
        emit computed(std::move(result));
    }
}

void RobustnessEvaluator::finished(std::shared_ptr<const RobustnessResult> result) {
    if (m_closing) {
        return;
    }
    if (!result) { // stopped for a newer request, or for one that was taken back since
        ++m_stopped;
        const RobustnessRequest next = m_pending ? *m_pending : *m_running;
        m_pending.reset();
        start(next);
        return;
    }
    m_result = std::move(result); // kept to reuse its parts, published only if newest
    if (m_pending) {
        const RobustnessRequest next = *m_pending;
        m_pending.reset();
        if (next != m_result->request) {
            start(next);
            return;
        }
    }
    m_running.reset();
    emit busyChanged(false);
    emit computed(m_result);
}

} // namespace armtune::ui
