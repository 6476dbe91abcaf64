#pragma once

#include "design_input.h"
#include "simulation.h"

#include <optional>
#include <vector>

/// @file
/// Figures of merit of one response. Times are measured at the samples; rise-time crossings are
/// interpolated linearly between samples. An empty optional means "not reached" (never rose,
/// never settled, did not recover before the next disturbance), never a NaN.

namespace armtune {

/// The band for settling and recovery: +-2 % of the step |theta_r - theta(0)|, or of
/// max(|theta_r|, 0.01 rad) when the arm starts at the setpoint.
inline constexpr double kSettlingBand = 0.02;

struct ResponseMetrics {
    /// 10 % to 90 % of the step, before the first disturbance, s.
    std::optional<double> riseTime;
    /// First sample time after which the response stays within the band around theta_r until
    /// the first disturbance (or the end), s.
    std::optional<double> settlingTime;
    /// Largest excursion past theta_r before the first disturbance, in % of the step (>= 0).
    std::optional<double> overshoot;
    /// theta(end) - theta_r in rad, given when the last 20 % of the response (after the last
    /// disturbance) varies by less than the band, i.e. it has come to rest.
    std::optional<double> steadyStateError;
    /// The absolute accuracy of the overshoot (%) and of the steady-state error (rad): a
    /// response at rest is computed to restAccuracy() (accuracy.h), so an overshoot or an
    /// error below these is rounding noise. 0 where the metric is not given.
    double overshootAccuracy = 0.0;
    double steadyStateErrorAccuracy = 0.0;
    /// max |u(k)| over the applied torques, N m.
    double peakTorque = 0.0;
    /// J of eq. (17): 1/2 sum_{k=0}^{n-1} E'QE + R (u_ss - u(k))^2, E = X_f - X(k).
    double cost = 0.0;
    /// For each disturbance: time from its instant until the response is back in the band for
    /// good (before the next disturbance or the end), s.
    std::vector<std::optional<double>> recoveryTimes;
};

/// Metrics of `result` for `input` with the holding torque u_ss (N m) used as the cost's u_f.
ResponseMetrics computeMetrics(const SimulationResult& result, const DesignInput& input,
                               double holdingTorque);

} // namespace armtune
