// Floating rigid bodies: wall bodies that the fluid moves, in 6 degrees of freedom (3 in 2-D), as OpenFOAM's
// sixDoFRigidBodyMotion or DualSPHysics' floatings:
//   walls: { box: { floating: { density: 500, fixed: [x] } } }
// A body takes the fluid's pressure force (the reaction to the wall terms of each momentum pass, Simulation::
// addBodyLoads), the reaction to the no-slip viscous term (once per advection step, as the laminar viscosity
// applies it), its weight and its contacts (BodyContact.hpp), and moves as motion/RigidBodyDynamics.hpp integrates
// it. Every load is summed in the order of the particles' ids (core/BodyLoads.hpp), over all processes. Its
// particles move rigidly with it and carry its velocity and acceleration, which the wall model reads. Its state is
// part of the simulation (Simulation::bodies) and of every written time.
#include "case/CaseError.hpp"
#include "core/Simulation.hpp"
#include "effects/BodyContact.hpp"
#include "effects/DrivenWalls.hpp"
#include "motion/RigidBodyDynamics.hpp"

#include <Eigen/Eigenvalues>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <bit>
#include <optional>

namespace sluice {

namespace {

using Vector3 = Eigen::Vector3d;

// What physicalProperties says of one floating body.
struct FloatingSpec {
    std::string name;
    int wall = -1;
    std::optional<double> mass, density;
    std::optional<Vector3> centre;
    std::optional<Eigen::Matrix3d> inertia;
    BodyConstraints constraints;
    std::vector<std::string> fixed;          // as the case names them (a 2-D body's other motions are implied)
    Vector3 velocity = Vector3::Zero(), angularVelocity = Vector3::Zero();   // at the start of the run
};

Vector3 vector3(const std::vector<double>& v) {
    Vector3 x = Vector3::Zero();
    for (std::size_t k = 0; k < v.size(); ++k) x[static_cast<int>(k)] = v[k];
    return x;
}

FloatingSpec readFloating(const Dict& f, const std::string& name, int wall, int D) {
    f.allowOnly({"mass", "density", "centreOfMass", "inertia", "fixed", "velocity", "angularVelocity"});
    FloatingSpec s;
    s.name = name;
    s.wall = wall;
    if (f.has("mass") == f.has("density")) f.failHere("give the body's 'mass' or its 'density', one of them");
    if (f.has("mass")) s.mass = f.positive("mass");
    else s.density = f.positive("density");
    const auto n = static_cast<std::size_t>(D);
    if (f.has("centreOfMass")) s.centre = vector3(f.numbers("centreOfMass", n));
    if (f.has("inertia")) {
        if (D == 2) {
            s.inertia = Eigen::Matrix3d::Zero();
            (*s.inertia)(2, 2) = f.positive("inertia");   // about z through the centre of mass, kg m2 per m
        } else {
            const auto I = f.numbers("inertia", 6);
            Eigen::Matrix3d inertia;
            inertia << I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2];
            s.inertia = inertia;
            if (Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues().minCoeff() <= 0)
                f.fail("inertia", "[Ixx, Iyy, Izz, Ixy, Ixz, Iyz] must be positive definite");
        }
    }
    auto& C = s.constraints;
    if (D == 2) C.freeTranslation[2] = C.freeRotation[0] = C.freeRotation[1] = false;
    if (f.has("fixed")) {
        const std::vector<std::string> valid = D == 2 ? std::vector<std::string>{"x", "y", "rotationZ"}
                                                      : std::vector<std::string>{"x", "y", "z", "rotationX", "rotationY", "rotationZ"};
        s.fixed = f.names("fixed");
        for (const auto& axis : s.fixed) {
            const auto it = std::find(valid.begin(), valid.end(), axis);
            if (it == valid.end()) f.fail("fixed", fmt::format("unknown motion '{}'; valid: {}", axis, fmt::join(valid, ", ")));
            const char last = axis.back();
            const std::size_t k = static_cast<std::size_t>(last == 'x' || last == 'X' ? 0 : last == 'y' || last == 'Y' ? 1 : 2);
            (axis.size() == 1 ? C.freeTranslation : C.freeRotation)[k] = false;
        }
    }
    if (f.has("velocity")) s.velocity = vector3(f.numbers("velocity", n));
    if (f.has("angularVelocity")) {
        if (D == 2) s.angularVelocity.z() = f.get<double>("angularVelocity");
        else s.angularVelocity = vector3(f.numbers("angularVelocity", 3));
    }
    return s;
}

std::string describe(const FloatingSpec& s) {
    return fmt::format("{}: {}{}", s.name, s.mass ? fmt::format("mass {} kg", *s.mass) : fmt::format("density {} kg/m3", *s.density),
                       s.fixed.empty() ? "" : fmt::format(", fixed {}", fmt::join(s.fixed, " ")));
}

} // namespace

