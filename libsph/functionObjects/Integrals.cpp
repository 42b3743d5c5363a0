#include "functionObjects/Integrals.hpp"

#include <array>
#include <cstdint>
#include <iomanip>

namespace sph {

Integrals::Integrals(const FunctionObjectConfig& config, const std::filesystem::path& dir,
                     std::ostream& log, const Communicator& comm)
    : FunctionObject(config, dir, log, comm) {
    file_ = &open("integrals",
                  {"mass [kg], kineticEnergy [J], potentialEnergy [J] (zero at the "
                   "origin), particles, removed (left the domain, so far)",
                   std::string(13, ' ') + "Time            mass   kineticEnergy potentialEnergy"
                                          "       particles         removed"});
}

Integrals::Result Integrals::measure(const FieldView& f) {
    // Each process's owned particles (the ghosts are others' owned ones), then the sums over
    // the processes: the serial sums but for round-off.
    Result r;
    for (const ParticleSet& s : f.sets) {
        if (s.isWall()) continue;
        r.particles += s.owned();
        for (std::size_t j = 0; j < s.owned(); ++j) {
            const double m = s.mass[j];
            r.mass += m;
            r.kineticEnergy += 0.5 * m * s.velocity(j).squaredNorm();
            r.potentialEnergy -= m * f.g.dot(s.position(j));
        }
    }
    std::array<double, 3> sums{r.mass, r.kineticEnergy, r.potentialEnergy};
    f.comm.sum(sums);
    r.mass = sums[0];
    r.kineticEnergy = sums[1];
    r.potentialEnergy = sums[2];
    r.particles = static_cast<std::size_t>(f.comm.sum(static_cast<std::int64_t>(r.particles)));
    return r;
}

void Integrals::sample(double time, const FieldView& f) {
    const Result r = measure(f);
    *file_ << std::setw(16) << time << std::setw(16) << r.mass << std::setw(16) << r.kineticEnergy
           << std::setw(16) << r.potentialEnergy << std::setw(16) << r.particles << std::setw(16)
           << f.removedParticles << "\n";
    file_->flush();
}

} // namespace sph
