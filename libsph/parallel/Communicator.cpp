#include "parallel/Communicator.hpp"

#include <algorithm>
#include <climits>
#include <cstdlib>
#include <stdexcept>

#ifdef SPH_HAVE_MPI
#include <mpi.h>
#endif

namespace sph {

#ifdef SPH_HAVE_MPI
namespace {
bool mpiRunning() {
    int initialised = 0, finalised = 0;
    MPI_Initialized(&initialised);
    MPI_Finalized(&finalised);
    return initialised && !finalised;
}

int count(std::size_t n) {
    if (n > static_cast<std::size_t>(INT_MAX))
        throw std::length_error("an MPI message of more than 2^31 values");
    return static_cast<int>(n);
}
} // namespace

MpiSession::MpiSession(int& argc, char**& argv, bool start) {
    if (!start) return;
    // Threads (OpenMP) never call MPI: the main thread does, between parallel loops.
    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
}
MpiSession::~MpiSession() {
    if (mpiRunning()) MPI_Finalize();
}
bool MpiSession::available() {
    return true;
}
void MpiSession::abort(int code) {
    if (mpiRunning()) MPI_Abort(MPI_COMM_WORLD, code);
}

Communicator Communicator::world() {
    Communicator c;
    if (!mpiRunning()) return c;
    MPI_Comm_rank(MPI_COMM_WORLD, &c.rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &c.size_);
    c.world_ = c.size_ > 1;
    return c;
}

void Communicator::sum(std::span<std::int64_t> v) const {
    if (world_)
        MPI_Allreduce(MPI_IN_PLACE, v.data(), count(v.size()), MPI_INT64_T, MPI_SUM,
                      MPI_COMM_WORLD);
}
void Communicator::sum(std::span<double> v) const {
    if (world_)
        MPI_Allreduce(MPI_IN_PLACE, v.data(), count(v.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
}
void Communicator::max(std::span<double> v) const {
    if (world_)
        MPI_Allreduce(MPI_IN_PLACE, v.data(), count(v.size()), MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
}
void Communicator::min(std::span<double> v) const {
    if (world_)
        MPI_Allreduce(MPI_IN_PLACE, v.data(), count(v.size()), MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
}

void Communicator::bitOr(std::span<std::uint64_t> v) const {
    if (!world_) return;
    // In rounds of 2^27 words (1 GiB): MPI counts in int.
    constexpr std::size_t round = std::size_t{1} << 27;
    for (std::size_t first = 0; first < v.size(); first += round)
        MPI_Allreduce(MPI_IN_PLACE, v.data() + first, count(std::min(round, v.size() - first)),
                      MPI_UINT64_T, MPI_BOR, MPI_COMM_WORLD);
}

void Communicator::barrier() const {
    if (world_) MPI_Barrier(MPI_COMM_WORLD);
}

void Communicator::exchange(const std::vector<int>& peers,
                            const std::vector<std::vector<double>>& send,
                            std::vector<std::vector<double>>& received, bool sizesKnown) const {
    received.resize(peers.size());
    if (!world_ || peers.empty()) return;
    // The sizes first (unless known), then the values: rounds of non-blocking sends and
    // receives.
    const std::size_t n = peers.size();
    std::vector<std::uint64_t> sizesOut(n), sizesIn(n);
    std::vector<MPI_Request> requests(2 * n);
    if (!sizesKnown) {
        for (std::size_t k = 0; k < n; ++k) {
            sizesOut[k] = send[k].size();
            MPI_Irecv(&sizesIn[k], 1, MPI_UINT64_T, peers[k], 1, MPI_COMM_WORLD, &requests[k]);
            MPI_Isend(&sizesOut[k], 1, MPI_UINT64_T, peers[k], 1, MPI_COMM_WORLD, &requests[n + k]);
        }
        MPI_Waitall(static_cast<int>(2 * n), requests.data(), MPI_STATUSES_IGNORE);
        for (std::size_t k = 0; k < n; ++k) received[k].resize(sizesIn[k]);
    }
    for (std::size_t k = 0; k < n; ++k) {
        MPI_Irecv(received[k].data(), count(received[k].size()), MPI_DOUBLE, peers[k], 2,
                  MPI_COMM_WORLD, &requests[k]);
        MPI_Isend(send[k].data(), count(send[k].size()), MPI_DOUBLE, peers[k], 2, MPI_COMM_WORLD,
                  &requests[n + k]);
    }
    MPI_Waitall(static_cast<int>(2 * n), requests.data(), MPI_STATUSES_IGNORE);
}

std::vector<double> Communicator::allGather(const std::vector<double>& values) const {
    if (!world_) return values;
    std::vector<int> sizes(static_cast<std::size_t>(size_)), offsets(sizes.size() + 1, 0);
    const int mine = count(values.size());
    MPI_Allgather(&mine, 1, MPI_INT, sizes.data(), 1, MPI_INT, MPI_COMM_WORLD);
    for (std::size_t r = 0; r < sizes.size(); ++r) offsets[r + 1] = offsets[r] + sizes[r];
    std::vector<double> all(static_cast<std::size_t>(offsets.back()));
    MPI_Allgatherv(values.data(), mine, MPI_DOUBLE, all.data(), sizes.data(), offsets.data(),
                   MPI_DOUBLE, MPI_COMM_WORLD);
    return all;
}

std::vector<std::int64_t> Communicator::allGather(const std::vector<std::int64_t>& values) const {
    if (!world_) return values;
    std::vector<int> sizes(static_cast<std::size_t>(size_)), offsets(sizes.size() + 1, 0);
    const int mine = count(values.size());
    MPI_Allgather(&mine, 1, MPI_INT, sizes.data(), 1, MPI_INT, MPI_COMM_WORLD);
    for (std::size_t r = 0; r < sizes.size(); ++r) offsets[r + 1] = offsets[r] + sizes[r];
    std::vector<std::int64_t> all(static_cast<std::size_t>(offsets.back()));
    MPI_Allgatherv(values.data(), mine, MPI_INT64_T, all.data(), sizes.data(), offsets.data(),
                   MPI_INT64_T, MPI_COMM_WORLD);
    return all;
}

std::optional<std::string> Communicator::firstError(const std::optional<std::string>& mine) const {
    if (!world_) return mine;
    int first = mine ? rank_ : size_;
    MPI_Allreduce(MPI_IN_PLACE, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    if (first == size_) return std::nullopt;
    std::string message = first == rank_ ? *mine : std::string();
    std::uint64_t length = message.size();
    MPI_Bcast(&length, 1, MPI_UINT64_T, first, MPI_COMM_WORLD);
    message.resize(length);
    MPI_Bcast(message.data(), count(length), MPI_CHAR, first, MPI_COMM_WORLD);
    return message;
}

#else // one process

MpiSession::MpiSession(int&, char**&, bool) {}
MpiSession::~MpiSession() = default;
bool MpiSession::available() {
    return false;
}
void MpiSession::abort(int) {}
Communicator Communicator::world() {
    return {};
}
void Communicator::sum(std::span<std::int64_t>) const {}
void Communicator::sum(std::span<double>) const {}
void Communicator::max(std::span<double>) const {}
void Communicator::min(std::span<double>) const {}
void Communicator::bitOr(std::span<std::uint64_t>) const {}
void Communicator::barrier() const {}
void Communicator::exchange(const std::vector<int>& peers, const std::vector<std::vector<double>>&,
                            std::vector<std::vector<double>>& received, bool) const {
    received.resize(peers.size());
}
std::vector<double> Communicator::allGather(const std::vector<double>& values) const {
    return values;
}
std::vector<std::int64_t> Communicator::allGather(const std::vector<std::int64_t>& values) const {
    return values;
}
std::optional<std::string> Communicator::firstError(const std::optional<std::string>& mine) const {
    return mine;
}

#endif

std::int64_t Communicator::sum(std::int64_t value) const {
    sum(std::span<std::int64_t>(&value, 1));
    return value;
}
double Communicator::sum(double value) const {
    sum(std::span<double>(&value, 1));
    return value;
}
double Communicator::max(double value) const {
    max(std::span<double>(&value, 1));
    return value;
}

} // namespace sph
