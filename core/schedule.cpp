#include "schedule.h"

#include "number_format.h"
#include "sweep.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace armtune {

void GainSchedule::at(double theta, Eigen::RowVector2d& K, double& uff) const {
    const std::size_t n = angles.size();
    const double span = angles.back() - angles.front();
    // The fractional index of theta along the path; equal ends give 0.
    double s = span != 0.0 ? (theta - angles.front()) / span * static_cast<double>(n - 1) : 0.0;
    s = std::clamp(s, 0.0, static_cast<double>(n - 1));
    const std::size_t i = std::min(static_cast<std::size_t>(s), n - 2);
    const double w = s - static_cast<double>(i);
    // a + w (b - a): exactly a at w = 0 and when the points are equal.
    K = gains[i] + w * (gains[i + 1] - gains[i]);
    uff = feedForward[i] + w * (feedForward[i + 1] - feedForward[i]);
}

GainSchedule designSchedule(const DesignInput& in) {
    const int n = std::max(2, in.controllers.schedulePoints);
    const GridSpec path{in.simulation.initialAngle, in.setpoint, n};
    GainSchedule s;
    for (int i = 0; i < n; ++i) {
        DesignInput point = in;
        point.linearization = Linearization::AtTheta0;
        point.theta0 = path.at(i);
        const GainRow row = designGains(point); // the gain sweep's design of one point
        if (!row.lqrOk) {
            throw std::runtime_error(
                "the LQR cannot be designed at the schedule's point theta_0 = " +
                formatNumber(point.theta0, 6) + " rad: " + row.lqrError);
        }
        s.angles.push_back(point.theta0);
        s.gains.push_back(row.lqrK);
        s.feedForward.push_back(row.lqrFeedForward);
        s.holdingTorque.push_back(row.holdingTorque);
    }
    return s;
}

} // namespace armtune
