// armtune-cli. It links no Qt, so that design, simulate and sweep start in milliseconds;
// `plot` is handed to armtune-plot, beside it, which draws with the ui's figures offscreen.

#include "cli.h"

#include <cerrno>
#include <cstring>
#include <iostream>
#include <string>

#include <limits.h>
#include <unistd.h>

int main(int argc, char** argv) {
    std::ios::sync_with_stdio(false);
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (!args.empty() && args[0] == "plot") {
        char self[PATH_MAX] = {};
        const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
        std::string helper = n > 0 ? std::string(self, static_cast<std::size_t>(n)) : argv[0];
        helper = helper.substr(0, helper.find_last_of('/') + 1) + "armtune-plot";
        argv[0] = const_cast<char*>(helper.c_str());
        ::execv(helper.c_str(), argv);
        std::cerr << "armtune-cli: plot: cannot start " << helper << ": " << std::strerror(errno)
                  << "\n";
        return armtune::cli::kExitFailure;
    }
    return armtune::cli::run(args, std::cout, std::cerr);
}
