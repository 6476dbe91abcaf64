#pragma once

#include "design.h"
#include "simulation.h"

#include <Eigen/Core>

#include <cstddef>
#include <vector>

/// @file
/// The torque a controller of a Design computes at each sample, as simulation applies it.

namespace armtune {

/// The form of a law.
enum class LawKind {
    Constant, ///< u = c - K X
    Table,    ///< u = u_ff(k) - K(k) X (the finite horizon), u = after beyond the table
    Memory,   ///< u = c - K X - sum_j K_j u(k-j): its own past commands (delay compensation)
    /// The LQR with integral action (docs/method.md section 11): u = u^ - K (X - X^) - Ki z,
    /// z(k+1) = z(k) + T (theta - theta^), where X^ is the linear model under the LQR (u^ its
    /// torque): an exact model gives the LQR's response, a mismatch the integral's correction.
    Integral,
    Scheduled, ///< u = u_ff(theta) - K(theta) X (gain scheduling)
    /// The minimum-time law: the first torque of the fewest-samples sequence re-solved from the
    /// measured state with the samples that remain (shrinking horizon), then the LQR.
    MinTime,
};

/// The most fresh searches of the least N a minimum-time response makes after its plan became
/// infeasible from the measured state (a disturbance, a mismatch the model does not know, an
/// uncompensated delay); beyond them the LQR takes over, so a plan that can never be kept does
/// not cost a search at every sample.
inline constexpr int kMinTimeReplans = 3;

/// The most past commands a Memory law keeps: ceil(3 T / T).
inline constexpr int kMaxLawMemory = 3;

/// What a law carries from one sample to the next, one a response.
struct LawState {
    double memory[kMaxLawMemory] = {}; ///< u(k-1), ..., u(k-p): its commands as applied
    double integral = 0.0;             ///< z in rad s
    double reference[2] = {};          ///< X^ = (theta^, omega^), the LQR on the linear model
    double referenceTorque = 0.0;      ///< u^, its torque at this sample
    int remaining = 0;                 ///< MinTime: samples to the setpoint; 0: the LQR holds
    int replans = 0;                   ///< MinTime: fresh searches so far (kMinTimeReplans)
    std::vector<double> sequence;      ///< MinTime: the last sequence solved, from its next
    std::size_t next = 0;              ///< MinTime: the index of its torque for this sample
    double predicted[2] = {};          ///< MinTime: where the linear model says the arm is
};

/// The law u(k) = uff(k) - K(k) X(k) and its extensions: a table (the finite horizon's, not
/// copied), one gain, or a gain with the law's own state (LawKind).
struct ControlLaw {
    const Eigen::RowVector2d* gains = nullptr;
    const double* feedForward = nullptr;
    std::size_t size = 0;
    Eigen::RowVector2d gain = Eigen::RowVector2d::Zero(); ///< a constant law's gain
    double constant = 0.0;                                ///< and its feed-forward
    double after = 0.0; ///< torque applied once k passes the table (finite horizon)
    bool table = false;
    LawKind kind = LawKind::Constant;
    double memoryGain[kMaxLawMemory] = {}; ///< Memory: K_1 ... K_p
    int memory = 0;                        ///< p
    double integralGain = 0.0;             ///< Integral: Ki
    double setpoint = 0.0;                 ///< theta_r, rad
    double period = 0.0;                   ///< T, s
    bool antiWindup = true;                ///< conditional integration
    /// Integral: the reference loop, the LQR (gain `referenceGain`, constant `referenceConstant`)
    /// on the sampled linear model X(k+1) = G (X - X0) + H (u - u0) + X0, its torque clipped to
    /// +-`referenceLimit` (infinite without the torque limit).
    Eigen::RowVector2d referenceGain = Eigen::RowVector2d::Zero();
    double referenceConstant = 0.0;
    double referenceLimit = 0.0;
    Eigen::Matrix2d G = Eigen::Matrix2d::Identity();
    Eigen::Vector2d H = Eigen::Vector2d::Zero();
    double theta0 = 0.0, u0 = 0.0;
    const GainSchedule* schedule = nullptr;
    const MinTimeDesign* minTime = nullptr;

    /// u(k) for the state x = (theta, omega) of a law without state (Constant, Table).
    double torque(std::size_t k, const Eigen::Vector2d& x) const {
        if (!table) {
            return constant - gain.dot(x);
        }
        if (k >= size) {
            return after;
        }
        return feedForward[k] - gains[k].dot(x);
    }
    /// True when the law has a state (LawState) to start and update.
    bool stateful() const { return kind != LawKind::Constant && kind != LawKind::Table; }
    /// The state before t_0: the joint has been holding `preTorque` (N m) at x0.
    void start(LawState& s, double preTorque, const Eigen::Vector2d& x0) const;
    /// u(k) for the measured x = (theta, omega) and the law's state (the minimum-time law
    /// keeps the sequence it solves there).
    double torque(std::size_t k, const Eigen::Vector2d& x, LawState& s) const {
        switch (kind) {
        case LawKind::Constant:
        case LawKind::Table:
            return torque(k, x);
        case LawKind::Memory: {
            double u = constant - gain.dot(x);
            for (int j = 0; j < memory; ++j) {
                u -= memoryGain[j] * s.memory[j];
            }
            return u;
        }
        case LawKind::Integral: {
            const Eigen::Vector2d reference(s.reference[0], s.reference[1]);
            return s.referenceTorque - gain.dot(x - reference) - integralGain * s.integral;
        }
        case LawKind::MinTime:
            return minTimeTorque(x, s);
        case LawKind::Scheduled:
            break;
        }
        Eigen::RowVector2d K;
        double uff = 0.0;
        schedule->at(x(0), K, uff);
        return uff - K.dot(x);
    }
    /// The minimum-time law's u(k) (LawKind::MinTime).
    double minTimeTorque(const Eigen::Vector2d& x, LawState& s) const;
    /// After the sample: `raw` is what torque() returned, `applied` the command after the torque
    /// limit (the controller knows its limit), x the state torque() saw.
    void update(LawState& s, const Eigen::Vector2d& x, double raw, double applied) const;
};

/// The law of `controller` in `design`, which must outlive it. Throws std::invalid_argument
/// with controllerUnavailable()'s message when the controller could not be designed.
ControlLaw controlLaw(const DesignInput& input, const Design& design, Controller controller);

} // namespace armtune
