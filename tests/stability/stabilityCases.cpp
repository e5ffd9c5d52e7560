// stabilityCases: hard cases run long enough to show trouble, each checked at every written time for
//   - no NaN or Inf in any field (the solver also stops on one),
//   - no fluid particle outside the fluid's container (through a wall, or out of the domain): zero. A particle is
//     through a wall once it is past the wall's first particle layer, dx/2 beyond the wall's surface: closer in,
//     the wall particles still push it back;
//   - the density error max |rho/rho0 - 1| under the case's bound,
//   - the total energy E = sum m (|v|^2/2 - g.x + e(rho)) never above its initial value by more than the case's
//     tolerance (no case has an energy source: walls are fixed, there is no inflow),
//   - no particle pair closer than 0.3 dx (clumping), at the start of every advection step (the solver's monitor,
//     which the run's log reports) and at the written times (which say where).
// `stabilityCases` runs the short versions (CI); `stabilityCases -full` the lengths the cases are named for.
// Prints one table row per case and exits non-zero when any check fails.
#include "../physics/TestCase.hpp"
#include "core/Simulation.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>
#include <cstring>
#include <functional>
#include <iostream>
#include <random>
#include <set>

using namespace sluice;

namespace {

constexpr double minimumPairDistance = 0.3;   // dx: closer than this, particles have clumped

// The bounds, per case below. Density error: weak compressibility keeps |rho/rho0 - 1| near Ma^2 = 0.01 at the
// reference speed (c0 = 10 Umax), and near U/c0 in an impact (the water hammer); each bound leaves a factor of
// about 1.5-2 above that estimate. Energy: no case has a source, so any rise is numerical. The still tanks' is
// 1e-4 of E0 (E0 ~ M g H/2: the energy of lifting all the water by 1e-4 H/2, 0.0015 dx); the moving cases',
// 1e-3 of E0 (in the dam break, were it kinetic energy spread over the water, a speed of 0.03 sqrt(g H)).
struct Bounds {
    double densityError;       // max |rho/rho0 - 1|
    double energyRise;         // max (E - E0) / E0
};

struct StabilityCase {
    std::string name;
    std::string tutorial;
    std::function<void(cases::TestCase&)> edit;     // applied before generating the particles
    std::function<void(cases::TestCase&)> perturb;  // applied to 0/ after generating (may be empty)
    double shortEnd, fullEnd;                       // s
    Vec<2> containerLo, containerHi;                // the walls' surfaces, or the domain (2-D cases)
    Bounds bounds;
};

struct Measured {
    bool finite = true;
    std::size_t escaped = 0;     // particles through a wall, or out of the domain, at some written time
    double farthestOut = -1e300; // dx past the container's edge (negative: inside)
    double densityError = 0, energyRise = 0, closestPair = 1e300;   // closest pair of the written times, in dx
    double closestInRun = 1e300;   // the solver's monitor: the closest pair at the start of every advection step
    double closestTime = 0;
    Vec<2> closestAt = Vec<2>::Zero();
    bool closestToWall = false;
    double end = 0, wall = 0;
    long steps = 0;
    std::size_t particles = 0;
};

template <int D> double totalEnergy(const TimeState<D>& s, const EquationOfState& eos, const Vec<D>& g) {
    const auto& P = s.particles;
    double e = 0;
    for (std::size_t i = 0; i < P.nFluid; ++i)
        e += P.mass[i] * (0.5 * P.vel[i].squaredNorm() - g.dot(P.pos[i]) + eos.internalEnergy(P.rho[i]));
    return e;
}

struct ClosestPair {
    double distance = 1e300;   // in dx
    Vec<2> at = Vec<2>::Zero();
    bool wall = false;   // the partner is a wall particle
};

// The closest fluid-fluid or fluid-wall pair, in units of dx, and where it is.
ClosestPair closestPair(const Particles<2>& P, const Box<2>& grid, double dx) {
    NeighbourSearch<2> search(grid, 2.0 * dx);
    search.build(P);
    ClosestPair closest;
    for (std::size_t i = 0; i < P.nFluid; ++i)
        for (std::size_t k = search.rowBegin(i); k < search.rowEnd(i); ++k) {
            const std::uint32_t j = search.neighbours()[k];
            const double r = grid.separation(P.pos[i], P.pos[j]).norm() / dx;
            if (r < closest.distance) closest = {r, P.pos[i], P.kind[j] == Kind::wall};
        }
    return closest;
}

Measured run(const StabilityCase& c, bool full) {
    cases::TestCase tc(c.tutorial, "stability." + c.name);
    c.edit(tc);
    tc.set("system/controlDict", "endTime", fmt::format("{}", full ? c.fullEnd : c.shortEnd));
    tc.set("system/controlDict", "writeInterval", fmt::format("{}", (full ? c.fullEnd : c.shortEnd) / 40));
    tc.generate<2>();
    if (c.perturb) c.perturb(tc);
    Measured m;
    const auto start = std::chrono::steady_clock::now();
    const int status = tc.run();
    m.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (status != 0) {
        m.finite = tc.log().find("non-finite") == std::string::npos;
        std::cerr << tc.log();
    }
    const std::string monitor = "Closest particle pair of the run: ";
    if (const auto at = tc.log().find(monitor); at != std::string::npos)
        m.closestInRun = std::stod(tc.log().substr(at + monitor.size()));
    const PhysicalProperties physics = PhysicalProperties::read(tc.dir());
    const EquationOfState eos = physics.fluids.at(0).equationOfState();   // the cases have one fluid
    const Vec<2> g(physics.gravity[0], physics.gravity[1]);
    double e0 = 0;
    std::set<std::int64_t> escaped;   // by particle id
    for (const auto& [t, name] : tc.times()) {
        const auto s = tc.read<2>(name);
        const auto& P = s.particles;
        if (name == "0") e0 = totalEnergy(s, eos, g);
        for (std::size_t i = 0; i < P.nFluid; ++i) {
            bool finite = P.pos[i].allFinite() && P.vel[i].allFinite() && std::isfinite(P.rho[i]) && std::isfinite(P.p[i]);
            m.finite = m.finite && finite;
            const double outside = std::max((c.containerLo - P.pos[i]).maxCoeff(), (P.pos[i] - c.containerHi).maxCoeff());
            m.farthestOut = std::max(m.farthestOut, outside / s.info.spacing);
            if (outside > 0.5 * s.info.spacing) escaped.insert(P.id[i]);
            m.densityError = std::max(m.densityError, std::abs(P.rho[i] / eos.rho0() - 1));
        }
        m.energyRise = std::max(m.energyRise, (totalEnergy(s, eos, g) - e0) / std::abs(e0));
        const Box<2> grid = caseGrid(physics, P, 2 * s.info.spacing);
        if (const ClosestPair pair = closestPair(P, grid, s.info.spacing); pair.distance < m.closestPair) {
            m.closestPair = pair.distance;
            m.closestTime = t;
            m.closestAt = pair.at;
            m.closestToWall = pair.wall;
        }
        m.end = t;
        m.steps = s.info.step;
        m.particles = P.nFluid;
    }
    m.escaped = escaped.size();
    return m;
}

std::vector<StabilityCase> stabilityCases() {
    const double H = 0.6, g = 9.81, T = std::sqrt(H / g);   // the dam break's length and time scales
    auto damBreak = [](double dx) {
        return [dx](cases::TestCase& c) { c.set("system/particleDict", "dx", fmt::format("{}", dx)); };
    };
    const Vec<2> tankLo(0, 0), tankHi(3.22, 1.8);
    std::vector<StabilityCase> list;
    // Impact on the far wall (T 2.5), the overturning jet and its re-entry (T 5-6), sloshing back (T 8-20). The
    // front hits the wall at about sqrt(2 g H) = Umax: a water hammer of up to Umax / c0 = 0.1 at a single particle,
    // 0.05 over the impact's first rows: density bound 0.08.
    list.push_back({"damBreak H/30 to T 20", "damBreak2D", damBreak(0.02), {}, 6 * T, 20 * T, tankLo, tankHi, {0.08, 1e-3}});
    list.push_back({"damBreak H/10 to T 20", "damBreak2D", damBreak(0.06), {}, 6 * T, 20 * T, tankLo, tankHi, {0.08, 1e-3}});
    list.push_back({"damBreak H/60 to T 20", "damBreak2D", damBreak(0.01), {}, 3 * T, 20 * T, tankLo, tankHi, {0.08, 1e-3}});
    // Still water, H = 0.9 m, g = 1: T = sqrt(H/g) = 0.95 s. The hydrostatic density at the bottom is
    // g H / c0^2 = 0.01 above rho0: density bound 0.02.
    list.push_back({"still water to T 100", "hydrostaticTank2D", [](cases::TestCase&) {}, {}, 20 * 0.9487, 100 * 0.9487,
                    Vec<2>(0, 0), Vec<2>(2, 1.2), {0.02, 1e-4}});
    // The same tank closed and brim-full, every particle moved randomly by up to 0.2 dx. Without a free surface it
    // is set up as the enclosed flows are: the density is the kernel sum (densitySummation), which sees the
    // disorder, and the transport-velocity correction spreads the particles that the disorder left crowded.
    list.push_back({"perturbed lattice 0.2 dx", "hydrostaticTank2D",
                    [](cases::TestCase& c) {
                        c.append("system/sphSchemes", "densitySummation: true\ntransportVelocity: { coefficient: 0.2 }\n");
                        c.write("system/particleDict",
                                "dx: 0.03\nregions:\n  - { type: tank, wall: tank, min: [0, 0], max: [2, 0.9], layers: 3 }\n"
                                "  - { type: box, fluid: water, min: [0, 0], max: [2, 0.9], hydrostatic: true }\n");
                    },
                    [](cases::TestCase& c) {
                        auto s = c.read<2>("0");
                        std::mt19937 random(2017);
                        std::uniform_real_distribution<double> unit(-1, 1);
                        const double dx = s.info.spacing;
                        for (std::size_t i = 0; i < s.particles.nFluid; ++i) {
                            Vec<2> d(unit(random), unit(random));
                            while (d.norm() > 1) d = Vec<2>(unit(random), unit(random));
                            s.particles.pos[i] += 0.2 * dx * d;
                        }
                        writeTimeDirectory(c.dir(), "0", s);
                    },
                    10 * 0.9487, 100 * 0.9487, Vec<2>(0, 0), Vec<2>(2, 0.9), {0.02, 1e-4}});
    // Taylor-Green at Re = 1000 (nu = 1e-3), periodic: the container is the periodic box. Ma = 0.1: density
    // bound 0.02.
    list.push_back({"Taylor-Green Re 1000 to t 5", "taylorGreen2D",
                    [](cases::TestCase& c) {
                        c.write("constant/physicalProperties",
                                "dimension: 2\nfluids:\n  fluid: { rho0: 1, nu: 0.001, eos: { type: linear, c0: 10 } }\n"
                                "periodic: [x, y]\ndomain: { min: [0, 0], max: [1, 1] }\n");
                    },
                    {}, 1.0, 5.0, Vec<2>(-0.02, -0.02), Vec<2>(1.02, 1.02), {0.02, 1e-3}});   // positions wrap once a step: dx of slack
    // A block 0.4 x 0.1 m at 10 m/s into the wall at x = 1, c0 = 33.3 m/s: impact at 0.3 c0, no gravity. The
    // water-hammer density rise is U / c0 = 0.3: density bound 0.45.
    list.push_back({"jet at 0.3 c0 on a wall", "hydrostaticTank2D",
                    [](cases::TestCase& c) {
                        c.write("constant/physicalProperties",
                                "dimension: 2\ngravity: [0, 0]\nfluids:\n  water: { rho0: 1000, nu: 0, eos: { type: linear, "
                                "c0: 33.333 } }\nwalls:\n  tank: { noSlip: false }\n");
                        c.write("system/particleDict",
                                "dx: 0.01\nregions:\n  - { type: tank, wall: tank, min: [0, 0], max: [1, 0.5], layers: 3 }\n"
                                "  - { type: box, fluid: water, min: [0.1, 0.2], max: [0.5, 0.3], velocity: [10, 0] }\n");
                        c.append("system/controlDict", "maxDensityError: 0.5\n");
                        // The schemes of a violent free-surface flow, as the damBreak2D tutorial sets them.
                        c.append("system/sphSchemes", "freeSurfaceReinitialisation: true\nparticleCollisions: { distance: 0.5 }\n");
                    },
                    {}, 0.1, 0.5, Vec<2>(0, 0), Vec<2>(1, 0.5), {0.45, 1e-3}});
    return list;
}

} // namespace

