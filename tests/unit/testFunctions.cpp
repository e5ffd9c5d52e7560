// The function objects against states with known answers, built in memory: a hydrostatic tank (probes, forces),
// a translated block (surgeFront), a block of known height (waterHeight, sampleGrid), blocks at rest and in uniform
// motion (energy); the EOS internal energy against quadrature; -time selection; entry errors word for word.
#include "core/Simulation.hpp"
#include "functions/FunctionObject.hpp"
#include "interaction/PairPasses.hpp"
#include "io/TimeSelection.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <numbers>

#include <unistd.h>

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkXMLImageDataReader.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

using namespace sluice;
namespace fs = std::filesystem;

namespace {

constexpr double rho0 = 1000, g = 9.81, c0 = 30, dx = 0.02;

// A 2-D case: water (linear EOS), gravity -g y, three wall bodies; kernel Wendland C2 at h = 1.3 dx, corrected.
CaseSetup setup2() {
    CaseSetup s;
    s.physics.dimension = 2;
    s.physics.gravity = {0, -g, 0};
    s.physics.fluids = {{.name = "water", .rho0 = rho0, .c0 = c0}};
    s.physics.walls = {{"bottom", true}, {"left", true}, {"right", true}};
    s.dx = dx;
    s.hasWalls = true;
    return s;
}

// Fluid on the lattice of [lo, hi] (particles at lo + dx/2 + k dx), density rho(x), mass rho dx^2.
void addFluid(Particles<2>& P, const Vec<2>& lo, const Vec<2>& hi, const EquationOfState& eos,
              const std::function<double(const Vec<2>&)>& rho) {
    for (double y = lo.y() + dx / 2; y < hi.y(); y += dx)
        for (double x = lo.x() + dx / 2; x < hi.x(); x += dx) {
            const std::size_t i = P.size();
            P.resize(i + 1);
            P.pos[i] = {x, y};
            P.rho[i] = rho(P.pos[i]);
            P.p[i] = eos.pressure(P.rho[i]);
            P.mass[i] = P.rho[i] * dx * dx;
            P.id[i] = static_cast<std::int64_t>(i);
        }
    P.nFluid = P.size();
}

// Water of depth H in a tank of width L: three layers of wall particles, the bottom (body 0) under the whole
// width and the corners, the side walls (bodies 1, 2) beside the water. Hydrostatic density, at rest.
Particles<2> hydrostaticTank(double L, double H, const EquationOfState& eos) {
    Particles<2> P;
    addFluid(P, {0, 0}, {L, H}, eos, [&](const Vec<2>& x) { return eos.density(rho0 * g * (H - x.y())); });
    for (double y = -2.5 * dx; y < H + 3 * dx; y += dx)
        for (double x = -2.5 * dx; x < L + 3 * dx; x += dx) {
            const bool bottom = y < 0, left = x < 0, right = x > L;
            if (!bottom && !left && !right) continue;
            const std::size_t w = P.size();
            P.resize(w + 1);
            P.pos[w] = {x, y};
            P.rho[w] = rho0;
            P.mass[w] = rho0 * dx * dx;
            P.material[w] = bottom ? 0 : left ? 1 : 2;
            P.kind[w] = Kind::wall;
            P.id[w] = static_cast<std::int64_t>(w);
        }
    return P;
}

Box<2> boxAround(const Particles<2>& P, double support) {
    PhysicalProperties none;
    return caseGrid(none, P, support);
}

// A scratch case directory for the output, removed afterwards.
class Functions : public ::testing::Test {
protected:
    void SetUp() override {
        static std::atomic<int> counter{0};
        dir_ = fs::temp_directory_path() / ("sluiceTestFunctions-" + std::to_string(::getpid()) + "-" +
                                            std::to_string(counter++));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    // Builds the function of `yaml` (one controlDict entry) named `name` and samples `P` once.
    void sample(const std::string& name, const std::string& yaml, const Particles<2>& P, double time = 0.5) {
        const Dict entry = Dict::parse(yaml, "system/controlDict");
        auto f = makeFunction<2>(entry, {name, dir_, "0", &setup_});
        const Kernel kernel = caseKernel(setup_, 2);
        const Box<2> grid = boxAround(P, kernel.support());
        f->execute(Snapshot<2>(time, P, kernel, grid, setup_, {}));
    }
    // The numbers of the last row of postProcessing/<name>/0/<file>, and its column line.
    std::vector<double> lastRow(const std::string& name, const std::string& file, std::string* columns = nullptr) const {
        std::ifstream in(dir_ / "postProcessing" / name / "0" / file);
        EXPECT_TRUE(in.good()) << "no " << file;
        std::string line, last;
        while (std::getline(in, line)) {
            if (line.starts_with("#")) continue;
            if (columns && columns->empty()) *columns = line;
            last = line;
        }
        std::vector<double> out;
        std::stringstream row(last);
        for (std::string cell; std::getline(row, cell, ',');) out.push_back(std::strtod(cell.c_str(), nullptr));
        return out;
    }
    std::string errorOf(const std::string& yaml) {
        try {
            sample("f", yaml, hydrostaticTank(0.4, 0.2, setup_.physics.fluids[0].equationOfState()));
        } catch (const CaseError& e) {
            return e.what();
        }
        return "no error";
    }

    fs::path dir_;
    CaseSetup setup_ = setup2();
};

} // namespace

// In the bulk, the Shepard average of the linear hydrostatic field is exact up to the lattice quadrature of the
// kernel's first moment at an off-lattice point: 0.1 % is ample (and the settled-tank test in physicsTests, 3 %,
// carries the solver's own hydrostatic error).
TEST_F(Functions, ProbesReadTheHydrostaticPressure) {
    const double L = 1.0, H = 0.5;
    const auto P = hydrostaticTank(L, H, setup_.physics.fluids[0].equationOfState());
    sample("probe", "{ type: probes, points: [[0.513, 0.1], [0.371, 0.237], [5, 5]], interval: 0.1 }", P);
    std::string columns;
    const auto row = lastRow("probe", "probes.csv", &columns);
    EXPECT_EQ(columns, "time,p0,Ux0,Uy0,p1,Ux1,Uy1,p2,Ux2,Uy2");
    ASSERT_EQ(row.size(), 10u);
    EXPECT_DOUBLE_EQ(row[0], 0.5);
    EXPECT_NEAR(row[1], rho0 * g * (H - 0.1), 1e-3 * rho0 * g * (H - 0.1));
    EXPECT_NEAR(row[4], rho0 * g * (H - 0.237), 1e-3 * rho0 * g * (H - 0.237));
    EXPECT_DOUBLE_EQ(row[2], 0.0);
    EXPECT_TRUE(std::isnan(row[7])) << "a probe with no fluid in reach reads NaN";
}

// A probe on a moving body samples where the body has carried it: a point given at t = 0, on a wall sliding
// down at 0.2 m/s, reads at t = 0.5 s what a fixed probe 0.1 m lower reads. A fixed body is refused.
TEST_F(Functions, ProbesMoveWithTheirBody) {
    const double L = 1.0, H = 0.5;
    setup_.physics.walls[2].moving = true;
    setup_.physicsDict = Dict::parse("walls: { right: { motion: { type: linear, velocity: [0, -0.2] } } }",
                                     "constant/physicalProperties");
    const auto P = hydrostaticTank(L, H, setup_.physics.fluids[0].equationOfState());
    sample("moving", "{ type: probes, body: right, points: [[0.513, 0.2]], interval: 0.1 }", P);
    sample("fixed", "{ type: probes, points: [[0.513, 0.1]], interval: 0.1 }", P);
    const auto moving = lastRow("moving", "probes.csv"), fixed = lastRow("fixed", "probes.csv");
    ASSERT_EQ(moving.size(), 4u);
    EXPECT_EQ(moving[1], fixed[1]);
    EXPECT_NEAR(moving[1], rho0 * g * (H - 0.1), 1e-3 * rho0 * g * (H - 0.1));
    EXPECT_EQ(errorOf("{ type: probes, body: left, points: [[0.1, 0.1]], interval: 0.1 }"),
              "system/controlDict:1: key 'body': no moving or floating wall 'left' in constant/physicalProperties; "
              "they are: right");
}

// On a floating body the points follow its state: a point given in the starting pose, on a body that has moved
// by d and turned by 90 degrees about its centre, reads what a fixed probe at c + R (X - c0) reads.
TEST_F(Functions, ProbesFollowAFloatingBody) {
    const double L = 1.0, H = 0.5;
    setup_.physics.walls[1].floating = true;
    const auto P = hydrostaticTank(L, H, setup_.physics.fluids[0].equationOfState());
    RigidBodyState body;
    body.name = "left";
    body.startCentre = Eigen::Vector3d(0.3, 0.3, 0);
    body.centre = Eigen::Vector3d(0.5, 0.25, 0);
    body.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()));
    auto f = makeFunction<2>(Dict::parse("{ type: probes, body: left, points: [[0.4, 0.3]], interval: 0.1 }",
                                         "system/controlDict"), {"floating", dir_, "0", &setup_});
    const Kernel kernel = caseKernel(setup_, 2);
    const Box<2> grid = boxAround(P, kernel.support());
    f->execute(Snapshot<2>(0.5, P, kernel, grid, setup_, {body}));
    sample("fixed", "{ type: probes, points: [[0.5, 0.35]], interval: 0.1 }", P);   // 0.1 along x turned to y
    const auto moved = lastRow("floating", "probes.csv"), fixed = lastRow("fixed", "probes.csv");
    ASSERT_EQ(moved.size(), 4u);
    EXPECT_NEAR(moved[1], fixed[1], 1e-9 * fixed[1]);
    EXPECT_NEAR(moved[1], rho0 * g * (H - 0.35), 1e-3 * rho0 * g * (H - 0.35));
}

