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

// Each kernel holds the lanes in one AVX register (integrateAvx2) or lists them (ok below).
static_assert(kSimulationLanes == 4, "the kernels are written for four lanes");

namespace {

using Kernel = unsigned (*)(double*, double*, const double*, const ArmCoefficients*, double, int,
                            const LaneTrace*);

/// sin of 2 kSimulationLanes arguments, lane by lane.
template <class Sin>
unsigned integrateGeneric(double* theta, double* omega, const double* applied,
                          const ArmCoefficients* arms, double h, int substeps, const LaneTrace* out,
                          Sin sin8) {
    constexpr std::size_t L = kSimulationLanes;
    bool ok[L] = {true, true, true, true};
    auto accel = [arms](std::size_t l, double u, double om, double sine) {
        const ArmCoefficients& c = arms[l];
        return c.c2 * (u - c.b * om) - c.a * sine;
    };
    for (int s = 0; s < substeps; ++s) {
        // The sines of a step in two rounds: sin(theta) and sin(theta + h/2 k1t) need only the
        // state; the arguments of stages 3 and 4 need only k1w and k2w.
        double arg[2 * L], sine[2 * L], k1w[L], k2t[L], k2w[L], k3t[L];
        for (std::size_t l = 0; l < L; ++l) {
            arg[l] = theta[l];
            arg[L + l] = theta[l] + 0.5 * h * omega[l]; // k1t = omega
        }
        sin8(arg, sine);
        for (std::size_t l = 0; l < L; ++l) {
            k1w[l] = accel(l, applied[l], omega[l], sine[l]);
            k2t[l] = omega[l] + 0.5 * h * k1w[l];
            k2w[l] = accel(l, applied[l], omega[l] + 0.5 * h * k1w[l], sine[L + l]);
            k3t[l] = omega[l] + 0.5 * h * k2w[l];
            arg[l] = theta[l] + 0.5 * h * k2t[l];
            arg[L + l] = theta[l] + h * k3t[l];
        }
        sin8(arg, sine);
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
                         const ArmCoefficients* c, double h, int substeps, const LaneTrace* out) {
    return integrateGeneric(theta, omega, applied, c, h, substeps, out,
                            [](const double* in, double* out) {
                                for (std::size_t i = 0; i < 2 * kSimulationLanes; ++i) {
                                    out[i] = std::sin(in[i]);
                                }
                            });
}

#ifdef ARMTUNE_LIBMVEC
__attribute__((target("sse4.1"))) void sin8Sse4(const double* in, double* out) {
    for (std::size_t i = 0; i < 2 * kSimulationLanes; i += 2) {
        _mm_storeu_pd(out + i, _ZGVbN2v_sin(_mm_loadu_pd(in + i)));
    }
}

unsigned integrateSse4(double* theta, double* omega, const double* applied,
                       const ArmCoefficients* c, double h, int substeps, const LaneTrace* out) {
    return integrateGeneric(theta, omega, applied, c, h, substeps, out, sin8Sse4);
}

/// The four lanes in one AVX register, with the same RK4 rearranged so that each sine's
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
/// The four lanes' values of a coefficient, each computed from its lane's arm by `f`.
template <class F>
__attribute__((target("avx2,fma"))) __m256d perLane(const ArmCoefficients* arms, F&& f) {
    return _mm256_set_pd(f(arms[3]), f(arms[2]), f(arms[1]), f(arms[0]));
}

__attribute__((target("avx2,fma"))) unsigned integrateAvx2(double* theta, double* omega,
                                                           const double* applied,
                                                           const ArmCoefficients* arms, double h,
                                                           int substeps, const LaneTrace* out) {
    // Every lane's coefficients, from its own arm (the same expressions as one arm's would be).
    const double hh = 0.5 * h, h26 = h * h / 6.0, h6 = h / 6.0;
    auto beta = [](const ArmCoefficients& c) { return c.c2 * c.b; };
    auto bh = [&](const ArmCoefficients& c) { return beta(c) * hh; };
    const __m256d vHh = _mm256_set1_pd(hh), vH = _mm256_set1_pd(h), vTwo = _mm256_set1_pd(2.0);
    const __m256d vBeta = perLane(arms, beta), vBh = perLane(arms, bh);
    const __m256d vA = perLane(arms, [](const ArmCoefficients& c) { return c.a; });
    const __m256d vOneMinusBh =
        perLane(arms, [&](const ArmCoefficients& c) { return 1.0 - bh(c); });
    const __m256d vHh2 = _mm256_set1_pd(hh * hh); // arg3
    const __m256d vHh2A = perLane(arms, [&](const ArmCoefficients& c) { return hh * hh * c.a; });
    const __m256d vHhh = _mm256_set1_pd(h * hh); // arg4
    const __m256d vHhhA = perLane(arms, [&](const ArmCoefficients& c) { return h * hh * c.a; });
    const __m256d vHhhBhA =
        perLane(arms, [&](const ArmCoefficients& c) { return h * hh * bh(c) * c.a; }); // arg4
    const __m256d vBhA = perLane(arms, [&](const ArmCoefficients& c) { return bh(c) * c.a; });
    const __m256d vH26 = _mm256_set1_pd(h26); // theta'
    const __m256d vH26A = perLane(arms, [&](const ArmCoefficients& c) { return h26 * c.a; });
    const __m256d vH6 = _mm256_set1_pd(h6); // omega'
    const __m256d vH6A = perLane(arms, [&](const ArmCoefficients& c) { return h6 * c.a; });
    const __m256d vTwoMinusBfull =
        perLane(arms, [&](const ArmCoefficients& c) { return 2.0 - beta(c) * h; });
    const __m256d vS2Omega = perLane(arms, [&](const ArmCoefficients& c) {
        return h6 * c.a * (beta(c) * h - 2.0); // omega' in s2
    });
    const __m256d vS2Arg = perLane(arms, [&](const ArmCoefficients& c) {
        return hh * h6 * c.a * (beta(c) * h - 2.0) - h26 * c.a; // next arg2 in s2
    });
    const __m256d vS3Arg =
        perLane(arms, [&](const ArmCoefficients& c) { return hh * h6 * c.a; }); // in s3
    const __m256d u = _mm256_mul_pd(perLane(arms, [](const ArmCoefficients& c) { return c.c2; }),
                                    _mm256_loadu_pd(applied));
    __m256d th = _mm256_loadu_pd(theta), om = _mm256_loadu_pd(omega);
    __m256d arg2 = _mm256_fmadd_pd(vHh, om, th);
    const __m256d magnitude = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffffLL));
    const __m256d angleBound = _mm256_set1_pd(kDivergedAngle);
    const __m256d velocityBound = _mm256_set1_pd(kDivergedVelocity);
    __m256d ok = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
    for (int s = 0; s < substeps; ++s) {
        const __m256d s0 = _ZGVdN4v_sin(th);
        const __m256d s1 = _ZGVdN4v_sin(arg2);
        const __m256d p = _mm256_fnmadd_pd(vBeta, om, u);
        const __m256d thw = _mm256_fmadd_pd(vH, om, th);
        const __m256d k1w = _mm256_fnmadd_pd(vA, s0, p);
        const __m256d k2wPart = _mm256_fmadd_pd(vBhA, s0, _mm256_mul_pd(vOneMinusBh, p));
        const __m256d k2w = _mm256_fnmadd_pd(vA, s1, k2wPart);
        const __m256d arg3 = _mm256_fnmadd_pd(vHh2A, s0, _mm256_fmadd_pd(vHh2, p, arg2));
        const __m256d arg4 = _mm256_fnmadd_pd(
            vHhhA, s1,
            _mm256_fmadd_pd(vHhhBhA, s0,
                            _mm256_fmadd_pd(vHhh, _mm256_mul_pd(vOneMinusBh, p), thw)));
        const __m256d s2 = _ZGVdN4v_sin(arg3);
        const __m256d s3 = _ZGVdN4v_sin(arg4);
        const __m256d e = _mm256_fnmadd_pd(vBh, k2w, p);
        // theta' = thw + h^2/6 (k1w + k2w + E) - h^2/6 a s2
        const __m256d thRest =
            _mm256_fmadd_pd(vH26, _mm256_add_pd(_mm256_add_pd(k1w, k2w), e), thw);
        // omega' = omega + h/6 (k1w + 2 k2w + (2 - beta h) E + P) + h/6 a (beta h - 2) s2
        //          - h/6 a s3
        const __m256d omSum =
            _mm256_add_pd(_mm256_fmadd_pd(vTwo, k2w, k1w), _mm256_fmadd_pd(vTwoMinusBfull, e, p));
        const __m256d omRest = _mm256_fmadd_pd(vH6, omSum, om);
        th = _mm256_fnmadd_pd(vH26A, s2, thRest);
        om = _mm256_fnmadd_pd(vH6A, s3, _mm256_fmadd_pd(vS2Omega, s2, omRest));
        // The next step's theta + h/2 omega, expanded in s2 and s3 likewise.
        arg2 = _mm256_fnmadd_pd(vS3Arg, s3,
                                _mm256_fmadd_pd(vS2Arg, s2, _mm256_fmadd_pd(vHh, omRest, thRest)));
        // Written while the next sines are computed; NaN compares false (ordered).
        alignas(32) double angles[kSimulationLanes], velocities[kSimulationLanes];
        _mm256_store_pd(angles, th);
        _mm256_store_pd(velocities, om);
        for (std::size_t l = 0; l < kSimulationLanes; ++l) {
            out[l].angle[s] = angles[l];
            out[l].velocity[s] = velocities[l];
        }
        ok = _mm256_and_pd(ok, _mm256_cmp_pd(_mm256_and_pd(th, magnitude), angleBound, _CMP_LE_OQ));
        ok = _mm256_and_pd(ok,
                           _mm256_cmp_pd(_mm256_and_pd(om, magnitude), velocityBound, _CMP_LE_OQ));
    }
    _mm256_storeu_pd(theta, th);
    _mm256_storeu_pd(omega, om);
    return static_cast<unsigned>(_mm256_movemask_pd(ok));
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
                        const ArmCoefficients* arms, double h, int substeps, const LaneTrace* out) {
    return chosen().fn(theta, omega, applied, arms, h, substeps, out);
}

const char* laneKernel() { return chosen().name; }

} // namespace armtune
