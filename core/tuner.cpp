#include "tuner.h"

#include "design.h"
#include "fields.h"
#include "metrics.h"
#include "number_format.h"
#include "robustness.h"
#include "validation.h"

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace armtune {

namespace {

/// The penalty's weight on the summed violations: a design that misses a requirement by 1 %
/// of its bound costs as much as one that doubles the objective.
constexpr double kPenalty = 100.0;
/// What an evaluation that could not be designed (or is invalid) scores.
constexpr double kUndesigned = 1e6;

/// The names --vary takes and the field each sets.
struct VaryName {
    const char* name;
    const char* key;
};
constexpr VaryName kVaryNames[] = {
    {"q1", "q1"}, {"q2", "q2"}, {"r", "r"}, {"qi", "controllers.qi"}, {"period", "period"}};

bool hasWeights(Controller c) { return c == Controller::Lqr || c == Controller::Lqi; }

/// The input the tuner designs and simulates: the start with only the tuned controller among
/// those beyond the paper, and a one-sample horizon (the finite-horizon LQR is not tuned).
double valueAt(const TuneVariable& v, double x) {
    return v.logarithmic ? v.low * std::pow(v.high / v.low, x) : v.low + (v.high - v.low) * x;
}

double positionOf(const TuneVariable& v, double value) {
    const double x = v.logarithmic ? std::log(value / v.low) / std::log(v.high / v.low)
                                   : (value - v.low) / (v.high - v.low);
    return std::clamp(std::isfinite(x) ? x : 0.0, 0.0, 1.0);
}

/// One evaluated design.
struct Scored {
    double penalized = kUndesigned; ///< what the optimizer minimizes
    double objective = 0.0;
    double violation = std::numeric_limits<double>::infinity();
    bool designed = false; ///< valid, designed and simulated
    bool feasible = false;
    std::vector<double> x;
};

class Tuner {
public:
    Tuner(const DesignInput& start, const TuneSpec& spec, const TuneProgress& progress,
          const std::atomic<bool>* stop)
        : m_start(start), m_spec(spec), m_progress(progress), m_stop(stop),
          m_budget(spec.globalEvaluations + spec.localEvaluations) {
        // The objective's scale, the start's own (not an evaluation of the search).
        const Scored s = score(startPosition());
        if (s.designed && s.objective > 0.0) {
            m_scale = s.objective;
        }
        m_evaluations = 0;
        m_bestFeasible = m_bestClosest = Scored{};
        m_searching = true;
    }

    std::vector<double> startPosition() const {
        std::vector<double> x;
        for (const TuneVariable& v : m_spec.vary) {
            x.push_back(positionOf(v, findField(v.key)->get(m_start)));
        }
        return x;
    }

    DesignInput inputAt(const DesignInput& base, const std::vector<double>& x) const {
        DesignInput in = base;
        for (std::size_t i = 0; i < x.size(); ++i) {
            findField(m_spec.vary[i].key)->set(in, valueAt(m_spec.vary[i], x[i]));
        }
        // Not clamped: a period whose 3 T no longer holds the delay is an invalid design
        // (scored kUndesigned), never a shorter delay.
        return in;
    }

    Scored score(const std::vector<double>& x) {
        Scored s;
        s.x = x;
        ++m_evaluations;
        const DesignInput in = inputAt(onlyController(m_start, m_spec.controller), x);
        if (validate(in).empty()) {
            const Design design = computeValidDesign(in);
            if (controllerUnavailable(design, m_spec.controller).empty()) {
                simulate(in, design, m_spec.plant, m_spec.controller, m_result, m_scratch);
                const ResponseMetrics metrics = computeMetrics(m_result, in, design.holdingTorque);
                const std::vector<RequirementResult> results =
                    checkRequirements(in, design, m_spec.controller, m_spec.plant,
                                      m_start.requirements, &m_result, nullptr, &metrics);
                s.violation = 0.0;
                for (const RequirementResult& r : results) {
                    s.violation += r.violation;
                }
                s.feasible = allPass(results);
                s.objective = tuneObjective(m_spec.objective, m_result, in, m_start,
                                            design.holdingTorque, &metrics);
                s.penalized = s.objective / m_scale + kPenalty * s.violation;
                s.designed = true;
            }
        }
        if (s.feasible && (!m_bestFeasible.feasible || s.objective < m_bestFeasible.objective)) {
            m_bestFeasible = s;
        }
        if (s.violation < m_bestClosest.violation ||
            (s.violation == m_bestClosest.violation && s.penalized < m_bestClosest.penalized)) {
            m_bestClosest = s;
        }
        if (m_progress && m_searching) {
            m_progress(m_evaluations, m_budget);
        }
        return s;
    }

    /// NLopt's objective: stops the run when the flag is raised.
    static double objective(const std::vector<double>& x, std::vector<double>& /*grad*/,
                            void* data) {
        auto* self = static_cast<Tuner*>(data);
        if (self->m_stop && self->m_stop->load(std::memory_order_relaxed)) {
            self->m_stopped = true;
            throw nlopt::forced_stop();
        }
        try {
            return self->score(x).penalized;
        } catch (const std::exception&) {
            // NLopt's wrapper would turn it into a bare "nlopt failure": kept, and rethrown
            // once optimize() has returned.
            self->m_error = std::current_exception();
            throw nlopt::forced_stop();
        }
    }

    void run(nlopt::algorithm algorithm, int evaluations, std::vector<double> x) {
        const double left =
            m_spec.maxSeconds - std::chrono::duration<double>(Clock::now() - m_began).count();
        if (evaluations <= 0 || m_outOfTime) {
            return;
        }
        if (!(left > 0.0)) {
            m_outOfTime = true;
            return;
        }
        const auto n = static_cast<unsigned>(x.size());
        nlopt::opt opt(algorithm, n);
        opt.set_lower_bounds(std::vector<double>(n, 0.0));
        opt.set_upper_bounds(std::vector<double>(n, 1.0));
        opt.set_min_objective(&Tuner::objective, this);
        opt.set_maxeval(evaluations);
        opt.set_maxtime(left);
        opt.set_xtol_rel(1e-6);
        double f = 0.0;
        try {
            m_outOfTime = opt.optimize(x, f) == nlopt::MAXTIME_REACHED;
        } catch (const nlopt::forced_stop&) {
        } catch (const nlopt::roundoff_limited&) {
            // the best point so far is kept (m_bestFeasible, m_bestClosest)
        }
        if (m_error) {
            std::rethrow_exception(m_error);
        }
        if (m_stopped) {
            throw StudyStopped();
        }
    }

    TuneResult tune() {
        m_began = Clock::now();
        nlopt::srand(m_spec.seed);
        run(nlopt::GN_CRS2_LM, m_spec.globalEvaluations, startPosition());
        run(nlopt::LN_SBPLX, m_spec.localEvaluations, best().x);
        const Scored& b = best();
        TuneResult r;
        r.input = inputAt(m_start, b.x);
        if (m_spec.controller == Controller::Lqi) {
            r.input.controllers.lqi = true;
        }
        const DesignInput in = inputAt(onlyController(m_start, m_spec.controller), b.x);
        const Design design = computeDesign(in);
        r.results =
            checkRequirements(in, design, m_spec.controller, m_spec.plant, m_start.requirements);
        r.feasible = allPass(r.results);
        r.objective = b.objective;
        r.evaluations = m_evaluations;
        if (m_outOfTime) {
            r.message = "the tuner stopped at its time budget of " +
                        formatNumber(m_spec.maxSeconds, 3) + " s after " +
                        std::to_string(m_evaluations) + " of " + std::to_string(m_budget) +
                        " evaluations; the best design found by then is kept";
        }
        return r;
    }

private:
    const Scored& best() const { return m_bestFeasible.feasible ? m_bestFeasible : m_bestClosest; }

    const DesignInput& m_start;
    const TuneSpec& m_spec;
    const TuneProgress& m_progress;
    const std::atomic<bool>* m_stop;
    int m_budget;
    int m_evaluations = 0;
    double m_scale = 1.0;
    bool m_stopped = false;
    bool m_outOfTime = false; ///< a search ended at TuneSpec::maxSeconds
    using Clock = std::chrono::steady_clock;
    Clock::time_point m_began;
    std::exception_ptr m_error; ///< what a scoring threw
    bool m_searching = false;   ///< past the start's scoring: evaluations are reported
    Scored m_bestFeasible, m_bestClosest;
    SimulationResult m_result;
    SimulationScratch m_scratch;
};

} // namespace

double tuneObjective(TuneObjective objective, const SimulationResult& result,
                     const DesignInput& input, const DesignInput& start, double holdingTorque,
                     const ResponseMetrics* metrics) {
    switch (objective) {
    case TuneObjective::Settling:
        return (metrics ? *metrics : computeMetrics(result, input, holdingTorque))
            .settlingTime.value_or(input.simulation.duration);
    case TuneObjective::PeakTorque:
        return (metrics ? *metrics : computeMetrics(result, input, holdingTorque)).peakTorque;
    case TuneObjective::Cost:
        break;
    }
    DesignInput weights = input; // the starting design's criterion, whatever is tuned
    weights.q1 = start.q1;
    weights.q2 = start.q2;
    weights.r = start.r;
    return computeMetrics(result, weights, holdingTorque).cost * input.period / start.period;
}

std::vector<TuneVariable> parseTuneVariables(const std::string& text, const DesignInput& start,
                                             Controller controller) {
    std::vector<TuneVariable> vars;
    std::stringstream list(text);
    std::string valid;
    for (const VaryName& n : kVaryNames) {
        valid += (valid.empty() ? "" : ", ") + std::string(n.name);
    }
    for (std::string part; std::getline(list, part, ',');) {
        const std::string name = part.substr(0, part.find(':'));
        const VaryName* found = nullptr;
        for (const VaryName& n : kVaryNames) {
            found = name == n.name ? &n : found;
        }
        if (!found) {
            throw std::invalid_argument("unknown field '" + name + "' (valid: " + valid + ")");
        }
        const bool weight = std::string(found->key) != "period";
        if (weight && !hasWeights(controller)) {
            throw std::invalid_argument(name + ": the " + toString(controller) +
                                        " has no weights to tune (vary period)");
        }
        if (std::string(found->key) == "controllers.qi" && controller != Controller::Lqi) {
            throw std::invalid_argument("qi: only the LQI has the integral weight");
        }
        for (const TuneVariable& v : vars) {
            if (v.key == found->key) {
                throw std::invalid_argument(name + ": given twice");
            }
        }
        const FieldSpec& f = *findField(found->key);
        DesignInput on = start;
        f.setSwitch(on, true);
        const double value = f.get(on);
        // A weight of 0 (valid for q1, q2) has no log range about it: 1e-3 to 1e3 then. The
        // period's floor keeps the delay and the box's delay within 3 T.
        const double shortest = std::max(start.sensor.delay, start.robust.delayMax) / 3.0;
        TuneVariable v{found->key,
                       weight ? (value > 0.0 ? value / 1e3 : 1e-3)
                              : std::max(value / 5.0, shortest),
                       weight ? (value > 0.0 ? value * 1e3 : 1e3) : value * 2.0, weight};
        bool given = false;
        if (part.size() > name.size()) {
            const std::string range = part.substr(name.size() + 1);
            const auto colon = range.find(':');
            char* end = nullptr;
            const std::string lo = range.substr(0, colon);
            const std::string hi = colon == std::string::npos ? "" : range.substr(colon + 1);
            v.low = std::strtod(lo.c_str(), &end);
            const bool loOk = !lo.empty() && *end == '\0';
            v.high = std::strtod(hi.c_str(), &end);
            if (!loOk || hi.empty() || *end != '\0' || !std::isfinite(v.low) ||
                !std::isfinite(v.high)) {
                throw std::invalid_argument(name + ": the range '" + range +
                                            "' must be LOW:HIGH, two numbers");
            }
            given = true;
        }
        if (!given) { // the defaults within the field's range
            v.low = std::max(v.low, weight ? std::max(f.range.min, 1e-9) : f.range.min);
            v.high = std::min(v.high, f.range.max);
        }
        if (!(v.low < v.high) || !f.range.contains(v.low) || !f.range.contains(v.high) ||
            (weight && !(v.low > 0.0))) {
            throw std::invalid_argument(name + ": the range must be LOW < HIGH within [" +
                                        formatNumber(f.range.min) + ", " +
                                        formatNumber(f.range.max) + "]" +
                                        (f.range.unit[0] ? std::string(" ") + f.range.unit : ""));
        }
        vars.push_back(v);
    }
    if (vars.empty()) {
        throw std::invalid_argument("nothing to vary (give q1, q2, r, qi or period)");
    }
    return vars;
}

TuneResult tune(const DesignInput& start, const TuneSpec& spec, const TuneProgress& progress,
                const std::atomic<bool>* stop) {
    requireValid(start, "tune");
    if (spec.controller != Controller::Lqr && spec.controller != Controller::Lqi &&
        spec.controller != Controller::Deadbeat) {
        throw std::invalid_argument(std::string("tune: the tuner designs the lqr, the lqi or the "
                                                "deadbeat (got ") +
                                    toString(spec.controller) + ")");
    }
    if (spec.vary.empty()) {
        throw std::invalid_argument("tune: nothing to vary");
    }
    if (!(spec.maxSeconds > 0.0 && spec.maxSeconds <= kMaxTuneSeconds)) {
        throw std::invalid_argument("tune: the time budget must be in (0, " +
                                    formatNumber(kMaxTuneSeconds) + "] s (got " +
                                    formatNumber(spec.maxSeconds) + " s)");
    }
    if (std::none_of(start.requirements.begin(), start.requirements.end(),
                     [](const Requirement& r) { return r.enabled; })) {
        throw std::invalid_argument("tune: no requirement to meet (give --require EXPR)");
    }
    Tuner tuner(start, spec, progress, stop);
    return tuner.tune();
}

} // namespace armtune
