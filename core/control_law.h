#pragma once

#include "design.h"
#include "simulation.h"

#include <Eigen/Core>

#include <cstddef>

/// @file
/// The torque a controller of a Design computes at each sample, as simulation applies it.

namespace armtune {

/// The law u(k) = uff(k) - K(k) X(k): a table (the finite horizon's, not copied) or one gain.
struct ControlLaw {
    const Eigen::RowVector2d* gains = nullptr;
    const double* feedForward = nullptr;
    std::size_t size = 0;
    Eigen::RowVector2d gain = Eigen::RowVector2d::Zero(); ///< a constant law's gain
    double constant = 0.0;                                ///< and its feed-forward
    double after = 0.0; ///< torque applied once k passes the table (finite horizon)
    bool table = false;

    /// u(k) for the state x = (theta, omega).
    double torque(std::size_t k, const Eigen::Vector2d& x) const {
        if (!table) {
            return constant - gain.dot(x);
        }
        if (k >= size) {
            return after;
        }
        return feedForward[k] - gains[k].dot(x);
    }
};

/// The law of `controller` in `design`, which must outlive it. Throws std::invalid_argument
/// with controllerUnavailable()'s message when the controller could not be designed.
ControlLaw controlLaw(const Design& design, Controller controller);

} // namespace armtune
