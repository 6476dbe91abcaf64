#include "lane_integrator.h"

#include <cmath>

#if defined(__x86_64__) && defined(__GLIBC__) && !defined(ARMTUNE_NO_LIBMVEC)
#define ARMTUNE_LIBMVEC 1
#include <immintrin.h>
// glibc's libmvec under the x86_64 vector function ABI names: b = SSE4, d = AVX2; N<lanes>v =
// one vector argument.
// The AVX2 one is declared for AVX2 callers: clang refuses to pass a __m256d to a function
// whose declaration lacks AVX (the ABI would differ).
extern "C" __m128d _ZGVbN2v_sin(__m128d);
extern "C" __attribute__((target("avx2,fma"))) __m256d _ZGVdN4v_sin(__m256d);
#endif

namespace armtune {

// The AVX2 kernel holds a group of four lanes in one register; the lanes come in whole groups.
static_assert(kSimulationLanes % kLaneGroup == 0 && kLaneGroup == 4,
              "the AVX2 kernel holds four lanes a register");

namespace {

using Kernel = unsigned (*)(double*, double*, const double*, const ArmCoefficients*, double, int,
                            const LaneTrace*, std::size_t);

/// `sines(in, out, n)`: the sines of n arguments, one by one.
template <class Sin>
unsigned integrateGeneric(double* theta, double* omega, const double* applied,
                          const ArmCoefficients* arms, double h, int substeps, const LaneTrace* out,
                          std::size_t lanes, Sin sines) {
    constexpr std::size_t Max = kSimulationLanes;
    const std::size_t L = lanes;
    bool ok[Max];
    std::fill(ok, ok + Max, true);
    auto accel = [arms](std::size_t l, double u, double om, double sine) {
        const ArmCoefficients& c = arms[l];
        return c.c2 * (u - c.b * om) - c.a * sine;
    };
    for (int s = 0; s < substeps; ++s) {
        // The sines of a step in two rounds: sin(theta) and sin(theta + h/2 k1t) need only the
        // state; the arguments of stages 3 and 4 need only k1w and k2w.
        double arg[2 * Max] = {}, sine[2 * Max], k1w[Max], k2t[Max], k2w[Max], k3t[Max];
        for (std::size_t l = 0; l < L; ++l) {
            arg[l] = theta[l];
            arg[L + l] = theta[l] + 0.5 * h * omega[l]; // k1t = omega
        }
        sines(arg, sine, 2 * L);
        for (std::size_t l = 0; l < L; ++l) {
            k1w[l] = accel(l, applied[l], omega[l], sine[l]);
            k2t[l] = omega[l] + 0.5 * h * k1w[l];
            k2w[l] = accel(l, applied[l], omega[l] + 0.5 * h * k1w[l], sine[L + l]);
            k3t[l] = omega[l] + 0.5 * h * k2w[l];
            arg[l] = theta[l] + 0.5 * h * k2t[l];
            arg[L + l] = theta[l] + h * k3t[l];
        }
        sines(arg, sine, 2 * L);
        for (std::size_t l = 0; l < L; ++l) {
            const double k3w = accel(l, applied[l], omega[l] + 0.5 * h * k2w[l], sine[l]);
            const double k4t = omega[l] + h * k3w;
            const double k4w = accel(l, applied[l], omega[l] + h * k3w, sine[L + l]);
            theta[l] += h / 6.0 * (omega[l] + 2.0 * k2t[l] + 2.0 * k3t[l] + k4t);
            omega[l] += h / 6.0 * (k1w[l] + 2.0 * k2w[l] + 2.0 * k3w + k4w);
            out[l].angle[s] = theta[l];
            out[l].velocity[s] = omega[l];
            ok[l] = ok[l] && withinSimulationBounds(theta[l], omega[l]);
        }
    }
    unsigned mask = 0;
    for (std::size_t l = 0; l < L; ++l) {
        mask |= ok[l] ? 1u << l : 0u;
    }
    return mask;
}

unsigned integrateScalar(double* theta, double* omega, const double* applied,
                         const ArmCoefficients* c, double h, int substeps, const LaneTrace* out,
                         std::size_t lanes) {
    return integrateGeneric(theta, omega, applied, c, h, substeps, out, lanes,
                            [](const double* in, double* out, std::size_t n) {
                                for (std::size_t i = 0; i < n; ++i) {
                                    out[i] = std::sin(in[i]);
                                }
                            });
}

#ifdef ARMTUNE_LIBMVEC
__attribute__((target("sse4.1"))) void sinesSse4(const double* in, double* out, std::size_t n) {
    for (std::size_t i = 0; i < n; i += 2) { // n is even
        _mm_storeu_pd(out + i, _ZGVbN2v_sin(_mm_loadu_pd(in + i)));
    }
}

unsigned integrateSse4(double* theta, double* omega, const double* applied,
                       const ArmCoefficients* c, double h, int substeps, const LaneTrace* out,
                       std::size_t lanes) {
    return integrateGeneric(theta, omega, applied, c, h, substeps, out, lanes, sinesSse4);
}

/// A group of four lanes in one AVX register, with the same RK4 rearranged so that each sine's
/// argument is at most two fused multiply-adds from the sines before it (sin() is a long
/// latency, and the four sines of a step are a chain). With P = c2 u - c2 b omega,
/// beta = c2 b, s0 ... s3 the sines of the stage angles:
///   k1w = P - a s0,  k2w = P - beta h/2 k1w - a s1,  E = P - beta h/2 k2w,
///   k3w = E - a s2,  k4w = P - beta h k3w - a s3,
///   stage angles theta, theta + h/2 omega, theta + h/2 omega + h^2/4 k1w,
///   theta + h omega + h^2/2 k2w,
///   theta' = theta + h omega + h^2/6 (k1w + k2w + k3w),
///   omega' = omega + h/6 (k1w + 2 k2w + 2 k3w + k4w),
/// which is classical RK4 with k1t ... k4t = omega, omega + h/2 k1w, omega + h/2 k2w,
/// omega + h k3w substituted; each line is then expanded in the sines it waits for.
struct alignas(32) AvxGroup {
    // Every lane's coefficients, from its own arm (the same expressions as one arm's would be).
    __m256d beta, bh, a, oneMinusBh, hh2A, hhhA, hhhBhA, bhA, h26A, h6A, twoMinusBfull, s2Omega,
        s2Arg, s3Arg, u;
    __m256d th, om, arg2, ok; // the state, the next step's second stage angle, in bounds
};

/// The four lanes' values of a coefficient, each computed from its lane's arm by `f`.
template <class F>
__attribute__((target("avx2,fma"))) __m256d perLane(const ArmCoefficients* arms, F&& f) {
    return _mm256_set_pd(f(arms[3]), f(arms[2]), f(arms[1]), f(arms[0]));
}

__attribute__((target("avx2,fma"))) void loadGroup(AvxGroup& g, const double* theta,
                                                   const double* omega, const double* applied,
                                                   const ArmCoefficients* arms, double h) {
    const double hh = 0.5 * h, h26 = h * h / 6.0, h6 = h / 6.0;
    auto beta = [](const ArmCoefficients& c) { return c.c2 * c.b; };
    auto bh = [&](const ArmCoefficients& c) { return beta(c) * hh; };
    g.beta = perLane(arms, beta);
    g.bh = perLane(arms, bh);
    g.a = perLane(arms, [](const ArmCoefficients& c) { return c.a; });
    g.oneMinusBh = perLane(arms, [&](const ArmCoefficients& c) { return 1.0 - bh(c); });
    g.hh2A = perLane(arms, [&](const ArmCoefficients& c) { return hh * hh * c.a; }); // arg3
    g.hhhA = perLane(arms, [&](const ArmCoefficients& c) { return h * hh * c.a; });  // arg4
    g.hhhBhA = perLane(arms, [&](const ArmCoefficients& c) { return h * hh * bh(c) * c.a; });
    g.bhA = perLane(arms, [&](const ArmCoefficients& c) { return bh(c) * c.a; });
    g.h26A = perLane(arms, [&](const ArmCoefficients& c) { return h26 * c.a; }); // theta'
    g.h6A = perLane(arms, [&](const ArmCoefficients& c) { return h6 * c.a; });   // omega'
    g.twoMinusBfull = perLane(arms, [&](const ArmCoefficients& c) { return 2.0 - beta(c) * h; });
    g.s2Omega = perLane(arms, [&](const ArmCoefficients& c) {
        return h6 * c.a * (beta(c) * h - 2.0); // omega' in s2
    });
    g.s2Arg = perLane(arms, [&](const ArmCoefficients& c) {
        return hh * h6 * c.a * (beta(c) * h - 2.0) - h26 * c.a; // next arg2 in s2
    });
    g.s3Arg = perLane(arms, [&](const ArmCoefficients& c) { return hh * h6 * c.a; }); // in s3
    g.u = _mm256_mul_pd(perLane(arms, [](const ArmCoefficients& c) { return c.c2; }),
                        _mm256_loadu_pd(applied));
    g.th = _mm256_loadu_pd(theta);
    g.om = _mm256_loadu_pd(omega);
    g.arg2 = _mm256_fmadd_pd(_mm256_set1_pd(hh), g.om, g.th);
    g.ok = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
}

/// `Groups` groups of four lanes stepped side by side: their sines are independent, so the
/// CPU overlaps their latencies (on the machine of README's figures two groups take 1.13
/// times as long as one).
template <std::size_t Groups>
__attribute__((target("avx2,fma"))) unsigned
integrateAvx2Groups(double* theta, double* omega, const double* applied,
                    const ArmCoefficients* arms, double h, int substeps, const LaneTrace* out) {
    const double hh = 0.5 * h;
    const __m256d vHh = _mm256_set1_pd(hh), vH = _mm256_set1_pd(h), vTwo = _mm256_set1_pd(2.0);
    const __m256d vHh2 = _mm256_set1_pd(hh * hh), vHhh = _mm256_set1_pd(h * hh);
    const __m256d vH26 = _mm256_set1_pd(h * h / 6.0), vH6 = _mm256_set1_pd(h / 6.0);
    const __m256d magnitude = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffffLL));
    const __m256d angleBound = _mm256_set1_pd(kDivergedAngle);
    const __m256d velocityBound = _mm256_set1_pd(kDivergedVelocity);
    AvxGroup g[Groups];
    for (std::size_t v = 0; v < Groups; ++v) {
        const std::size_t at = v * kLaneGroup;
        loadGroup(g[v], theta + at, omega + at, applied + at, arms + at, h);
    }
    for (int s = 0; s < substeps; ++s) {
        __m256d s0[Groups], s1[Groups], s2[Groups], s3[Groups], p[Groups], thw[Groups], k1w[Groups],
            k2w[Groups], arg3[Groups], arg4[Groups];
        for (std::size_t v = 0; v < Groups; ++v) {
            s0[v] = _ZGVdN4v_sin(g[v].th);
            s1[v] = _ZGVdN4v_sin(g[v].arg2);
        }
        for (std::size_t v = 0; v < Groups; ++v) {
            const AvxGroup& c = g[v];
            p[v] = _mm256_fnmadd_pd(c.beta, c.om, c.u);
            thw[v] = _mm256_fmadd_pd(vH, c.om, c.th);
            k1w[v] = _mm256_fnmadd_pd(c.a, s0[v], p[v]);
            const __m256d k2wPart =
                _mm256_fmadd_pd(c.bhA, s0[v], _mm256_mul_pd(c.oneMinusBh, p[v]));
            k2w[v] = _mm256_fnmadd_pd(c.a, s1[v], k2wPart);
            arg3[v] = _mm256_fnmadd_pd(c.hh2A, s0[v], _mm256_fmadd_pd(vHh2, p[v], c.arg2));
            arg4[v] = _mm256_fnmadd_pd(
                c.hhhA, s1[v],
                _mm256_fmadd_pd(c.hhhBhA, s0[v],
                                _mm256_fmadd_pd(vHhh, _mm256_mul_pd(c.oneMinusBh, p[v]), thw[v])));
        }
        for (std::size_t v = 0; v < Groups; ++v) {
            s2[v] = _ZGVdN4v_sin(arg3[v]);
            s3[v] = _ZGVdN4v_sin(arg4[v]);
        }
        for (std::size_t v = 0; v < Groups; ++v) {
            AvxGroup& c = g[v];
            const __m256d e = _mm256_fnmadd_pd(c.bh, k2w[v], p[v]);
            // theta' = thw + h^2/6 (k1w + k2w + E) - h^2/6 a s2
            const __m256d thRest =
                _mm256_fmadd_pd(vH26, _mm256_add_pd(_mm256_add_pd(k1w[v], k2w[v]), e), thw[v]);
            // omega' = omega + h/6 (k1w + 2 k2w + (2 - beta h) E + P) + h/6 a (beta h - 2) s2
            //          - h/6 a s3
            const __m256d omSum = _mm256_add_pd(_mm256_fmadd_pd(vTwo, k2w[v], k1w[v]),
                                                _mm256_fmadd_pd(c.twoMinusBfull, e, p[v]));
            const __m256d omRest = _mm256_fmadd_pd(vH6, omSum, c.om);
            c.th = _mm256_fnmadd_pd(c.h26A, s2[v], thRest);
            c.om = _mm256_fnmadd_pd(c.h6A, s3[v], _mm256_fmadd_pd(c.s2Omega, s2[v], omRest));
            // The next step's theta + h/2 omega, expanded in s2 and s3 likewise.
            c.arg2 = _mm256_fnmadd_pd(
                c.s3Arg, s3[v],
                _mm256_fmadd_pd(c.s2Arg, s2[v], _mm256_fmadd_pd(vHh, omRest, thRest)));
            // Written while the next sines are computed; NaN compares false (ordered).
            alignas(32) double angles[kLaneGroup], velocities[kLaneGroup];
            _mm256_store_pd(angles, c.th);
            _mm256_store_pd(velocities, c.om);
            for (std::size_t l = 0; l < kLaneGroup; ++l) {
                out[v * kLaneGroup + l].angle[s] = angles[l];
                out[v * kLaneGroup + l].velocity[s] = velocities[l];
            }
            c.ok = _mm256_and_pd(
                c.ok, _mm256_cmp_pd(_mm256_and_pd(c.th, magnitude), angleBound, _CMP_LE_OQ));
            c.ok = _mm256_and_pd(
                c.ok, _mm256_cmp_pd(_mm256_and_pd(c.om, magnitude), velocityBound, _CMP_LE_OQ));
        }
    }
    unsigned mask = 0;
    for (std::size_t v = 0; v < Groups; ++v) {
        const std::size_t at = v * kLaneGroup;
        _mm256_storeu_pd(theta + at, g[v].th);
        _mm256_storeu_pd(omega + at, g[v].om);
        mask |= static_cast<unsigned>(_mm256_movemask_pd(g[v].ok)) << at;
    }
    return mask;
}

