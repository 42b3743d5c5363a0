#include "functionObjects/Probes.hpp"

#include <iomanip>
#include <limits>
#include <sstream>

namespace sph {

namespace {
std::string point(const Vec3& x) {
    std::ostringstream s;
    s << "(" << x.x() << " " << x.y() << " " << x.z() << ")";
    return s.str();
}
} // namespace

Probes::Probes(const FunctionObjectConfig& config, const std::filesystem::path& dir,
               std::ostream& log)
    : FunctionObject(config, dir, log), probes_(std::get<ProbesConfig>(config.settings)),
      warned_(probes_.locations.size(), 0) {
    std::vector<std::string> header;
    for (std::size_t i = 0; i < probes_.locations.size(); ++i)
        header.push_back("Probe " + std::to_string(i) + " " + point(probes_.locations[i]));
    std::ostringstream columns;
    columns << std::setw(14) << "Probe";
    for (std::size_t i = 0; i < probes_.locations.size(); ++i) columns << std::setw(16) << i;
    header.push_back(columns.str());
    header.push_back(std::string(13, ' ') + "Time");
    for (const std::string& field : probes_.fields) files_.push_back(&open(field, header));
}

PointValues sampleAt(const FieldView& f, const Vec3& x) {
    double weight = 0.0;
    const Eigen::Vector2d state = interpolate(
        f, x, weight, Eigen::Vector2d::Zero().eval(),
        [](const ParticleSet& s, std::uint32_t j) { return Eigen::Vector2d(s.p[j], s.rho[j]); },
        Support::fluidAndWalls);
    const Vec3 U = interpolate(f, x, weight, Vec3::Zero().eval(),
                               [](const ParticleSet& s, std::uint32_t j) { return s.velocity(j); });
    if (weight > 0.0) return {state[0], state[1], U, false};
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, Vec3::Constant(nan), true};
}

void Probes::sample(double time, const FieldView& f) {
    for (std::ofstream* out : files_) *out << std::setw(16) << time;
    for (std::size_t i = 0; i < probes_.locations.size(); ++i) {
        const Vec3 x = f.inFrame(probes_.frame, probes_.locations[i]);
        const PointValues v = sampleAt(f, x);
        if (v.dry && !warned_[i]) {
            warned_[i] = 1;
            log() << "--> Warning: " << name() << ": probe " << i << " at " << point(x)
                  << " has no fluid within the support radius at time " << time
                  << "; it reads nan while it stays dry\n";
        }
        for (std::size_t k = 0; k < probes_.fields.size(); ++k) {
            std::ofstream& out = *files_[k];
            const std::string& field = probes_.fields[k];
            if (field == "U")
                out << "    (" << v.U.x() << " " << v.U.y() << " " << v.U.z() << ")";
            else
                out << std::setw(16) << v.scalar(field);
        }
    }
    for (std::ofstream* out : files_) {
        *out << "\n";
        out->flush();
    }
}

} // namespace sph
