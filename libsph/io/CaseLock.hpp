#pragma once
// One run per case: sphFoam holds an exclusive lock (flock) on <case>/.sphFoam.lock while it
// runs, with its PID in the file. A second run on the same case stops at once, naming the PID
// that holds it; the system drops the lock when the holder exits, even when it is killed.
// Taking the lock is also the first write into the case: a directory that cannot be written
// stops the run before it starts.

#include <filesystem>

namespace sph {

class CaseLock {
public:
    /// Throws CaseLockedError when another process holds the case, WriteError when the lock
    /// file cannot be made (a read-only case directory).
    explicit CaseLock(const std::filesystem::path& caseDir);
    ~CaseLock();
    CaseLock(const CaseLock&) = delete;
    CaseLock& operator=(const CaseLock&) = delete;

    static constexpr const char* fileName = ".sphFoam.lock";

private:
    int fd_ = -1;
};

} // namespace sph
