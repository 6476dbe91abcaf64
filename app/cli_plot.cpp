// `armtune-cli plot`, run by armtune-plot: the figures of the design window, drawn offscreen.

#include "cli.h"

#include "evaluation.h"
#include "figure_export.h"
#include "response_plots.h"

#include <qcustomplot.h>

#include <QApplication>

#include <memory>
#include <stdexcept>

namespace armtune::cli {

std::string renderFigureForCli(const DesignInput& input, const PlotOptions& options,
                               const std::string& output) {
    const ui::ImageFormat format = ui::imageFormatFor(QString::fromStdString(output));
    if (!QApplication::instance()) {
        throw std::logic_error("renderFigureForCli: needs a QApplication (see plot_main.cpp)");
    }
    const ui::ImageSize standard = ui::defaultImageSize(format);
    const ui::ImageSize size{options.width > 0 ? options.width : standard.width,
                             options.height > 0 ? options.height : standard.height, options.scale};
    const QString caption = ui::figureCaption(input);
    auto plantMode = [&](ui::PlantMode fallback) {
        if (options.plant == "linear")
            return ui::PlantMode::Linear;
        if (options.plant == "nonlinear")
            return ui::PlantMode::Nonlinear;
        if (options.plant == "both")
            return ui::PlantMode::Both;
        return fallback;
    };
    QByteArray bytes;
    if (options.paper) {
        const Evaluation disturbed = evaluate(ui::withPaperDisturbancesIfNone(input));
        const Evaluation undisturbed = evaluate(ui::withoutDisturbances(input), &disturbed);
        auto plot = ui::buildPaperFigure(disturbed, undisturbed, plantMode(ui::PlantMode::Linear),
                                         ui::layoutSize(format, size).width());
        bytes = ui::renderPlot(plot.get(), caption, format, size);
    } else {
        ui::ResponsePlots plots;
        plots.resize(size.width, size.height);
        plots.setPlantMode(plantMode(ui::PlantMode::Nonlinear));
        plots.resample(size.columns());
        plots.setEvaluation(std::make_shared<const Evaluation>(evaluate(input)));
        bytes = ui::renderPlot(plots.plot(), caption, format, size);
    }
    return bytes.toStdString();
}

} // namespace armtune::cli
