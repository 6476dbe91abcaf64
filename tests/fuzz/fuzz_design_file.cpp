// libFuzzer target: the design-file reader (core/design_file.h), with every section it reads:
// the top-level fields, arm, simulation (the torque limit), realArm, sensor (the delay),
// controllers (delay compensation, LQI, the minimum-time law, the gain schedule), robust (the
// box of robust requirements), disturbances and requirements; format versions 1 to 5.
// Properties, each a trap when it fails (libFuzzer reports it as a crash):
// * designFromJson() returns or throws DesignFileError; any other exception escapes and
//   libFuzzer reports it.
// * A refused file gets a message, and its line, when known, lies within the file.
// * An accepted file gives a design that passes validate(), and the round trip holds: written
//   back (designToJson()) and read again it is the same design, and writing that gives the
//   same text (the written form is a fixed point).

#include "design_file.h"
#include "fuzz_check.h"
#include "validation.h"

#include <algorithm>
#include <cstdint>
#include <string>

using armtune::fuzz::check;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    armtune::DesignInput in;
    try {
        in = armtune::designFromJson(text);
    } catch (const armtune::DesignFileError& e) {
        const auto lines = 1 + std::count(text.begin(), text.end(), '\n');
        // refused with a message, at a line the file has
        check(e.what()[0] != '\0' && e.line() >= 0 && e.line() <= lines);
        return 0;
    }
    check(armtune::validate(in).empty()); // only a valid design is accepted
    const std::string written = armtune::designToJson(in);
    try {
        const armtune::DesignInput again = armtune::designFromJson(written);
        check(again == in && armtune::designToJson(again) == written); // it round-trips
    } catch (const armtune::DesignFileError&) {
        __builtin_trap(); // the file written is refused
    }
    return 0;
}
