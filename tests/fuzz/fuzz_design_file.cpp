// libFuzzer target: the design-file reader (core/design_file.h), with every section it reads:
// the top-level fields, arm, simulation (the torque limit), realArm, sensor (the delay),
// controllers (delay compensation, LQI, the minimum-time law, the gain schedule), robust (the
// box of robust requirements), disturbances and requirements; format versions 1 to 5.
// Properties, each an abort when it fails (libFuzzer reports it as a crash):
// * designFromJson() returns or throws DesignFileError; any other exception escapes and
//   libFuzzer reports it.
// * A refused file gets a message, and its line, when known, lies within the file.
// * An accepted file gives a design that passes validate(), and the round trip holds: written
//   back (designToJson()) and read again it is the same design, and writing that gives the
//   same text (the written form is a fixed point).

#include "design_file.h"
#include "validation.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    armtune::DesignInput in;
    try {
        in = armtune::designFromJson(text);
    } catch (const armtune::DesignFileError& e) {
        const auto lines = 1 + std::count(text.begin(), text.end(), '\n');
        if (e.what()[0] == '\0' || e.line() < 0 || e.line() > lines) {
            std::abort(); // refused without a message, or at a line the file does not have
        }
        return 0;
    }
    if (!armtune::validate(in).empty()) {
        std::abort(); // accepted something invalid
    }
    const std::string written = armtune::designToJson(in);
    try {
        const armtune::DesignInput again = armtune::designFromJson(written);
        if (again != in || armtune::designToJson(again) != written) {
            std::abort(); // it does not round-trip
        }
    } catch (const armtune::DesignFileError&) {
        std::abort(); // the file written is refused
    }
    return 0;
}