// A sensor on the floor reads the hydrostatic rho0 g H: every fluid particle's pressure extrapolated to the wall
// along the vertical is that value up to the EOS density in rho_i g y_i (0.05 % here), and the face mean of a
// uniform field is the field. A sensor on the side wall above the water is dry and reads 0. A normal into the
// wall, or a point with no wall near, is the entry's error at the first sample, before the run steps.
TEST_F(Functions, WallPressureIsTheHydrostaticWallStateOnTheFloor) {
    const double L = 1.0, H = 0.5, exact = rho0 * g * H;
    const auto P = hydrostaticTank(L, H, setup_.physics.fluids[0].equationOfState());
    sample("floor", "{ type: wallPressure, points: [[0.513, 0], [0.2, 0]], normal: [0, 1], diameter: 0.03, "
                    "interval: 0.001 }", P);
    sample("dry", "{ type: wallPressure, points: [[0, 0.555]], normal: [1, 0], diameter: 0.01, interval: 0.001 }", P);
    std::string columns;
    const auto floor = lastRow("floor", "wallPressure.csv", &columns), dry = lastRow("dry", "wallPressure.csv");
    EXPECT_EQ(columns, "time,p0,p1");
    ASSERT_EQ(floor.size(), 3u);
    EXPECT_NEAR(floor[1], exact, 1e-3 * exact);
    EXPECT_NEAR(floor[2], exact, 1e-3 * exact);
    ASSERT_EQ(dry.size(), 2u);
    EXPECT_EQ(dry[1], 0.0);
    EXPECT_EQ(errorOf("{ type: wallPressure, points: [[0.5, 0]], normal: [0, -1], diameter: 0.01, interval: 1 }"),
              "system/controlDict:1: key 'normal': at sensor 0 ([0.5, 0]) it points into the wall; it must point "
              "into the fluid");
    EXPECT_EQ(errorOf("{ type: wallPressure, points: [[0.2, 0.1]], normal: [0, 1], diameter: 0.01, interval: 1 }"),
              "system/controlDict:1: key 'points': sensor 0 at [0.2, 0.1] has no wall particle within 2h = 0.052 m: "
              "it is not on a wall");
}

