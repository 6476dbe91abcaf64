#pragma once

#include "design.h"
#include "design_input.h"
#include "enum_names.h"
#include "simulation.h"

#include <string>
#include <vector>

/// @file
/// The control law of one controller as portable C99 for a microcontroller (armtune-cli
/// codegen, File > Export > Controller code; docs/method.md section 13): a header and a source
/// with no allocation and no dependency beyond the C library, and test vectors from a
/// closed-loop simulation that the generated code must reproduce.

namespace armtune {

/// The floating-point type of the generated code (armtune_real).
enum class CodePrecision { Float, Double };

template <> struct EnumNames<CodePrecision> {
    static constexpr std::array<const char*, 2> names{"float", "double"};
};

/// The names of the files writeControllerCode() puts in its folder.
inline constexpr const char* kControllerHeaderFile = "armtune_controller.h";
inline constexpr const char* kControllerSourceFile = "armtune_controller.c";
inline constexpr const char* kTestVectorsFile = "test_vectors.csv";

/// True for the controllers that have a C form: deadbeat, lqr, lqr-finite, lqi,
/// deadbeat-delay and lqr-delay. (The minimum-time law solves a linear program at every
/// sample, and the scheduled LQR is a table over the angle the header export already writes.)
bool hasControllerCode(Controller controller);

/// "deadbeat, lqr, lqr-finite, lqi, deadbeat-delay or lqr-delay", for messages.
std::string controllerCodeList();

/// One sample the controller saw and what it returned: the measured angle (rad) and velocity
/// (rad/s) at t_k, and the torque (N m) of that sample after the torque limit.
struct TestVector {
    double theta = 0.0, omega = 0.0, torque = 0.0;
};

/// The samples of the closed-loop simulation of `controller` on the real arm (the nonlinear
/// plant with the design's sensor: encoder, noise, backward-difference velocity, delay) from
/// the design's initial state: what its law measured at each sample, and the torque it
/// returned. One row a sample, k = 0 ... n (fewer when the response stopped).
std::vector<TestVector> controllerTestVectors(const DesignInput& input, const Design& design,
                                              Controller controller);

/// The generated files' contents.
struct ControllerCode {
    std::string header;      ///< armtune_controller.h
    std::string source;      ///< armtune_controller.c
    std::string vectors;     ///< test_vectors.csv: theta,omega,torque, 17 significant digits
    std::size_t samples = 0; ///< rows of the vectors
    std::size_t saturatedSamples = 0; ///< of them, those where the torque limit clipped
};

/// The C form of `controller` of `design` (designed from `input`). Throws
/// std::invalid_argument naming the controller when it has no C form (hasControllerCode) or
/// could not be designed (with the reason).
ControllerCode generateControllerCode(const DesignInput& input, const Design& design,
                                      Controller controller, CodePrecision precision);

/// What codegen wrote, for people (ReportFormat::Markdown: a line a file, then the samples)
/// or scripts (ReportFormat::Json, docs/schemas/codegen.schema.json).
std::string controllerCodeReport(const ControllerCode& code, const std::string& folder,
                                 Controller controller, CodePrecision precision, bool json);

/// Writes the three files into `folder` (created when missing, with its parents): each to a
/// temporary file first, and all three put in place only once every one is written, so a
/// failure leaves the folder's existing files as they were. Throws std::runtime_error naming
/// the path and the reason.
void writeControllerCode(const ControllerCode& code, const std::string& folder);

} // namespace armtune
