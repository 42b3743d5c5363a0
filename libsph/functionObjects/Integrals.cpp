#include "functionObjects/Integrals.hpp"

#include <iomanip>

namespace sph {

Integrals::Integrals(const FunctionObjectConfig& config, const std::filesystem::path& dir,
                     std::ostream& log)
    : FunctionObject(config, dir, log) {
    file_ = &open("integrals",
                  {"mass [kg], kineticEnergy [J], potentialEnergy [J] (zero at the "
                   "origin), particles, removed (left the domain, so far)",
                   std::string(13, ' ') + "Time            mass   kineticEnergy potentialEnergy"
                                          "       particles         removed"});
}

Integrals::Result Integrals::measure(const FieldView& f) {
    Result r;
    for (const ParticleSet& s : f.sets) {
        if (s.isWall()) continue;
        r.particles += s.size();
        for (std::size_t j = 0; j < s.size(); ++j) {
            const double m = s.mass[j];
            r.mass += m;
            r.kineticEnergy += 0.5 * m * s.velocity(j).squaredNorm();
            r.potentialEnergy -= m * f.g.dot(s.position(j));
        }
    }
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