// The particles of P for which keep(i) holds, in their order.
Particles<2> keepOnly(const Particles<2>& P, const std::function<bool(std::size_t)>& keep) {
    std::vector<std::size_t> kept;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (keep(i)) kept.push_back(i);
    Particles<2> out = P;
    out.forEachArray([&](auto& a) {
        std::decay_t<decltype(a)> values;
        for (const std::size_t i : kept) values.push_back(a[i]);
        a.swap(values);
    });
    out.nFluid = static_cast<std::size_t>(std::count_if(kept.begin(), kept.end(), [&](std::size_t i) { return i < P.nFluid; }));
    return out;
}

// A decomposed run gathers for probes, wallPressure and waterHeight only the particles in the regions they read, in
// their order, and a serial run's snapshot searches only those: a sample of those alone gives the numbers of a
// sample of the whole state (the same terms in the same order), from a small part of it. What makes a region too
// small show: a field that varies along the wall and across the probes' reach, a water surface that is higher away
// from the gauges (a scan from the highest fluid anywhere would start elsewhere), probes on a moving wall (the
// region must be where the wall has carried them). A function that reads the whole state says so.
TEST_F(Functions, PointFunctionsNeedOnlyTheRegionsTheyRead) {
    setup_.physics.walls[2].moving = true;
    setup_.physicsDict = Dict::parse("walls: { right: { motion: { type: linear, velocity: [0, -0.2] } } }",
                                     "constant/physicalProperties");
    const auto tank = hydrostaticTank(1.0, 0.5, setup_.physics.fluids[0].equationOfState());
    auto P = keepOnly(tank, [&](std::size_t i) { return i >= tank.nFluid || tank.pos[i].x() > 0.7 || tank.pos[i].y() < 0.3; });
    for (std::size_t i = 0; i < P.nFluid; ++i) {
        P.p[i] += 500 * std::sin(9 * P.pos[i].x() + 4 * P.pos[i].y());
        P.vel[i] = {std::sin(3 * P.pos[i].x()), std::cos(5 * P.pos[i].y())};
        if (P.pos[i].x() > 0.7) P.pos[i].y() += 0.0013;   // the higher water's top off the gauges' dx/4 scan grid
    }
    const Kernel kernel = caseKernel(setup_, 2);
    const Box<2> grid = boxAround(P, kernel.support());
    const std::vector<RigidBodyState> noBodies;   // a Snapshot keeps references
    const Snapshot<2> whole(0.5, P, kernel, grid, setup_, noBodies);
    const std::vector<std::pair<std::string, std::string>> functions{
        {"probes.csv", "{ type: probes, points: [[0.513, 0.1], [0.371, 0.237]], interval: 0.1 }"},
        {"probes.csv", "{ type: probes, body: right, points: [[0.513, 0.2], [0.3, 0.35]], interval: 0.1 }"},
        {"wallPressure.csv", "{ type: wallPressure, points: [[0.513, 0], [0.2, 0]], normal: [0, 1], diameter: 0.03, "
                             "interval: 0.001 }"},
        {"waterHeight.csv", "{ type: waterHeight, points: [[0.513], [0.2]], interval: 0.1 }"},
        {"waterHeight.csv", "{ type: waterHeight, points: [[0.513], [0.2]], interval: 0.1, measure: depth }"}};
    for (const auto& [file, yaml] : functions) {
        const Dict entry = Dict::parse(yaml, "system/controlDict");
        auto fromWhole = makeFunction<2>(entry, {"whole", dir_, "0", &setup_});
        auto fromRegions = makeFunction<2>(entry, {"regions", dir_, "0", &setup_});
        auto fromSearch = makeFunction<2>(entry, {"search", dir_, "0", &setup_});
        const auto regions = fromRegions->reads(whole);
        ASSERT_TRUE(regions) << yaml;
        const Particles<2> near = keepOnly(P, [&](std::size_t i) {
            return std::any_of(regions->begin(), regions->end(), [&](const Region<2>& r) { return r.holds(grid, P.pos[i]); });
        });
        EXPECT_LT(near.size(), P.size() / 4) << yaml;
        fromWhole->execute(whole);
        fromRegions->execute(Snapshot<2>(0.5, near, kernel, grid, setup_, noBodies));
        fromSearch->execute(Snapshot<2>(0.5, P, kernel, grid, setup_, noBodies, regions));   // what a serial run hands
        const auto a = lastRow("whole", file), b = lastRow("regions", file);
        ASSERT_GT(a.size(), 1u) << yaml;
        EXPECT_EQ(a, b) << yaml;
        EXPECT_EQ(a, lastRow("search", file)) << yaml;
        fs::remove_all(dir_ / "postProcessing");
    }
    EXPECT_FALSE(makeFunction<2>(Dict::parse("{ type: energy, interval: 0.1 }", "system/controlDict"),
                                 {"energy", dir_, "0", &setup_})->reads(whole));
}

