#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace armtune::cli {

/// Exit codes of armtune-cli.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1; ///< an unexpected internal failure
inline constexpr int kExitBadInput = 2; ///< bad flags, values, files, or a failed write

/// Runs armtune-cli with `args` (without the program name), writing results to `out` and
/// messages to `err`. Never throws.
int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

} // namespace armtune::cli
