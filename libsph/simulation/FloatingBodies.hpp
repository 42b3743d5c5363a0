#pragma once
// The wall sets that move as rigid bodies driven by the fluid (a `rigidBody` motion in
// 0/particles.yaml): each body's loads from its wall particles, its step with the fluid's
// integrator, and its wall particles put where it is. Simulation::step calls them in order:
//   advance (the body to t_n+1 from its loads at t_n)  ->  place (its walls there)  ->  the
//   fluid's evaluation at t_n+1  ->  load (the loads at t_n+1)  ->  closingKick (leapfrog)
// The fluid's force on the body is the forces function object's (Forces::onParticle, pressure
// and viscous, summed over the body's particles in the order of their ids: the same bits
// whatever their order in memory, after a restart, or over several processes); so is the
// contact force of the other walls on it (motion/Contact.hpp), each particle's contacts with
// the walls' volumes (boundary/WallVolume.hpp, which every process holds whole).

#include "boundary/WallVolume.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "motion/RigidBody.hpp"
#include "particles/ParticleSet.hpp"
#include "time/Integrator.hpp"

#include <array>
#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace sph {

class FloatingBodies {
public:
    struct Body {
        std::string name; // the wall set's
        std::size_t set;
        RigidBody body;
        std::int64_t firstId; // the set's ids are firstId, firstId + 1, ...
        std::vector<Vec3> x0; // positions at t = 0, by id - firstId
    };

    void add(Body b) { bodies_.push_back(std::move(b)); }
    bool empty() const { return bodies_.empty(); }
    const std::vector<Body>& bodies() const { return bodies_; }
    /// The body of a set, or nullptr.
    const RigidBody* ofSet(std::size_t set) const;

    /// The bodies from t_n to t_n + dt as the fluid goes (its opening kick f1 and drift, or
    /// verlet's step with `span` and `euler`), from their loads at t_n.
    void advance(const Integrator& integrator, double dt, double span, bool euler);
    /// The closing kick f2 dt with the loads at t_n+1 (leapfrog).
    void closingKick(const Integrator& integrator, double dt);
    void startVerlet();
    /// Each body's owned wall particles where the body is: position, velocity, acceleration.
    void place(std::vector<ParticleSet>& sets) const;
    /// The loads at the current state (every process: collective): the fluid's, and the
    /// contacts' with the other walls' volumes (motion/Contact.hpp) at the step `dt` just taken.
    void load(const FieldView& fields, double dt, const NoPenetration& walls);

    /// The restart file of a time directory: each body's state, every number exact.
    static constexpr const char* fileName = "rigidBodies";
    std::string stateText(double time) const;
    /// Read back what stateText wrote; InputError naming `file` when a body is missing or a
    /// line is broken (and then no body's state changed).
    void restoreState(const std::filesystem::path& file);

    /// postProcessing/<body>/<time>/rigidBody.dat: its header, and a row at `time`.
    static void writeHeader(std::ostream& out, const Body& b);
    static void writeRow(std::ostream& out, const Body& b, double time);

private:
    static constexpr std::size_t loadRow = 14; // id; fluid F, M; contacts' sum delta f, M, delta
    std::vector<Body> bodies_;
    // load()'s storage, kept from step to step.
    std::vector<Vec3> centres_;
    std::vector<WallTouch> touches_;
    std::vector<std::array<double, 7>> contact_;
    std::vector<double> rows_;
    std::vector<std::array<double, loadRow - 1>> byId_;
};

} // namespace sph
