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
    if (name == "paper") {
        return Preset::Paper;
    }
    if (name == "paper-theta0-zero") {
        return Preset::PaperTheta0Zero;
    }
    throw std::invalid_argument("parsePreset: unknown preset '" + name +
                                "' (valid: paper, paper-theta0-zero)");
}

} // namespace armtune
