#include "robustness_evaluator.h"

#include <QThread>

#include <chrono>
#include <exception>

namespace armtune::ui {

namespace {
bool sameGrid(const GridSpec& a, const GridSpec& b) {
    return a.from == b.from && a.to == b.to && a.count == b.count;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
} // namespace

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

std::shared_ptr<const RobustnessResult>
computeRobustness(const RobustnessRequest& request,
                  const std::shared_ptr<const RobustnessResult>& previous, unsigned threads) {
    auto result = std::make_shared<RobustnessResult>();
    result->request = request;
    if (previous && previous->request.sameMap(request)) {
        result->map = previous->map;
        result->mapError = previous->mapError;
    } else {
        const auto start = std::chrono::steady_clock::now();
        try {
            result->map =
                mismatchMap(request.input, request.massRatio, request.second, request.axis,
                            request.plant, threads, false); // no margins drawn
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
        result->monteCarlo = monteCarlo(request.input, request.arms, request.spread, request.seed,
                                        request.plant, threads);
        result->band = monteCarloBand(request.input, request.arms, request.spread, request.seed,
                                      request.plant, threads);
    } catch (const std::exception& e) {
        result->monteCarlo.reset();
        result->monteCarloError = QString::fromUtf8(e.what());
    }
    result->monteCarloSeconds = secondsSince(start);
    return result;
}

RobustnessEvaluator::RobustnessEvaluator(QObject* parent) : QObject(parent) {
    m_pool.setMaxThreadCount(1); // one study at a time
    m_threads = static_cast<unsigned>(std::max(1, QThread::idealThreadCount() - 1));
}

RobustnessEvaluator::~RobustnessEvaluator() { m_pool.waitForDone(); }

void RobustnessEvaluator::setRequest(const RobustnessRequest& request) {
    if (m_running) {
        // Replaces any older waiting request; the one running is dropped when it ends unless
        // it is this one.
        m_pending.reset();
        if (*m_running != request) {
            m_pending = request;
        }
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
    m_pool.start([this, request, previous = m_result, threads = m_threads] {
        std::shared_ptr<const RobustnessResult> result =
            computeRobustness(request, previous, threads);
        QMetaObject::invokeMethod(
            this, [this, result] { finished(result); }, Qt::QueuedConnection);
    });
}

void RobustnessEvaluator::finished(std::shared_ptr<const RobustnessResult> result) {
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
