// The function objects on the settled hydrostatic tank (depth H = 0.9 in a 2 x 1 tank, g = 1, dx = 0.03), run by
// the solver during the solve, then by the post-processor from the written times: the probe reads
// rho g (H - y), the force on the tank is the water's weight, the water height is H, the front is the far wall;
// the post-processor writes the same rows as the solver did at the same times.
#include "TestCase.hpp"
#include "app/PostProcess.hpp"

#include <cmath>
#include <fstream>

using namespace sluice;

namespace {

// The data rows of a CSV file (without the # header and the column line), by their time column.
std::map<std::string, std::string> rows(const std::filesystem::path& file, std::string* columns = nullptr) {
    std::ifstream in(file);
    EXPECT_TRUE(in.good()) << "no " << file;
    std::map<std::string, std::string> out;
    bool first = true;
    for (std::string line; std::getline(in, line);) {
        if (line.starts_with("#")) continue;
        if (first) {
            if (columns) *columns = line;
            first = false;
            continue;
        }
        out[line.substr(0, line.find(','))] = line;
    }
    return out;
}

std::vector<double> numbers(const std::string& row) {
    std::vector<double> out;
    std::stringstream in(row);
    for (std::string cell; std::getline(in, cell, ',');) out.push_back(std::strtod(cell.c_str(), nullptr));
    return out;
}

} // namespace

TEST(PostProcess, HydrostaticTankDuringTheRunAndAfterwards) {
    cases::TestCase c("hydrostaticTank2D", "postProcess");
    c.set("system/controlDict", "endTime", "10");       // settled, as in HydrostaticTank
    c.set("system/controlDict", "writeInterval", "5");
    std::ofstream(c.dir() / "system/controlDict", std::ios::app)
        << "functions:\n"
           "  probe: { type: probes, points: [[1.0, 0.18]], interval: 5 }\n"
           "  tank: { type: forces, body: tank, CofR: [1, 0], interval: 5 }\n"
           "  level: { type: waterHeight, points: [[1.0], [0.31]], interval: 5 }\n"
           "  front: { type: surgeFront, axis: x, interval: 5 }\n"
           "  energy: { type: energy, interval: 5 }\n"
           "  grid: { type: sampleGrid, min: [0, 0], max: [2, 1], spacing: 0.05, interval: 5 }\n";
    c.generate<2>();
    ASSERT_EQ(c.run(), 0) << c.log();
    EXPECT_NE(c.log().find("Function   : tank (forces)"), std::string::npos) << c.log();
    const auto state = c.latest<2>();
    double M = 0;
    for (std::size_t i = 0; i < state.particles.nFluid; ++i) M += state.particles.mass[i];
    const double rho0 = 1000, g = 1, H = 0.9, dx = 0.03;
    const auto out = [&](const std::string& name, const std::string& file) {
        return c.dir() / "postProcessing" / name / "0" / file;
    };

    // The settled tank is within 2 % of hydrostatic (HydrostaticTank) and the Shepard average of the linear
    // field adds less than 0.1 %: 3 %.
    const auto probe = rows(out("probe", "probes.csv"));
    ASSERT_EQ(probe.size(), 3u);
    const double exact = rho0 * g * (H - 0.18);
    EXPECT_NEAR(numbers(probe.at("10"))[1], exact, 0.03 * exact);

    // At rest the walls carry the water's weight: 1 %.
    const auto tank = numbers(rows(out("tank", "forces.csv")).at("10"));
    EXPECT_NEAR(-tank[2], M * g, 0.01 * M * g) << "force on the tank " << -tank[2] << " N/m, weight " << M * g;
    EXPECT_NEAR(tank[1], 0.0, 0.01 * M * g);

    // The level of the generated water is H (the lattice's surface); the front is the far wall. (The settled water
    // stands higher: the solver's still tank rises by about dx in 10 time units, with its potential energy.)
    const auto level = numbers(rows(out("level", "waterHeight.csv")).at("0"));
    EXPECT_NEAR(level[1], H, dx / 2);
    EXPECT_NEAR(level[2], H, dx / 2);
    EXPECT_NEAR(numbers(rows(out("front", "surgeFront.csv")).at("10"))[1], 2.0, dx) << "the water fills the tank";

    // At the start the water is at rest: potential energy sum m g y only, besides the compression.
    const auto energy = rows(out("energy", "energy.csv"));
    const auto e0 = numbers(energy.at("0")), e10 = numbers(energy.at("10"));
    const auto initial = c.read<2>("0");
    double potential = 0;
    for (std::size_t i = 0; i < initial.particles.nFluid; ++i)
        potential += initial.particles.mass[i] * g * initial.particles.pos[i].y();
    EXPECT_EQ(e0[1], 0.0);
    EXPECT_NEAR(e0[2], potential, 1e-9 * potential);
    EXPECT_NEAR(e0[4], e0[2] + e0[3], 1e-9 * potential);
    EXPECT_GT(e0[3], 0.0) << "hydrostatic compression stores energy";
    EXPECT_LT(e10[1], 1e-4 * e10[2]) << "still water";
    EXPECT_TRUE(std::filesystem::exists(out("grid", "grid_10.vti")));

    // The post-processor, from the written times 5 and 10: the same columns and the same rows, digit for digit.
    for (const std::string name : {"probe", "tank", "level", "front", "energy", "grid"}) {
        std::stringstream log;
        ASSERT_EQ(postProcess(c.dir(), {name, "5:10", false}, log), 0) << log.str();
        const std::string file = name == "probe" ? "probes.csv" : name == "tank" ? "forces.csv"
                                 : name == "level" ? "waterHeight.csv" : name == "front" ? "surgeFront.csv"
                                 : name == "energy" ? "energy.csv" : "sampleGrid.csv";
        std::string solverColumns, postColumns;
        const auto during = rows(out(name, file), &solverColumns);
        const auto after = rows(c.dir() / "postProcessing" / name / "5" / file, &postColumns);
        EXPECT_EQ(postColumns, solverColumns) << name;
        ASSERT_EQ(after.size(), 2u) << name;
        for (const char* t : {"5", "10"}) EXPECT_EQ(after.at(t), during.at(t)) << name << " at " << t;
    }

    // A type without parameters runs by its name; a type with parameters, or a name that is neither, does not.
    std::stringstream log;
    EXPECT_EQ(postProcess(c.dir(), {"surgeFront", std::nullopt, true}, log), 0);
    EXPECT_TRUE(std::filesystem::exists(c.dir() / "postProcessing/surgeFront/10/surgeFront.csv"));
    const auto errorOf = [&](const PostProcessOptions& o) -> std::string {
        try {
            postProcess(c.dir(), o, log);
        } catch (const CaseError& e) {
            return e.what();
        }
        return "no error";
    };
    EXPECT_EQ(errorOf({"forces", std::nullopt, true}),
              "-func forces: a forces function needs parameters: give it an entry in system/controlDict functions, "
              "as NAME: { type: forces, ... }; valid names: probe (probes), tank (forces), level (waterHeight), front "
              "(surgeFront), energy (energy), grid (sampleGrid), surgeFront");
    EXPECT_EQ(errorOf({"energy", "7", false}),
              c.dir().string() + ": no time directory selected by -time '7' (times present: 0 .. 10)");
}
