#include "threads/ThreadGovernor.hpp"

#include <cstdlib>
#include <cstring>

namespace sph {

ThreadGovernor::ThreadGovernor(int maxThreads, bool adapt) {
    candidates_.push_back(maxThreads > 1 ? maxThreads : 1);
    if (adapt)
        for (int n = candidates_.back() / 2; n >= 1; n /= 2) candidates_.push_back(n);
    seconds_.assign(candidates_.size(), 0.0);
    trial_ = candidates_.size() > 1;
}

ThreadGovernor ThreadGovernor::fromEnvironment(bool adapt) {
    const char* dynamic = std::getenv("OMP_DYNAMIC");
    const bool fixed =
        dynamic && (std::strcmp(dynamic, "false") == 0 || std::strcmp(dynamic, "FALSE") == 0);
    return ThreadGovernor(omp_get_max_threads(), adapt && !fixed);
}

void ThreadGovernor::stepped(double seconds) {
    if (candidates_.size() == 1) return;
    ++steps_;
    if (!trial_) { // holding the fastest: time them all again after holdSteps
        if (steps_ >= holdSteps) {
            trial_ = true;
            steps_ = 0;
            current_ = 0;
            seconds_.assign(candidates_.size(), 0.0);
        }
        return;
    }
    if (steps_ > 1) seconds_[current_] += seconds; // the first step on a count settles it
    if (steps_ < trialSteps + 1) return;
    steps_ = 0;
    if (++current_ < candidates_.size()) return;
    // The trial is over: hold the fastest.
    current_ = 0;
    for (std::size_t k = 1; k < candidates_.size(); ++k)
        if (seconds_[k] < seconds_[current_]) current_ = k;
    trial_ = false;
}

} // namespace sph
