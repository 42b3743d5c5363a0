#pragma once
// sets: the fields along lines of evenly spaced points, as OpenFOAM's `sets` function object
// (type lineUniform) with its raw .xy format. Each point reads what a probe there would
// (Probes.hpp: sampleAt); a point with no fluid within the support radius reads nan, so that
// every file of a line has one row per point. Every sample writes, whole (AtomicFile),
// postProcessing/<name>/<time>/<line>_<scalar fields joined by _>.xy and <line>_U.xy: '#'
// header lines, then a row per point, the axis coordinate(s) first. In parallel each point is
// read by the process whose subdomain holds it, and the master writes.

#include "functionObjects/FunctionObject.hpp"

namespace sph {

class Sets : public FunctionObject {
public:
    /// `dir` is postProcessing/<name>/<startTime>; each sample writes beside it, into
    /// postProcessing/<name>/<its own time>/.
    Sets(const FunctionObjectConfig& config, const std::filesystem::path& dir, std::ostream& log,
         const Communicator& comm = Communicator{});
    void sample(double time, const FieldView& fields) override;

    /// The points of a line: start + (end - start) i / (nPoints - 1), i = 0 .. nPoints - 1.
    static std::vector<Vec3> points(const SetsConfig::Line& line);

private:
    SetsConfig sets_;
    std::filesystem::path root_; // postProcessing/<name>
    std::vector<std::string> scalars_, vectors_;
    std::vector<char> warned_; // per line: the log said it was dry
    std::string lastName_;     // the time directory of the last sample
    double lastTime_ = 0.0;
    bool warnedName_ = false;
};

} // namespace sph