// The run hands a wallPressure function every acoustic sub-step; it writes at start + k interval. Without gravity
// the wall state is the fluid's own uniform pressure, so the signal is what the test sets at each sub-step. A
// signal linear in time is interpolated exactly between irregular sub-steps; a step from 0 to 1000 Pa between
// sub-steps at 0.5 and 1 ms gives, behind a 1 ms window, the exact means of the interpolated signal: 250 Pa over
// [0, 1] ms and 1000 Pa over [1, 2] ms. A sample at an advection step's end, already taken as a sub-step, is not
// counted twice.
TEST_F(Functions, WallPressureInterpolatesAndAveragesBetweenSubSteps) {
    setup_.physics.gravity = {0, 0, 0};
    auto P = hydrostaticTank(1.0, 0.5, setup_.physics.fluids[0].equationOfState());
    const Kernel kernel = caseKernel(setup_, 2);
    const Box<2> grid = boxAround(P, kernel.support());
    const std::vector<RigidBodyState> noBodies;   // a Snapshot keeps references
    auto run = [&](const std::string& name, const std::string& keys, const std::vector<std::pair<double, double>>& signal) {
        auto f = makeFunction<2>(Dict::parse("{ type: wallPressure, points: [[0.5, 0]], normal: [0, 1], "
                                             "diameter: 0.02, interval: 0.001" + keys + " }", "system/controlDict"),
                                 {name, dir_, "0", &setup_});
        EXPECT_TRUE(f->followsSubSteps());
        for (std::size_t k = 0; k < signal.size(); ++k) {
            for (std::size_t i = 0; i < P.nFluid; ++i) P.p[i] = signal[k].second;
            const Snapshot<2> s(signal[k].first, P, kernel, grid, setup_, noBodies);
            if (k == 0) f->execute(s);
            else f->record(s);
            if (k == 2) f->execute(s);   // the advection step ends at this sub-step
        }
        std::ifstream in(dir_ / "postProcessing" / name / "0" / "wallPressure.csv");
        std::vector<std::pair<double, double>> rows;
        for (std::string line; std::getline(in, line);) {
            if (line.starts_with("#") || line.starts_with("time")) continue;
            const auto comma = line.find(',');
            rows.emplace_back(std::stod(line.substr(0, comma)), std::stod(line.substr(comma + 1)));
        }
        return rows;
    };
    auto linear = [](double t) { return 1000.0 + 2e6 * t; };
    std::vector<std::pair<double, double>> ramp;
    for (double t : {0.0, 0.0003, 0.0011, 0.0016, 0.0029}) ramp.emplace_back(t, linear(t));
    const auto interpolated = run("ramp", "", ramp);
    ASSERT_EQ(interpolated.size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_NEAR(interpolated[k].first, 0.001 * static_cast<double>(k), 1e-15);
        EXPECT_NEAR(interpolated[k].second, linear(0.001 * static_cast<double>(k)), 1e-9);
    }
    const auto step = run("step", ", window: 0.001", {{0, 0}, {0.0005, 0}, {0.001, 1000}, {0.002, 1000}});
    ASSERT_EQ(step.size(), 3u);
    EXPECT_DOUBLE_EQ(step[0].second, 0.0);
    EXPECT_NEAR(step[1].second, 250.0, 1e-9);
    EXPECT_NEAR(step[2].second, 1000.0, 1e-9);
}

