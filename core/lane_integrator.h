#pragma once

#include "simulation_limits.h"

#include <cstddef>
#include <string>
#include <vector>

/// @file
/// RK4 integration of the nonlinear arm, eq. (1), for several responses at once. Nearly all
/// of a recompute is this integration, and nearly all of it is sin(): the responses are
/// stepped together in SIMD lanes, with the vector sin of glibc's libmvec when the CPU has the
/// instructions.

namespace armtune {

/// theta'' = c2 (u - b omega) - a sin(theta), as armAcceleration().
struct ArmCoefficients {
    double c2 = 0.0; ///< 3 / (m l^2)
    double a = 0.0;  ///< 3 g / (2 l)
    double b = 0.0;  ///< viscous damping
};

/// Where integrateLanes writes one lane's states after each step: `substeps` doubles each.
struct LaneTrace {
    double* angle = nullptr;
    double* velocity = nullptr;
};

/// Advances `lanes` arms (kLaneGroup or kSimulationLanes; arms[l] the coefficients of lane l)
/// by `substeps` classical RK4 steps of `h` under the constant torques applied[l]: theta and
/// omega (`lanes` each) hold the start and receive the end; the state after step s (s = 0 ...
/// substeps - 1) of lane l goes to out[l].angle[s] and out[l].velocity[s]. Returns a mask
/// whose bit l is set when every state of lane l was withinSimulationBounds(). A lane's result
/// depends on that lane's inputs only (not on the other lanes, nor on how many there are), so
/// a response integrated with others equals it integrated alone, bit for bit. Different CPUs
/// may differ in the last bits: libmvec's sin is within 4 ulp (glibc's manual) and the AVX2
/// kernel uses fused multiply-adds.
unsigned integrateLanes(double* theta, double* omega, const double* applied,
                        const ArmCoefficients* arms, double h, int substeps, const LaneTrace* out,
                        std::size_t lanes);

/// The kernel integrateLanes uses: "avx2+fma (libmvec)", "sse4 (libmvec)" or "scalar (libm)";
/// the fastest the CPU has unless useLaneKernel() chose another.
const char* laneKernel();

/// The kernels this CPU can run, fastest first.
std::vector<std::string> laneKernels();

/// Makes integrateLanes use the kernel whose name starts with `prefix` (for tests and
/// benchmarks; not thread-safe against a running integration). False when the CPU has none.
bool useLaneKernel(const std::string& prefix);

} // namespace armtune
