#include "simulation/FloatingBodies.hpp"

#include "core/Error.hpp"
#include "functionObjects/Forces.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <sstream>
#include <yaml-cpp/yaml.h>

namespace sph {

const RigidBody* FloatingBodies::ofSet(std::size_t set) const {
    for (const Body& b : bodies_)
        if (b.set == set) return &b.body;
    return nullptr;
}

void FloatingBodies::advance(const Integrator& integrator, double dt, double span, bool euler) {
    for (Body& b : bodies_) {
        b.body.beginStep();
        if (integrator.isVerlet()) {
            b.body.verletStep(dt, span, euler);
        } else {
            b.body.kick(integrator.openingKick * dt);
            b.body.drift(dt);
        }
    }
}

void FloatingBodies::closingKick(const Integrator& integrator, double dt) {
    if (integrator.closingKick > 0.0)
        for (Body& b : bodies_) b.body.kick(integrator.closingKick * dt);
}

void FloatingBodies::startVerlet() {
    for (Body& b : bodies_) b.body.startVerlet();
}

void FloatingBodies::place(std::vector<ParticleSet>& sets) const {
    for (const Body& b : bodies_) {
        ParticleSet& w = sets[b.set];
        const std::size_t n = w.owned();
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            Vec3 x, v, a;
            b.body.move(b.x0[static_cast<std::size_t>(w.id[i] - b.firstId)], x, v, a);
            w.setMotion(i, x, v, a);
        }
    }
}

void FloatingBodies::load(const FieldView& f, double dt, const NoPenetration& walls) {
    std::vector<Vec3>& centres = centres_;
    std::vector<std::array<double, 7>>& contact = contact_; // per owned particle: delta f, M, delta
    for (Body& b : bodies_) {
        const ParticleSet& w = f.sets[b.set];
        const Vec3 X = b.body.state().centre;
        // The other walls each owned particle touches (one contact a wall): the sums of its
        // contacts' delta f (the force over M / S), their moments about X and delta, in the
        // walls' order.
        const ContactLaw law(b.body.config().contact, dt);
        centres.clear();
        for (std::size_t k = 0; k < w.owned(); ++k) centres.push_back(w.position(k));
        contact.assign(w.owned(), std::array<double, 7>{});
        walls.touches(centres, f.spacing, f.time, &b.body, touches_);
        for (const WallTouch& c : touches_) {
            const std::size_t k = c.particle;
            const Vec3 v = Vec3(w.vx[k], w.vy[k], w.vz[k]) - c.velocity;
            const Vec3 a = c.overlap * law.pairAcceleration(c.overlap, c.normal, v);
            const Vec3 m = (c.point - X).cross(a);
            std::array<double, 7>& e = contact[k];
            for (int i = 0; i < 3; ++i) {
                e[i] += a[i];
                e[3 + i] += m[i];
            }
            e[6] += c.overlap;
        }
        // Each owned particle's fluid force and moment about X, and its contacts', by id; then
        // summed in id order.
        constexpr std::size_t row = loadRow;
        std::vector<double>& mine = rows_;
        mine.clear();
        for (std::size_t k = 0; k < w.owned(); ++k) {
            const Forces::Pair on = Forces::onParticle(f, b.set, k);
            const Vec3 F = on.pressure + on.viscous;
            const Vec3 M = (w.position(k) - X).cross(F);
            mine.insert(mine.end(), {static_cast<double>(w.id[k] - b.firstId), F.x(), F.y(), F.z(),
                                     M.x(), M.y(), M.z()});
            mine.insert(mine.end(), contact[k].begin(), contact[k].end());
        }
        const std::vector<double> gathered =
            f.comm.parallel() ? f.comm.allGather(mine) : std::vector<double>();
        const std::vector<double>& all = f.comm.parallel() ? gathered : mine; // serial: no copy
        std::vector<std::array<double, row - 1>>& byId = byId_;
        byId.assign(b.x0.size(), std::array<double, row - 1>{});
        for (std::size_t r = 0; r + row - 1 < all.size(); r += row)
            std::copy_n(all.begin() + static_cast<std::ptrdiff_t>(r + 1), row - 1,
                        byId[static_cast<std::size_t>(all[r])].begin());
        Vec3 F = Vec3::Zero(), M = Vec3::Zero(), Fc = Vec3::Zero(), Mc = Vec3::Zero();
        double S = 0.0;
        for (const auto& e : byId) {
            F += Vec3(e[0], e[1], e[2]);
            M += Vec3(e[3], e[4], e[5]);
            Fc += Vec3(e[6], e[7], e[8]);
            Mc += Vec3(e[9], e[10], e[11]);
            S += e[12];
        }
        // Each pair's share of the body's mass is m* = M_b delta / S (motion/Contact.hpp).
        const double share = S > 0.0 ? b.body.config().mass / S : 0.0;
        b.body.load(F, M, f.time, share * Fc, share * Mc);
    }
}

