#pragma once

#include <cstddef>
#include <string>

/// @file
/// Whole-file reads with a size limit, and atomic writes: a failure never leaves a partial
/// file, and an existing file stays intact.

namespace armtune {

/// Writes `contents` to `path` through a temporary file in the same folder that is flushed,
/// fsync'd and renamed over `path`. If `path` exists and is not a regular file (a device such
/// as /dev/stdout), it is written in place instead. Throws std::runtime_error naming the path
/// and the system's reason (e.g. "No space left on device"); on failure the temporary file is
/// removed and any existing file is unchanged.
void writeFileAtomically(const std::string& path, const std::string& contents);

/// Reads the whole of `path`. Throws std::runtime_error naming the path when it cannot be read
/// or is larger than maxBytes.
std::string readFileLimited(const std::string& path, std::size_t maxBytes);

} // namespace armtune