// The force is the reaction to the wall terms of the solver's momentum equation: summed over all bodies it is
// -sum_i m_i (dv_i/dt - g), with dv_i/dt from the solver's own momentum pass and wall model (the velocity
// reflected at the wall normal from the wall particles in the support; fluid-fluid pairs cancel). The fluid
// moves, so a force mirrored otherwise (along e_iw) would differ.
TEST_F(Functions, ForcesAreTheReactionToTheMomentumEquationsWallTerms) {
    const double L = 1.0, H = 0.5;
    const auto eos = setup_.physics.fluids[0].equationOfState();
    auto P = hydrostaticTank(L, H, eos);
    for (std::size_t i = 0; i < P.nFluid; ++i) P.vel[i] = {0.05 * std::sin(7 * P.pos[i].y()), 0.03 * P.pos[i].x()};
    Vec<2> total = Vec<2>::Zero();
    double moment = 0;
    for (const char* body : {"bottom", "left", "right"}) {
        sample(body, fmt::format("{{ type: forces, body: {}, CofR: [0.5, 0], interval: 0.1 }}", body), P);
        const auto row = lastRow(body, "forces.csv");
        ASSERT_EQ(row.size(), 10u);   // total, pressure, viscous (zero: no viscosity here)
        total += Vec<2>(row[1], row[2]);
        moment += row[3];
    }
    const Kernel kernel = caseKernel(setup_, 2);
    const Box<2> box = boxAround(P, kernel.support());
    NeighbourSearch<2> ns(box, kernel.support());
    ns.build(P);
    std::vector<double> volume(P.size());
    for (std::size_t j = 0; j < P.size(); ++j) volume[j] = P.mass[j] / P.rho[j];
    const std::vector<Vec<2>> prior(P.nFluid, Vec<2>(0, -g));
    std::vector<Vec<2>> normals;
    wallNormals(P, ns, kernel, normals);
    const PairInputs<2> in{P, volume.data(), prior.data(), ns, {&eos}, {&P, {&eos}, prior.data(), normals.data()}};
    Vec<2> expected = Vec<2>::Zero();
    for (std::size_t i = 0; i < P.nFluid; ++i) {
        const Vec<2> a = momentum(in, RiemannScheme{{3.0, true}}, LiveGeometry<2, false>{P.pos.data(), &box, &kernel}, i);
        expected -= P.mass[i] * (a - prior[i]);
    }
    // To the CSV's 9 significant digits: half a unit in the 9th digit of each body's force, three bodies.
    EXPECT_NEAR(total.x(), expected.x(), 3 * 5e-9 * expected.norm());
    EXPECT_NEAR(total.y(), expected.y(), 3 * 5e-9 * expected.norm());
    EXPECT_TRUE(std::isfinite(moment));
}

// The viscous part is the reaction to the no-slip wall term of the laminar viscosity: summed over all bodies it is
// -sum_i m_i a_visc,i with a_visc from the solver's own effect (fluid-fluid pairs cancel, m_i V_j / rho_i being
// symmetric), and the total is the pressure part plus it.
TEST_F(Functions, ViscousForcesAreTheReactionToTheViscousWallTerm) {
    setup_.physics.fluids[0].nu = 1e-3;
    const auto eos = setup_.physics.fluids[0].equationOfState();
    auto P = hydrostaticTank(1.0, 0.5, eos);
    for (std::size_t i = 0; i < P.nFluid; ++i) P.vel[i] = {0.05 * std::sin(7 * P.pos[i].y()), 0.03 * P.pos[i].x()};
    Vec<2> viscous = Vec<2>::Zero();
    for (const char* body : {"bottom", "left", "right"}) {
        sample(body, fmt::format("{{ type: forces, body: {}, interval: 0.1 }}", body), P);
        const auto row = lastRow(body, "forces.csv");
        ASSERT_EQ(row.size(), 10u);
        for (int k = 1; k <= 3; ++k) EXPECT_NEAR(row[k], row[k + 3] + row[k + 6], 1e-8 * std::abs(row[k]) + 1e-12);
        viscous += Vec<2>(row[7], row[8]);
    }
    Simulation<2> sim(setup_, P, boxAround(P, caseKernel(setup_, 2).support()), 0.0, 0);
    sim.refreshNeighbours();
    for (auto& a : sim.priorAcceleration()) a.setZero();
    for (const auto& e : sim.effects())
        if (e->name() == "laminarViscosity") e->addViscousForce(sim, {0.0, 0.0});
    Vec<2> expected = Vec<2>::Zero();
    const auto& Q = sim.particles();
    for (std::size_t i = 0; i < Q.nFluid; ++i) expected -= Q.mass[i] * sim.priorAcceleration()[i];
    ASSERT_GT(expected.norm(), 0.0);
    // To the CSV's 9 significant digits, three bodies.
    EXPECT_NEAR(viscous.x(), expected.x(), 3 * 5e-9 * expected.norm());
    EXPECT_NEAR(viscous.y(), expected.y(), 3 * 5e-9 * expected.norm());
}

