#include "exporter.h"

#include "atomic_file.h"
#include "report.h"

#include <qcustomplot.h>

#include <QFileInfo>
#include <QRegularExpression>

#include <stdexcept>

namespace armtune::ui {

namespace {
QString write(const QString& path, const std::string& bytes) {
    try {
        writeFileAtomically(path.toStdString(), bytes);
        return {};
    } catch (const std::exception& e) {
        return QString::fromUtf8(e.what());
    }
}

QString extension(const QString& path) { return QFileInfo(path).suffix().toLower(); }

QString wrongExtension(const QString& path, const char* valid) {
    return QStringLiteral("cannot export '%1': the file name must end in %2")
        .arg(path, QString::fromLatin1(valid));
}
} // namespace

QString exportGainTable(const Evaluation& e, const QString& path) {
    const QString ext = extension(path);
    ReportFormat format;
    if (ext == "csv")
        format = ReportFormat::Csv;
    else if (ext == "json")
        format = ReportFormat::Json;
    else if (ext == "md")
        format = ReportFormat::Markdown;
    else if (ext == "tex")
        format = ReportFormat::Latex;
    else if (ext == "h" || ext == "hpp")
        format = ReportFormat::Header;
    else
        return wrongExtension(path, ".csv, .json, .md, .tex or .h");
    return write(path, designReport(e, format));
}

QString exportCheckScript(const Evaluation& e, const QString& path) {
    const QString ext = extension(path);
    if (ext != "m" && ext != "py") {
        return wrongExtension(path, ".m or .py");
    }
    std::string script;
    try {
        script = designReport(e, ext == "m" ? ReportFormat::Octave : ReportFormat::Python);
    } catch (const std::exception& ex) {
        return QStringLiteral("cannot export '%1': %2").arg(path, QString::fromUtf8(ex.what()));
    }
    return write(path, script);
}

QString exportTimeSeries(const Evaluation& e, const QString& path) {
    if (extension(path) != "csv") {
        return wrongExtension(path, ".csv");
    }
    return write(path, responsesCsv(e));
}

QString exportImage(QCustomPlot* plot, const DesignInput& input, const QString& path,
                    const ImageSize& size) {
    try {
        const ImageFormat format = imageFormatFor(path);
        const QByteArray bytes = renderPlot(plot, figureCaption(input), format, size);
        return write(path, bytes.toStdString());
    } catch (const std::exception& ex) {
        return QString::fromUtf8(ex.what());
    }
}

QString exportPaperFigure(const Evaluation& disturbed, const Evaluation& undisturbed,
                          PlantMode plant, const QString& path, const ImageSize& size,
                          const std::vector<PinnedFigure>& pins) {
    try {
        const ImageFormat format = imageFormatFor(path);
        auto figure =
            buildPaperFigure(disturbed, undisturbed, plant, layoutSize(format, size).width(), pins);
        const QByteArray bytes =
            renderPlot(figure.get(), figureCaption(disturbed.input), format, size);
        return write(path, bytes.toStdString());
    } catch (const std::exception& ex) {
        return QString::fromUtf8(ex.what());
    }
}

QString exportGainSchedule(const std::vector<GainRow>& rows, const QString& path) {
    const QString ext = extension(path);
    if (ext != "csv" && ext != "json") {
        return wrongExtension(path, ".csv or .json");
    }
    return write(path, sweepReport(rows, ext == "csv" ? ReportFormat::Csv : ReportFormat::Json));
}

QString gainTableFilter() {
    return QObject::tr("CSV (*.csv);;JSON (*.json);;Markdown (*.md);;LaTeX, longtable (*.tex);;"
                       "C/C++ header (*.h)");
}

QString checkScriptFilter() {
    return QObject::tr("GNU Octave / MATLAB script (*.m);;Python script, numpy and scipy (*.py)");
}

QString imageFilter() {
    return QObject::tr("PNG image (*.png);;PDF document (*.pdf);;SVG drawing (*.svg)");
}

QString designFilter(bool open) {
    const QString designs = QObject::tr("ArmTune designs (*.json)");
    return open ? designs + QStringLiteral(";;") + QObject::tr("All files (*)") : designs;
}

QString filterExtension(const QString& filter) {
    static const QRegularExpression pattern(QStringLiteral(R"(\(\*\.([A-Za-z0-9_]+)[ )])"));
    const QRegularExpressionMatch m = pattern.match(filter);
    return m.hasMatch() ? m.captured(1) : QString();
}

QString withFilterExtension(const QString& path, const QString& filter) {
    const QString ext = filterExtension(filter);
    if (ext.isEmpty() || !QFileInfo(path).suffix().isEmpty() || path.endsWith(QLatin1Char('/'))) {
        return path;
    }
    return path + (path.endsWith(QLatin1Char('.')) ? ext : QLatin1Char('.') + ext);
}

} // namespace armtune::ui
