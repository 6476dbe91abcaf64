#pragma once

#include <cstddef>
#include <string>

/// @file
/// Whole-file reads with a size limit, and atomic writes: a failure never leaves a partial
/// file, and an existing file stays intact.

namespace armtune {

/// A file written piece by piece and put in place only by commit(). For a regular file (new
/// or existing) the pieces go to a temporary file in the target's folder that commit()
/// flushes, fsyncs and renames over the target; a symbolic link is followed to its target
/// (the link stays a link). A device, FIFO or socket, or any path under /dev or /proc (such
/// as /dev/stdout), is written in place instead, as it cannot be replaced. Destroying a writer
/// that was not committed removes its temporary file, so an existing file is unchanged.
/// Every failure throws std::runtime_error naming the path and the system's reason (e.g. "No
/// space left on device").
class AtomicFileWriter {
public:
    explicit AtomicFileWriter(const std::string& path);
    ~AtomicFileWriter();
    AtomicFileWriter(const AtomicFileWriter&) = delete;
    AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

    void write(const std::string& data);
    void commit();

    /// The file the bytes end up in: the path with its symbolic links followed.
    const std::string& target() const { return m_target; }

private:
    std::string m_path;   ///< as given, for messages
    std::string m_target; ///< symbolic links followed
    std::string m_tmp;    ///< empty when writing in place
    int m_fd = -1;
    bool m_committed = false;
};

/// Writes `contents` to `path` with an AtomicFileWriter.
void writeFileAtomically(const std::string& path, const std::string& contents);

/// The name of the temporary file a write to `target` uses before its random suffix: in the
/// same folder, and short enough that with the suffix it stays within the system's limit of
/// 255 bytes per name (a target of 254 bytes gets a shortened one). For tests.
std::string temporaryNameFor(const std::string& target);

/// Reads the whole of `path`. Throws std::runtime_error naming the path when it cannot be read
/// or is larger than maxBytes.
std::string readFileLimited(const std::string& path, std::size_t maxBytes);

} // namespace armtune
