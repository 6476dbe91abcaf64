#include "loop_response.h"

#include "arm_model.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace armtune::ui {

namespace {

/// Each frequency where a margin of `m` is read, when it is above 0.
std::vector<double> marginFrequencies(const LoopMargins& m) {
    std::vector<double> f;
    for (const Crossover& c : m.crossovers) {
        f.push_back(c.frequency);
    }
    for (const auto& w : {m.gainMarginFrequency, m.lowerGainMarginFrequency}) {
        if (w) {
            f.push_back(*w);
        }
    }
    f.push_back(m.sensitivityPeakFrequency);
    f.erase(std::remove_if(f.begin(), f.end(), [](double w) { return !(w > 0.0); }), f.end());
    return f;
}

/// The frequency of G's complex eigenvalues (rad/s), 0 when they are real.
double resonance(const DelayedPlant& p) {
    const double half = 0.5 * p.G.trace();
    const double discriminant = half * half - p.G.determinant();
    return discriminant < 0.0 ? std::atan2(std::sqrt(-discriminant), half) / p.period : 0.0;
}

std::vector<double> frequencyGrid(const DelayedPlant& p, double lowest, const LoopMargins* m) {
    const double nyquist = kPi / p.period;
    std::vector<double> grid;
    grid.reserve(kResponsePoints + 40);
    const double decades = std::log10(nyquist / lowest);
    for (int i = 0; i < kResponsePoints; ++i) {
        grid.push_back(lowest * std::pow(10.0, decades * i / (kResponsePoints - 1)));
    }
    const double r = resonance(p);
    for (int i = 1; r > lowest && r < nyquist && i <= 10; ++i) {
        grid.push_back(r * (1.0 - std::pow(10.0, -i)));
        grid.push_back(r * (1.0 + std::pow(10.0, -i)));
    }
    if (m) {
        const std::vector<double> more = marginFrequencies(*m);
        grid.insert(grid.end(), more.begin(), more.end());
    }
    grid.erase(std::remove_if(grid.begin(), grid.end(),
                              [&](double w) { return !(w >= lowest && w <= nyquist); }),
               grid.end());
    grid.push_back(nyquist);
    std::sort(grid.begin(), grid.end());
    grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
    return grid;
}

/// Splits the curve (Re L, Im L) into the pieces that stay within kNyquistClip of −1.
class NyquistClipper {
public:
    explicit NyquistClipper(std::vector<QVector<QPointF>>& pieces) : m_pieces(pieces) {}

    void add(std::complex<double> L) {
        const bool inside = std::isfinite(std::abs(L)) && std::abs(L + 1.0) <= kNyquistClip;
        if (inside && !m_inside) {
            m_pieces.emplace_back();
            if (m_has && std::isfinite(std::abs(m_last))) {
                m_pieces.back().push_back(cut(L, m_last));
            }
        }
        if (inside) {
            m_pieces.back().push_back(QPointF(L.real(), L.imag()));
        } else if (m_inside && std::isfinite(std::abs(L))) {
            m_pieces.back().push_back(cut(m_last, L));
        }
        m_inside = inside;
        m_last = L;
        m_has = true;
    }

private:
    /// Where the segment from `in` (inside the disc) to `out` (outside) leaves it.
    static QPointF cut(std::complex<double> in, std::complex<double> out) {
        const std::complex<double> a = in + 1.0, d = out - in;
        // |a + t d| = R: t² |d|² + 2 t Re(a conj d) + |a|² − R² = 0, the root in [0, 1].
        const double dd = std::norm(d), ad = (a * std::conj(d)).real();
        const double c = std::norm(a) - kNyquistClip * kNyquistClip;
        const double t = dd > 0.0 ? (-ad + std::sqrt(std::max(0.0, ad * ad - dd * c))) / dd : 0.0;
        const std::complex<double> z = in + std::clamp(t, 0.0, 1.0) * d;
        return QPointF(z.real(), z.imag());
    }

    std::vector<QVector<QPointF>>& m_pieces;
    std::complex<double> m_last;
    bool m_inside = false;
    bool m_has = false;
};

double wrapDegrees(double d) {
    while (d > 180.0) {
        d -= 360.0;
    }
    while (d <= -180.0) {
        d += 360.0;
    }
    return d;
}

} // namespace

double lowestFrequency(const Evaluation& e) {
    const double nyquist = kPi / e.input.period;
    double lowest = 1e-3 * nyquist;
    for (const auto* m : {&e.margins.deadbeat, &e.margins.lqr}) {
        if (*m) {
            for (double w : marginFrequencies(**m)) {
                lowest = std::min(lowest, 0.5 * w);
            }
        }
    }
    return std::max(lowest, 1e-6 * nyquist);
}

DelayedPlant loopPlant(const Evaluation& e) {
    return delayedPlant(e.design.model, e.design.discrete, e.input.sensor.delay);
}

LoopResponse loopResponse(const DelayedPlant& plant, const Eigen::RowVector2d& K, double lowest,
                          const LoopMargins* margins) {
    const std::vector<double> grid = frequencyGrid(plant, lowest, margins);
    const double pole = std::abs(plant.G.determinant()) >= 1.0 - 1e-12 ? resonance(plant) : 0.0;
    LoopResponse r;
    r.frequency.reserve(static_cast<int>(grid.size()));
    r.magnitudeDb.reserve(static_cast<int>(grid.size()));
    r.phaseDeg.reserve(static_cast<int>(grid.size()));
    NyquistClipper clipper(r.nyquist);
    double previousAngle = 0.0, previousOmega = 0.0;
    for (double w : grid) {
        const std::complex<double> L = loopGain(plant, K, w);
        clipper.add(L);
        const double magnitude = std::abs(L);
        if (!std::isfinite(magnitude)) {
            continue;
        }
        const double angle = std::arg(L) * 180.0 / kPi;
        if (r.phaseDeg.isEmpty()) {
            r.phaseDeg.push_back(angle);
        } else {
            double step = wrapDegrees(angle - previousAngle);
            if (step > 90.0 && previousOmega < pole && pole <= w) {
                step -= 360.0; // through the undamped resonance: falls by 180°
            }
            r.phaseDeg.push_back(r.phaseDeg.back() + step);
        }
        previousAngle = angle;
        previousOmega = w;
        r.frequency.push_back(w);
        r.magnitudeDb.push_back(
            std::clamp(20.0 * std::log10(magnitude), -kMagnitudeLimitDb, kMagnitudeLimitDb));
    }
    return r;
}

} // namespace armtune::ui
