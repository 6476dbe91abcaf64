#pragma once

#include "design_input.h"

#include <stdexcept>
#include <string>

/// @file
/// The versioned JSON design format (README.md, "Design files"). Reading is strict: unknown or
/// duplicate keys, wrong types, non-finite or out-of-range values and newer format versions
/// are errors that name the field (and the line for syntax errors). Missing fields take the
/// defaults of DesignInput.

namespace armtune {

inline constexpr const char* kDesignFormatName = "armtune-design";
/// 2 added arm.payload, 3 realArm and sensor, 4 controllers, 5 robust and requirements; 1 to 4
/// still read
inline constexpr int kDesignFormatVersion = 5;
inline constexpr std::size_t kMaxDesignFileBytes = 1 << 20; ///< 1 MiB
inline constexpr int kMaxDesignNesting = 16;

/// A design file that cannot be read. field() is the JSON path ("arm.mass",
/// "disturbances[0].time"), empty for whole-file problems; line() is 1-based, 0 when unknown.
class DesignFileError : public std::invalid_argument {
public:
    DesignFileError(const std::string& message, std::string field, int line)
        : std::invalid_argument(message), m_field(std::move(field)), m_line(line) {}
    const std::string& field() const { return m_field; }
    int line() const { return m_line; }

private:
    std::string m_field;
    int m_line;
};

/// The design as pretty-printed JSON (2-space indent, trailing newline).
std::string designToJson(const DesignInput& input);

/// Parses a design; throws DesignFileError. The result passes validate().
DesignInput designFromJson(const std::string& text);

/// Reads a design file (at most kMaxDesignFileBytes). Throws DesignFileError, whose message
/// starts with the path.
DesignInput readDesignFile(const std::string& path);

/// Writes a design file atomically (writeFileAtomically); throws std::runtime_error.
void writeDesignFile(const std::string& path, const DesignInput& input);

} // namespace armtune
