// Start-up plane Couette flow: fluid at rest between a fixed floor (y = 0) and a lid (y = H) that
// slides at U from t = 0 (a wall set with a velocity, no-slip), no gravity. Against the analytic
// solution of u_t = nu u_yy, u(0, t) = 0, u(H, t) = U, u(y, 0) = 0:
//   u(y, t) = U y/H + sum_n 2 U (-1)^n / (n pi) sin(n pi y/H) exp(-n^2 pi^2 nu t/H^2),
// sampled early (nu t/H^2 = 0.02: Stokes' first problem under the lid, u = U erfc((H - y) /
// (2 sqrt(nu t))) to 1e-6), while the profile develops (0.1) and near the steady linear profile
// (0.5), for each physical viscosity model at two resolutions.

#include "RunHelpers.hpp"
#include "case/CaseConfig.hpp"
#include "functionObjects/Forces.hpp"
#include "geometry/Shapes.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

using namespace sph;

namespace {

constexpr double H = 0.05;  // gap [m]
constexpr double L = 0.5;   // length of the fluid block [m], 10 H
constexpr double U = 1.0;   // lid velocity [m/s]
constexpr double nu = 0.01; // kinematic viscosity [m^2/s]: Re = U H / nu = 5

/// The analytic u(y, t), with viscosity `viscosity`.
double couette(double y, double t, double viscosity = nu) {
    double u = U * y / H;
    for (int n = 1; n <= 200; ++n) {
        const double k = n * std::numbers::pi / H;
        u += 2.0 * U * (n % 2 ? -1.0 : 1.0) / (n * std::numbers::pi) * std::sin(k * y) *
             std::exp(-k * k * viscosity * t);
    }
    return u;
}

/// The rms over the gap of the analytic profile's change when nu becomes nuEff, / U.
double lagOfViscosity(double nuEff, double t) {
    double sum = 0.0;
    const int n = 200;
    for (int k = 0; k < n; ++k) {
        const double y = (k + 0.5) * H / n, d = (couette(y, t, nuEff) - couette(y, t)) / U;
        sum += d * d;
    }
    return std::sqrt(sum / n);
}

// The fluid fills [0, L] x [0, H] (n particles across the gap); the floor and the lid, three
// layers each, reach past the fluid's ends by more than the fluid travels (about U t near the lid).
CaseConfig couetteCase(const std::string& model, int n) {
    CaseConfig c;
    const double dp = H / n;
    c.control.endTime = 0.5 * H * H / nu;
    c.control.deltaT = 1e-5;
    c.control.maxCo = 0.25;
    c.schemes.viscosity.model = model;
    c.particles.dimension = 2;
    c.particles.spacing = dp;
    c.particles.supportRadius = 3 * dp;
    c.physics.nu = nu;
    c.physics.eos.rho0 = 1000.0;
    c.physics.eos.stiffness = EquationOfState::stiffnessFor("tait", 1000.0, 20.0, 7.0); // c0 20 U
    c.physics.g = Vec3::Zero();
    ParticleSetSpec fluid;
    fluid.name = "fluid";
    fluid.positions = fillBox(Vec3(0, 0, 0), Vec3(L, H, 0), dp, 2);
    ParticleSetSpec floor;
    floor.name = "floor";
    floor.kind = ParticleKind::wall;
    floor.positions = boxWalls(Vec3(-0.1, 0, 0), Vec3(L + 0.1, H, 0), dp, 3,
                               {false, false, true, false, false, false}, 2);
    ParticleSetSpec lid;
    lid.name = "lid";
    lid.kind = ParticleKind::wall;
    lid.velocity = Vec3(U, 0, 0);
    lid.positions = boxWalls(Vec3(-0.1, 0, 0), Vec3(L + 0.25, H, 0), dp, 3,
                             {false, false, false, true, false, false}, 2);
    c.sets = {fluid, floor, lid};
    return c;
}

struct ProfileError {
    double rms = 0.0; // of u - u_exact over the sampled particles, / U
    double max = 0.0;
};

constexpr double sampleTimes[] = {0.02, 0.1, 0.5}; // nu t / H^2

/// Runs the case and returns the error of the velocity profile at each sample time, over the
/// particles that started within H of the middle of the block, 4 H from its free ends (which
/// travel with them in this one-dimensional flow). The ends are traction-free, so the flow near
/// them is not Couette's: there the fluid is stretched, and with the pressure clamped at zero it
/// tears; in a block 6 H long the torn region reached 2 H in from an end by nu t/H^2 = 0.4.
std::vector<ProfileError> profileErrors(const std::string& model, int n) {
    const CaseConfig config = couetteCase(model, n);
    std::vector<char> middle; // by id: the fluid set's ids are its positions' indices
    for (const Vec3& x : config.sets[0].positions) middle.push_back(std::abs(x.x() - 0.5 * L) < H);
    Simulation sim(config);
    test::Stepper stepper(sim);
    std::vector<ProfileError> errors;
    for (const double tau : sampleTimes) {
        const double t = stepper.advanceTo(tau * H * H / nu);
        const ParticleSet& f = sim.sets()[0];
        ProfileError e;
        std::size_t count = 0;
        for (std::size_t i = 0; i < f.size(); ++i) {
            if (!middle[f.id[i]]) continue;
            const double d = (f.vx[i] - couette(f.y[i], t)) / U;
            e.rms += d * d;
            e.max = std::max(e.max, std::abs(d));
            ++count;
        }
        e.rms = std::sqrt(e.rms / count);
        errors.push_back(e);
    }
    return errors;
}

/// A model, and its viscosity on the lattice: the discrete sum at h = 3 dp with eps2 = 0.01 h^2
/// gives nu_eff < nu, whatever dp (testViscosity.cpp:
/// ViscosityModels.EffectiveViscosityOfAShearProfileOnALattice).
struct Model {
    std::string name;
    double nuEffOverNu;
};

void PrintTo(const Model& m, std::ostream* os) {
    *os << m.name;
}

class StartUpCouette : public ::testing::TestWithParam<Model> {};

} // namespace

