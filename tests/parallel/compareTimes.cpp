// compareTimes A B: whether two written times (time directories) hold the same particles in the same state,
// matched by id, and the same floating bodies: every field's largest difference relative to its largest
// magnitude, and the exit status 0 when all are within -tolerance (default 0: the same bits), 1 otherwise; the
// fields are listed where any differs.
// What the decomposed runs are checked by.
#include "case/Arguments.hpp"
#include "io/TimeDirectory.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>

using namespace sluice;

namespace {

template <int D> int compare(const std::filesystem::path& a, const std::filesystem::path& b, double tolerance) {
    const TimeState<D> A = readTimeDirectory<D>(a), B = readTimeDirectory<D>(b);
    const Particles<D>&P = A.particles, &Q = B.particles;
    std::map<std::int64_t, std::size_t> inQ;
    for (std::size_t j = 0; j < Q.size(); ++j) inQ[Q.id[j]] = j;
    if (P.size() != Q.size() || inQ.size() != Q.size()) {
        fmt::print("{} and {}: {} and {} particles, not the same set\n", a.string(), b.string(), P.size(), Q.size());
        return 1;
    }
    double worst = 0;
    std::string report;
    auto field = [&](const char* name, const std::function<double(const Particles<D>&, std::size_t)>& value) {
        double difference = 0, scale = 0;
        std::size_t differing = 0;
        for (std::size_t i = 0; i < P.size(); ++i) {
            const auto j = inQ.find(P.id[i]);
            if (j == inQ.end()) throw std::runtime_error(fmt::format("particle {} is missing from {}", P.id[i], b.string()));
            const double x = value(P, i), y = value(Q, j->second);
            difference = std::max(difference, std::abs(x - y));
            scale = std::max(scale, std::abs(x));
            differing += x != y;
        }
        const double relative = difference / (scale > 0 ? scale : 1.0);
        worst = std::max(worst, relative);
        report += fmt::format("  {:<12} largest difference {:.3e} ({:.3e} relative), {} particles differ\n", name,
                              difference, relative, differing);
    };
    for (int k = 0; k < D; ++k) {
        field(fmt::format("position {}", k).c_str(), [k](const auto& S, std::size_t i) { return S.pos[i][k]; });
        field(fmt::format("velocity {}", k).c_str(), [k](const auto& S, std::size_t i) { return S.vel[i][k]; });
    }
    field("density", [](const auto& S, std::size_t i) { return S.rho[i]; });
    field("pressure", [](const auto& S, std::size_t i) { return S.p[i]; });
    field("drho/dt", [](const auto& S, std::size_t i) { return S.drho[i]; });
    field("mass", [](const auto& S, std::size_t i) { return S.mass[i]; });
    field("kind", [](const auto& S, std::size_t i) { return static_cast<double>(S.kind[i]); });
    if (A.bodies.size() != B.bodies.size()) {
        fmt::print("{} and {}: {} and {} floating bodies\n", a.string(), b.string(), A.bodies.size(), B.bodies.size());
        return 1;
    }
    for (std::size_t k = 0; k < A.bodies.size(); ++k) {
        const RigidBodyState &x = A.bodies[k], &y = B.bodies[k];
        const auto body = [&](const std::string& what, const auto& u, const auto& v) {
            const double scale = u.cwiseAbs().maxCoeff();
            const double relative = (u - v).cwiseAbs().maxCoeff() / (scale > 0 ? scale : 1.0);
            worst = std::max(worst, relative);
            report += fmt::format("  body {} {:<16} {:.3e} relative\n", x.name, what, relative);
        };
        body("centre", x.centre, y.centre);
        body("orientation", x.orientation.coeffs(), y.orientation.coeffs());
        body("velocity", x.velocity, y.velocity);
        body("angularMomentum", x.angularMomentum, y.angularMomentum);
    }
    const bool same = worst <= tolerance;
    if (worst > 0) fmt::print("{}", report);
    fmt::print("{} and {}: {}\n", a.string(), b.string(),
               worst == 0 ? "the same bits" : fmt::format("largest relative difference {:.3e}{}", worst, same ? "" : ", above the tolerance"));
    return same ? 0 : 1;
}

} // namespace

int main(int argc, char** argv) {
    Arguments args("compareTimes", "Compares the particles of two written times (time directories), by id.",
                   {{"dimension", "D", "2 or 3"}, {"tolerance", "X", "largest relative difference allowed (default 0)"},
                    {"a", "DIR", "one time directory"}, {"b", "DIR", "the other"}});
    try {
        if (!args.parse(argc, argv)) return 0;
        const double tolerance = std::stod(args.get("tolerance", "0"));
        if (!args.has("a") || !args.has("b")) throw std::invalid_argument("-a and -b name the two time directories");
        return args.getInt("dimension", 2) == 3 ? compare<3>(args.get("a"), args.get("b"), tolerance)
                                                : compare<2>(args.get("a"), args.get("b"), tolerance);
    } catch (const std::exception& e) {
        fmt::print(stderr, "error: {}\n", e.what());
        return 2;
    }
}
