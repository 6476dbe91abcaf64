#include "format.h"
#include "arm_model.h"

#include <QLocale>

#include <algorithm>
#include <clocale>
#include <cmath>

namespace armtune::ui {

void useDecimalPoint() {
    std::setlocale(LC_NUMERIC, "C");
    QLocale::setDefault(QLocale::c());
}

QString formatValue(double x, int digits) {
    if (!std::isfinite(x)) {
        return QStringLiteral("–");
    }
    return QLocale::c().toString(x, 'g', digits);
}

QString formatOptional(const std::optional<double>& x, int digits) {
    return x ? formatValue(*x, digits) : QStringLiteral("–");
}

QString formatDegrees(double degrees, bool sign) {
    if (!std::isfinite(degrees)) {
        return QStringLiteral("–");
    }
    const QString text = QLocale::c().toString(degrees, 'f', 1) + QStringLiteral("°");
    return sign && degrees > 0.0 ? QStringLiteral("+") + text : text;
}

QString formatWhole(double x, int digits) {
    if (!std::isfinite(x) || std::abs(x) < 1.0 || std::abs(x) >= 1e15) {
        return formatValue(x, digits);
    }
    const int whole = static_cast<int>(std::log10(std::abs(x))) + 1;
    QString text = QLocale::c().toString(x, 'f', std::max(0, digits - whole));
    if (text.contains(QLatin1Char('.'))) { // as 'g' writes it: no trailing zeros
        while (text.endsWith(QLatin1Char('0'))) {
            text.chop(1);
        }
        if (text.endsWith(QLatin1Char('.'))) {
            text.chop(1);
        }
    }
    return text;
}

QString formatComplex(const std::complex<double>& z, int digits) {
    if (z.imag() == 0.0) {
        return formatValue(z.real(), digits);
    }
    return QStringLiteral("%1 %2 %3i")
        .arg(formatValue(z.real(), digits),
             z.imag() < 0 ? QStringLiteral("−") : QStringLiteral("+"),
             formatValue(std::abs(z.imag()), digits));
}

} // namespace armtune::ui
