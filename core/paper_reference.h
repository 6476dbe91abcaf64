#pragma once

#include "design.h"
#include "design_input.h"

#include <string>
#include <vector>

/// @file
/// The paper's printed numbers beside the computed ones, with the errata of docs/method.md
/// section 2 (Soliman & Zaher, "Optimal Position Control for Linearized Robot Arm").

namespace armtune {

/// One printed quantity of the paper's example.
struct PaperComparison {
    std::string quantity;  ///< e.g. "deadbeat K1"
    double printed = 0.0;  ///< the number as printed in the paper
    double computed = 0.0; ///< what ArmTune computes for the same design
    bool erratum = false;  ///< the printed number (or formula) is wrong
    std::string note;      ///< one line: where it is printed and, for an erratum, what is wrong
    std::string unit;      ///< of printed and computed ("N m/rad", "rad/s")
};

/// True when `input` has the paper example's model data (arm, operating point, T, setpoint,
/// weights, holding torque), so that the printed numbers apply.
bool isPaperExample(const DesignInput& input);

/// The comparison rows for the paper's example; empty when !isPaperExample(input) or a
/// controller failed.
std::vector<PaperComparison> comparePaper(const DesignInput& input, const Design& design);

} // namespace armtune
