#include "functionObjects/SurfaceElevation.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace sph {

SurfaceElevation::SurfaceElevation(const FunctionObjectConfig& config,
                                   const std::filesystem::path& dir, std::ostream& log)
    : FunctionObject(config, dir, log), gauges_(std::get<SurfaceElevationConfig>(config.settings)) {
    std::vector<std::string> header;
    for (std::size_t i = 0; i < gauges_.locations.size(); ++i) {
        const Vec3& x = gauges_.locations[i];
        std::ostringstream s;
        s << "Gauge " << i << " (" << x.x() << " " << x.y() << " " << x.z() << ")";
        header.push_back(s.str());
    }
    std::ostringstream columns;
    columns << std::setw(14) << "Gauge";
    for (std::size_t i = 0; i < gauges_.locations.size(); ++i) columns << std::setw(16) << i;
    header.push_back(columns.str());
    header.push_back(std::string(13, ' ') + "Time   (height above the gauge location, m)");
    file_ = &open("height", header);
}

double SurfaceElevation::height(const FieldView& f, const Vec3& location, const Vec3& up) {
    // The top of the search: the highest fluid particle, plus the support radius.
    double top = -std::numeric_limits<double>::infinity();
    for (const ParticleSet& s : f.sets) {
        if (s.isWall()) continue;
        for (std::size_t j = 0; j < s.size(); ++j) top = std::max(top, s.position(j).dot(up));
    }
    const double base = location.dot(up);
    top += f.supportRadius;
    if (!(top > base)) return 0.0;
    const double ds = 0.25 * f.spacing;
    auto fraction = [&](double elevation) {
        double c = 0.0;
        interpolate(f, location + (elevation - base) * up, c, 0.0,
                    [](const ParticleSet&, std::uint32_t) { return 0.0; });
        return c;
    };
    double above = top, cAbove = fraction(above);
    for (double e = top - ds; e >= base; e -= ds) {
        const double c = fraction(e);
        if (c >= 0.5) // between e and above: interpolate to c = 1/2
            return e + (c - 0.5) / (c - cAbove) * (above - e) - base;
        above = e;
        cAbove = c;
    }
    return 0.0;
}

void SurfaceElevation::sample(double time, const FieldView& f) {
    *file_ << std::setw(16) << time;
    for (const Vec3& x0 : gauges_.locations) {
        Vec3 up = -f.g.normalized();
        const Vec3 x = f.inFrame(gauges_.frame, x0, &up);
        *file_ << std::setw(16) << height(f, x, up);
    }
    *file_ << "\n";
    file_->flush();
}

} // namespace sph
