#pragma once

// Double comparisons for Qt Test that print both values (17 digits) and the tolerance.

#include <QString>
#include <QTest>

#include <cmath>

namespace armtune::test {

inline QString describeMismatch(const char* expr, double actual, double expected, double tol,
                                const char* kind) {
    return QStringLiteral("%1: actual %2, expected %3, |diff| %4 > %5 tolerance %6")
        .arg(QString::fromLatin1(expr))
        .arg(actual, 0, 'g', 17)
        .arg(expected, 0, 'g', 17)
        .arg(std::abs(actual - expected), 0, 'g', 3)
        .arg(QString::fromLatin1(kind))
        .arg(tol, 0, 'g', 3);
}

} // namespace armtune::test

/// |actual - expected| <= rel * |expected| (and both finite).
#define ARMTUNE_COMPARE_REL(actual, expected, rel)                                                 \
    do {                                                                                           \
        const double a_ = (actual), e_ = (expected), t_ = (rel);                                   \
        if (!(std::isfinite(a_) && std::abs(a_ - e_) <= t_ * std::abs(e_)))                        \
            QFAIL(qPrintable(armtune::test::describeMismatch(#actual, a_, e_, t_, "relative")));   \
    } while (false)

/// |actual - expected| <= tol (and both finite).
#define ARMTUNE_COMPARE_ABS(actual, expected, tol)                                                 \
    do {                                                                                           \
        const double a_ = (actual), e_ = (expected), t_ = (tol);                                   \
        if (!(std::isfinite(a_) && std::abs(a_ - e_) <= t_))                                       \
            QFAIL(qPrintable(armtune::test::describeMismatch(#actual, a_, e_, t_, "absolute")));   \
    } while (false)

/// value <= bound, printing both.
#define ARMTUNE_VERIFY_BELOW(value, bound)                                                         \
    do {                                                                                           \
        const double v_ = (value), b_ = (bound);                                                   \
        if (!(v_ <= b_))                                                                           \
            QFAIL(qPrintable(QStringLiteral("%1 = %2 is not <= %3")                                \
                                 .arg(QString::fromLatin1(#value))                                 \
                                 .arg(v_, 0, 'g', 6)                                               \
                                 .arg(b_, 0, 'g', 6)));                                            \
    } while (false)
