#include "case/RigidBodyReader.hpp"

#include "core/Error.hpp"

#include <string>

namespace sph {

namespace {
/// OpenFOAM's constraints: each removes directions of translation or axes of rotation.
void readConstraint(Dictionary& c, int dim, RigidBodyConfig& b) {
    const std::string type = c.getChoice("sixDoFRigidBodyMotionConstraint",
                                         {"point", "line", "plane", "axis", "orientation"});
    const auto unit = [&](const char* key) {
        const Vec3 v = c.getVector(key, dim);
        if (!(v.norm() > 0.0)) c.fail(key, "must not be the zero vector");
        return Vec3(v.normalized());
    };
    if (type == "point") { // no translation: the centre of mass stays where it is
        for (const Vec3 e : {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()})
            b.fixedTranslations.push_back(e);
    } else if (type == "line") { // along direction only
        const Vec3 d = unit("direction");
        const Vec3 a = d.unitOrthogonal();
        b.fixedTranslations.push_back(a);
        b.fixedTranslations.push_back(d.cross(a));
    } else if (type == "plane") { // in the plane of this normal only
        b.fixedTranslations.push_back(unit("normal"));
    } else if (type == "axis") { // turning about axis only
        const Vec3 a = dim == 2 ? Vec3(Vec3::UnitZ()) : unit("axis");
        if (dim == 2 && c.has("axis")) c.fail("axis", "a 2D body turns about z: leave axis out");
        const Vec3 e = a.unitOrthogonal();
        b.fixedRotations.push_back(e);
        b.fixedRotations.push_back(a.cross(e));
    } else { // orientation: no rotation
        for (const Vec3 e : {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()})
            b.fixedRotations.push_back(e);
    }
    c.finish();
}

void readRestraint(Dictionary& r, const std::string& name, int dim, RigidBodyConfig& b,
                   const std::function<RigidMotionConfig(Dictionary&)>& readMotion) {
    const std::string type =
        r.getChoice("sixDoFRigidBodyMotionRestraint",
                    {"linearSpring", "sphericalAngularSpring", "linearAxialAngularSpring"});
    if (type == "linearSpring") {
        LinearSpringRestraint s;
        s.name = name;
        s.anchor = r.getVector("anchor", dim);
        s.refAttachmentPt = r.getVector("refAttachmentPt", dim);
        s.stiffness = r.requireNonNegative("stiffness", r.getScalar("stiffness"));
        s.damping = r.requireNonNegative("damping", r.getScalar("damping", 0.0));
        s.restLength = r.requireNonNegative("restLength", r.getScalar("restLength", 0.0));
        if (auto m = r.optionalSubDict("anchorMotion")) s.anchorMotion = readMotion(*m);
        b.linearSprings.push_back(s);
    } else {
        AngularSpringRestraint s;
        s.name = name;
        s.type = type == "sphericalAngularSpring" ? AngularSpringRestraint::Type::spherical
                                                  : AngularSpringRestraint::Type::linearAxial;
        if (s.type == AngularSpringRestraint::Type::linearAxial && dim == 3) {
            s.axis = r.getVector("axis", 3);
            if (!(s.axis.norm() > 0.0)) r.fail("axis", "must not be the zero vector");
            s.axis.normalize();
        }
        s.stiffness = r.requireNonNegative("stiffness", r.getScalar("stiffness"));
        s.damping = r.requireNonNegative("damping", r.getScalar("damping", 0.0));
        b.angularSprings.push_back(s);
    }
    r.finish();
}

/// The contact with the other walls (motion/Contact.hpp): DualSPHysics's
/// Restitution_Coefficient and Kfric, under their usual names.
ContactConfig readContact(Dictionary& c) {
    c.expectKeys({"restitution", "friction"},
                 {{"restitutionCoefficient", "restitution is expected"},
                  {"e", "restitution is expected"},
                  {"kfric", "friction is expected (Coulomb's coefficient)"},
                  {"mu", "friction is expected (Coulomb's coefficient)"}});
    ContactConfig k;
    k.restitution = c.getScalar("restitution", k.restitution);
    if (!(k.restitution >= 0.0 && k.restitution <= 1.0))
        c.fail("restitution",
               "must lie between 0 (no rebound) and 1 (elastic), got " + numberText(k.restitution));
    k.friction = c.requireNonNegative("friction", c.getScalar("friction", k.friction));
    c.finish();
    return k;
}
} // namespace

/// OpenFOAM's `orientation`: the principal axes of momentOfInertia in the global axes, the
/// rotation tensor (xx xy xz yx yy yz zx zy zz) whose columns they are (global = Q body); 3D,
/// with momentOfInertia only (with density, the inertia is the shape's, in the global axes).
Eigen::Matrix3d readOrientation(Dictionary& d, int dim) {
    if (dim == 2)
        d.fail("orientation", "a 2D body turns about z only: its moment about z does not depend "
                              "on its axes; leave orientation out");
    if (d.has("density"))
        d.fail("orientation", "goes with momentOfInertia (the moments about these axes); with "
                              "density the inertia is the shape's, in the global axes");
    const Eigen::Matrix3d Q = d.getTensor("orientation");
    // A rotation: orthonormal columns, right-handed, to the digits a user writes (1e-6).
    if (!((Q.transpose() * Q - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-6 &&
          Q.determinant() > 0.0))
        d.fail("orientation", "must be a rotation (orthonormal columns, determinant +1): its "
                              "columns are the body's principal axes in the global axes");
    return Q;
}

RigidBodyConfig readRigidBody(Dictionary& d, int dim,
                              const std::vector<std::pair<Vec3, Vec3>>& boxes,
                              const std::vector<Vec3>& positions, double dp,
                              const std::function<RigidMotionConfig(Dictionary&)>& readMotion) {
    d.expectKeys({"mass", "centreOfMass", "momentOfInertia", "orientation", "density", "velocity",
                  "constraints", "restraints", "contact"},
                 {{"inertia", "momentOfInertia is expected (OpenFOAM's name)"},
                  {"centreOfGravity", "centreOfMass is expected (OpenFOAM's name)"},
                  {"CofG", "centreOfMass is expected (OpenFOAM's name)"}});
    RigidBodyConfig b;
    if (d.has("density")) {
        for (const char* key : {"mass", "centreOfMass", "momentOfInertia"})
            if (d.has(key))
                d.fail(key, "give either density (the mass, centre and inertia from the body's "
                            "volume) or mass, centreOfMass and momentOfInertia, not both");
        const double rho = d.requirePositive("density", d.getScalar("density"));
        if (positions.empty()) d.fail("density", "the set has no particles to weigh");
        const MassProperties p =
            boxes.empty() ? massOfCells(positions, dp, rho, dim) : massOfBoxes(boxes, rho, dim);
        b.mass = p.mass;
        b.centreOfMass = p.centre;
        b.momentOfInertia = p.inertia;
    } else {
        b.mass = d.requirePositive("mass", d.getScalar("mass"));
        b.centreOfMass = d.getVector("centreOfMass", dim);
        if (dim == 2) { // turning about z only: its moment about z
            b.momentOfInertia = Vec3(0.0, 0.0, d.getScalar("momentOfInertia"));
            d.requirePositive("momentOfInertia", b.momentOfInertia.z());
        } else {
            b.momentOfInertia = d.getVector("momentOfInertia", 3);
            if (!(b.momentOfInertia.minCoeff() > 0.0))
                d.fail("momentOfInertia", "the principal moments must be positive");
        }
    }
    if (d.has("orientation")) b.orientation = readOrientation(d, dim);
    b.velocity = d.getVector("velocity", dim, Vec3::Zero());
    if (auto c = d.optionalSubDict("constraints"))
        for (const std::string& name : c->keys()) {
            Dictionary one = c->subDict(name);
            readConstraint(one, dim, b);
        }
    if (auto r = d.optionalSubDict("restraints"))
        for (const std::string& name : r->keys()) {
            Dictionary one = r->subDict(name);
            readRestraint(one, name, dim, b, readMotion);
        }
    if (auto c = d.optionalSubDict("contact")) b.contact = readContact(*c);
    d.finish();
    return b;
}

} // namespace sph
