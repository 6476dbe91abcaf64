// armtune-plot: `armtune-cli plot ...`, with Qt. armtune-cli execs it for the plot command.

#include "cli.h"
#include "format.h"

#include <QApplication>

#include <iostream>

#include <sys/stat.h>
#include <unistd.h>

int main(int argc, char** argv) {
    std::ios::sync_with_stdio(false);
    qputenv("QT_QPA_PLATFORM", "offscreen"); // headless: no display needed
    if (qEnvironmentVariableIsEmpty("XDG_RUNTIME_DIR")) {
        // Outside a desktop session Qt warns on every run; give it a private folder instead.
        const QByteArray dir = "/tmp/armtune-runtime-" + QByteArray::number(::getuid());
        ::mkdir(dir.constData(), 0700);
        qputenv("XDG_RUNTIME_DIR", dir);
    }
    QApplication app(argc, argv);
    armtune::ui::useDecimalPoint(); // '.' in every number, whatever the locale (README)
    const std::vector<std::string> args(argv + 1, argv + argc);
    return armtune::cli::run(args, std::cout, std::cerr, &armtune::cli::renderFigureForCli);
}
