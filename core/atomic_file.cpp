#include "atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace armtune {

namespace {

[[noreturn]] void fail(const std::string& what, const std::string& path, int err) {
    throw std::runtime_error(what + " '" + path + "': " + std::strerror(err));
}

/// Writes all of data to fd; returns 0 or the errno of the failure.
int writeAll(int fd, const std::string& data) {
    const char* p = data.data();
    std::size_t left = data.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR) {
                continue;
            }
            return errno;
        }
        p += n;
        left -= static_cast<std::size_t>(n);
    }
    return 0;
}

std::string folderOf(const std::string& path) {
    const auto slash = path.find_last_of('/');
    if (slash == std::string::npos) {
        return ".";
    }
    return slash == 0 ? "/" : path.substr(0, slash);
}

/// `path` with a symbolic link as its last part followed (repeatedly, as the system would;
/// a dangling link gives the file it would create). The folders are left as they are.
std::string followLinks(const std::string& path) {
    std::string p = path;
    for (int hops = 0; hops < 40; ++hops) {
        struct stat st {};
        if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) {
            return p;
        }
        std::vector<char> buf(static_cast<std::size_t>(st.st_size > 0 ? st.st_size : 255) + 1);
        const ssize_t n = ::readlink(p.c_str(), buf.data(), buf.size() - 1);
        if (n <= 0) {
            return p;
        }
        const std::string link(buf.data(), static_cast<std::size_t>(n));
        p = link[0] == '/' ? link : folderOf(p) + "/" + link;
    }
    fail("cannot write", path, ELOOP);
}

/// True for a path the system provides rather than stores (/dev/stdout, /proc/self/fd/1):
/// such a file is written in place, never replaced.
bool isSystemPath(const std::string& path) {
    return path.rfind("/dev/", 0) == 0 || path.rfind("/proc/", 0) == 0;
}

/// The descriptor a path names when it is one of the process's own (/dev/stdout,
/// /dev/fd/1, /proc/self/fd/1): written there as it is (a file the shell opened with >>
/// keeps being appended to); -1 for other paths.
int ownDescriptor(const std::string& path) {
    if (path == "/dev/stdout") {
        return 1;
    }
    if (path == "/dev/stderr") {
        return 2;
    }
    for (const char* prefix : {"/dev/fd/", "/proc/self/fd/"}) {
        const std::string pre(prefix);
        if (path.size() > pre.size() && path.compare(0, pre.size(), pre) == 0 &&
            path.find_first_not_of("0123456789", pre.size()) == std::string::npos &&
            path.size() - pre.size() < 9) {
            return std::stoi(path.substr(pre.size()));
        }
    }
    return -1;
}

} // namespace

std::string temporaryNameFor(const std::string& target) {
    constexpr std::size_t kNameMax = 255, kSuffix = 11; // ".tmp-XXXXXX"
    const auto slash = target.find_last_of('/');
    const std::string folder = slash == std::string::npos ? "" : target.substr(0, slash + 1);
    std::string name = slash == std::string::npos ? target : target.substr(slash + 1);
    if (name.size() + kSuffix > kNameMax) {
        name.resize(kNameMax - kSuffix);
        while (!name.empty() && (static_cast<unsigned char>(name.back()) & 0xC0) == 0x80) {
            name.pop_back(); // do not cut a UTF-8 character in two
        }
        if (!name.empty() && static_cast<unsigned char>(name.back()) >= 0xC0) {
            name.pop_back();
        }
    }
    return folder + name + ".tmp-";
}

AtomicFileWriter::AtomicFileWriter(const std::string& path) : m_path(path) {
    if (path.empty()) {
        throw std::runtime_error("cannot write: the file name is empty");
    }
    if (const int own = ownDescriptor(path); own >= 0) {
        m_target = path;
        m_fd = ::fcntl(own, F_DUPFD_CLOEXEC, 0);
        if (m_fd < 0) {
            fail("cannot write", path, errno);
        }
        return;
    }
    m_target = followLinks(path);
    struct stat st {};
    const bool exists = ::stat(m_target.c_str(), &st) == 0;
    if (exists && S_ISDIR(st.st_mode)) {
        fail("cannot write", path, EISDIR);
    }
    if ((exists && !S_ISREG(st.st_mode)) || isSystemPath(path) || isSystemPath(m_target)) {
        const int flags = exists ? (S_ISREG(st.st_mode) ? O_TRUNC : 0) : O_CREAT;
        m_fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | flags, 0644);
        if (m_fd < 0) {
            fail("cannot open", path, errno);
        }
        return;
    }
    std::string tmpl = temporaryNameFor(m_target) + "XXXXXX";
    std::vector<char> name(tmpl.begin(), tmpl.end());
    name.push_back('\0');
    m_fd = ::mkstemp(name.data());
    if (m_fd < 0) {
        fail("cannot create a file in the folder of", path, errno);
    }
    m_tmp = name.data();
}

AtomicFileWriter::~AtomicFileWriter() {
    if (m_fd >= 0) {
        ::close(m_fd);
    }
    if (!m_committed && !m_tmp.empty()) {
        ::unlink(m_tmp.c_str());
    }
}

void AtomicFileWriter::write(const std::string& data) {
    if (m_fd < 0 || m_committed) {
        throw std::runtime_error("cannot write '" + m_path + "': the file is already closed");
    }
    if (const int err = writeAll(m_fd, data); err != 0) {
        fail("cannot write", m_path, err);
    }
}

void AtomicFileWriter::commit() {
    if (m_fd < 0 || m_committed) {
        throw std::runtime_error("cannot write '" + m_path + "': the file is already closed");
    }
    const int fd = m_fd;
    m_fd = -1;
    if (m_tmp.empty()) { // in place
        if (::close(fd) != 0) {
            fail("cannot write", m_path, errno);
        }
        m_committed = true;
        return;
    }
    int err = ::fsync(fd) == 0 ? 0 : errno;
    // Keep the mode an existing file had; new files get 0644 (mkstemp makes 0600).
    struct stat st {};
    if (err == 0) {
        const mode_t mode = ::stat(m_target.c_str(), &st) == 0 ? (st.st_mode & 07777) : 0644;
        ::fchmod(fd, mode);
    }
    if (::close(fd) != 0 && err == 0) {
        err = errno;
    }
    if (err == 0 && ::rename(m_tmp.c_str(), m_target.c_str()) != 0) {
        err = errno;
    }
    if (err != 0) {
        fail("cannot write", m_path, err); // the destructor removes the temporary file
    }
    m_committed = true;
    // Make the rename itself durable.
    const int dir = ::open(folderOf(m_target).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
}

void writeFileAtomically(const std::string& path, const std::string& contents) {
    AtomicFileWriter file(path);
    file.write(contents);
    file.commit();
}

std::string readFileLimited(const std::string& path, std::size_t maxBytes) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        fail("cannot open", path, errno);
    }
    struct stat st {};
    if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
        ::close(fd);
        fail("cannot read", path, EISDIR);
    }
    std::string data;
    char buf[65536];
    for (;;) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n < 0) {
            if (errno == EINTR) {
                continue;
            }
            const int err = errno;
            ::close(fd);
            fail("cannot read", path, err);
        }
        if (n == 0) {
            break;
        }
        data.append(buf, static_cast<std::size_t>(n));
        if (data.size() > maxBytes) {
            ::close(fd);
            throw std::runtime_error("cannot read '" + path + "': larger than the limit of " +
                                     std::to_string(maxBytes) + " bytes");
        }
    }
    ::close(fd);
    return data;
}

} // namespace armtune
