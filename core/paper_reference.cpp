#include "paper_reference.h"

#include "evaluation.h"
#include "number_format.h"

#include <cmath>

namespace armtune {

bool isPaperExample(const DesignInput& in) {
    DesignInput paper = presetInput(Preset::Paper);
    paper.horizon = in.horizon; // the paper prints no finite-horizon numbers
    return sameDesign(in, paper);
}

std::vector<PaperComparison> comparePaper(const DesignInput& in, const Design& d) {
    std::vector<PaperComparison> rows;
    if (!isPaperExample(in) || !d.deadbeat.ok() || !d.lqr.ok()) {
        return rows;
    }
    const DeadbeatDesign& db = *d.deadbeat.value;
    const LqrDesign& lqr = *d.lqr.value;
    const double C1 = d.model.C1, C2 = d.model.C2, T = in.period;
    const double w = std::sqrt(C1);
    // The state one sample after rest at 0 under the deadbeat law, on the linear model.
    const Eigen::Vector2d x0(in.simulation.initialAngle - d.model.theta0, 0.0);
    const double u0 = db.feedForward - db.K(0) * in.simulation.initialAngle;
    const Eigen::Vector2d x1 = d.discrete.G * x0 + d.discrete.H * (u0 - d.model.u0);
    // The printed formulas, evaluated literally.
    const double k2Printed = C1 / C2 * (std::cos(w * T) - std::cos(2 * w * T)) /
                             (2 * std::sin(w * T) - std::sin(2 * w * T));
    const double rPrinted = C1 / C2 * in.setpoint / (2 * (1 - std::cos(w * T)));

    rows.push_back({"deadbeat R (eq. 14)", 0.164604, db.feedForward, false,
                    "printed number right; eq. (15-a) as printed gives " +
                        formatNumber(rPrinted, 6) +
                        " here: it holds only for theta_0 = 0 (use R = u_ss + K1 theta_r)",
                    "N m"});
    rows.push_back({"deadbeat K1 (eq. 15-b)", 0.18538, db.K(0), false, "agrees", "N m/rad"});
    rows.push_back({"deadbeat K2 (eq. 15-c)", 0.04251, db.K(1), true,
                    "printed number right; eq. (15-c) as printed lacks a division by "
                    "w = sqrt(C1) and gives " +
                        formatNumber(k2Printed, 6),
                    "N m s/rad"});
    rows.push_back({"x1(T)", 0.25, x1(0) + d.model.theta0, false, "agrees", "rad"});
    rows.push_back({"x2(T)", 4.82, x1(1), false, "agrees (printed to 3 digits)", "rad/s"});
    rows.push_back({"LQR K1", -0.71963, lqr.K(0), true,
                    "decimal point slipped: the gain is -0.07196; -0.71963 makes the loop "
                    "unstable (pole modulus 2.28)",
                    "N m/rad"});
    rows.push_back({"LQR K2", 0.02912, lqr.K(1), false, "agrees", "N m s/rad"});
    return rows;
}

} // namespace armtune
