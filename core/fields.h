#pragma once

#include "design_input.h"

#include <string>
#include <vector>

/// @file
/// The one table of DesignInput's scalar fields. Each entry says everything the program needs
/// to know about a field: its key in design files, its command-line flag, label, symbol, unit,
/// hard range (and any limit that depends on other fields), the slider span and scale, what it
/// affects, its help text and how to read and write it. Validation, the design file, the
/// command line's parser and help, the design report and caption, sameDesign() and the GUI's
/// parameter panel all iterate this table; none of them names a field. The defaults are
/// DesignInput's member initializers, read through the table (defaultValue()).
///
/// The disturbance list is not a scalar field; it has its own section of each format.

namespace armtune {

/// A closed interval [min, max] with a unit for messages.
struct FieldRange {
    double min = 0.0;
    double max = 0.0;
    const char* unit = "";
    bool contains(double x) const { return x >= min && x <= max; } // false for NaN
};

/// How a field's value is stored and written.
enum class FieldType {
    Real,    ///< a double
    Integer, ///< an int (written without a fraction; the command line refuses "1.5")
    Boolean, ///< 0 or 1 through get/set; true/false in files
    Choice,  ///< an enum's index through get/set; its EnumNames name in files and flags
};

/// What a change of the field invalidates.
enum class FieldEffect {
    Design,         ///< the models and the controllers
    OperatingPoint, ///< the design only through DesignInput::operatingPoint()
    Simulation,     ///< only the responses (the design is reused)
};

enum class FieldScale { Linear, Logarithmic };

/// How the GUI shows a value: as it is (SI), or an angle in degrees with radians beside it.
enum class FieldDisplay { Native, Angle };

/// A limit of a field that depends on other fields (for example the duration, at least one
/// sampling period). `range` is where the field may move with the others fixed; `message`
/// is empty when the value is within it, else it says why not.
struct CrossLimit {
    FieldRange range;
    std::string message;
};

/// One scalar field of DesignInput.
struct FieldSpec {
    const char* key = "";      ///< design-file path and control name: "arm.mass"
    const char* flag = "";     ///< command-line flag, "--mass"; "" when set through another
    const char* metavar = "";  ///< the flag's value in help: "KG"
    const char* name = "";     ///< what it is, in words: "Mass", "Sampling period"
    const char* symbol = "";   ///< ASCII symbol for captions and reports: "m", "theta_r"
    const char* uiSymbol = ""; ///< the same in UTF-8 for the window: "m", "θr"
    FieldType type = FieldType::Real;
    FieldEffect effect = FieldEffect::Design;
    FieldRange range;   ///< hard limits (Real and Integer), SI units
    FieldRange typical; ///< the slider's span, within range
    FieldScale scale = FieldScale::Linear;
    FieldDisplay display = FieldDisplay::Native;
    const char* group = ""; ///< the panel's group; "" for a field with no control
    /// Rarely changed: shown when its group's "More" is open, so that the common fields of a
    /// page fit a 1280 x 720 screen (issue 11.17).
    bool more = false;
    const char* help = ""; ///< one sentence: what it is
    /// Choice: one UI label per option, in enum order (the names are EnumNames<E>).
    std::vector<const char*> optionLabels;
    std::vector<const char*> optionNames; ///< Choice: EnumNames<E>::names
    /// Boolean or two-option Choice shown as a check box: its text (checked = value 0 for a
    /// Choice, value 1 for a Boolean).
    const char* checkLabel = "";

    double (*get)(const DesignInput&) = nullptr;
    void (*set)(DesignInput&, double) = nullptr;
    /// "": always in use. Otherwise the key of the two-valued switch (a Boolean or a
    /// two-option Choice) that turns the field on, and the switch's value when it is on; the
    /// field is validated, reported and editable only then (the torque limit only when it is
    /// switched on). Giving the field a value on the command line turns the switch on; the
    /// word `offWord` ("off", "setpoint") turns it off.
    const char* switchKey = "";
    double switchOn = 1.0;
    const char* offWord = "";
    /// nullptr: no limit beyond `range`.
    CrossLimit (*crossLimit)(const DesignInput&) = nullptr;

    /// Written in the one-line caption of figures and headers (when it applies).
    bool inCaption = true;
    /// ...and then only when its value differs from the default (friction, delay: a caption
    /// does not list what is not there).
    bool quietAtDefault = false;
    /// "": none. Otherwise the key of the model's field whose value this one takes when its
    /// switch turns it on (the real arm's mass starts from the model's mass).
    const char* follows = "";
    /// The window's page that shows the field: the Parameters, Real arm or Controllers tab.
    enum class Page { Parameters, RealArm, Controllers } page = Page::Parameters;

    /// "Setpoint θr": the panel's label and the undo text.
    std::string label() const { return uiSymbol[0] ? std::string(name) + " " + uiSymbol : name; }
    /// "setpoint theta_r": the reports' quantity (an initial capital is kept in "LQR").
    std::string textLabel() const;
    bool isNumeric() const { return type == FieldType::Real || type == FieldType::Integer; }
    bool hasSwitch() const { return switchKey[0] != '\0'; }
    /// True when the field is in use in `in` (always, without a switch).
    bool appliesTo(const DesignInput& in) const;
    /// Turns the field's switch on or off in `in` (nothing without a switch). Turning it on
    /// copies the value of the field it `follows`, when it was off.
    void setSwitch(DesignInput& in, bool on) const;
};

/// Every scalar field, in the order of the panel, the file and the reports.
const std::vector<FieldSpec>& designFields();

/// The field with `key`, or nullptr.
const FieldSpec* findField(const std::string& key);

/// The field set by `flag` ("--mass"), or nullptr.
const FieldSpec* findFieldByFlag(const std::string& flag);

/// The value of DesignInput{} (the paper's example).
double defaultValue(const FieldSpec& field);

/// The value as text with `digits` significant digits (Real), a whole number (Integer),
/// "true"/"false" (Boolean) or the option's name (Choice).
std::string fieldText(const FieldSpec& field, const DesignInput& in, int digits = 10);

/// The symbols a caption writes: ASCII ("theta_r", for text files and C headers) or the
/// window's UTF-8 ones ("θr", for the figures, which draw the window's θ on their axes).
enum class CaptionSymbols { Ascii, Window };

/// One line with the design's fields ("m = 0.1 kg, l = 0.3 m, ..."), for figure captions and
/// file headers: every field marked inCaption that applies. With CaptionSymbols::Window each
/// field's uiSymbol, also where a choice's label names a field ("linearized at θ0").
std::string designCaption(const DesignInput& in, CaptionSymbols symbols = CaptionSymbols::Ascii);

/// Moves every field with a cross limit into the range the other fields leave it (in table
/// order: the duration within the samples allowed for the period, then the substeps). A whole
/// number stays whole.
void clampToLimits(DesignInput& in);

/// True when every field of `effect` is equal in a and b (FieldEffect::OperatingPoint fields
/// are compared through operatingPoint()).
bool sameFields(const DesignInput& a, const DesignInput& b, FieldEffect effect);

} // namespace armtune