namespace {
/// The state's numbers, named, in the file's order.
struct Field {
    const char* name;
    int size;
};
constexpr std::array<Field, 14> fields = {{{"centre", 3},
                                           {"orientation", 4},
                                           {"velocity", 3},
                                           {"angularVelocity", 3},
                                           {"acceleration", 3},
                                           {"angularAcceleration", 3},
                                           {"wallAcceleration", 3},
                                           {"wallAngularAcceleration", 3},
                                           {"velocityPrev", 3},
                                           {"angularVelocityPrev", 3},
                                           {"fluidForce", 3},
                                           {"fluidMoment", 3},
                                           {"force", 3},
                                           {"moment", 3}}};

std::array<double*, 14> pointers(RigidBodyState& s) {
    return {s.centre.data(),
            s.orientation.coeffs().data(), // x y z w (Eigen's storage order)
            s.velocity.data(),
            s.angularVelocity.data(),
            s.acceleration.data(),
            s.angularAcceleration.data(),
            s.wallAcceleration.data(),
            s.wallAngularAcceleration.data(),
            s.velocityPrev.data(),
            s.angularVelocityPrev.data(),
            s.fluidForce.data(),
            s.fluidMoment.data(),
            s.force.data(),
            s.moment.data()};
}

std::string exact(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return buffer;
}
} // namespace

std::string FloatingBodies::stateText(double time) const {
    std::ostringstream out;
    out << "# sphFoam rigid bodies at time " << exact(time)
        << ": the state a restart continues from (SI units, global axes; orientation is the "
           "unit quaternion [x, y, z, w] from t = 0; every number with 17 digits, exact)\n";
    for (const Body& b : bodies_) {
        RigidBodyState s = b.body.state();
        const auto p = pointers(s);
        out << b.name << ":\n";
        for (std::size_t k = 0; k < fields.size(); ++k) {
            out << "  " << fields[k].name << ": [";
            for (int i = 0; i < fields[k].size; ++i) out << (i ? ", " : "") << exact(p[k][i]);
            out << "]\n";
        }
    }
    return out.str();
}

void FloatingBodies::restoreState(const std::filesystem::path& file) {
    YAML::Node root;
    try {
        root = YAML::LoadFile(file.string());
    } catch (const YAML::Exception& e) {
        throw InputError(file.string(), e.mark.line + 1, "", e.msg);
    }
    std::vector<RigidBodyState> states; // all read before any is set: none or every one
    for (Body& b : bodies_) {
        const YAML::Node n = root[b.name];
        if (!n || !n.IsMap())
            throw InputError(file.string(), 0, b.name,
                             "no state for the rigid body '" + b.name + "'");
        RigidBodyState s = b.body.state();
        const auto p = pointers(s);
        for (std::size_t k = 0; k < fields.size(); ++k) {
            const YAML::Node v = n[fields[k].name];
            const std::string key = b.name + "." + fields[k].name;
            if (!v || !v.IsSequence() || static_cast<int>(v.size()) != fields[k].size)
                throw InputError(file.string(), 0, key,
                                 "expected " + std::to_string(fields[k].size) + " numbers");
            for (int i = 0; i < fields[k].size; ++i) {
                const std::string text = v[i].as<std::string>();
                char* end = nullptr;
                p[k][i] = std::strtod(text.c_str(), &end);
                if (text.empty() || *end != '\0')
                    throw InputError(file.string(), v[i].Mark().line + 1, key,
                                     "'" + text + "' is not a number");
            }
        }
        states.push_back(s);
    }
    for (std::size_t k = 0; k < bodies_.size(); ++k) bodies_[k].body.setState(states[k]);
}

void FloatingBodies::writeHeader(std::ostream& out, const Body& b) {
    out << "# Rigid body " << b.name << " (wall set " << b.name << "): mass "
        << b.body.config().mass << " kg (2D: per m of depth), centre of mass at t = 0 "
        << pointText(b.body.centre0())
        << "; SI units, global axes; q: the orientation from t = 0 as a unit quaternion; "
           "force and moment (about the centre of mass): the total, fluid + gravity + "
           "restraints + contacts; fluidForce: the fluid's alone; contactForce: the walls' "
           "contacts' alone\n"
        << "# x [m], y [m], z [m], qw [-], qx [-], qy [-], qz [-], Ux [m/s], Uy [m/s], "
           "Uz [m/s], omegax [rad/s], omegay [rad/s], omegaz [rad/s], Fx [N], Fy [N], Fz [N], "
           "Mx [N m], My [N m], Mz [N m], fluidFx [N], fluidFy [N], fluidFz [N], contactFx [N], "
           "contactFy [N], contactFz [N]\n"
        << "# Time  x y z  qw qx qy qz  Ux Uy Uz  omegax omegay omegaz  Fx Fy Fz  Mx My Mz  "
           "fluidFx fluidFy fluidFz  contactFx contactFy contactFz\n";
    out.precision(10);
}

void FloatingBodies::writeRow(std::ostream& out, const Body& b, double time) {
    const RigidBodyState& s = b.body.state();
    out << time;
    const auto put = [&](const Vec3& v) { out << "  " << v.x() << " " << v.y() << " " << v.z(); };
    put(s.centre);
    out << "  " << s.orientation.w() << " " << s.orientation.x() << " " << s.orientation.y() << " "
        << s.orientation.z();
    put(s.velocity);
    put(s.angularVelocity);
    put(s.force);
    put(s.moment);
    put(s.fluidForce);
    put(s.contactForce);
    out << "\n";
}

} // namespace sph
