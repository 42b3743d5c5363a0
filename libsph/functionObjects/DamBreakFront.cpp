#include "functionObjects/DamBreakFront.hpp"

#include <algorithm>
#include <array>
#include <iomanip>
#include <sstream>

namespace sph {

DamBreakFront::DamBreakFront(const FunctionObjectConfig& config, const std::filesystem::path& dir,
                             std::ostream& log, const Communicator& comm)
    : FunctionObject(config, dir, log, comm),
      settings_(std::get<DamBreakFrontConfig>(config.settings)) {
    const Vec3 &o = settings_.origin, &d = settings_.direction;
    std::ostringstream s;
    s << "origin (" << o.x() << " " << o.y() << " " << o.z() << ") direction (" << d.x() << " "
      << d.y() << " " << d.z() << ")";
    file_ = &open("front", {s.str(), "front: surge front from the origin along the direction [m]",
                            "height: column height on the wall at the origin [m]",
                            std::string(13, ' ') + "Time           front          height"});
}

DamBreakFront::Result DamBreakFront::measure(const FieldView& f, const DamBreakFrontConfig& c) {
    const Vec3 up = -f.g.normalized();
    const Vec3 dir = c.direction.normalized();
    const double dp = f.spacing;
    Result r{0.0, 0.0};
    for (const ParticleSet& s : f.sets) {
        if (s.isWall()) continue;
        for (std::size_t j = 0; j < s.owned(); ++j) {
            const Vec3 x = s.position(j) - c.origin;
            const double along = x.dot(dir), elevation = x.dot(up);
            if (elevation < 2.0 * dp) r.front = std::max(r.front, along + 0.5 * dp);
            if (along < 2.0 * dp) r.height = std::max(r.height, elevation + 0.5 * dp);
        }
    }
    // The largest over the processes: exactly the serial one.
    std::array<double, 2> extent{r.front, r.height};
    f.comm.max(extent);
    return {extent[0], extent[1]};
}

void DamBreakFront::sample(double time, const FieldView& f) {
    const Result r = measure(f, settings_);
    *file_ << std::setw(16) << time << std::setw(16) << r.front << std::setw(16) << r.height
           << "\n";
    file_->flush();
}

} // namespace sph
