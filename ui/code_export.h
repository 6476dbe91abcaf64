#pragma once

#include "codegen.h"
#include "evaluation.h"

#include <QString>

class QWidget;

/// @file
/// File > Export > Controller code: the question (which controller, which precision, which
/// folder) and the export itself (core/codegen.h).

namespace armtune::ui {

/// What the controller-code export is asked for.
struct CodeExportChoice {
    Controller controller = Controller::Lqr;
    CodePrecision precision = CodePrecision::Double;
    QString folder;
};

/// Why `controller` of `evaluation` cannot be exported as C, or an empty string when it can: it
/// has no C form, its switch is off, or it could not be designed.
QString codeUnavailable(const Evaluation& evaluation, Controller controller);

/// Asks for the controller (those of `evaluation` that can be written; the others disabled,
/// with the reason as a tooltip), the precision and the folder (starting in `folder`, with a
/// Browse button). False when cancelled; `choice` holds the answer.
bool askCodeExport(QWidget* parent, const Evaluation& evaluation, CodeExportChoice& choice);

/// Writes armtune_controller.h, armtune_controller.c and test_vectors.csv into the folder
/// (see writeControllerCode). The error message, naming the folder and the reason, or empty.
QString exportControllerCode(const Evaluation& evaluation, const CodeExportChoice& choice);

} // namespace armtune::ui
