#include "io/CaseLock.hpp"

#include "core/Error.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <string>
#include <sys/file.h>
#include <unistd.h>

namespace sph {

CaseLock::CaseLock(const std::filesystem::path& caseDir) {
    const std::filesystem::path file = caseDir / fileName;
    fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0)
        throw WriteError(file.string(), std::string(std::strerror(errno)) +
                                            " (sphFoam writes its time directories into the "
                                            "case directory, which must be writable)");
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        const int error = errno;
        char pid[32] = {};
        const ssize_t n = ::pread(fd_, pid, sizeof pid - 1, 0);
        ::close(fd_);
        fd_ = -1;
        if (error != EWOULDBLOCK) throw WriteError(file.string(), std::strerror(error));
        std::string holder(pid, n > 0 ? static_cast<std::size_t>(n) : 0);
        while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' '))
            holder.pop_back();
        throw CaseLockedError("the case " +
                              std::filesystem::absolute(caseDir).lexically_normal().string() +
                              " is in use by another sphFoam" +
                              (holder.empty() ? std::string() : " (PID " + holder + ")") +
                              ", which holds " + file.string() +
                              "; wait for it to end or stop it (kill -TERM, which writes and "
                              "stops) before running again");
    }
    const std::string pid = std::to_string(::getpid()) + "\n";
    if (::ftruncate(fd_, 0) != 0 ||
        ::pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
        const int error = errno;
        ::close(fd_);
        fd_ = -1;
        throw WriteError(file.string(), std::strerror(error));
    }
}

CaseLock::~CaseLock() {
    if (fd_ >= 0) ::close(fd_);
}

} // namespace sph
