#pragma once
// pressureSensors: the pressure a wall's transducers read. A probe reads the pressure at one
// point, and at an impact that is single-particle noisy; a transducer reads the mean over its
// face, and an experiment's curve is often also a mean over a few milliseconds (Kleefsman et
// al. 2005 compare such means). Each sensor is an area on a wall's face: a disc of a diameter
// or a square of a side (in 2D a segment of that length), its pressure the mean of the probe
// pressure (Probes.hpp: fluid and walls) at points spread evenly over it. With `timeFilter`,
// a second file holds each sensor's trailing mean over that window, integrated at every step
// (not only at the written samples), so that it filters the acoustic ringing instead of
// aliasing it.
//
// Files, OpenFOAM's column layout: p (the area means) and, with a filter, pFiltered.

#include "functionObjects/FunctionObject.hpp"

#include <cstdint>

namespace sph {

/// The mean of a signal over the trailing window [t - window, t], from samples at increasing
/// times, the signal taken as linear between them:
/// mean(t) = (1/window) * integral_{t - window}^{t} v dt
/// (over the time since the first sample while that is shorter than the window). The integral
/// is kept per bin of window/bins, so that its memory is fixed: a bin cut by the window's start
/// counts in proportion to its part inside. After 1e15 bins (a window of 5 ms: 2500 years)
/// it starts anew from the sample then, as from the first.
class TrailingMean {
public:
    explicit TrailingMean(double window, int bins = 64);
    /// The signal's value v at time t (t at least the last time given; a repeat is ignored).
    void add(double t, double v);
    /// The trailing mean at the last time given; nan before any sample, and nan when the
    /// window holds a nan.
    double mean() const;

private:
    std::int64_t binOf(double t) const;
    double& bin(std::int64_t b) { return sums_[static_cast<std::size_t>(b % slots())]; }
    double bin(std::int64_t b) const { return sums_[static_cast<std::size_t>(b % slots())]; }
    std::int64_t slots() const { return static_cast<std::int64_t>(sums_.size()); }

    double window_, width_;
    std::vector<double> sums_; // the integral of each bin, a ring of the bins in the window
    bool started_ = false;
    double first_ = 0.0, last_ = 0.0, lastValue_ = 0.0;
    std::int64_t lastBin_ = 0;
};

class PressureSensors : public FunctionObject {
public:
    PressureSensors(const FunctionObjectConfig& config, const std::filesystem::path& dir,
                    std::ostream& log, const Communicator& comm = Communicator{});
    /// With a time filter: the area means at every step, into the filters.
    void execute(double time, const FieldView& fields) override;
    void sample(double time, const FieldView& fields) override;

    /// The points a sensor's area is read at, in its own plane, with equal weights: the
    /// midpoints of an m x m grid of equal cells over the square (m x 1 along the segment in
    /// 2D), m = max(3, ceil(size / (dp / 2))), the disc keeping those inside it.
    static std::vector<Vec3> areaPoints(const PressureSensorsConfig::Sensor& sensor, double dp,
                                        int dimension);
    /// The trailing means' number of bins a window.
    static constexpr int filterBins = 64;

private:
    /// Every sensor's area mean now into means_ (a dry point counts as 0), and into the filters.
    void measure(double time, const FieldView& f);

    PressureSensorsConfig config_;
    std::vector<std::vector<Vec3>> points_; // per sensor, in its own (fixed) frame
    std::vector<Vec3> world_;               // every sensor's points, now (reused)
    std::vector<double> packed_;            // per point: its pressure (reused)
    std::vector<double> means_;
    std::vector<TrailingMean> filters_;
    double measuredAt_ = -1.0;
    bool measured_ = false;
    std::ostream* p_ = nullptr;
    std::ostream* filtered_ = nullptr;
};

} // namespace sph
