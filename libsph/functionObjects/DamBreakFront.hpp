#pragma once
// damBreakFront: the surge front of a dam break and the height of the column on the wall
// behind it, as Martin & Moyce measured them. With o the corner of the floor and that wall,
// d the surge direction and up = -g/|g|:
//   front  = max over fluid within 2 dp of the floor of (x - o).d, plus dp/2
//   height = max over fluid within 2 dp of the wall of (x - o).up, plus dp/2
// (a particle's centre lies dp/2 inside the water's edge). File "front": Time front height.

#include "functionObjects/FunctionObject.hpp"

namespace sph {

class DamBreakFront : public FunctionObject {
public:
    DamBreakFront(const FunctionObjectConfig& config, const std::filesystem::path& dir,
                  std::ostream& log, const Communicator& comm = Communicator{});
    void sample(double time, const FieldView& fields) override;

    struct Result {
        double front, height;
    };
    /// Over every process's owned particles, on every process (collective).
    static Result measure(const FieldView& fields, const DamBreakFrontConfig& config);

private:
    DamBreakFrontConfig settings_;
    std::ostream* file_;
};

} // namespace sph
