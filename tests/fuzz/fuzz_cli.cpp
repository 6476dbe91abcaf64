// libFuzzer target: the command-line parser. The input is split at newlines into arguments;
// parsing must return normally (accepting, or with a usage message), never crash or throw.

#include "cli.h"

#include <cstdint>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::string> args(1);
    for (std::size_t i = 0; i < size; ++i) {
        if (data[i] == '\n') {
            args.emplace_back();
        } else {
            args.back() += static_cast<char>(data[i]);
        }
    }
    // No files from the fuzzer: --design, --output and --save would touch the disk.
    for (const std::string& a : args) {
        if (a.rfind("--design", 0) == 0 || a.rfind("--output", 0) == 0 ||
            a.rfind("--save", 0) == 0) {
            return 0;
        }
    }
    (void)armtune::cli::checkArguments(args);
    return 0;
}
