#pragma once

// A full disk for the tests of failed writes: a file size limit (RLIMIT_FSIZE, with SIGXFSZ
// ignored), under which a write past the limit fails with EFBIG as one on a full disk fails
// with ENOSPC, at the same point of the writer. It works for root, who may write into a
// read-only folder.

#include <csignal>
#include <sys/resource.h>

namespace armtune::test {

/// While it lives, this process cannot write a file beyond `bytes`.
class FullDisk {
public:
    explicit FullDisk(rlim_t bytes) {
        std::signal(SIGXFSZ, SIG_IGN);
        getrlimit(RLIMIT_FSIZE, &m_saved);
        rlimit limited = m_saved;
        limited.rlim_cur = bytes;
        setrlimit(RLIMIT_FSIZE, &limited);
    }
    ~FullDisk() { setrlimit(RLIMIT_FSIZE, &m_saved); }
    FullDisk(const FullDisk&) = delete;
    FullDisk& operator=(const FullDisk&) = delete;

private:
    rlimit m_saved{};
};

} // namespace armtune::test