int main(int argc, char** argv) {
    bool full = false;
    std::string only;   // run only the cases whose name contains this
    for (int a = 1; a < argc; ++a) {
        if (std::strcmp(argv[a], "-full") == 0) full = true;
        else if (std::strcmp(argv[a], "-only") == 0 && a + 1 < argc) only = argv[++a];
        else {
            std::cerr << "usage: stabilityCases [-full] [-only NAME-PART]\n";
            return 2;
        }
    }
    fmt::print("{:<30} {:>8} {:>7} {:>7} {:>6} {:>8} {:>13} {:>13} {:>10} {:>7}  {}\n", "case", "fluid", "t end", "steps",
               "finite", "escaped", "max|drho|", "energy rise", "pair/dx", "wall s", "result");
    bool allPass = true;
    std::string closest, edges, failures;
    for (const auto& c : stabilityCases()) {
        if (c.name.find(only) == std::string::npos) continue;
        const Measured m = run(c, full);
        std::vector<std::string> failed;
        if (!m.finite) failed.push_back("a field is not finite");
        if (m.escaped > 0)
            failed.push_back(fmt::format("{} particles left the container, the farthest by {:.2f} dx", m.escaped, m.farthestOut));
        if (m.densityError > c.bounds.densityError) failed.push_back("density error");
        if (m.energyRise > c.bounds.energyRise) failed.push_back("energy rise");
        if (std::min(m.closestPair, m.closestInRun) < minimumPairDistance) failed.push_back("closest pair");
        if (m.end < (full ? c.fullEnd : c.shortEnd) * (1 - 1e-5))   // time names carry 6 digits
            failed.push_back(fmt::format("stopped at t = {:.4g} s", m.end));
        const bool pass = failed.empty();
        allPass = allPass && pass;
        fmt::print("{:<30} {:>8} {:>7.3g} {:>7} {:>6} {:>8} {:>5.3f} < {:<5.3g} {:>+5.0e} < {:<5.0e} {:>4.2f} > {:<3} {:>7.0f}  {}\n",
                   c.name, m.particles, m.end, m.steps, m.finite ? "yes" : "NO", m.escaped, m.densityError,
                   c.bounds.densityError, m.energyRise, c.bounds.energyRise, std::min(m.closestPair, m.closestInRun),
                   minimumPairDistance, m.wall, pass ? "pass" : "FAIL");
        std::fflush(stdout);
        if (!pass) failures += fmt::format("  {}: {}\n", c.name, fmt::join(failed, ", "));
        edges += fmt::format("  {}: {:+.2f} dx\n", c.name, m.farthestOut);
        closest += fmt::format("  {}: {:.2f} dx, {} pair, at t = {:.3g} s near ({:.3f}, {:.3f})\n", c.name,
                               m.closestPair, m.closestToWall ? "fluid-wall" : "fluid-fluid", m.closestTime,
                               m.closestAt.x(), m.closestAt.y());
    }
    // Which columns a row is judged by, and which are only reported: the run's size and cost say what ran, not
    // whether it was stable, and the wall time varies with the machine's load.
    fmt::print("\nbounded: t end (the case's end: a run that stops early fails), finite (yes), escaped (0), max|drho| and\n"
               "energy rise (under the case's bounds), pair/dx (over 0.3). Report only, as what ran and what it cost: fluid\n"
               "(particles), steps (advection), wall s (the machine's load varies it).\n");
    fmt::print("\nclosest pair (report only: where it was; its bound is the table's pair/dx, the least over every advection\n"
               "step from the solver's monitor; below: of the written times):\n{}", closest);
    fmt::print("\nfarthest past the walls' surfaces (report only: its bound is the table's escaped, the particles past\n"
               "+0.5 dx, the first wall layer):\n{}", edges);
    if (!failures.empty()) fmt::print("\nfailed:\n{}", failures);
    return allPass ? 0 : 1;
}
