// 0/particles.yaml's rigidBody motion: what it reads (the mass from a density, the constraints
// and restraints), and its errors, each naming the file, line and key, and the valid names.

#include "CaseReadingFixture.hpp"
#include "case/CaseConfig.hpp"

#include <gtest/gtest.h>
#include <string>

namespace sph {
namespace {
using test::checkInputError;
using test::TempCase;
using test::twoD;

const std::string water = "water:\n"
                          "  type: fluid\n"
                          "  shapes:\n"
                          "    - box: {min: [0, 0], max: [0.1, 0.1]}\n";

std::vector<ParticleSetSpec>
readBody(const TempCase& c, const std::string& rigidBody,
         const std::string& shapes = "    - box: {min: [0.2, 0.1], max: [0.3, 0.14]}\n") {
    c.write("0/particles.yaml", water +
                                    "body:\n"
                                    "  type: wall\n"
                                    "  motion:\n"
                                    "    rigidBody:\n" +
                                    rigidBody + "  shapes:\n" + shapes);
    return readParticleSets(c.path("0/particles.yaml"), twoD());
}
/// A 3D body of given mass and moments, and `more` (its orientation).
std::vector<ParticleSetSpec> readBody3D(const TempCase& c, const std::string& more) {
    ParticleProperties p = twoD();
    p.dimension = 3;
    c.write("0/particles.yaml", "water:\n"
                                "  type: fluid\n"
                                "  shapes:\n"
                                "    - box: {min: [0, 0, 0], max: [0.05, 0.05, 0.05]}\n"
                                "body:\n"
                                "  type: wall\n"
                                "  motion:\n"
                                "    rigidBody:\n"
                                "      mass: 2\n"
                                "      centreOfMass: [0.25, 0.12, 0.02]\n"
                                "      momentOfInertia: [1, 2, 3]\n" +
                                    more +
                                    "  shapes:\n"
                                    "    - box: {min: [0.2, 0.1, 0], max: [0.3, 0.14, 0.04]}\n");
    return readParticleSets(c.path("0/particles.yaml"), p);
}
} // namespace

TEST(RigidBodyReading, OrientationIsOpenFoamsRotationTensorOfThePrincipalAxes) {
    // OpenFOAM's orientation, global = Q body, its 9 numbers xx xy xz yx yy yz zx zy zz or 3
    // rows: the body's x axis along global y, its y along -x (a quarter turn about z).
    TempCase c("rb");
    Eigen::Matrix3d q;
    q << 0, -1, 0, 1, 0, 0, 0, 0, 1;
    EXPECT_EQ(readBody3D(c, "      orientation: [0, -1, 0, 1, 0, 0, 0, 0, 1]\n")[1]
                  .rigidBody->orientation,
              q);
    EXPECT_EQ(readBody3D(c, "      orientation: [[0, -1, 0], [1, 0, 0], [0, 0, 1]]\n")[1]
                  .rigidBody->orientation,
              q);
    EXPECT_EQ(readBody3D(c, "")[1].rigidBody->orientation, Eigen::Matrix3d::Identity());
    EXPECT_INPUT_ERROR(readBody3D(c, "      orientation: [1, 0, 0, 0, 1, 0, 0, 0, -1]\n"),
                       "particles.yaml", 12, "body.motion.rigidBody.orientation", "determinant +1");
    EXPECT_INPUT_ERROR(readBody3D(c, "      orientation: [1, 0.1, 0, 0, 1, 0, 0, 0, 1]\n"),
                       "particles.yaml", 12, "body.motion.rigidBody.orientation", "orthonormal");
    EXPECT_INPUT_ERROR(readBody3D(c, "      orientation: [1, 0, 0, 0, 1, 0]\n"), "particles.yaml",
                       12, "body.motion.rigidBody.orientation", "9 numbers");
    EXPECT_INPUT_ERROR(readBody(c, "      density: 500\n      orientation: [1, 0, 0, 0, 1, 0, 0, "
                                   "0, 1]\n"),
                       "particles.yaml", 10, "body.motion.rigidBody.orientation", "2D body");
}

TEST(RigidBodyReading, DensityGivesTheBoxsMassCentreAndInertia) {
    TempCase c("rb");
    // 0.1 m x 0.04 m of density 500: m = 2 kg per m, centre (0.25, 0.12), I_z = m (a^2 + b^2)
    // / 12 = 2 (0.01 + 0.0016) / 12
    const auto sets = readBody(c, "      density: 500\n");
    ASSERT_TRUE(sets[1].rigidBody);
    const RigidBodyConfig& b = *sets[1].rigidBody;
    EXPECT_NEAR(b.mass, 2.0, 1e-12);
    EXPECT_NEAR(b.centreOfMass.x(), 0.25, 1e-12);
    EXPECT_NEAR(b.centreOfMass.y(), 0.12, 1e-12);
    EXPECT_NEAR(b.momentOfInertia.z(), 2.0 * (0.01 + 0.0016) / 12.0, 1e-14);
    EXPECT_FALSE(sets[1].motion); // no prescribed motion
    // Another shape: the particles' cells, 10 x 4 of them, each dp^2 with its own m dp^2 / 6
    const auto cells =
        readBody(c, "      density: 500\n",
                 "    - fill: {inside: [box: {min: [0.2, 0.1], max: [0.3, 0.14]}]}\n");
    EXPECT_NEAR(cells[1].rigidBody->mass, 2.0, 1e-12);
    EXPECT_NEAR(cells[1].rigidBody->momentOfInertia.z(), 2.0 * (0.01 + 0.0016) / 12.0, 1e-14);
}

TEST(RigidBodyReading, GivenMassConstraintsAndRestraints) {
    TempCase c("rb");
    const auto sets = readBody(c, "      mass: 3\n"
                                  "      centreOfMass: [0.25, 0.12]\n"
                                  "      momentOfInertia: 0.01\n"
                                  "      constraints:\n"
                                  "        heave: {sixDoFRigidBodyMotionConstraint: line, "
                                  "direction: [0, 1]}\n"
                                  "      restraints:\n"
                                  "        spring:\n"
                                  "          sixDoFRigidBodyMotionRestraint: linearSpring\n"
                                  "          anchor: [0.25, 0.5]\n"
                                  "          refAttachmentPt: [0.25, 0.14]\n"
                                  "          stiffness: 100\n"
                                  "          damping: 2\n"
                                  "          restLength: 0.3\n"
                                  "        turn: {sixDoFRigidBodyMotionRestraint: "
                                  "linearAxialAngularSpring, stiffness: 5}\n");
    const RigidBodyConfig& b = *sets[1].rigidBody;
    EXPECT_EQ(b.mass, 3.0);
    EXPECT_EQ(b.momentOfInertia.z(), 0.01);
    ASSERT_EQ(b.fixedTranslations.size(), 2u); // the two directions across the line
    ASSERT_EQ(b.linearSprings.size(), 1u);
    EXPECT_EQ(b.linearSprings[0].name, "spring");
    EXPECT_EQ(b.linearSprings[0].restLength, 0.3);
    EXPECT_EQ(b.linearSprings[0].damping, 2.0);
    ASSERT_EQ(b.angularSprings.size(), 1u);
    EXPECT_EQ(b.angularSprings[0].type, AngularSpringRestraint::Type::linearAxial);
}

// The contact with the walls: its defaults (motion/Contact.hpp), and given.
TEST(RigidBodyReading, ContactCoefficients) {
    TempCase c("rb");
    const ContactConfig defaults = readBody(c, "      density: 500\n")[1].rigidBody->contact;
    EXPECT_EQ(defaults.restitution, 0.5);
    EXPECT_EQ(defaults.friction, 0.3);
    const ContactConfig given =
        readBody(c, "      density: 500\n      contact: {restitution: 0, friction: 0.6}\n")[1]
            .rigidBody->contact;
    EXPECT_EQ(given.restitution, 0.0);
    EXPECT_EQ(given.friction, 0.6);
    EXPECT_EQ(dampingRatio(0.0), 1.0); // critical: no rebound
    EXPECT_EQ(dampingRatio(1.0), 0.0);
    EXPECT_INPUT_ERROR(readBody(c, "      density: 500\n      contact: {restitution: 1.2}\n"),
                       "particles.yaml", 10, "body.motion.rigidBody.contact.restitution",
                       "between 0");
    EXPECT_INPUT_ERROR(readBody(c, "      density: 500\n      contact:\n        mu: 0.2\n"),
                       "particles.yaml", 11, "body.motion.rigidBody.contact.mu",
                       "friction is expected");
    EXPECT_INPUT_ERROR(readBody(c, "      density: 500\n      contact: {friction: [1]}\n"),
                       "particles.yaml", 10, "body.motion.rigidBody.contact.friction", "");
}

TEST(RigidBodyReading, ErrorsNameTheKeyAndTheValidNames) {
    TempCase c("rb");
    EXPECT_INPUT_ERROR(readBody(c, "      density: 500\n      mass: 2\n"), "particles.yaml", 10,
                       "body.motion.rigidBody.mass", "either density");
    EXPECT_INPUT_ERROR(readBody(c, "      density: 500\n      inertia: 2\n"), "particles.yaml", 10,
                       "body.motion.rigidBody.inertia", "momentOfInertia");
    EXPECT_INPUT_ERROR(readBody(c, "      density: 500\n"
                                   "      constraints:\n"
                                   "        c: {sixDoFRigidBodyMotionConstraint: lne}\n"),
                       "particles.yaml", 11,
                       "body.motion.rigidBody.constraints.c.sixDoFRigidBodyMotionConstraint",
                       "Valid values are: point line plane axis orientation");
    EXPECT_INPUT_ERROR(readBody(c, "      density: 500\n"
                                   "      restraints:\n"
                                   "        r: {sixDoFRigidBodyMotionRestraint: spring}\n"),
                       "particles.yaml", 11,
                       "body.motion.rigidBody.restraints.r.sixDoFRigidBodyMotionRestraint",
                       "linearSpring sphericalAngularSpring linearAxialAngularSpring");
    EXPECT_INPUT_ERROR(readBody(c, "      mass: 2\n"), "particles.yaml", 9,
                       "body.motion.rigidBody.centreOfMass", "missing");
}

} // namespace sph
