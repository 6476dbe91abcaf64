#include "margins.h"

#include "delay_split.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

namespace armtune {

namespace {

constexpr double kMaxGainMargin = 1e6;
constexpr int kGridPoints = 128;

using Complex = std::complex<double>;

/// The sweep's part that is the same for every plant, in units of omega T: 128 points
/// log-spaced on [1e-5, 1] pi (the last exactly pi) and 127 evenly spaced on (0, pi), sorted,
/// with e^{j omega T} at each, computed once.
struct BaseGrid {
    std::vector<double> phase;
    std::vector<Complex> z;
};

const BaseGrid& baseGrid() {
    static const BaseGrid grid = [] {
        BaseGrid g;
        const double ratio = std::pow(10.0, 5.0 / (kGridPoints - 1));
        double x = kPi * 1e-5;
        for (int i = 0; i < kGridPoints; ++i, x *= ratio) { // log-spaced for the low frequencies
            g.phase.push_back(i + 1 == kGridPoints ? kPi : x);
        }
        for (int i = 1; i < kGridPoints; ++i) { // evenly spaced for the band up to pi/T
            g.phase.push_back(kPi * i / kGridPoints);
        }
        std::sort(g.phase.begin(), g.phase.end());
        g.phase.erase(std::unique(g.phase.begin(), g.phase.end()), g.phase.end());
        for (double p : g.phase) {
            g.z.push_back(std::polar(1.0, p));
        }
        return g;
    }();
    return grid;
}

/// A root of f on [a, b] where f(a) and f(b) differ in sign (or are not finite): regula falsi
/// with the Illinois modification, falling back to bisection, to the last bits.
template <class F> double refineRoot(F&& f, double a, double b) {
    double fa = f(a), fb = f(b);
    int moved = 0; // which end the last step moved: -1 a, +1 b
    for (int i = 0; i < 200; ++i) {
        double m = (a * fb - b * fa) / (fb - fa);
        if (!(m > a && m < b) || i % 8 == 7) { // every eighth step halves, whatever the rest
            m = 0.5 * (a + b);
        }
        if (m <= a || m >= b) {
            break;
        }
        const double fm = f(m);
        if (fm == 0.0) {
            return m;
        }
        if ((fm < 0.0) == (fa < 0.0)) {
            a = m;
            fa = fm;
            fb = moved == -1 ? 0.5 * fb : fb; // a moved twice: pull the estimate towards b
            moved = -1;
        } else {
            b = m;
            fb = fm;
            fa = moved == 1 ? 0.5 * fa : fa;
            moved = 1;
        }
        if (b - a <= 4.0 * std::numeric_limits<double>::epsilon() * std::abs(b)) {
            break;
        }
    }
    return 0.5 * (a + b);
}

/// The maximum of f on [a, b] by golden-section search (f unimodal there), as (x, f(x)).
template <class F> std::pair<double, double> goldenMax(F&& f, double a, double b) {
    const double r = 0.5 * (std::sqrt(5.0) - 1.0);
    double c = b - r * (b - a), d = a + r * (b - a);
    double fc = f(c), fd = f(d);
    for (int i = 0; i < 100 && b - a > 1e-10 * b; ++i) { // the peak's value to ~1e-20
        if (fc > fd) {
            b = d;
            d = c;
            fd = fc;
            c = b - r * (b - a);
            fc = f(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + r * (b - a);
            fd = f(d);
        }
    }
    return fc > fd ? std::pair{c, fc} : std::pair{d, fd};
}

double degrees(double radians) { return radians * 180.0 / kPi; }

/// 180 deg + angle(L), wrapped to (-180, 180].
double phaseMarginOf(Complex L) {
    double pm = 180.0 + degrees(std::arg(L));
    while (pm > 180.0) {
        pm -= 360.0;
    }
    while (pm <= -180.0) {
        pm += 360.0;
    }
    return pm;
}

// The finders below take the loop as `loop(omega)` = L(e^{j omega T}): the constant gain's
// K times the plant's resolvent, or a dynamic law's C(z) times it; L holds it on the grid.

template <class Loop>
void findCrossovers(const Loop& loop, double period, const std::vector<double>& grid,
                    const std::vector<Complex>& L, LoopMargins& out) {
    auto excess = [&](double w) { return std::norm(loop(w)) - 1.0; }; // |L|^2 - 1
    for (std::size_t i = 0; i + 1 < grid.size(); ++i) {
        const double a = std::norm(L[i]) - 1.0, b = std::norm(L[i + 1]) - 1.0;
        if (!std::isfinite(a) || !std::isfinite(b) || (a < 0.0) == (b < 0.0)) {
            continue;
        }
        const double w = refineRoot(excess, grid[i], grid[i + 1]);
        out.crossovers.push_back({w, phaseMarginOf(loop(w))});
    }
    double best = HUGE_VAL, delay = HUGE_VAL;
    for (const Crossover& c : out.crossovers) {
        if (std::abs(c.phaseMargin) < std::abs(best)) {
            best = c.phaseMargin;
            out.phaseMarginFrequency = c.frequency;
        }
        const double lag = c.phaseMargin < 0.0 ? c.phaseMargin + 360.0 : c.phaseMargin;
        delay = std::min(delay, lag * kPi / 180.0 / c.frequency);
    }
    if (!out.crossovers.empty()) {
        out.phaseMargin = best;
        out.delayMargin = delay;
        out.delayMarginSamples = delay / period;
    }
}

/// The gains k = -1 / L at which a closed-loop pole is on the unit circle: where L is real
/// and negative (Im L changes sign with L finite), and at 0 and pi/T, where L is real.
template <class Loop>
void findGainMargins(const Loop& loop, const std::vector<double>& grid,
                     const std::vector<Complex>& L, LoopMargins& out) {
    auto imag = [&](double w) { return loop(w).imag(); };
    std::vector<std::pair<double, double>> candidates; // (k, frequency)
    auto consider = [&](double w) {
        const Complex l = loop(w);
        if (std::isfinite(std::abs(l)) && l.real() < 0.0 &&
            std::abs(l.imag()) <= 1e-9 * std::abs(l)) {
            candidates.emplace_back(-1.0 / l.real(), w);
        }
    };
    for (std::size_t i = 0; i + 1 < grid.size(); ++i) {
        if ((L[i].imag() < 0.0) != (L[i + 1].imag() < 0.0) &&
            (L[i].real() < 0.0 || L[i + 1].real() < 0.0)) {
            consider(refineRoot(imag, grid[i], grid[i + 1]));
        }
    }
    consider(0.0); // z = 1, where L is real (unless the arm has a pole there)
    consider(grid.back());
    for (const auto& [k, w] : candidates) {
        if (k > 1.0 && k < kMaxGainMargin && (!out.gainMargin || k < *out.gainMargin)) {
            out.gainMargin = k;
            out.gainMarginFrequency = w;
        }
        if (k < 1.0 && (!out.lowerGainMargin || k > *out.lowerGainMargin)) {
            out.lowerGainMargin = k;
            out.lowerGainMarginFrequency = w;
        }
    }
}

template <class Loop>
void findSensitivityPeak(const Loop& loop, const std::vector<double>& grid,
                         const std::vector<Complex>& L, LoopMargins& out) {
    auto s = [&](double w) { return 1.0 / std::sqrt(std::norm(1.0 + loop(w))); };
    std::vector<double> v(grid.size());
    for (std::size_t i = 0; i < grid.size(); ++i) {
        v[i] = 1.0 / std::sqrt(std::norm(1.0 + L[i]));
        v[i] = std::isfinite(v[i]) ? v[i] : 0.0;
    }
    out.sensitivityPeak = v.back();
    out.sensitivityPeakFrequency = grid.back();
    for (const double w : {0.0, grid.front()}) { // the low end, where |S| may be largest
        const double at = s(w);
        if (std::isfinite(at) && at > out.sensitivityPeak) {
            out.sensitivityPeak = at;
            out.sensitivityPeakFrequency = w;
        }
    }
    for (std::size_t i = 1; i + 1 < grid.size(); ++i) {
        if (v[i] >= v[i - 1] && v[i] >= v[i + 1]) {
            const auto [w, peak] = goldenMax(s, grid[i - 1], grid[i + 1]);
            if (peak > out.sensitivityPeak) {
                out.sensitivityPeak = peak;
                out.sensitivityPeakFrequency = w;
            }
        }
    }
    out.modulusMargin = 1.0 / out.sensitivityPeak;
}

/// The margins of `loop` from its values L on `grid` (docs/method.md section 8.2).
template <class Loop>
LoopMargins marginsOf(const Loop& loop, double period, bool stable, const std::vector<double>& grid,
                      const std::vector<Complex>& L, bool sensitivity) {
    LoopMargins out;
    out.stable = stable;
    if (sensitivity) {
        findSensitivityPeak(loop, grid, L, out);
    }
    if (!out.stable) {
        return out; // margins of an unstable loop mean nothing
    }
    findCrossovers(loop, period, grid, L, out);
    findGainMargins(loop, grid, L, out);
    return out;
}

/// p q without the checks for infinite parts that make the library's product a call (the
/// sweep's values are finite except at an open-loop pole on the circle, infinite either way).
inline Complex times(Complex p, Complex q) {
    return {p.real() * q.real() - p.imag() * q.imag(), p.real() * q.imag() + p.imag() * q.real()};
}

/// delayedResolvent() at z = e^{j omega T}.
std::array<Complex, 2> resolventAt(const DelayedPlant& p, Complex z) {
    const Complex zinv = std::conj(z); // |z| = 1
    const Complex a = z - p.G(0, 0), d = z - p.G(1, 1);
    const double b = -p.G(0, 1), c = -p.G(1, 0);
    const Complex det = times(a, d) - b * c;
    const Complex v0 = p.H0(0) + p.H1(0) * zinv, v1 = p.H0(1) + p.H1(1) * zinv;
    // (zI - G)^-1 v with the adjugate of [[a, b], [c, d]], divided by det without the
    // library's careful (slow) complex division: det is far from 0 and infinity except at an
    // open-loop pole on the circle, where the result is infinite either way.
    const Complex x0 = times(d, v0) - b * v1, x1 = -c * v0 + times(a, v1);
    Complex scale = std::conj(det) / std::norm(det);
    for (int i = 0; i < p.wholeSamples; ++i) { // z^-m
        scale = times(scale, zinv);
    }
    return {times(x0, scale), times(x1, scale)};
}

/// Frequencies clustered around the arm's own resonance (the angle of G's eigenvalues), where
/// |L| may peak sharply, inside (low, pi/T), sorted.
std::vector<double> resonanceCluster(const DelayedPlant& p, double low) {
    const double nyquist = kPi / p.period;
    // A complex pair of eigenvalues of G, tr/2 +- j sqrt(det - tr^2/4), has the angle of the
    // resonance; real ones (angle 0 or pi) have none inside (0, pi/T).
    const double half = 0.5 * p.G.trace(), disc = half * half - p.G.determinant();
    const double resonance = disc < 0.0 ? std::atan2(std::sqrt(-disc), half) / p.period : 0.0;
    std::vector<double> cluster;
    if (resonance > 0.0 && resonance < nyquist) {
        for (int i = 12; i >= 1; --i) {
            const double w = resonance * (1.0 - std::pow(10.0, -i));
            if (w > low) {
                cluster.insert(cluster.begin(), w);
            }
        }
        for (int i = 12; i >= 1; --i) {
            const double w = resonance * (1.0 + std::pow(10.0, -i));
            if (w < nyquist) {
                cluster.push_back(w);
            }
        }
    }
    return cluster;
}

} // namespace

DelayedPlant delayedPlant(const LinearModel& model, const DiscreteModel& sampled, double delay) {
    DelayedPlant p;
    p.G = sampled.G;
    p.period = sampled.period;
    const double T = sampled.period;
    const DelaySplit split = splitDelay(delay, T);
    const double f = split.fraction;
    p.wholeSamples = static_cast<int>(split.wholeSamples);
    if (f == 0.0) {
        p.H0 = sampled.H;
        return p;
    }
    const DiscreteModel first = discretize(model, f), rest = discretize(model, T - f);
    p.H0 = rest.H;
    p.H1 = rest.G * first.H;
    return p;
}

std::array<std::complex<double>, 2> delayedResolvent(const DelayedPlant& p, double omega) {
    return resolventAt(p, std::polar(1.0, omega * p.period));
}

std::complex<double> loopGain(const DelayedPlant& p, const Eigen::RowVector2d& K, double omega) {
    const std::array<Complex, 2> x = delayedResolvent(p, omega);
    return K(0) * x[0] + K(1) * x[1];
}

double closedLoopRadius(const DelayedPlant& p, const Eigen::RowVector2d& K, double k) {
    const int m = p.wholeSamples;
    if (m == 0 && p.H1.isZero(0.0)) {
        // No delay: the 2 x 2 loop G - k H K, whose eigenvalues tr/2 +- sqrt(tr^2/4 - det)
        // have the larger modulus sqrt(det) when complex, |tr/2| + sqrt(...) when real.
        const Eigen::Matrix2d A = p.G - p.H0 * (k * K);
        const double half = 0.5 * A.trace(), disc = half * half - A.determinant();
        return disc < 0.0 ? std::sqrt(A.determinant()) : std::abs(half) + std::sqrt(disc);
    }
    const int n = 2 + m + 1; // x, then u(k-1) ... u(k-m-1)
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
    A.topLeftCorner<2, 2>() = p.G;
    const Eigen::RowVector2d gain = -k * K;
    if (m == 0) {
        A.topLeftCorner<2, 2>() += p.H0 * gain;
    } else {
        A.block<2, 1>(0, 2 + m - 1) += p.H0;
    }
    A.block<2, 1>(0, 2 + m) += p.H1;
    A.block<1, 2>(2, 0) = gain; // u(k) becomes u(k-1)
    for (int i = 3; i < n; ++i) {
        A(i, i - 1) = 1.0;
    }
    return Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues().cwiseAbs().maxCoeff();
}

LoopSweep loopSweep(const DelayedPlant& plant) {
    // The plant's grid: the base grid's points (whose e^{j omega T} are known) merged with the
    // resonance cluster.
    const BaseGrid& base = baseGrid();
    const double T = plant.period;
    const std::vector<double> cluster = resonanceCluster(plant, base.phase.front() / T);
    LoopSweep sweep;
    sweep.frequencies.reserve(base.phase.size() + cluster.size());
    sweep.resolvent.reserve(base.phase.size() + cluster.size());
    std::size_t i = 0, j = 0;
    while (i < base.phase.size() || j < cluster.size()) {
        const double w = i < base.phase.size() ? base.phase[i] / T : HUGE_VAL;
        if (j < cluster.size() && cluster[j] < w) {
            sweep.frequencies.push_back(cluster[j]);
            sweep.resolvent.push_back(delayedResolvent(plant, cluster[j++]));
        } else {
            if (j < cluster.size() && cluster[j] == w) {
                ++j; // the same frequency once
            }
            sweep.frequencies.push_back(w);
            sweep.resolvent.push_back(resolventAt(plant, base.z[i++]));
        }
    }
    return sweep;
}

LoopMargins loopMargins(const DelayedPlant& p, const Eigen::RowVector2d& K) {
    return loopMargins(p, K, loopSweep(p));
}

LoopMargins loopMargins(const DelayedPlant& p, const Eigen::RowVector2d& K, const LoopSweep& sweep,
                        bool sensitivity) {
    const bool stable = closedLoopRadius(p, K) < 1.0;
    const std::vector<double>& grid = sweep.frequencies;
    std::vector<Complex> L(grid.size());
    for (std::size_t i = 0; i < grid.size(); ++i) {
        L[i] = K(0) * sweep.resolvent[i][0] + K(1) * sweep.resolvent[i][1];
    }
    return marginsOf([&](double w) { return loopGain(p, K, w); }, p.period, stable, grid, L,
                     sensitivity);
}

AugmentedModel delayAugmented(const DelayedPlant& p) {
    const int m = p.wholeSamples;
    const bool fractional = !p.H1.isZero(0.0);
    const int q = m + (fractional ? 1 : 0); // ceil(delay / T)
    AugmentedModel a;
    a.delayStates = q;
    a.period = p.period;
    a.Phi = Eigen::MatrixXd::Zero(2 + q, 2 + q);
    a.Gamma = Eigen::VectorXd::Zero(2 + q);
    a.Phi.topLeftCorner<2, 2>() = p.G;
    // x(k+1) = G x(k) + H0 u(k - m) + H1 u(k - m - 1); u(k - i) is state 2 + i - 1.
    if (m == 0) {
        a.Gamma.head<2>() = p.H0;
    } else {
        a.Phi.block<2, 1>(0, 2 + m - 1) = p.H0;
    }
    if (fractional) {
        a.Phi.block<2, 1>(0, 2 + m) = p.H1;
    }
    if (q > 0) {
        a.Gamma(2) = 1.0; // u(k) becomes u(k-1)
        for (int i = 3; i < 2 + q; ++i) {
            a.Phi(i, i - 1) = 1.0; // u(k-i) becomes u(k-i-1)
        }
    }
    return a;
}

namespace {

/// det(zI - A) of a small real matrix: its coefficients, lowest power first (monic, degree n),
/// by the recurrence on A's Hessenberg form (La Budde's method), backward stable for small n.
Eigen::VectorXd characteristicPolynomial(const Eigen::MatrixXd& A) {
    const Eigen::Index n = A.rows();
    Eigen::MatrixXd H = A;
    if (n > 2) {
        H = Eigen::HessenbergDecomposition<Eigen::MatrixXd>(A).matrixH();
    }
    std::vector<Eigen::VectorXd> p(n + 1); // p[i]: the leading i x i block's, degree i
    p[0] = Eigen::VectorXd::Ones(1);
    for (Eigen::Index i = 1; i <= n; ++i) {
        p[i] = Eigen::VectorXd::Zero(i + 1);
        p[i].tail(i) = p[i - 1];                    // z p[i-1]
        p[i].head(i) -= H(i - 1, i - 1) * p[i - 1]; // - h_ii p[i-1]
        double subdiagonal = 1.0;
        for (Eigen::Index m = 1; m < i; ++m) {
            subdiagonal *= H(i - m, i - m - 1);
            p[i].head(i - m) -= H(i - m - 1, i - 1) * subdiagonal * p[i - m - 1];
        }
    }
    return p[n];
}

/// c(z) by Horner's rule, c lowest power first.
Complex polynomialAt(const Eigen::VectorXd& c, Complex z) {
    Complex v = c(c.size() - 1);
    for (Eigen::Index i = c.size() - 2; i >= 0; --i) {
        v = times(v, z) + c(i);
    }
    return v;
}

/// C(z) = (Kx + Kc (zI - Ac)^-1 Bx) / (1 + Kc (zI - Ac)^-1 Bu) of a law with n_c > 0, as a
/// ratio of polynomials computed once: by the matrix determinant lemma,
/// det(zI - Ac + b k) = det(zI - Ac) (1 + k (zI - Ac)^-1 b), so with p_M(z) = det(zI - M)
///   C_i(z) = ((Kx_i - 1) p_Ac(z) + p_{Ac - Bx_i Kc}(z)) / p_{Ac - Bu Kc}(z),
/// a few multiply-adds a frequency instead of a complex LU (docs/method.md section 8.4). Where
/// the denominator vanishes (an integrator at z = 1, with Bu = 0) C is infinite.
class LawResponse {
public:
    explicit LawResponse(const DynamicLaw& law) {
        const Eigen::VectorXd own = characteristicPolynomial(law.Ac);
        for (int i = 0; i < 2; ++i) {
            numerator_[i] =
                (law.Kx(i) - 1.0) * own + characteristicPolynomial(law.Ac - law.Bx.col(i) * law.Kc);
        }
        denominator_ = characteristicPolynomial(law.Ac - law.Bu * law.Kc);
    }
    std::array<Complex, 2> at(Complex z) const {
        const Complex den = polynomialAt(denominator_, z);
        const double scale = std::norm(den);
        if (!(scale > 0.0) || !std::isfinite(scale)) {
            return {Complex(HUGE_VAL, 0.0), Complex(HUGE_VAL, 0.0)};
        }
        const Complex inverse = std::conj(den) / scale;
        return {times(polynomialAt(numerator_[0], z), inverse),
                times(polynomialAt(numerator_[1], z), inverse)};
    }

private:
    std::array<Eigen::VectorXd, 2> numerator_;
    Eigen::VectorXd denominator_;
};

Complex lawLoopGain(const DelayedPlant& p, const LawResponse& c, double omega) {
    const Complex z = std::polar(1.0, omega * p.period);
    const std::array<Complex, 2> x = resolventAt(p, z);
    const std::array<Complex, 2> k = c.at(z);
    return k[0] * x[0] + k[1] * x[1];
}

} // namespace

std::complex<double> loopGain(const DelayedPlant& p, const DynamicLaw& law, double omega) {
    requireLaw(law);
    if (law.states() == 0) {
        return loopGain(p, law.Kx, omega);
    }
    return lawLoopGain(p, LawResponse(law), omega);
}

double closedLoopRadius(const DelayedPlant& p, const DynamicLaw& law, double k) {
    requireLaw(law);
    if (law.states() == 0) {
        return closedLoopRadius(p, law.Kx, k);
    }
    // The state [x; u_p(k-1) ... u_p(k-q); xi] with the plant input u_p = k u and
    // u = -Kx x - Kc xi.
    const AugmentedModel a = delayAugmented(p);
    const Eigen::Index np = a.size(), nc = law.states();
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(np + nc, np + nc);
    A.topLeftCorner(np, np) = a.Phi;
    A.topLeftCorner(np, 2) -= k * a.Gamma * law.Kx;
    A.topRightCorner(np, nc) = -k * a.Gamma * law.Kc;
    A.bottomLeftCorner(nc, 2) = law.Bx - law.Bu * law.Kx;
    A.bottomRightCorner(nc, nc) = law.Ac - law.Bu * law.Kc;
    return Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues().cwiseAbs().maxCoeff();
}

LoopMargins loopMargins(const DelayedPlant& p, const DynamicLaw& law) {
    return loopMargins(p, law, loopSweep(p));
}

LoopMargins loopMargins(const DelayedPlant& p, const DynamicLaw& law, const LoopSweep& sweep,
                        bool sensitivity) {
    requireLaw(law);
    if (law.states() == 0) {
        return loopMargins(p, law.Kx, sweep, sensitivity);
    }
    const bool stable = closedLoopRadius(p, law) < 1.0;
    const LawResponse c(law);
    const std::vector<double>& grid = sweep.frequencies;
    std::vector<Complex> L(grid.size());
    for (std::size_t i = 0; i < grid.size(); ++i) {
        const std::array<Complex, 2> k = c.at(std::polar(1.0, grid[i] * p.period));
        L[i] = k[0] * sweep.resolvent[i][0] + k[1] * sweep.resolvent[i][1];
    }
    return marginsOf([&](double w) { return lawLoopGain(p, c, w); }, p.period, stable, grid, L,
                     sensitivity);
}

const std::optional<LoopMargins>& ControllerMargins::of(Controller c) const {
    static const std::optional<LoopMargins> none;
    switch (c) {
    case Controller::Deadbeat:
        return deadbeat;
    case Controller::Lqr:
        return lqr;
    case Controller::DeadbeatDelay:
        return deadbeatDelay;
    case Controller::LqrDelay:
        return lqrDelay;
    case Controller::Lqi:
        return lqi;
    case Controller::Scheduled:
        return scheduled;
    case Controller::MinTime:
        return minTime;
    case Controller::None:
    case Controller::LqrFinite:
        break;
    }
    return none;
}

namespace {

/// The margins of `design`'s loops on `plant`; the scheduled LQR's last gain on `end`, the
/// plant linearized at the setpoint.
ControllerMargins marginsOn(const DesignInput& input, const Design& design,
                            const DelayedPlant& plant, const ArmParameters& endArm) {
    ControllerMargins m;
    const LoopSweep sweep = loopSweep(plant); // the plant's part, shared by both gains
    if (design.deadbeat.ok()) {
        m.deadbeat = loopMargins(plant, design.deadbeat.value->K, sweep);
    }
    if (design.lqr.ok()) {
        m.lqr = loopMargins(plant, design.lqr.value->K, sweep);
    }
    // The loops of the laws with a memory: broken at the torque input, the law's own states
    // (its past commands, its integral) inside the controller (docs/method.md section 11).
    auto compensated = [&](const Outcome<AugmentedDesign>& o) -> std::optional<LoopMargins> {
        if (!o.ok()) {
            return std::nullopt;
        }
        const AugmentedDesign& a = *o.value;
        const DynamicLaw law = a.memory == 0 ? staticLaw(a.stateGain()) : delayCompensationLaw(a.K);
        return loopMargins(plant, law, sweep);
    };
    m.deadbeatDelay = compensated(design.deadbeatDelay);
    m.lqrDelay = compensated(design.lqrDelay);
    if (design.lqi.ok()) {
        // z(k+1) = z(k) + T theta(k) + ...: the integral of the angle, as designLqi has it
        m.lqi = loopMargins(plant, integralLaw(design.lqi.value->K, input.period), sweep);
    }
    if (design.minTime.ok() && m.lqr) {
        m.minTime = m.lqr; // once at the setpoint the LQR holds it
    }
    if (design.scheduled.ok()) {
        // At the end of the move: the last point's gain on the model linearized there.
        const LinearModel there = linearize(endArm, input.setpoint);
        const DelayedPlant end =
            delayedPlant(there, discretize(there, input.period), input.sensor.delay);
        m.scheduled = loopMargins(end, design.scheduled.value->gains.back());
    }
    return m;
}

} // namespace

ControllerMargins controllerMargins(const DesignInput& input, const Design& design) {
    return marginsOn(input, design, delayedPlant(design.model, design.discrete, input.sensor.delay),
                     input.arm);
}

ControllerMargins controllerMarginsOnRealArm(const DesignInput& real, const Design& design) {
    const ArmParameters arm = realArmParameters(real);
    const LinearModel model = linearize(arm, design.operatingPoint);
    return marginsOn(real, design,
                     delayedPlant(model, discretize(model, real.period), real.sensor.delay), arm);
}

} // namespace armtune
