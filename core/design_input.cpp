#include "design_input.h"

#include <stdexcept>

namespace armtune {

DesignInput presetInput(Preset preset) {
    DesignInput in; // the defaults are the paper's example
    if (preset == Preset::PaperTheta0Zero) {
        in.linearization = Linearization::AtTheta0;
        in.theta0 = 0.0;
    }
    return in;
}

Preset parsePreset(const std::string& name) {
    return parseEnum<Preset>(name, "parsePreset", "preset");
}

} // namespace armtune
