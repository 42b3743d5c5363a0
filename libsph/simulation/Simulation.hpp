#pragma once
// A WCSPH simulation: the particle sets of a case, their cell lists, the chosen models, and one
// evaluation and one step of the equations. The time loop (time control, writing, the log) is
// in TimeLoop.hpp.

#include "case/CaseConfig.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "kernels/Kernels.hpp"
#include "neighbors/CellGrid.hpp"
#include "neighbors/CellList.hpp"
#include "neighbors/NeighbourList.hpp"
#include "physics/EquationOfState.hpp"
#include "physics/Interaction.hpp"
#include "physics/Viscosity.hpp"
#include "time/Integrator.hpp"
#include "time/TimeStep.hpp"

#include <memory>
#include <vector>

namespace sph {

struct FluidStatistics {
    std::size_t nParticles = 0;
    double vMax = 0.0;        ///< max |v| [m/s]
    double aMax = 0.0;        ///< max |a| [m/s^2]
    double compression = 0.0; ///< max (rho/rho0 - 1), the compressibility error
    double deficit = 0.0;     ///< max (1 - rho/rho0): free-surface particles lack neighbours
    bool finite = true;       ///< false when a position, velocity or density is NaN or infinite
    std::int64_t badId = -1;  ///< the first particle found not finite
    Vec3 badPosition = Vec3::Zero();
};

/// Wall-clock seconds spent in each phase of the evaluations and steps so far.
struct PhaseTimes {
    double neighbourSearch = 0.0; ///< binning by cell, reordering, neighbour lists
    double density = 0.0;         ///< density summation and the equation of state
    double walls = 0.0;           ///< wall pressure extrapolation
    double forces = 0.0;          ///< pressure, viscous and gravity accelerations
    double integration = 0.0;     ///< kicks and drifts (and moving walls)
};

class Simulation {
public:
    /// Particle sets are made from the case's specifications (ids numbered in set order).
    explicit Simulation(const CaseConfig& config);

    const CaseConfig& config() const { return config_; }
    /// The sets, to change them (a restart reads particles back): the next evaluation then
    /// searches and sums everything afresh.
    std::vector<ParticleSet>& sets() {
        stale_ = true;
        return sets_;
    }
    const std::vector<ParticleSet>& sets() const { return sets_; }
    std::size_t count(ParticleKind kind) const;

    /// Density, pressure, walls and accelerations at the current state (the integrator's
    /// evaluation); the first three are reused when updateFields already made them.
    void evaluate();
    /// Density, pressure and walls only, so written fields match the written positions.
    void updateFields();

    /// Every this many neighbour searches, the moving sets are reordered in memory by cell, so
    /// that neighbours stay close in memory; the sums do not depend on it (CellList.hpp).
    static constexpr int sortInterval = 16;

    /// The simulated time of the current state.
    double time() const { return time_; }
    /// Set the time of the current state (the start or restart time); moving walls follow.
    void setTime(double t);

    /// Make the accelerations at the current state known (call before stableDeltaT and step).
    void prepareStep();
    /// The three bounds on the time step at the current state.
    TimeStepBounds stableDeltaT(double maxCo) const;
    /// Advance the fluid by dt.
    void step(double dt);
    /// Remove fluid particles outside the domain box; returns how many, and the last one's id
    /// and position in `lastId`, `lastPosition`.
    std::size_t removeEscaped(std::int64_t* lastId = nullptr, Vec3* lastPosition = nullptr);
    /// Particles were replaced (restart): forget the integrator's stored accelerations.
    void resetIntegrator() { integrator_->reset(); }

    FluidStatistics statistics() const;
    const PhaseTimes& phaseTimes() const { return times_; }
    /// Mean number of neighbours (within the support, any set, itself included) of a fluid
    /// particle, from the last neighbour search.
    double meanNeighbourCount() const;
    /// What function objects read: the sets and their current cell lists (call updateFields
    /// first, so the fields and the cells match the positions).
    FieldView fieldView(std::size_t removedParticles) const;
    const EquationOfState& eos() const { return eos_; }
    const Vec3& domainMin() const { return domainMin_; }
    /// The cells of the last neighbour search.
    const CellGrid& grid() const { return grid_; }
    const Vec3& domainMax() const { return domainMax_; }

private:
    /// d rho/dt by continuity at the current positions and velocities, with the neighbour
    /// lists of the last evaluation (the positions have not moved since); nothing with
    /// density summation.
    void densityRates();
    /// The hydrostatic pressure below the set's free surface and the matching density.
    void startHydrostatic(ParticleSet& fluid, double spacing) const;
    void searchNeighbours();
    /// Make the grid cover every particle (kept while it does, so static walls stay binned).
    void updateGrid();
    /// A wall set that never moves: binned and sorted once per grid.
    bool isStatic(std::size_t set) const { return sets_[set].isWall() && !motionOfSet_[set]; }
    /// Put every moving wall where its motion has it at time t, with its velocity and
    /// acceleration.
    void moveWalls(double t);
    void collectInteractions(std::size_t query, std::vector<Interaction>& with) const;

    CaseConfig config_;
    int dim_;
    double h_;
    Kernel kernel_;
    EquationOfState eos_;
    ViscosityModel viscosity_;
    std::unique_ptr<Integrator> integrator_;
    std::vector<ParticleSet> sets_;
    CellGrid grid_;
    bool gridClipped_ = false;        // the grid covers the bulk, not every particle
    std::vector<double> coordinates_; // scratch for the bulk's quantiles
    int gridVersion_ = 0;
    std::vector<int> cellsVersion_;                 // per set: the grid version it is binned on
    std::vector<CellList> cells_;                   // one per set
    std::vector<std::vector<std::size_t>> targets_; // [query]: the sets it sees
    std::vector<std::vector<const CellList*>> targetCells_; // [query]: their cell lists
    std::vector<NeighbourLists> lists_;                     // [query]
    int searchesSinceSort_ = 0;
    bool stale_ = true;                     // the sets were changed from outside: rebin everything
    bool fieldsCurrent_ = false;            // density, pressure and walls match the positions
    std::vector<WallCondition> conditions_; // per set (walls only)
    // What each set sees of the others, remade after every search; kept so that the time loop
    // reuses their storage instead of allocating.
    std::vector<std::vector<Interaction>> interactions_;
    std::vector<ParticleSet*> fluids_;
    struct MovingWall {
        std::size_t set;
        RigidMotion motion;
        std::int64_t firstId; // the set's ids are firstId, firstId + 1, ...
        std::vector<Vec3> x0; // positions at t = 0, by id - firstId
    };
    std::vector<MovingWall> movingWalls_;
    std::vector<const RigidMotion*> motionOfSet_; // per set, for function objects' frames
    double time_ = 0.0;
    PhaseTimes times_;
    Vec3 domainMin_, domainMax_;
    std::vector<char> escaped_;
};

} // namespace sph
