#include "neighbors/ClusterPairs.hpp"

#include <algorithm>
#include <bit>
#include <omp.h>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace sph {

namespace {
template <class... Vectors> void growTo(std::size_t n, Vectors&... v) {
    ((v.size() < n ? v.resize(n) : void()), ...);
}
} // namespace

int teamSize() {
    return omp_get_num_threads();
}

double wallTime() {
    return omp_get_wtime();
}

void ClusterPairs::timed(Scratch& s, const std::uint32_t* start, std::uint32_t b, std::uint32_t e,
                         double seconds) const {
    std::uint64_t work = 0; // as measured in this sweep: the cells with query particles
    for (std::uint32_t c = b; c < e; ++c)
        if (start[c + 1] > start[c]) work += work_[c];
    // Too short a range to time (a small case, a thread with no cells): keep what was known.
    if (work < 4096 || !(seconds > 0.0)) return;
    const double now = static_cast<double>(work) / seconds;
    // A running mean over some four sweeps: a thread that was preempted once (a few
    // milliseconds of a sweep) moves its share a quarter of the way, not all of it.
    s.speed = s.speed > 0.0 ? 0.75 * s.speed + 0.25 * now : now;
}

void ClusterPairs::prepare() {
#pragma omp single
    {
        const auto n = static_cast<std::size_t>(omp_get_num_threads());
        if (scratch_.size() < n) scratch_.resize(n);
    } // the barrier: every thread sees its buffers
}

void ClusterPairs::share(const CellList& query, const std::vector<const CellList*>& targets) {
#pragma omp single
    {
        const auto nThreads = static_cast<std::size_t>(omp_get_num_threads());
        const std::size_t nCells = query.size() == 0 ? 0 : query.grid().nCells();
        const std::uint32_t* start = query.cellStart();
        auto it = std::find_if(measured_.begin(), measured_.end(),
                               [&](const Measured& m) { return m.query == &query; });
        if (it == measured_.end()) it = measured_.insert(measured_.end(), Measured{&query, {}});
        std::vector<std::uint32_t>& work = it->work;
        if (work.size() != nCells) {
            // No sweep yet on this grid: the candidates of the row through each cell (the
            // cell and its two neighbours along x, one range) stand for its stencil's.
            work.assign(nCells, 0);
            for (std::size_t c = 0; c < nCells; ++c) {
                const std::uint32_t n = start[c + 1] - start[c];
                if (n == 0) continue;
                std::uint64_t row = 1;
                const std::size_t c0 = c == 0 ? 0 : c - 1, c1 = std::min(nCells, c + 2);
                for (const CellList* t : targets)
                    if (t->size() > 0) row += t->cellStart()[c1] - t->cellStart()[c0];
                work[c] = static_cast<std::uint32_t>(((n + laneCount - 1) / laneCount) * row);
            }
        }
        work_ = work.data();
        cumulative_.resize(nCells + 1);
        cumulative_[0] = 0;
        for (std::size_t c = 0; c < nCells; ++c)
            cumulative_[c + 1] = cumulative_[c] + (start[c + 1] > start[c] ? work[c] + 1u : 0u);
        const std::uint64_t total = cumulative_[nCells];
        // Each thread's share of the work, in proportion to its speed; equal shares until every
        // thread has been timed. No share below a quarter of an equal one, so that one bad
        // measurement cannot leave a thread idle.
        share_.resize(nThreads);
        const double equal = 1.0 / static_cast<double>(nThreads);
        double speeds = 0.0, shares = 0.0;
        bool timedAll = true;
        for (std::size_t t = 0; t < nThreads; ++t) {
            timedAll = timedAll && scratch_[t].speed > 0.0;
            speeds += scratch_[t].speed;
        }
        for (std::size_t t = 0; t < nThreads; ++t)
            shares += share_[t] =
                timedAll ? std::max(0.25 * equal, scratch_[t].speed / speeds) : equal;
        rangeBegin_.resize(nThreads + 1);
        double before = 0.0; // the work of the threads before t, a fraction of the total
        for (std::size_t t = 0; t < nThreads; ++t) {
            const auto goal = static_cast<std::uint64_t>(static_cast<double>(total) * before);
            rangeBegin_[t] = static_cast<std::uint32_t>(
                std::lower_bound(cumulative_.begin(), cumulative_.end(), std::min(goal, total)) -
                cumulative_.begin());
            before += share_[t] / shares;
        }
        rangeBegin_[nThreads] = static_cast<std::uint32_t>(nCells);
    } // the barrier: every thread sees the ranges
}

