// libFuzzer target: the design-file reader. Any input either parses into a valid design that
// round-trips, or is refused with a DesignFileError; anything else (a crash, another
// exception, a sanitizer report) is a bug.

#include "design_file.h"
#include "validation.h"

#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const armtune::DesignInput in = armtune::designFromJson(text);
        if (!armtune::validate(in).empty() ||
            armtune::designFromJson(armtune::designToJson(in)) != in) {
            std::abort(); // accepted something invalid, or it does not round-trip
        }
    } catch (const armtune::DesignFileError&) {
        // refused with a message: fine
    }
    return 0;
}
