// libFuzzer target: the requirement expressions (core/requirement.h), the text that
// `--require` and the requirements window read: "settling<=0.8", "robust:gain-margin>=1.6",
// "delay-margin>=0.5T". The whole input is one expression. Properties, each a trap when it
// fails (libFuzzer reports it as a crash):
// * parseRequirement() returns or throws std::invalid_argument; any other exception escapes
//   and is reported by libFuzzer itself.
// * A refused expression gets a message that quotes it: "requirement 'TEXT'..." (up to a
//   NUL in TEXT, where what() ends).
// * An accepted one is valid (requirementProblem() is empty, the bound finite, the requirement
//   enabled, inSamples only on a delay margin) and is an upper bound exactly when its text
//   says "<=".
// * Its text form, requirementExpression(), parses back to the same requirement and is a fixed
//   point (formatting it again gives the same text): the command line that designCommandLine()
//   writes reproduces the design.
// * Saved in a design file and read back, the requirement is unchanged (what --require with
//   --save does).

#include "design_file.h"
#include "fuzz_check.h"
#include "requirement.h"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

using armtune::fuzz::check;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    armtune::Requirement r;
    try {
        r = armtune::parseRequirement(text);
    } catch (const std::invalid_argument& e) {
        // what() ends at the first NUL of the text, if it has one.
        const std::string quoted = "requirement '" + text + "'";
        check(std::string(e.what()).rfind(quoted.c_str(), 0) == 0);
        return 0;
    }
    check(armtune::requirementProblem(r).empty() && std::isfinite(r.bound) && r.enabled);
    check(!r.inSamples || r.kind == armtune::RequirementKind::DelayMargin);
    check(text.find(armtune::isUpperBound(r.kind) ? "<=" : ">=") != std::string::npos);
    check(r.robust == (text.rfind("robust:", 0) == 0));

    const std::string expression = armtune::requirementExpression(r);
    armtune::Requirement again;
    try {
        again = armtune::parseRequirement(expression);
    } catch (const std::invalid_argument&) {
        __builtin_trap(); // the text form of a valid requirement is refused
    }
    check(again == r);
    check(armtune::requirementExpression(again) == expression);

    armtune::DesignInput in;
    in.requirements = {r};
    try {
        check(armtune::designFromJson(armtune::designToJson(in)).requirements == in.requirements);
    } catch (const armtune::DesignFileError&) {
        __builtin_trap(); // a design with an accepted requirement cannot be read back
    }
    return 0;
}
