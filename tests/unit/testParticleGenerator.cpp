// sluiceParticles' primitives: the fluid volume (count x dx^d) of a box, a circle and a sphere against the exact
// volume, tank walls in the requested layers at the lattice's distances, the hydrostatic initial density, and
// the one-line errors of system/particleDict.
#include "GeneratorFixture.hpp"

#include <cmath>
#include <numbers>

using namespace sluice;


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
        EXPECT_EQ(P.material[w], 0);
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
              "system/particleDict:3: key 'regions[0].type': unknown type 'cube'; valid types: box, sphere, cylinder, polygon, stl, tank");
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
    EXPECT_EQ(error(2, "dx: 0.1\nregions:\n  - { type: box, wall: tank, min: [0.5, 0.5], max: [0.7, 0.7] }\n" + box),
              "system/particleDict:2: key 'regions': fluid particle at [0.55, 0.55] lies within dx/2 of a wall "
              "particle: fluid and wall regions overlap (a wall region listed after the fluid cuts the fluid out)");
    EXPECT_EQ(error(2, "dx: 0.1\nregions:\n  - { type: box, fluid: water, layers: 2, min: [0, 0], max: [1, 1] }\n"),
              "system/particleDict:3: key 'regions[0].layers': only a wall region has layers");
    EXPECT_EQ(error(2, "dx: 0.1\nregions:\n  - { type: box, wall: tank, layers: 2, min: [0, 0], max: [1, 1] }\n"),
              "system/particleDict:3: wall layers lie on one side of the surface: give 'side: inside' or 'side: "
              "outside' in 'regions[0]'");
    EXPECT_EQ(error(2, "dx: 0.1\nregions:\n" + box + "  - { type: sphere, cut: true, centre: [5, 5], radius: 1 }\n"),
              "system/particleDict:4: key 'regions[1].cut': this cut region removes no fluid particle");
    EXPECT_EQ(error(2, "dx: 0.1\nregions:\n  - { type: box, fluid: water, wall: tank, min: [0, 0], max: [1, 1] }\n"),
              "system/particleDict:3: a region gives exactly one of 'fluid: NAME', 'wall: NAME' or 'cut: true' in "
              "'regions[0]'");
    EXPECT_EQ(error(2, "dx: 0.1\nregions:\n  - { type: box, fluid: water, file: a.stl, min: [0, 0], max: [1, 1] }\n"),
              "system/particleDict:3: key 'regions[0].file': unknown key; valid keys: type, fluid, wall, cut, layers, "
              "side, hydrostatic, velocity, initialFlow, min, max");
}

TEST_F(Generator, LaterRegionsReplaceEarlierFluid) {
    // A second fluid box over the first replaces it (no doubled particles); a wall box inside the fluid removes
    // the fluid it covers; a cut removes the fluid inside a circle.
    const std::string box = "  - { type: box, fluid: water, min: [0, 0], max: [1, 1] }\n";
    write(2, "dx: 0.1\nregions:\n" + box + box);
    EXPECT_EQ(generateParticles<2>(dir).particles.nFluid, 100u);
    write(2, "dx: 0.1\nregions:\n" + box + "  - { type: box, wall: tank, min: [0.5, 0.5], max: [0.7, 0.7] }\n");
    const auto walled = generateParticles<2>(dir);
    EXPECT_EQ(walled.particles.nFluid, 96u);
    EXPECT_EQ(walled.particles.nWall(), 4u);
    write(2, "dx: 0.1\nregions:\n" + box + "  - { type: sphere, cut: true, centre: [0.5, 0.5], radius: 0.2 }\n");
    const auto cut = generateParticles<2>(dir);
    for (std::size_t i = 0; i < cut.particles.nFluid; ++i)
        EXPECT_GT((cut.particles.pos[i] - Vec<2>(0.5, 0.5)).norm(), 0.2);
    EXPECT_EQ(cut.particles.nFluid, 100u - 12u);   // the lattice points (0.05 + 0.1 k) within 0.2 of the centre
}
