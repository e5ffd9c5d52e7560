#include "io/BodyStates.hpp"

#include "case/Dict.hpp"
#include "io/TimeDirectory.hpp"

#include <fmt/format.h>

#include <cmath>

namespace sluice {

namespace {

std::string list(const double* x, int n) {
    std::string out = "[";
    for (int k = 0; k < n; ++k) out += (k ? ", " : "") + yamlNumber(x[k]);
    return out + "]";
}

Eigen::Vector3d vector3(const Dict& d, const char* key) {
    const auto v = d.numbers(key, 3);
    return {v[0], v[1], v[2]};
}

} // namespace

std::string bodyStatesText(const std::string& timeName, const std::vector<RigidBodyState>& bodies) {
    std::string text = fmt::format("# {}/bodies: the floating bodies' state (orientation: unit quaternion w, x, y, z "
                                   "from the starting pose; inertia about the centre in that pose: xx, yy, zz, xy, "
                                   "xz, yz)\n", timeName);
    for (const auto& b : bodies) {
        const Eigen::Quaterniond& q = b.orientation;
        const double quaternion[4] = {q.w(), q.x(), q.y(), q.z()};
        const Eigen::Matrix3d& I = b.inertia;
        const double inertia[6] = {I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)};
        text += fmt::format("{}:\n  centre: {}\n  startCentre: {}\n  orientation: {}\n  velocity: {}\n  angularMomentum: {}\n  angularVelocity: {}\n"
                            "  acceleration: {}\n  angularAcceleration: {}\n  mass: {}\n  inertia: {}\n",
                            b.name, list(b.centre.data(), 3), list(b.startCentre.data(), 3), list(quaternion, 4), list(b.velocity.data(), 3),
                            list(b.angularMomentum.data(), 3), list(b.angularVelocity.data(), 3),
                            list(b.acceleration.data(), 3),
                            list(b.angularAcceleration.data(), 3), yamlNumber(b.mass), list(inertia, 6));
    }
    return text;
}

std::vector<RigidBodyState> readBodyStates(const std::filesystem::path& file) {
    const Dict all = Dict::read(file, file.string());
    std::vector<RigidBodyState> bodies;
    for (const auto& name : all.keys()) {
        const Dict d = all.sub(name);
        d.allowOnly({"centre", "startCentre", "orientation", "velocity", "angularMomentum", "angularVelocity",
                     "acceleration", "angularAcceleration",
                     "mass", "inertia"});
        RigidBodyState b;
        b.name = name;
        b.centre = vector3(d, "centre");
        b.startCentre = vector3(d, "startCentre");
        const auto q = d.numbers("orientation", 4);
        b.orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
        if (std::abs(b.orientation.norm() - 1) > 1e-9)
            d.fail("orientation", fmt::format("must be a unit quaternion, its norm is {}", b.orientation.norm()));
        b.velocity = vector3(d, "velocity");
        b.angularMomentum = vector3(d, "angularMomentum");
        b.angularVelocity = vector3(d, "angularVelocity");
        b.acceleration = vector3(d, "acceleration");
        b.angularAcceleration = vector3(d, "angularAcceleration");
        b.mass = d.positive("mass");
        const auto I = d.numbers("inertia", 6);
        b.inertia << I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2];
        bodies.push_back(std::move(b));
    }
    return bodies;
}

} // namespace sluice