// On the bottom alone of still water the force is the hydrostatic pressure rho0 g H over the width L.
TEST_F(Functions, ForceOnTheBottomIsTheHydrostaticLoad) {
    const double L = 1.0, H = 0.5;
    const auto P = hydrostaticTank(L, H, setup_.physics.fluids[0].equationOfState());
    sample("bottom", "{ type: forces, body: bottom, interval: 0.1 }", P);
    const auto row = lastRow("bottom", "forces.csv");
    const double exact = rho0 * g * H * L;
    EXPECT_NEAR(-row[2], exact, 0.01 * exact) << "bottom force " << -row[2] << " N/m, rho0 g H L = " << exact;
    EXPECT_NEAR(row[1], 0.0, 1e-9 * exact);
    // The tank is symmetric about x = L/2: the side walls push equally outwards, with equal and opposite moments
    // about the bottom's centre.
    sample("left", "{ type: forces, body: left, CofR: [0.5, 0], interval: 0.1 }", P);
    sample("right", "{ type: forces, body: right, CofR: [0.5, 0], interval: 0.1 }", P);
    const auto left = lastRow("left", "forces.csv"), right = lastRow("right", "forces.csv");
    EXPECT_LT(left[1], 0.0);
    EXPECT_NEAR(left[1], -right[1], 1e-9 * exact);
    EXPECT_NEAR(left[3], -right[3], 1e-9 * exact);
    // The side load is the hydrostatic rho0 g H^2 / 2, to the resolution of the wall near the free surface.
    EXPECT_NEAR(-left[1], rho0 * g * H * H / 2, 0.03 * rho0 * g * H * H / 2);
    // One entry without `body` reports every body, each with the numbers of its own entry, to the last digit.
    sample("all", "{ type: forces, CofR: [0.5, 0], interval: 0.1 }", P);
    EXPECT_EQ(lastRow("all", "forces_left.csv"), left);
    EXPECT_EQ(lastRow("all", "forces_right.csv"), right);
    sample("bottom0", "{ type: forces, body: bottom, CofR: [0.5, 0], interval: 0.1 }", P);
    EXPECT_EQ(lastRow("all", "forces_bottom.csv"), lastRow("bottom0", "forces.csv"));
}

TEST_F(Functions, SurgeFrontIsTheBlockEdgeAfterTheShift) {
    const auto eos = setup_.physics.fluids[0].equationOfState();
    const double shift = 0.2371;
    Particles<2> P;
    addFluid(P, {shift, 0}, {shift + 0.5, 0.3}, eos, [](const Vec<2>&) { return rho0; });
    // A splashed particle far ahead, and a pair of them: too few neighbours to be the front.
    for (const Vec<2>& x : {Vec<2>(2.0, 0.1), Vec<2>(1.5, 0.05), Vec<2>(1.5 + dx, 0.05)}) {
        const std::size_t i = P.size();
        P.resize(i + 1);
        P.pos[i] = x;
        P.rho[i] = rho0;
        P.mass[i] = rho0 * dx * dx;
    }
    P.nFluid = P.size();
    sample("front", "{ type: surgeFront, axis: x, interval: 0.1 }", P);
    sample("back", "{ type: surgeFront, axis: x, direction: -1, interval: 0.1 }", P);
    sample("top", "{ type: surgeFront, axis: y, interval: 0.1 }", P);
    std::string columns;
    const auto front = lastRow("front", "surgeFront.csv", &columns);
    EXPECT_EQ(columns, "time,front");
    EXPECT_NEAR(front[1], shift + 0.5, 1e-9);
    EXPECT_NEAR(lastRow("back", "surgeFront.csv")[1], shift, 1e-9);
    EXPECT_NEAR(lastRow("top", "surgeFront.csv")[1], 0.3, 1e-9);
}

// The fraction falls to 1/2 at the block's surface, half a spacing above the top row: within dx/2 (it is within a
// few percent of dx on the lattice).
TEST_F(Functions, WaterHeightIsTheBlockHeight) {
    const double H = 0.3137;
    Particles<2> P;
    const auto eos = setup_.physics.fluids[0].equationOfState();
    addFluid(P, {0, 0}, {0.6, H}, eos, [](const Vec<2>&) { return rho0; });
    const double top = P.pos[P.nFluid - 1].y() + dx / 2;   // the lattice's surface
    sample("gauges", "{ type: waterHeight, points: [[0.3], [0.111], [0.9]], interval: 0.1 }", P);
    std::string columns;
    const auto row = lastRow("gauges", "waterHeight.csv", &columns);
    EXPECT_EQ(columns, "time,y0,y1,y2");
    EXPECT_NEAR(row[1], top, dx / 2);
    EXPECT_NEAR(row[2], top, dx / 2);
    EXPECT_NEAR(row[1], top, 0.05 * dx) << "on a lattice the 0.5 level is the surface, to a few percent of dx";
    EXPECT_TRUE(std::isnan(row[3])) << "no fluid at x = 0.9";
}

// measure: depth integrates the fluid fraction along the line: on the block it is the block's height, to the
// fraction's lattice ripple across the columns (+-0.4 % near a column, x = 0.111, and midway between two, x = 0.3;
// bound 0.5 %), and a sheet of spray two rows thick above it adds the sheet's thickness, where the surface reading
// jumps to the sheet's top. A dry line reads 0.
TEST_F(Functions, WaterDepthIsTheFluidOnTheLine) {
    const double H = 0.3137;
    Particles<2> P;
    const auto eos = setup_.physics.fluids[0].equationOfState();
    addFluid(P, {0, 0}, {0.6, H}, eos, [](const Vec<2>&) { return rho0; });
    const double top = P.pos[P.nFluid - 1].y() + dx / 2;
    addFluid(P, {0, 0.5}, {0.6, 0.5 + 2 * dx}, eos, [](const Vec<2>&) { return rho0; });
    sample("surface", "{ type: waterHeight, points: [[0.3]], interval: 0.1 }", P);
    sample("depth", "{ type: waterHeight, points: [[0.3], [0.111], [0.9]], interval: 0.1, measure: depth }", P);
    std::string columns;
    const auto depth = lastRow("depth", "waterHeight.csv", &columns);
    EXPECT_EQ(columns, "time,y0,y1,y2");
    EXPECT_NEAR(depth[1], top + 2 * dx, 0.005 * top);
    EXPECT_NEAR(depth[2], top + 2 * dx, 0.005 * top);
    EXPECT_EQ(depth[3], 0) << "no fluid at x = 0.9";
    EXPECT_NEAR(lastRow("surface", "waterHeight.csv")[1], 0.5 + 2 * dx, dx / 2) << "the surface reading finds the spray";
}

