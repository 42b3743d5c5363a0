#pragma once
// Test helper: step a Simulation in memory without output, with the solver's own choice of the
// time step (sph::nextDeltaT, as TimeLoop takes it), landing on each time it is asked to reach
// as the solver lands on a write time with writeControl adjustableRunTime.

#include "simulation/Simulation.hpp"
#include "time/TimeStep.hpp"

#include <functional>

namespace sph::test {

class Stepper {
public:
    /// The first step grows from controlDict's deltaT, as a run's does.
    explicit Stepper(Simulation& sim) : sim_(sim), previous_(sim.config().control.deltaT) {}

    /// Step to `endTime`; `observe(time)` after each step. Returns the time reached.
    double advanceTo(double endTime, const std::function<void(double)>& observe = {}) {
        const ControlDict& c = sim_.config().control;
        while (sim_.time() < endTime - 1e-12) {
            sim_.prepareStep();
            const double stable = c.adjustTimeStep ? sim_.stableDeltaT(c.maxCo).min() : 0.0;
            const double dt = nextDeltaT({c.adjustTimeStep, c.deltaT, c.maxDeltaT}, stable,
                                         previous_, sim_.time(), endTime, endTime);
            sim_.step(dt);
            previous_ = dt;
            if (observe) observe(sim_.time());
        }
        return sim_.time();
    }

private:
    Simulation& sim_;
    double previous_;
};

} // namespace sph::test
