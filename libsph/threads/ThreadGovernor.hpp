#pragma once
// How many OpenMP threads the steps use, chosen by timing them. On a machine where other
// processes run, a step on as many threads as cores waits at every barrier for a thread that
// is not running: with one busy process beside it on two cores, a small 2D case ran 2.3 times
// slower on two threads than on one. So the run times a few steps on each candidate count
// (all threads, half of them, ... one), keeps the fastest for a while, and times them again,
// since the machine's load changes. The fields do not depend on the number of threads (every
// pair sum is in a fixed order), so the choice changes the speed and nothing else.
//
// The candidates go down from the threads OpenMP would use (OMP_NUM_THREADS, else every core);
// OMP_DYNAMIC=false fixes the count at that, as OpenMP users expect.

#include <chrono>
#include <cstddef>
#include <omp.h>
#include <vector>

namespace sph {

class ThreadGovernor {
public:
    /// Up to `maxThreads`; `adapt` false keeps maxThreads throughout.
    ThreadGovernor(int maxThreads, bool adapt);
    /// OMP_NUM_THREADS's threads (omp_get_max_threads), adapting unless OMP_DYNAMIC is false
    /// or `adapt` is (a parallel run: its processes wait for each other, so a process's step
    /// times are not its own).
    static ThreadGovernor fromEnvironment(bool adapt = true);

    /// Run one step, step(), on threads() threads, timed; returns what it returns.
    template <class Step> auto timed(Step&& step) {
        if (threads() != omp_get_max_threads()) omp_set_num_threads(threads());
        const auto start = std::chrono::steady_clock::now();
        auto result = step();
        stepped(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        return result;
    }

    /// The threads for the next step.
    int threads() const { return candidates_[current_]; }
    /// Account a step that took `seconds` on threads() threads.
    void stepped(double seconds);

    /// Steps timed on each candidate in a trial (after one step to settle), and steps held on
    /// the fastest before the next trial.
    static constexpr int trialSteps = 8;
    static constexpr int holdSteps = 500;

private:
    std::vector<int> candidates_; // maxThreads, maxThreads / 2, ..., 1
    std::vector<double> seconds_; // in this trial: each candidate's time over its steps
    std::size_t current_ = 0;
    int steps_ = 0; // steps on the current candidate (trial) or held
    bool trial_ = true;
};

} // namespace sph