// On nodes at particle positions and between them the lattice is symmetric about the node, so the Shepard average
// of a linear field is exact to round-off there. The fraction sum_j V_j W is 0 beyond 2h and 1 inside up to the
// kernel's lattice ripple (1.0105 at particles, 0.993 at cell centres for Wendland C2 at h = 1.3 dx): 2 %; its
// mean over a cell is the kernel's integral, so the fraction integrates to the block's area (0.5 %: the
// trapezoidal rule at dx/2 across the surface layer).
TEST_F(Functions, SampleGridFractionAndLinearPressure) {
    Particles<2> P;
    const auto eos = setup_.physics.fluids[0].equationOfState();
    addFluid(P, {0, 0}, {0.6, 0.4}, eos, [](const Vec<2>&) { return rho0; });
    const auto linear = [](const Vec<2>& x) { return 100.0 + 2000.0 * x.x() - 500.0 * x.y(); };
    for (std::size_t i = 0; i < P.nFluid; ++i) P.p[i] = linear(P.pos[i]), P.vel[i] = {1.5, -0.25};
    // Nodes every dx/2 from (-0.2 + dx/2, ...): particle positions and midpoints.
    sample("grid", "{ type: sampleGrid, min: [-0.19, -0.19], max: [0.81, 0.61], cells: [100, 80], interval: 0.1 }", P);
    std::string columns;
    const auto row = lastRow("grid", "sampleGrid.csv", &columns);
    EXPECT_EQ(columns, "time,file,fluidVolume");
    EXPECT_NEAR(row[2], 0.6 * 0.4, 0.005 * 0.24) << "the fraction integrates to the block's area";

    const fs::path file = dir_ / "postProcessing/grid/0/grid_0.5.vti";
    ASSERT_TRUE(fs::exists(file));
    ASSERT_TRUE(fs::exists(dir_ / "postProcessing/grid/0/grid.pvd"));
    vtkNew<vtkXMLImageDataReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkImageData* image = reader->GetOutput();
    int dims[3];
    image->GetDimensions(dims);
    ASSERT_EQ(dims[0], 101);
    ASSERT_EQ(dims[1], 81);
    vtkDataArray* phi = image->GetPointData()->GetArray("fluidFraction");
    vtkDataArray* p = image->GetPointData()->GetArray("pressure");
    vtkDataArray* U = image->GetPointData()->GetArray("velocity");
    ASSERT_TRUE(phi && p && U && image->GetPointData()->GetArray("density"));
    const double reach = 2 * 1.3 * dx;
    int inside = 0, outside = 0;
    for (vtkIdType m = 0; m < image->GetNumberOfPoints(); ++m) {
        double y[3];
        image->GetPoint(m, y);
        const Vec<2> x(y[0], y[1]);
        const bool interior = x.x() > reach && x.x() < 0.6 - reach && x.y() > reach && x.y() < 0.4 - reach;
        const bool away = x.x() < -reach || x.x() > 0.6 + reach || x.y() < -reach || x.y() > 0.4 + reach;
        if (interior) {
            ++inside;
            EXPECT_NEAR(phi->GetComponent(m, 0), 1.0, 0.02) << "at " << x.transpose();
            EXPECT_NEAR(p->GetComponent(m, 0), linear(x), 1e-9 * 1000) << "at " << x.transpose();
            EXPECT_NEAR(U->GetComponent(m, 0), 1.5, 1e-12);
        }
        if (away) {
            ++outside;
            EXPECT_EQ(phi->GetComponent(m, 0), 0.0);
            EXPECT_TRUE(std::isnan(p->GetComponent(m, 0)));
        }
    }
    EXPECT_GT(inside, 1000);
    EXPECT_GT(outside, 1000);
}

TEST_F(Functions, EnergyOfBlocksAtRestAndInUniformMotion) {
    Particles<2> P;
    const auto eos = setup_.physics.fluids[0].equationOfState();
    addFluid(P, {0.1, 0.2}, {0.5, 0.6}, eos, [](const Vec<2>&) { return rho0; });
    double M = 0, potential = 0;
    for (std::size_t i = 0; i < P.nFluid; ++i) M += P.mass[i], potential += P.mass[i] * g * P.pos[i].y();
    sample("rest", "{ type: energy, interval: 0.1 }", P);
    std::string columns;
    const auto rest = lastRow("rest", "energy.csv", &columns);
    EXPECT_EQ(columns, "time,kinetic,potential,compressible,total");
    EXPECT_EQ(rest[1], 0.0);
    EXPECT_NEAR(rest[2], potential, 1e-11 * potential);
    EXPECT_EQ(rest[3], 0.0);
    EXPECT_NEAR(rest[4], potential, 1e-11 * potential);

    const Vec<2> U(1.25, -0.5);
    for (std::size_t i = 0; i < P.nFluid; ++i) P.vel[i] = U;
    sample("moving", "{ type: energy, interval: 0.1 }", P);
    const auto moving = lastRow("moving", "energy.csv");
    EXPECT_NEAR(moving[1], 0.5 * M * U.squaredNorm(), 1e-11 * M * U.squaredNorm());
}