template <int D> class FloatingBodies : public Effect<D> {
public:
    FloatingBodies(const CaseSetup& s, const EffectDict&) :
        contact_(s.dx, caseKernel(s, D).h(), s.physics.maxSoundSpeed()) {
        const Dict walls = s.physicsDict.subOrEmpty("walls");
        for (std::size_t b = 0; b < s.physics.walls.size(); ++b)
            if (s.physics.walls[b].floating)
                specs_.push_back(readFloating(walls.sub(s.physics.walls[b].name).sub("floating"),
                                              s.physics.walls[b].name, static_cast<int>(b), D));
        for (const auto& f : s.physics.fluids) mu_.push_back(f.rho0 * f.nu);
        for (const auto& w : s.physics.walls) noSlip_.push_back(w.noSlip);
        central_ = s.schemes.viscousTerm == ViscousTerm::central;
        for (int k = 0; k < D; ++k) gravity_[k] = s.physics.gravity[static_cast<std::size_t>(k)];
    }
    std::string name() const override { return "floatingBodies"; }
    std::string parameters() const override {
        std::vector<std::string> items;
        for (const auto& s : specs_) items.push_back(describe(s));
        return fmt::format("{}; contact: spring-dashpot between particles closer than dx", fmt::join(items, "; "));
    }
    double maxWallSpeed() const override { return maxSpeed_; }

    // Each body's state: the start time's, or from its particles and dictionary at the start of a run.
    void initialise(Simulation<D>& sim) override {
        auto& bodies = sim.mutableBodies();
        bodyOfWall_.assign(sim.setup().physics.walls.size(), -1);
        for (const auto& spec : specs_) {
            auto it = std::find_if(bodies.begin(), bodies.end(), [&](const auto& b) { return b.name == spec.name; });
            if (it == bodies.end()) {
                bodies.push_back(startState(sim, spec));
                it = bodies.end() - 1;
            }
            bodyOfWall_[static_cast<std::size_t>(spec.wall)] = static_cast<int>(it - bodies.begin());
        }
        moveBodies(sim, 0.0);
    }

    // The viscous reaction, from the velocities of the step's start, as LaminarViscosity takes them.
    void addViscousForce(Simulation<D>& sim, const StepContext&) override {
        viscous_.assign(sim.bodies().size(), BodyLoad{});
        if (std::all_of(mu_.begin(), mu_.end(), [](double mu) { return mu == 0; })) return;
        const auto& P = sim.particles();
        const auto& ns = sim.neighbours();
        const double eps = 0.01 * sim.kernel().h();
        OrderedBodyLoads loads(sim.bodies().size());
        std::vector<BodyLoad> ofParticle(sim.bodies().size());
        for (const std::size_t i : sim.fluidNearBodies()) {
            std::fill(ofParticle.begin(), ofParticle.end(), BodyLoad{});
            ns.forEachNeighbour(i, P.pos, Row::walls, [&](const Neighbour<D>& n) {
                const int b = bodyOfWall_[static_cast<std::size_t>(P.material[n.j])];
                if (b < 0 || !noSlip_[static_cast<std::size_t>(P.material[n.j])]) return;
                const double r = n.d.norm();
                const double mu = mu_[static_cast<std::size_t>(P.material[i])];
                const RigidBodyState& body = sim.bodies()[static_cast<std::size_t>(b)];
                Vector3 f = Vector3::Zero(), x = Vector3::Zero();
                f.template head<D>() = (-P.mass[i] * 2.0 * mu / P.rho[i]) *
                                       noSlipViscousSummand(P, i, n.j, r, sim.kernel().dW(r), eps, body.angularVelocity,
                                                            central_);
                x.template head<D>() = P.pos[n.j];
                auto& load = ofParticle[static_cast<std::size_t>(b)];
                load.force += f;
                load.moment += (x - body.centre).cross(f);
            });
            for (std::size_t b = 0; b < ofParticle.size(); ++b) loads.add(P.id[i], -1, static_cast<int>(b), ofParticle[b]);
        }
        viscous_ = loads.total(sim.communicator());
    }

    // The first half of the sub-step: each body drifts to the midpoint with its velocities at t.
    void subStep(Simulation<D>& sim, double, double dt) override { moveBodies(sim, 0.5 * dt); }

    // The kick of the midpoint's forces, then the second half of the drift with the new velocities.
    void respondToFluid(Simulation<D>& sim, double dt) override {
        OrderedBodyLoads terms(sim.bodies().size());
        sim.addBodyLoads(terms);
        contact_.add(sim.particles(), bodyOfWall_, sim.bodies(), sim.step(), terms);
        const std::vector<BodyLoad> loads = terms.total(sim.communicator());
        for (std::size_t k = 0; k < specs_.size(); ++k) {
            auto& body = bodyOf(sim, k);
            const auto b = static_cast<std::size_t>(bodyOfWall_[static_cast<std::size_t>(specs_[k].wall)]);
            Vector3 force = loads[b].force + body.mass * gravity_, moment = loads[b].moment;
            if (b < viscous_.size()) force += viscous_[b].force, moment += viscous_[b].moment;
            kick(body, force, moment, dt, specs_[k].constraints);
        }
        moveBodies(sim, 0.5 * dt);
    }

private:
    RigidBodyState& bodyOf(Simulation<D>& sim, std::size_t spec) {
        return sim.mutableBodies()[static_cast<std::size_t>(bodyOfWall_[static_cast<std::size_t>(specs_[spec].wall)])];
    }

    // The mass properties from the body's particles, summed in the order of their ids over every process.
    RigidBodyState startState(const Simulation<D>& sim, const FloatingSpec& spec) const {
        const auto& P = sim.particles();
        std::vector<double> mine;   // per particle: id (bit for bit), position, volume
        for (std::size_t w = P.nFluid; w < P.nOwned(); ++w)
            if (P.kind[w] == Kind::wall && P.material[w] == spec.wall) {
                mine.push_back(std::bit_cast<double>(P.id[w]));
                for (int k = 0; k < 3; ++k) mine.push_back(k < D ? P.pos[w][k] : 0.0);
                mine.push_back(P.mass[w] / P.rho[w]);
            }
        const std::vector<double> all = gatherInKeyOrder(sim.communicator(), std::move(mine), 5, 1);
        MassSums sums(D);
        for (std::size_t k = 0; k < all.size(); k += 5) sums.add(Vector3(&all[k + 1]), all[k + 4]);
        if (sums.volume() == 0)
            throw CaseError(fmt::format("constant/physicalProperties: floating wall '{}' has no particles", spec.name));
        const double mass = spec.mass ? *spec.mass : *spec.density * sums.volume();
        const MassProperties m = sums.of(mass, spec.centre ? &*spec.centre : nullptr);
        RigidBodyState b;
        b.name = spec.name;
        b.centre = b.startCentre = m.centre;
        b.mass = mass;
        b.inertia = spec.inertia ? *spec.inertia : m.inertia;
        b.velocity = spec.velocity;
        b.angularVelocity = spec.angularVelocity;
        b.angularMomentum = b.inertia * spec.angularVelocity;
        return b;
    }

    // Drifts every body by h, carrying its particles rigidly, and sets their velocity and acceleration from the
    // body's (h = 0: only the rates).
    void moveBodies(Simulation<D>& sim, double h) {
        auto& bodies = sim.mutableBodies();
        std::vector<Vector3> from(bodies.size());
        std::vector<Eigen::Matrix3d> turn(bodies.size());
        for (std::size_t b = 0; b < bodies.size(); ++b) {
            const Eigen::Quaterniond before = bodies[b].orientation;
            from[b] = bodies[b].centre;
            drift(bodies[b], h);
            turn[b] = (bodies[b].orientation * before.conjugate()).toRotationMatrix();
        }
        auto& omega = sim.mutableWallAngularVelocity();
        for (std::size_t wall = 0; wall < bodyOfWall_.size(); ++wall)
            if (bodyOfWall_[wall] >= 0) omega[wall] = bodies[static_cast<std::size_t>(bodyOfWall_[wall])].angularVelocity;
        maxSpeed_ = moveDrivenWalls(sim.mutableParticles(), bodyOfWall_, [&](Vector3 x, std::size_t b) {
            const RigidBodyState& body = bodies[b];
            if (h > 0) x = body.centre + turn[b] * (x - from[b]);
            const Vector3 r = x - body.centre, &omega = body.angularVelocity;
            return WallKinematics{x, body.velocity + omega.cross(r),
                                  body.acceleration + body.angularAcceleration.cross(r) + omega.cross(omega.cross(r))};
        });
    }

    std::vector<FloatingSpec> specs_;
    std::vector<int> bodyOfWall_;          // per wall body: its entry in Simulation::bodies, or -1
    std::vector<double> mu_;               // per fluid
    bool central_ = false;                 // sphSchemes viscousTerm
    std::vector<bool> noSlip_;             // per wall body
    Vector3 gravity_ = Vector3::Zero();
    BodyContact<D> contact_;
    std::vector<BodyLoad> viscous_;        // per body, of the advection step
    double maxSpeed_ = 0;
};

namespace {
const RegisterEffect<FloatingBodies> registered{{
    .name = "floatingBodies",
    .description = "wall bodies that the fluid's pressure and viscous forces, their weight and their contacts move "
                   "as rigid bodies (implied by a wall's floating entry)",
    .implied = [](const CaseSetup& s) {
        return std::any_of(s.physics.walls.begin(), s.physics.walls.end(), [](const auto& w) { return w.floating; });
    }}};
}

} // namespace sluice