TEST_P(StartUpCouette, ProfileAgainstAnalyticAtTwoResolutions) {
    const Model model = GetParam();
    const int coarse = 10, fine = 20; // particles across the gap
    const std::vector<ProfileError> a = profileErrors(model.name, coarse);
    const std::vector<ProfileError> b = profileErrors(model.name, fine);
    for (std::size_t k = 0; k < a.size(); ++k) {
        const double t = sampleTimes[k] * H * H / nu;
        // The error converges to the lag of the lattice's nu_eff (rms 0.5 to 0.7 % of U for
        // morris, 1.1 to 1.6 % for laplacian while the profile develops). Beyond that, 0.5 % of
        // U at H/dp = 20: Adami's ghost velocity 2 v_w - v~ puts the no-slip plane within about
        // dp/2 of the wall surface, which shifts the early profile under the lid, where it is
        // steepest (measured: at most 0.3 % above the lag).
        const double lag = lagOfViscosity(model.nuEffOverNu * nu, t);
        const double tolerance = lag + 0.005;
        std::cout << std::setprecision(3) << "start-up Couette, " << model.name
                  << ": nu t/H^2 = " << sampleTimes[k] << "  H/dp = " << coarse << ": rms "
                  << a[k].rms << " max " << a[k].max << "  H/dp = " << fine << ": rms " << b[k].rms
                  << " max " << b[k].max << " (of U); the lag of nu_eff = " << model.nuEffOverNu
                  << " nu: " << lag << ", tolerance " << tolerance << "\n";
        SCOPED_TRACE("nu t/H^2 = " + std::to_string(sampleTimes[k]));
        EXPECT_LE(b[k].rms, a[k].rms) << "the error must not grow with the resolution";
        EXPECT_LT(b[k].rms, tolerance);
    }
}

INSTANTIATE_TEST_SUITE_P(Models, StartUpCouette,
                         ::testing::Values(Model{"laplacian", 0.911}, Model{"morris", 0.959}),
                         [](const auto& info) { return info.param.name; });

namespace {

/// The analytic shear stress on the floor, mu du/dy at y = 0, over mu U / H:
///   1 + 2 sum_n (-1)^n exp(-n^2 pi^2 nu t / H^2).
double floorShear(double t, double viscosity = nu) {
    double s = 1.0;
    for (int n = 1; n <= 200; ++n)
        s += 2.0 * (n % 2 ? -1.0 : 1.0) *
             std::exp(-n * n * std::numbers::pi * std::numbers::pi * viscosity * t / (H * H));
    return s;
}

} // namespace

// The viscous part of `forces` (Forces::measure, what the forces function object writes) on
// the floor's middle 4 H, away from the block's free ends as the profile test samples it,
// against the analytic shear stress mu du/dy times that length, while the profile develops and
// near the steady state.
TEST(StartUpCouetteForces, ViscousForceOnTheFloorIsTheShearStress) {
    const int n = 20;
    CaseConfig config = couetteCase("morris", n);
    // The floor in three sets: the middle 4 H (whole columns of particles) and the rest.
    ParticleSetSpec floor = config.sets[1], middle = floor;
    middle.name = "floorMiddle";
    floor.positions.clear();
    middle.positions.clear();
    for (const Vec3& x : config.sets[1].positions)
        (std::abs(x.x() - 0.5 * L) < 2 * H ? middle : floor).positions.push_back(x);
    config.sets[1] = floor;
    config.sets.push_back(middle);
    const double mu = config.physics.eos.rho0 * nu, length = 4 * H;
    Simulation sim(config);
    test::Stepper stepper(sim);
    for (const double tau : {0.1, 0.5}) {
        const double t = stepper.advanceTo(tau * H * H / nu);
        const Forces::Result r = Forces::measure(sim.fieldView(), {"floorMiddle"}, Vec3::Zero());
        const double exact = mu * U / H * floorShear(t) * length;
        // With the lattice's viscosity (0.959 nu for morris at h = 3 dp, the profile test's
        // nu_eff), the stress at a time is the exact one at that nu at the same profile: the
        // shear near steady state scales with nu_eff, while the profile develops it follows
        // nu_eff's slower start. Allowed: that, and 3 % for the no-slip plane's dp/2 offset
        // (the gap's H/dp = 20: the stress of a gap dp/2 wider or narrower is 2.5 % off).
        const double lattice = mu * 0.959 * U / H * floorShear(t, 0.959 * nu) * length;
        std::cout << std::setprecision(4) << "start-up Couette, morris, H/dp = " << n
                  << ": floor viscous force at nu t/H^2 = " << tau << ": " << r.viscous.x()
                  << " N/m, exact " << exact << ", with nu_eff " << lattice << "\n";
        SCOPED_TRACE("nu t/H^2 = " + std::to_string(tau));
        EXPECT_NEAR(r.viscous.x(), lattice, 0.03 * lattice);
        EXPECT_NEAR(r.viscous.y(), 0.0, 0.01 * exact); // no normal viscous force in shear
    }
}