__attribute__((target("avx2,fma"))) unsigned
integrateAvx2(double* theta, double* omega, const double* applied, const ArmCoefficients* arms,
              double h, int substeps, const LaneTrace* out, std::size_t lanes) {
    static_assert(kSimulationLanes == 2 * kLaneGroup, "one or two groups");
    return lanes <= kLaneGroup
               ? integrateAvx2Groups<1>(theta, omega, applied, arms, h, substeps, out)
               : integrateAvx2Groups<2>(theta, omega, applied, arms, h, substeps, out);
}
#endif

struct Choice {
    Kernel fn;
    const char* name;
};

/// The kernels the CPU can run, fastest first.
std::vector<Choice> available() {
    std::vector<Choice> kernels;
#ifdef ARMTUNE_LIBMVEC
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) {
        kernels.push_back({integrateAvx2, "avx2+fma (libmvec)"});
    }
    if (__builtin_cpu_supports("sse4.1")) {
        kernels.push_back({integrateSse4, "sse4 (libmvec)"});
    }
#endif
    kernels.push_back({integrateScalar, "scalar (libm)"});
    return kernels;
}

Choice& chosen() {
    static Choice c = available().front();
    return c;
}

} // namespace

std::vector<std::string> laneKernels() {
    std::vector<std::string> names;
    for (const Choice& c : available()) {
        names.emplace_back(c.name);
    }
    return names;
}

bool useLaneKernel(const std::string& prefix) {
    for (const Choice& c : available()) {
        if (std::string(c.name).compare(0, prefix.size(), prefix) == 0) {
            chosen() = c;
            return true;
        }
    }
    return false;
}

unsigned integrateLanes(double* theta, double* omega, const double* applied,
                        const ArmCoefficients* arms, double h, int substeps, const LaneTrace* out,
                        std::size_t lanes) {
    return chosen().fn(theta, omega, applied, arms, h, substeps, out, lanes);
}

const char* laneKernel() { return chosen().name; }

} // namespace armtune
