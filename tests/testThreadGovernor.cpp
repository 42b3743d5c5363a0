// The thread governor (threads/ThreadGovernor.hpp) keeps the count whose steps were fastest,
// times the counts again after holdSteps, and never adapts when told not to.

#include "threads/ThreadGovernor.hpp"

#include <gtest/gtest.h>

using namespace sph;

namespace {

/// Run `steps` steps through the governor, each taking secondsOn(threads); returns the
/// threads used for each.
template <class Seconds> std::vector<int> run(ThreadGovernor& g, int steps, Seconds secondsOn) {
    std::vector<int> used;
    for (int s = 0; s < steps; ++s) {
        used.push_back(g.threads());
        g.stepped(secondsOn(g.threads()));
    }
    return used;
}

constexpr int trial = ThreadGovernor::trialSteps + 1; // steps on each candidate in a trial

} // namespace

TEST(ThreadGovernor, KeepsAllThreadsOnAQuietMachine) {
    ThreadGovernor g(2, true);
    const auto used = run(g, 2 * trial + 100, [](int n) { return 1.0 / n; });
    EXPECT_EQ(used.front(), 2); // the trial starts on every thread,
    EXPECT_EQ(used[trial], 1);  // then times one,
    EXPECT_EQ(used.back(), 2);  // and keeps the faster
    EXPECT_EQ(g.threads(), 2);
}

TEST(ThreadGovernor, UsesFewerThreadsWhenTheyAreSlower) {
    // A busy machine: two threads slower than one.
    ThreadGovernor g(8, true);
    const auto used = run(g, 4 * trial + 10, [](int n) { return n == 2 ? 0.5 : 1.0; });
    EXPECT_EQ(used[0], 8);
    EXPECT_EQ(used[trial], 4);
    EXPECT_EQ(used[2 * trial], 2);
    EXPECT_EQ(used[3 * trial], 1);
    EXPECT_EQ(used.back(), 2);
}

TEST(ThreadGovernor, TimesTheCountsAgainAfterHoldingTheFastest) {
    ThreadGovernor g(2, true);
    bool busy = true; // one thread faster at first, then two
    const auto seconds = [&](int n) { return busy ? (n == 1 ? 1.0 : 3.0) : 1.0 / n; };
    run(g, 2 * trial, seconds);
    EXPECT_EQ(g.threads(), 1);
    busy = false;
    run(g, ThreadGovernor::holdSteps + 2 * trial, seconds);
    EXPECT_EQ(g.threads(), 2);
}

TEST(ThreadGovernor, TheFirstStepOnACountIsNotTimed) {
    // A slow first step after a switch (caches, thread start-up) does not decide.
    ThreadGovernor g(2, true);
    int onOne = 0;
    run(g, 2 * trial, [&](int n) { return n == 2 ? 1.0 : (onOne++ == 0 ? 100.0 : 0.9); });
    EXPECT_EQ(g.threads(), 1);
}

TEST(ThreadGovernor, FixedWhenNotAdapting) {
    ThreadGovernor g(4, false); // OMP_DYNAMIC=false
    const auto used = run(g, 3 * trial, [](int n) { return static_cast<double>(n); });
    for (int n : used) EXPECT_EQ(n, 4);
    ThreadGovernor one(1, true);
    EXPECT_EQ(run(one, 5, [](int) { return 1.0; }), std::vector<int>(5, 1));
}