void ClusterPairs::Scratch::gather(const std::vector<const CellList*>& targets,
                                   const CellGrid& grid, const std::array<std::int64_t, 3>& c,
                                   std::int64_t reach) {
    corner = grid.cornerOf(c);
    targetBegin.clear();
    std::size_t total = 0;
    for (const CellList* t : targets) {
        targetBegin.push_back(static_cast<std::uint32_t>(total));
        total += t->countAround(c, reach);
    }
    targetBegin.push_back(static_cast<std::uint32_t>(total));
    // Sixteen to spare: keepNear reads whole vectors. Grown, never shrunk (resizing back up
    // would fill with zeros every time).
    growTo(total + laneCount, x, y, z);
    growTo(total + laneCount, j);
    std::size_t m = 0;
    for (const CellList* t : targets)
        t->forEachAround(c, reach, [&](const CellList::Binned& p) {
            x[m] = static_cast<float>(p.x - corner[0]);
            y[m] = static_cast<float>(p.y - corner[1]);
            z[m] = static_cast<float>(p.z - corner[2]);
            j[m++] = p.index;
        });
}

void ClusterPairs::Scratch::keepNear(PairCluster& cluster, std::size_t nTargets, float radius) {
    float lo[3], hi[3];
    const FloatLanes* axes[3] = {&cluster.x, &cluster.y, &cluster.z};
    for (int a = 0; a < 3; ++a) {
        lo[a] = hi[a] = (*axes[a])[0];
        for (int l = 1; l < laneCount; ++l) {
            lo[a] = std::min(lo[a], (*axes[a])[l]);
            hi[a] = std::max(hi[a], (*axes[a])[l]);
        }
    }
    const float r2 = radius * radius;
    const std::size_t total = targetBegin[nTargets];
    growTo(total + laneCount, kx, ky, kz);
    growTo(total + laneCount, kj);
    growTo(nTargets + 1, kBegin);
    std::uint32_t used = 0;
    for (std::size_t t = 0; t < nTargets; ++t) {
        kBegin[t] = used;
        const std::uint32_t b = targetBegin[t], e = targetBegin[t + 1];
#if defined(__AVX512F__)
        const FloatLanes lx = lo[0], ly = lo[1], lz = lo[2], hx = hi[0], hy = hi[1], hz = hi[2];
        const FloatLanes zero = 0.0f;
        auto load = [](const float* p) {
            return FloatLanes(std::bit_cast<FloatLanes::Vector>(_mm512_loadu_ps(p)));
        };
        for (std::uint32_t k = b; k < e; k += laneCount) {
            const __mmask16 valid =
                e - k >= 16 ? __mmask16(0xffff) : static_cast<__mmask16>((1u << (e - k)) - 1u);
            const FloatLanes X = load(x.data() + k), Y = load(y.data() + k), Z = load(z.data() + k);
            // The distance from the box, axis by axis: max(0, lo - x, x - hi).
            const FloatLanes ax = maxOf(zero, maxOf(lx - X, X - hx));
            const FloatLanes ay = maxOf(zero, maxOf(ly - Y, Y - hy));
            const FloatLanes az = maxOf(zero, maxOf(lz - Z, Z - hz));
            const FloatLanes d2 = ax * ax + ay * ay + az * az;
            const __mmask16 keep = _mm512_mask_cmp_ps_mask(valid, std::bit_cast<__m512>(d2.v),
                                                           _mm512_set1_ps(r2), _CMP_LT_OQ);
            _mm512_storeu_ps(kx.data() + used,
                             _mm512_maskz_compress_ps(keep, std::bit_cast<__m512>(X.v)));
            _mm512_storeu_ps(ky.data() + used,
                             _mm512_maskz_compress_ps(keep, std::bit_cast<__m512>(Y.v)));
            _mm512_storeu_ps(kz.data() + used,
                             _mm512_maskz_compress_ps(keep, std::bit_cast<__m512>(Z.v)));
            _mm512_storeu_si512(kj.data() + used, _mm512_maskz_compress_epi32(
                                                      keep, _mm512_loadu_si512(j.data() + k)));
            used += static_cast<std::uint32_t>(__builtin_popcount(keep));
        }
#else
        for (std::uint32_t k = b; k < e; ++k) {
            const float ax = std::max({0.0f, lo[0] - x[k], x[k] - hi[0]});
            const float ay = std::max({0.0f, lo[1] - y[k], y[k] - hi[1]});
            const float az = std::max({0.0f, lo[2] - z[k], z[k] - hi[2]});
            kx[used] = x[k];
            ky[used] = y[k];
            kz[used] = z[k];
            kj[used] = j[k];
            used += ax * ax + ay * ay + az * az < r2 ? 1u : 0u;
        }
#endif
    }
    kBegin[nTargets] = used;
    cluster.cx = kx.data();
    cluster.cy = ky.data();
    cluster.cz = kz.data();
    cluster.cj = kj.data();
    cluster.begin = kBegin.data();
}

} // namespace sph