// e(rho) = int_rho0^rho p(r) / r^2 dr, against Simpson's rule, for both EOS and a background pressure.
TEST(EquationOfState, InternalEnergyIsTheIntegralOfPOverRhoSquared) {
    for (const EosType type : {EosType::linear, EosType::tait})
        for (const double pb : {0.0, 5000.0})
            for (const double rho : {980.0, 999.9, 1000.0, 1000.1, 1030.0}) {
                const EquationOfState eos(type, rho0, c0, pb);
                const int n = 2000;
                const double step = (rho - rho0) / n;
                double sum = 0;
                for (int k = 0; k <= n; ++k) {
                    const double r = rho0 + k * step;
                    sum += (k == 0 || k == n ? 1 : k % 2 ? 4 : 2) * eos.pressure(r) / (r * r);
                }
                const double exact = sum * step / 3;
                EXPECT_NEAR(eos.internalEnergy(rho), exact, 1e-9 * std::max(1e-6, std::abs(exact)))
                    << (type == EosType::linear ? "linear" : "tait") << " pb " << pb << " rho " << rho;
            }
}

TEST(TimeSelection, ValuesRangesAndLists) {
    const TimeList times{{0, "0"}, {0.1, "0.1"}, {0.5, "0.5"}, {1, "1"}, {1.5, "1.5"}};
    const auto names = [&](const std::string& spec) {
        std::string out;
        for (const auto& t : selectTimes(times, spec)) out += (out.empty() ? "" : " ") + t.second;
        return out;
    };
    EXPECT_EQ(names("0.5"), "0.5");
    EXPECT_EQ(names("0.1:1"), "0.1 0.5 1");
    EXPECT_EQ(names(":0.1"), "0 0.1");
    EXPECT_EQ(names("1:"), "1 1.5");
    EXPECT_EQ(names("0,1:1.5"), "0 1 1.5");
    EXPECT_EQ(names("0.5 1.50"), "0.5 1.5");
    EXPECT_EQ(names("7"), "");
    for (const char* bad : {"", "abc", "1:0", ":", "0.1:x", ",,"})
        EXPECT_THROW(selectTimes(times, bad), std::invalid_argument) << bad;
    try {
        selectTimes(times, "a");
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "option '-time' expects times and ranges, as 0.5, 0.1:0.5 or 0,1:2; got 'a'");
    }
}

TEST_F(Functions, EntryErrorsNameFileLineAndKey) {
    EXPECT_EQ(errorOf("{ type: forces, body: lid, interval: 0.1 }"),
              "system/controlDict:1: key 'body': no wall 'lid' in constant/physicalProperties; valid walls: bottom, "
              "left, right");
    EXPECT_EQ(errorOf("{ type: forces, body: bottom }"), "system/controlDict:1: missing key 'interval'");
    EXPECT_EQ(errorOf("{ type: surgeFront, axis: z, interval: 1 }"),
              "system/controlDict:1: key 'axis': unknown axis 'z'; valid axes: x, y");
    EXPECT_EQ(errorOf("{ type: surgeFront, direction: 2, interval: 1 }"),
              "system/controlDict:1: key 'direction': must be 1 or -1, got 2");
    EXPECT_EQ(errorOf("{ type: energy, interval: 1, points: [[0, 0]] }"),
              "system/controlDict:1: key 'points': unknown key; valid keys: type, interval");
    EXPECT_EQ(errorOf("{ type: waterHeight, points: [[0, 0]], interval: 1 }"),
              "system/controlDict:1: key 'points': a point has 2 coordinates, expected 1");
    EXPECT_EQ(errorOf("{ type: waterHeight, points: [[0]], interval: 1, measure: level }"),
              "system/controlDict:1: key 'measure': unknown type 'level'; valid types: surface, depth");
    EXPECT_EQ(errorOf("{ type: sampleGrid, min: [0, 0], max: [1, 1], interval: 1 }"),
              "system/controlDict:1: give one of 'cells' and 'spacing'");
    EXPECT_EQ(errorOf("{ type: sampleGrid, min: [0, 0], max: [1, 1], cells: [10, 2.5], interval: 1 }"),
              "system/controlDict:1: key 'cells': expected whole numbers of cells from 1 to 1e6, got 2.5");
    EXPECT_EQ(errorOf("{ type: probe, interval: 1 }"),
              "system/controlDict:1: key 'type': unknown type 'probe'; valid types: bodyMotion, energy, forces, probes, "
              "sampleGrid, surgeFront, wallPressure, waterHeight");
    EXPECT_EQ(errorOf("{ type: wallPressure, points: [[0.5, 0]], normal: [0, 0], diameter: 0.01, interval: 1 }"),
              "system/controlDict:1: key 'normal': must be a non-zero vector");
    EXPECT_EQ(errorOf("{ type: wallPressure, points: [[0.5, 0]], normal: [0, 1], interval: 1 }"),
              "system/controlDict:1: missing key 'diameter'");
}
