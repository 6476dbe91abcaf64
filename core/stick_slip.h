#pragma once

#include "lane_integrator.h"

/// @file
/// Coulomb friction on the nonlinear arm, with exact stick and slip (docs/method.md section
/// 7.2). While the arm slips with velocity sign s, eq. (1) gains the torque -F s:
///   theta'' = c2 (u - b omega - F s) - a sin(theta),
/// a smooth right-hand side, integrated by RK4. When omega reaches 0 the step is cut at that
/// instant (found to the last bit by bisection on the step length), and the arm sticks there
/// if the net torque u - (a/c2) sin(theta) is within [-F, F]; otherwise it slips on in the
/// direction of the net torque. A stuck arm stays exactly at rest until the net torque leaves
/// [-F, F], which is checked at the start of every step (the torque changes only there).

namespace armtune {

/// The direction an arm at rest at theta starts to slip under torque u with friction F: +1 or
/// -1, or 0 when it sticks (|u - (a / c2) sin(theta)| <= F).
int slipFromRest(double theta, double u, const ArmCoefficients& c, double friction);

/// One classical RK4 step of h for the slipping arm with friction torque -F s (`effective` =
/// u - F s), scalar: the same formulas as integrateLanes().
void rk4Step(double& theta, double& omega, double effective, const ArmCoefficients& c, double h);

/// The rest of a step of h from (theta, omega), slipping with sign `slip` under torque u, whose
/// RK4 step ended with omega * slip <= 0: the instant omega reaches 0, then stick or slip on
/// for the remainder. theta and omega hold the start and receive the end.
void stopOrReverse(double& theta, double& omega, double u, int slip, const ArmCoefficients& c,
                   double friction, double h);

} // namespace armtune
