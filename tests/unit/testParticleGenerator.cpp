// sluiceParticles' primitives: the fluid volume (count x dx^d) of a box, a circle and a sphere against the exact
// volume, tank walls in the requested layers at the lattice's distances, the hydrostatic initial density, and
// the one-line errors of system/particleDict.
#include "ParticleGenerator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

using namespace sluice;
namespace fs = std::filesystem;

namespace {

class Generator : public ::testing::Test {
protected:
    fs::path dir = fs::temp_directory_path() / ("sluiceGenerator." + std::to_string(::getpid()));
    void SetUp() override { fs::create_directories(dir / "system"), fs::create_directories(dir / "constant"); }
    void TearDown() override { fs::remove_all(dir); }
    void write(int dimension, const std::string& particleDict) {
        const std::string g = dimension == 2 ? "[0, -9.81]" : "[0, 0, -9.81]";
        std::ofstream(dir / "constant/physicalProperties")
            << "dimension: " << dimension << "\ngravity: " << g
            << "\nfluids:\n  water: { rho0: 1000, eos: { type: linear, c0: 20 } }\nwalls:\n  tank: {}\n";
        std::ofstream(dir / "system/particleDict") << particleDict;
    }
    std::string error(int dimension, const std::string& particleDict) {
        write(dimension, particleDict);
        try {
            dimension == 2 ? (void)generateParticles<2>(dir) : (void)generateParticles<3>(dir);
        } catch (const CaseError& e) {
            return e.what();
        }
        return "";
    }
};

} // namespace

TEST_F(Generator, BoxHoldsExactlyItsLatticePoints) {
    write(2, "dx: 0.01\nregions:\n  - { type: box, fluid: water, min: [0, 0], max: [1.2, 0.6] }\n");
    const auto c = generateParticles<2>(dir);
    EXPECT_EQ(c.particles.nFluid, 120u * 60u);
    EXPECT_EQ(c.particles.nWall(), 0u);
}

TEST_F(Generator, CircleAndSphereVolumesWithinOnePercentAtSixtyParticlesAcross) {
    // The lattice points inside a disk miss its area by the boundary's lattice fluctuation (Gauss's circle
    // problem): up to 2 % at 30 particles across, under 0.3 % at 60 (checked for both lattice alignments).
    write(2, "dx: 0.01\nregions:\n  - { type: sphere, fluid: water, centre: [0.5, 0.5], radius: 0.3 }\n");
    const auto circle = generateParticles<2>(dir);
    EXPECT_NEAR(circle.particles.nFluid * 1e-4 / (std::numbers::pi * 0.3 * 0.3), 1.0, 0.01);
    write(3, "dx: 0.01\nregions:\n  - { type: sphere, fluid: water, centre: [0.5, 0.5, 0.5], radius: 0.3 }\n");
    const auto sphere = generateParticles<3>(dir);
    EXPECT_NEAR(sphere.particles.nFluid * 1e-6 / (4.0 / 3.0 * std::numbers::pi * std::pow(0.3, 3)), 1.0, 0.01);
    write(3, "dx: 0.01\nregions:\n  - { type: cylinder, fluid: water, centre: [0.5, 0.5, 0], radius: 0.3, axis: z, "
             "length: 0.2 }\n");
    const auto cylinder = generateParticles<3>(dir);
    EXPECT_NEAR(cylinder.particles.nFluid * 1e-6 / (std::numbers::pi * 0.3 * 0.3 * 0.2), 1.0, 0.01);
}

TEST_F(Generator, TankWallsLieInTheirLayersOutsideTheInnerBox) {
    write(2, "dx: 0.1\nregions:\n  - { type: tank, wall: tank, min: [0, 0], max: [1, 1], layers: 3, open: [ymax] }\n"
             "  - { type: box, fluid: water, min: [0, 0], max: [1, 0.5] }\n");
    const auto c = generateParticles<2>(dir);
    const auto& P = c.particles;
    // Three layers below (12 wide with the corners) and three on each side up to the top: 3*16 + 2*3*10.
    EXPECT_EQ(P.nWall(), 3u * 16u + 2u * 3u * 10u);
    for (std::size_t w = P.nFluid; w < P.size(); ++w) {
        const double x = P.pos[w].x(), y = P.pos[w].y();
        const double outside = std::max({-x, x - 1.0, -y});    // distance beyond the inner box
        EXPECT_GT(outside, 0.0);
        const double layer = (outside - 0.05) / 0.1;            // layers at dx/2, 3dx/2, 5dx/2
        EXPECT_NEAR(layer, std::round(layer), 1e-9);
        EXPECT_LE(std::round(layer), 2.0);
        EXPECT_LT(y, 1.0);
        EXPECT_EQ(P.body[w], 0);
    }
}

TEST_F(Generator, HydrostaticDensityFollowsTheDepth) {
    write(2, "dx: 0.1\nregions:\n  - { type: box, fluid: water, min: [0, 0], max: [1, 1], hydrostatic: true }\n");
    const auto c = generateParticles<2>(dir);
    for (std::size_t i = 0; i < c.particles.nFluid; ++i) {
        const double depth = 1.0 - c.particles.pos[i].y();
        EXPECT_NEAR(c.particles.rho[i], 1000 + 1000 * 9.81 * depth / (20 * 20), 1e-9);
        EXPECT_NEAR(c.particles.mass[i], c.particles.rho[i] * 0.01, 1e-12);
    }
}

TEST_F(Generator, ErrorsNameFileLineAndKey) {
    const std::string box = "  - { type: box, fluid: water, min: [0, 0], max: [1, 1] }\n";
    EXPECT_EQ(error(2, "dx: -0.1\nregions:\n" + box), "system/particleDict:1: key 'dx': must be positive, got -0.1");
    EXPECT_EQ(error(2, "dx: 0.1\nregions:\n  - { type: cube, fluid: water }\n"),
              "system/particleDict:3: key 'regions[0].type': unknown type 'cube'; valid types: box, sphere, cylinder, tank");
    EXPECT_EQ(error(2, "dx: 0.1\nregions:\n  - { type: box, fluid: oil, min: [0, 0], max: [1, 1] }\n"),
              "system/particleDict:3: key 'regions[0].fluid': no fluid 'oil' in constant/physicalProperties; valid "
              "fluids: water");
    EXPECT_EQ(error(2, "dx: 0.1\nregions:\n  - { type: sphere, fluid: water, centre: [0, 0], radius: 0.01 }\n"),
              "system/particleDict:3: key 'regions[0].type': this sphere region holds no lattice point at dx = 0.1");
    EXPECT_EQ(error(2, "dx: 1e-7\nregions:\n" + box),
              "system/particleDict:3: key 'regions[0].type': dx = 1e-07 would give about 1e+14 lattice points in "
              "this region (limit 2e+08); is the spacing right?");
    EXPECT_EQ(error(2, "dx: 0.1\nregions:\n  - { type: box, wall: tank, min: [0, 0], max: [1, 1] }\n"),
              "system/particleDict:2: key 'regions': no region gives fluid particles");
    EXPECT_EQ(error(2, "dx: 0.1\nregions:\n" + box + box),
              "system/particleDict:2: key 'regions': fluid particle at [0.05, 0.05] lies within dx/2 of a fluid "
              "particle: fluid regions overlap");
    EXPECT_EQ(error(2, "dx: 0.1\nregions:\n" + box + "  - { type: box, wall: tank, min: [0.5, 0.5], max: [0.7, 0.7] }\n"),
              "system/particleDict:2: key 'regions': fluid particle at [0.55, 0.55] lies within dx/2 of a wall "
              "particle: fluid and wall regions overlap");
}
