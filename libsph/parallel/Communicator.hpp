#pragma once
// The processes of a run and what they say to each other: MPI (OpenMPI from Debian) when sphFoam
// is built with it, one process otherwise. Nothing else in libsph includes mpi.h.
//
// A Communicator is a small value: the default one is this process alone (a serial run, every
// collective a no-op); Communicator::world() is every process of `mpirun -np N sphFoam
// -parallel`. Every collective must be called by all the processes, in the same order.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace sph {

/// MPI's lifetime for an executable: initialised at construction when `start` (a parallel run:
/// a serial one never starts MPI, its cost or its messages), finalised at destruction; nothing
/// when built without MPI.
class MpiSession {
public:
    MpiSession(int& argc, char**& argv, bool start = true);
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;
    /// Whether this build has MPI at all.
    static bool available();
    /// End every process of the run with `code` (a fatal error on one process, the others
    /// cannot be told to stop otherwise); returns normally only without MPI.
    static void abort(int code);
};

class Communicator {
public:
    /// This process alone.
    Communicator() = default;
    /// Every process of the run (MPI_COMM_WORLD); this process alone without MPI.
    static Communicator world();

    int rank() const { return rank_; }
    int size() const { return size_; }
    bool parallel() const { return size_ > 1; }
    /// The rank that writes the log, the series file and the function objects' files.
    bool master() const { return rank_ == 0; }

    // Reductions over every process: each returns the same result on every process.
    void sum(std::span<std::int64_t> values) const;
    void sum(std::span<double> values) const;
    void max(std::span<double> values) const;
    void min(std::span<double> values) const;
    /// Each word the bitwise or of every process's (bitmaps made in parts: a wall's cells).
    void bitOr(std::span<std::uint64_t> values) const;
    std::int64_t sum(std::int64_t value) const;
    double sum(double value) const;
    double max(double value) const;
    void barrier() const;

    /// Send `send[k]` to `peers[k]` and receive `received[k]` from it, for every k (the peers of
    /// every process must name each other). `sizesKnown`: each received[k] already has the size
    /// of what comes (a halo refresh), which saves the round that sends the sizes.
    void exchange(const std::vector<int>& peers, const std::vector<std::vector<double>>& send,
                  std::vector<std::vector<double>>& received, bool sizesKnown = false) const;
    /// Every process's `values`, rank after rank, on every process.
    std::vector<double> allGather(const std::vector<double>& values) const;
    std::vector<std::int64_t> allGather(const std::vector<std::int64_t>& values) const;

    /// The message of the lowest-ranked process that has one, on every process; none when no
    /// process has one. A fault found on one process is thus raised by all together (a blow-up,
    /// a failed write), instead of leaving the others waiting in the next collective.
    std::optional<std::string> firstError(const std::optional<std::string>& mine) const;

private:
    int rank_ = 0, size_ = 1;
    bool world_ = false;
};

} // namespace sph
