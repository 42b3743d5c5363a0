#pragma once
// Test helper: advance a Simulation in memory, as the solver's time loop does, without output.

#include "simulation/Simulation.hpp"

#include <algorithm>
#include <functional>

namespace sph::test {

/// Step from `time` to `endTime` with the adaptive time step; `observe(time)` after each step.
inline double advance(Simulation& sim, double time, double endTime,
                      const std::function<void(double)>& observe = {}) {
    const double maxCo = sim.config().control.maxCo;
    double dt = sim.config().control.deltaT;
    while (time < endTime - 1e-12) {
        sim.prepareStep();
        dt = std::min({sim.stableDeltaT(maxCo).min(), 1.2 * dt, endTime - time});
        sim.step(dt);
        time += dt;
        if (observe) observe(time);
    }
    return time;
}

} // namespace sph::test
