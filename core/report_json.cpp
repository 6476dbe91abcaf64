#include "report_detail.h"

#include "design_file.h"
#include "paper_reference.h"
#include "version.h"

#include <nlohmann/json.hpp>

namespace armtune::report_detail {

using nlohmann::ordered_json;

namespace {

ordered_json optJson(const std::optional<double>& x) {
    return x ? ordered_json(*x) : ordered_json(nullptr);
}

ordered_json polesJson(const std::array<std::complex<double>, 2>& p) {
    return ordered_json::array({{p[0].real(), p[0].imag()}, {p[1].real(), p[1].imag()}});
}

ordered_json matrixJson(const Eigen::Matrix2d& m) {
    return ordered_json::array({{m(0, 0), m(0, 1)}, {m(1, 0), m(1, 1)}});
}

ordered_json metricsJson(const Response& s) {
    ordered_json j;
    j["controller"] = toString(s.controller);
    j["plant"] = toString(s.plant);
    if (!s.result.ok()) {
        j["error"] = s.result.error;
        return j;
    }
    const ResponseMetrics& m = s.metrics;
    const SimulationResult& r = *s.result.value;
    j["status"] = r.status == SimulationStatus::Completed ? "completed" : "diverged";
    if (!r.message.empty()) {
        j["message"] = r.message;
    }
    j["riseTime"] = optJson(m.riseTime);
    j["settlingTime"] = optJson(m.settlingTime);
    j["overshoot"] = optJson(m.overshoot);
    j["steadyStateError"] = optJson(m.steadyStateError);
    j["peakTorque"] = m.peakTorque;
    j["cost"] = m.cost;
    j["recoveryTimes"] = ordered_json::array();
    for (const auto& r : m.recoveryTimes) {
        j["recoveryTimes"].push_back(optJson(r));
    }
    return j;
}

ordered_json modelJson(const DesignInput& in, const Design& d) {
    ordered_json model;
    model["theta0"] = d.operatingPoint;
    model["u0"] = d.model.u0;
    model["C1"] = d.model.C1;
    model["C2"] = d.model.C2;
    model["D"] = d.model.D;
    model["T"] = d.discrete.period;
    model["G"] = matrixJson(d.discrete.G);
    model["H"] = {d.discrete.H(0), d.discrete.H(1)};
    model["holdingTorque"] = d.holdingTorque;
    model["singularPeriods"] = singularPeriods(d.model, in.period, 2);
    return model;
}

/// "deadbeat", "lqr" and "lqrFinite", each its design or its error, added to `j`.
void controllersJson(const Design& d, ordered_json& j) {
    ordered_json db;
    if (d.deadbeat.ok()) {
        const DeadbeatDesign& x = *d.deadbeat.value;
        db["K"] = {x.K(0), x.K(1)};
        db["R"] = x.feedForward;
        db["poles"] = polesJson(x.poles);
        db["controllability"] = x.controllability;
        db["conditionNumber"] = x.conditionNumber;
    } else {
        db["error"] = d.deadbeat.error;
    }
    j["deadbeat"] = db;
    ordered_json lqr;
    if (d.lqr.ok()) {
        const LqrDesign& x = *d.lqr.value;
        lqr["K"] = {x.K(0), x.K(1)};
        lqr["feedForward"] = x.feedForward;
        lqr["P"] = matrixJson(x.P);
        lqr["poles"] = polesJson(x.poles);
        lqr["residual"] = x.residual;
        lqr["iterations"] = x.iterations;
    } else {
        lqr["error"] = d.lqr.error;
    }
    j["lqr"] = lqr;
    ordered_json fin;
    if (d.finiteLqr.ok()) {
        const FiniteHorizonLqr& x = *d.finiteLqr.value;
        fin["horizon"] = x.horizon();
        fin["K0"] = {x.gains.front()(0), x.gains.front()(1)};
        fin["F0"] = matrixJson(x.F0);
    } else {
        fin["error"] = d.finiteLqr.error;
    }
    j["lqrFinite"] = fin;
}

ordered_json conditioningJson(const Diagnostics& diagnostics) {
    ordered_json cond = ordered_json::object();
    if (diagnostics.deadbeat) {
        cond["deadbeat"] = {{"condition", diagnostics.deadbeat->condition},
                            {"twoStepResidual", diagnostics.deadbeat->twoStepResidual},
                            {"poleAccuracy", diagnostics.deadbeat->poleAccuracy}};
    }
    if (diagnostics.lqr) {
        cond["lqr"] = {{"residual", diagnostics.lqr->residual},
                       {"condition", diagnostics.lqr->condition},
                       {"errorEstimate", diagnostics.lqr->errorEstimate},
                       {"stabilityMargin", diagnostics.lqr->stabilityMargin},
                       {"poleAccuracy", diagnostics.lqr->poleAccuracy}};
    }
    return cond;
}

ordered_json loopMarginsJson(const LoopMargins& m) {
    ordered_json j;
    j["stable"] = m.stable;
    j["gainMargin"] = optJson(m.gainMargin);
    j["gainMarginFrequency"] = optJson(m.gainMarginFrequency);
    j["lowerGainMargin"] = optJson(m.lowerGainMargin);
    j["lowerGainMarginFrequency"] = optJson(m.lowerGainMarginFrequency);
    j["phaseMargin"] = optJson(m.phaseMargin);
    j["phaseMarginFrequency"] = optJson(m.phaseMarginFrequency);
    j["crossovers"] = ordered_json::array();
    for (const Crossover& c : m.crossovers) {
        j["crossovers"].push_back({{"frequency", c.frequency}, {"phaseMargin", c.phaseMargin}});
    }
    j["delayMargin"] = optJson(m.delayMargin);
    j["delayMarginSamples"] = optJson(m.delayMarginSamples);
    j["sensitivityPeak"] = m.sensitivityPeak;
    j["sensitivityPeakFrequency"] = m.sensitivityPeakFrequency;
    j["modulusMargin"] = m.modulusMargin;
    return j;
}

ordered_json controllerMarginsJson(const ControllerMargins& margins) {
    ordered_json j = ordered_json::object();
    if (margins.deadbeat) {
        j["deadbeat"] = loopMarginsJson(*margins.deadbeat);
    }
    if (margins.lqr) {
        j["lqr"] = loopMarginsJson(*margins.lqr);
    }
    return j;
}

ordered_json paperJson(const std::vector<PaperComparison>& paper) {
    ordered_json rows = ordered_json::array();
    for (const PaperComparison& p : paper) {
        rows.push_back({{"quantity", p.quantity},
                        {"printed", p.printed},
                        {"computed", p.computed},
                        {"erratum", p.erratum},
                        {"note", p.note}});
    }
    return rows;
}

} // namespace

std::string designJson(const Evaluation& e) {
    ordered_json j;
    j["armtune"] = ARMTUNE_VERSION;
    j["input"] = ordered_json::parse(designToJson(e.input));
    j["model"] = modelJson(e.input, e.design);
    controllersJson(e.design, j);
    j["conditioning"] = conditioningJson(e.diagnostics);
    j["margins"] = controllerMarginsJson(e.margins);
    j["warnings"] = e.warnings();
    j["responses"] = ordered_json::array();
    for (const Response& s : e.responses) {
        j["responses"].push_back(metricsJson(s));
    }
    const std::vector<PaperComparison> paper = comparePaper(e.input, e.design);
    if (!paper.empty()) {
        j["paper"] = paperJson(paper);
    }
    return j.dump(2) + "\n";
}

std::string marginsJson(const ControllerMargins& margins) {
    return controllerMarginsJson(margins).dump(2) + "\n";
}

std::string robustnessJson(const std::vector<RobustnessRow>& rows,
                           const MonteCarloResult* monteCarlo) {
    ordered_json j;
    j["rows"] = ordered_json::array();
    for (const RobustnessRow& r : rows) {
        j["rows"].push_back({{"massRatio", r.massRatio},
                             {"lengthRatio", r.lengthRatio},
                             {"payloadRatio", r.payloadRatio},
                             {"friction", r.friction},
                             {"delay", r.delay},
                             {"controller", toString(r.controller)},
                             {"stable", r.stable},
                             {"settlingTime", optJson(r.settlingTime)},
                             {"overshoot", optJson(r.overshoot)},
                             {"peakTorque", r.peakTorque},
                             {"cost", r.cost},
                             {"gainMargin", optJson(r.gainMargin)},
                             {"phaseMargin", optJson(r.phaseMargin)},
                             {"delayMargin", optJson(r.delayMargin)}});
    }
    if (monteCarlo) {
        ordered_json summary = ordered_json::object();
        for (const auto& [name, s] :
             {std::pair{"deadbeat", &monteCarlo->deadbeat}, std::pair{"lqr", &monteCarlo->lqr}}) {
            if (*s) {
                const MonteCarloSummary& m = **s;
                summary[name] = {{"arms", m.arms},
                                 {"fractionStable", m.fractionStable},
                                 {"medianSettlingTime", optJson(m.medianSettlingTime)},
                                 {"p95SettlingTime", optJson(m.p95SettlingTime)},
                                 {"medianPeakTorque", m.medianPeakTorque},
                                 {"p95PeakTorque", m.p95PeakTorque},
                                 {"worstGainMargin", optJson(m.worstGainMargin)},
                                 {"worstPhaseMargin", optJson(m.worstPhaseMargin)},
                                 {"worstDelayMargin", optJson(m.worstDelayMargin)}};
            }
        }
        j["summary"] = summary;
    }
    return j.dump(2) + "\n";
}

std::string simulationJson(const SimulationResult& r) {
    ordered_json j;
    j["plant"] = toString(r.plant);
    j["controller"] = toString(r.controller);
    j["status"] = r.status == SimulationStatus::Completed ? "completed" : "diverged";
    if (!r.message.empty()) {
        j["message"] = r.message;
    }
    j["t"] = r.time;
    j["theta"] = r.angle;
    j["omega"] = r.velocity;
    j["u"] = r.torque;
    if (!r.measuredAngle.empty()) {
        j["measured_theta"] = r.measuredAngle;
    }
    return j.dump(2) + "\n";
}

} // namespace armtune::report_detail
