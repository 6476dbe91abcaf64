#include "cli.h"

#include <QApplication>

#include <iostream>

int main(int argc, char** argv) {
    std::ios::sync_with_stdio(false);
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (!args.empty() && args[0] == "plot") {
        // Drawing needs a QApplication; offscreen, so no display is needed.
        qputenv("QT_QPA_PLATFORM", "offscreen");
        QApplication app(argc, argv);
        return armtune::cli::run(args, std::cout, std::cerr);
    }
    return armtune::cli::run(args, std::cout, std::cerr);
}
