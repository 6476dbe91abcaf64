#pragma once

#include "discretization.h"

#include <Eigen/Core>

#include <vector>

/// @file
/// How accurate a computed value is, in absolute terms, so that text for people can show
/// rounding noise as 0 instead of as a value (formatToAccuracy() in number_format.h). The
/// bounds and their reasons: docs/method.md section 6.4, "Values below their accuracy".

namespace armtune {

/// The error, in units of eps relative to |G_ij| + |H_i K_j|, assumed for each entry of a
/// closed loop G - H K formed in double precision. It also covers eigenvalues2()'s own
/// rounding, which perturbs a double eigenvalue by about sqrt(eps) ||G - H K||.
inline constexpr double kClosedLoopEntryUlps = 8.0;

/// The deadbeat gains' relative error, in units of eps cond([H~ G~H~]): the constant of the
/// two-step residual bound (README, "Accuracy and warnings"; the worst seen is 0.31).
inline constexpr double kDeadbeatGainUlps = 100.0;

/// The error, in units of eps times the largest magnitude involved, assumed for a value that a
/// simulation computes (an angle at rest, a sample of a response).
inline constexpr double kSampleUlps = 16.0;

/// A bound on how far the eigenvalues of A + E are from those of A for any E with
/// ||E||_F <= perturbation (>= 0). With the Schur form A = U [l1 t; 0 l2] U*
/// (|t|^2 = ||A||_F^2 - |l1|^2 - |l2|^2), the eigenvalues of [l1 + e11, t + e12; e21, l2 + e22]
/// move by at most 2 delta + min(sqrt(c), 2 c / (|l1 - l2| - 2 delta)), c = (|t| + delta) delta:
/// about kappa delta for simple eigenvalues (kappa = |t| / |l1 - l2|, the eigenvalue condition
/// number) and sqrt(|t| delta) for a double one (a Jordan block). 0 for perturbation 0.
double eigenvalueAccuracy2(const Eigen::Matrix2d& A, double perturbation);

/// The absolute accuracy of the computed closed-loop poles eig(G - H K): every entry of
/// G - H K rounded (kClosedLoopEntryUlps eps (|G_ij| + |H_i K_j|)), plus a relative error
/// gainRelativeError of K beyond its last bit (normwise: gainRelativeError ||H K||_F; the
/// deadbeat's kDeadbeatGainUlps eps cond([H~ G~H~]), 0 for gains taken as they are), in the
/// scaled state (theta, T omega), where the entries are balanced; the poles are the same in
/// any state. The deadbeat's exact poles are both 0; its computed ones are within this of 0.
double closedLoopPoleAccuracy(const DiscreteModel& model, const Eigen::RowVector2d& K,
                              double gainRelativeError);

/// The absolute accuracy (rad) of an angle computed at rest near theta_r, and so of the
/// steady-state error theta(end) - theta_r: kSampleUlps eps max(|theta_r|, |theta|).
double restAccuracy(double setpoint, double angle);

/// The absolute accuracy of each sample of one column of a response (theta, omega or u):
/// kSampleUlps eps max_k |x_k|. Every sample comes out of the same recursion, whose terms
/// take the column's sizes, so its rounding is relative to the largest of them, not to the
/// sample (omega at rest is the balance of terms of the size that moved the arm).
double sampleAccuracy(const std::vector<double>& column);

} // namespace armtune
