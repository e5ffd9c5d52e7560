// sluiceParticles' primitives: the fluid volume (count x dx^d) of a box, a circle and a sphere against the exact
// volume, tank walls in the requested layers at the lattice's distances, the hydrostatic initial density, the
// report of requested against filled extent and volume, a box's `fit: extent`, and the one-line errors of
// system/particleDict.
#include "GeneratorFixture.hpp"

#include <fmt/format.h>

#include <array>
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
              "side, hydrostatic, velocity, initialFlow, fit, min, max");
    EXPECT_EQ(error(2, "dx: 0.1\nregions:\n  - { type: box, fluid: water, fit: volume, min: [0, 0], max: [1, 1] }\n"),
              "system/particleDict:3: key 'regions[0].fit': unknown type 'volume'; valid types: lattice, extent");
    EXPECT_EQ(error(2, "dx: 0.1\nregions:\n  - { type: sphere, fluid: water, fit: extent, centre: [0, 0], radius: 1 }\n"),
              "system/particleDict:3: key 'regions[0].fit': 'fit: extent' fills a box; a sphere keeps the lattice of "
              "spacing dx (sluiceParticles reports the volume it fills)");
    EXPECT_EQ(error(2, "dx: 0.1\nregions:\n" + box + "  - { type: box, wall: tank, fit: extent, layers: 2, side: inside, "
                       "min: [0, 0], max: [1, 1] }\n"),
              "system/particleDict:4: key 'regions[1].fit': wall layers lie at the spacing dx from the surface; "
              "'fit: extent' fills a box");
    EXPECT_EQ(error(2, "dx: 0.1\nregions:\n" + box + "  - { type: box, cut: true, fit: extent, min: [0, 0], max: [1, 1] }\n"),
              "system/particleDict:4: key 'regions[1].fit': a cut region places no particle to fit");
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

TEST_F(Generator, ReportsTheRequestedAndTheFilledExtentOfABox) {
    // SPHERIC benchmark 2's column, 1.228 x 1 x 0.55 m at dx = 0.02 m: 61.4 and 27.5 spacings, so the lattice
    // fills 1.22 and 0.56 m, +1.15 % of the volume.
    write(3, "dx: 0.02\nregions:\n  - { type: box, fluid: water, min: [0, 0, 0], max: [1.228, 1, 0.55] }\n");
    const auto c = generateParticles<3>(dir);
    ASSERT_EQ(c.regions.size(), 1u);
    const auto& r = c.regions[0];
    EXPECT_TRUE(r.box);
    EXPECT_FALSE(r.fitExtent);
    EXPECT_EQ(r.line, 3u);
    EXPECT_EQ(r.counts, (std::array<long, 3>{61, 50, 28}));
    EXPECT_EQ(r.particles, 61u * 50u * 28u);
    EXPECT_EQ(c.particles.nFluid, r.particles);
    for (int a = 0; a < 3; ++a) EXPECT_EQ(r.spacing[a], 0.02);
    const Vec<3> requested(1.228, 1, 0.55), filled(1.22, 1, 0.56);
    for (int a = 0; a < 3; ++a) {
        EXPECT_DOUBLE_EQ(r.requestedExtent[a], requested[a]);
        EXPECT_NEAR(r.filledExtent[a], filled[a], 1e-12);
    }
    EXPECT_DOUBLE_EQ(r.requestedVolume, 1.228 * 0.55);
    EXPECT_NEAR(r.filledVolume, 61 * 50 * 28 * 8e-6, 1e-12);
    const std::string line = describe(r);
    EXPECT_NE(line.find("Region 0 (line 3): box, fluid water: 85400 particles (61 x 50 x 28)"), std::string::npos) << line;
    EXPECT_NE(line.find("extent [1.228, 1, 0.55] requested, [1.22, 1, 0.56] filled"), std::string::npos) << line;
    EXPECT_NE(line.find("volume 0.6754 m^3 requested, 0.6832 m^3 filled (+1.15 %); 'fit: extent' fills the box exactly"),
              std::string::npos) << line;
}

TEST_F(Generator, FitExtentFillsTheBoxWithTheMassOfItsVolume) {
    // The same column with `fit: extent`: 61 x 50 x 28 particles at spacings 1.228/61, 0.02 and 0.55/28 fill it to
    // round-off, half a spacing from each face, and each carries rho times its own cell volume.
    write(3, "dx: 0.02\nregions:\n  - { type: box, fluid: water, fit: extent, min: [0, 0, 0], max: [1.228, 1, 0.55] }\n");
    const auto c = generateParticles<3>(dir);
    const auto& r = c.regions[0];
    const Vec<3> hi(1.228, 1, 0.55), s(1.228 / 61, 1.0 / 50, 0.55 / 28);
    const double V = 1.228 * 0.55;
    EXPECT_TRUE(r.fitExtent);
    EXPECT_EQ(r.counts, (std::array<long, 3>{61, 50, 28}));
    EXPECT_EQ(c.particles.nFluid, 61u * 50u * 28u);
    for (int a = 0; a < 3; ++a) {
        EXPECT_DOUBLE_EQ(r.spacing[a], s[a]);
        EXPECT_NEAR(r.filledExtent[a], hi[a], 1e-14);
    }
    EXPECT_NEAR(r.filledVolume / V, 1.0, 1e-14);
    const auto& P = c.particles;
    long double mass = 0;   // a double sum of 85,400 terms would add up to 1e-11 of round-off by itself
    Vec<3> lo = P.pos[0], top = P.pos[0];
    for (std::size_t i = 0; i < P.nFluid; ++i) {
        mass += P.mass[i];
        lo = lo.cwiseMin(P.pos[i]);
        top = top.cwiseMax(P.pos[i]);
    }
    EXPECT_NEAR(static_cast<double>(mass) / (1000 * V), 1.0, 1e-13);
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(lo[a], 0.5 * s[a], 1e-14);
        EXPECT_NEAR(top[a], hi[a] - 0.5 * s[a], 1e-14);
    }
    EXPECT_NE(describe(r).find("(+0.00 %)"), std::string::npos) << describe(r);
    EXPECT_EQ(describe(r).find("'fit: extent' fills"), std::string::npos) << describe(r);

    // Hydrostatic: the free surface is the box's top, half the vertical spacing above the top particles, and
    // each particle's mass is its density times its cell volume.
    write(2, "dx: 0.02\nregions:\n  - { type: box, fluid: water, fit: extent, hydrostatic: true, min: [0, 0], "
             "max: [1.228, 0.55] }\n");
    const auto h = generateParticles<2>(dir);
    const double cell = (1.228 / 61) * (0.55 / 28);
    for (std::size_t i = 0; i < h.particles.nFluid; ++i) {
        const double depth = 0.55 - h.particles.pos[i].y();
        EXPECT_NEAR(h.particles.rho[i], 1000 + 1000 * 9.81 * depth / (20 * 20), 1e-9);
        EXPECT_DOUBLE_EQ(h.particles.mass[i], h.particles.rho[i] * cell);
    }
}

TEST_F(Generator, ReportsTheExactVolumeOfEachShapeAgainstTheFilledOne) {
    // Requested: the shapes' exact volumes (areas in 2-D); filled: particles x dx^D. Wall layers, tanks and cuts
    // report their counts only.
    write(3, "dx: 0.01\nregions:\n  - { type: sphere, fluid: water, centre: [0.5, 0.5, 0.5], radius: 0.3 }\n"
             "  - { type: cylinder, wall: obstacle, centre: [2, 0.5, 0], radius: 0.2, axis: z, length: 0.3 }\n");
    const auto c3 = generateParticles<3>(dir);
    ASSERT_EQ(c3.regions.size(), 2u);
    EXPECT_DOUBLE_EQ(c3.regions[0].requestedVolume, 4.0 / 3.0 * std::numbers::pi * 0.027);
    EXPECT_NEAR(c3.regions[0].filledVolume, c3.regions[0].particles * 1e-6, 1e-15);
    EXPECT_EQ(c3.regions[0].particles, c3.particles.nFluid);
    EXPECT_DOUBLE_EQ(c3.regions[1].requestedVolume, std::numbers::pi * 0.04 * 0.3);
    EXPECT_EQ(c3.regions[1].particles, c3.particles.nWall());
    EXPECT_FALSE(c3.regions[0].box);
    const double change = 100 * (c3.regions[0].filledVolume / c3.regions[0].requestedVolume - 1);
    EXPECT_NE(describe(c3.regions[0]).find(fmt::format("filled ({:+.2f} %)", change)), std::string::npos)
        << describe(c3.regions[0]);

    write(2, "dx: 0.1\nregions:\n  - { type: tank, wall: tank, min: [0, 0], max: [1, 1], layers: 3, open: [ymax] }\n"
             "  - { type: polygon, fluid: water, points: [[0, 0], [0.96, 0], [0.96, 0.48], [0, 0.48]] }\n"
             "  - { type: sphere, cut: true, centre: [0, 0], radius: 0.2 }\n");
    const auto c2 = generateParticles<2>(dir);
    ASSERT_EQ(c2.regions.size(), 3u);
    EXPECT_EQ(c2.regions[0].layers, 3);
    EXPECT_EQ(c2.regions[0].particles, 3u * 16u + 2u * 3u * 10u);
    EXPECT_TRUE(std::isnan(c2.regions[0].requestedVolume));
    EXPECT_EQ(describe(c2.regions[0]), "Region 0 (line 3): tank, wall tank: 108 particles in 3 layers around the "
                                       "inner extent [1, 1] (count x dx), requested [1, 1]");
    EXPECT_DOUBLE_EQ(c2.regions[1].requestedVolume, 0.96 * 0.48);   // the shoelace area
    EXPECT_EQ(c2.regions[1].particles, 50u);   // the lattice points 0.05 + 0.1 k: 10 up to 0.95, 5 up to 0.45
    EXPECT_NEAR(c2.regions[1].filledVolume, 0.5, 1e-12);
    EXPECT_EQ(c2.regions[2].role, "cut");
    EXPECT_EQ(c2.regions[2].particles, 3u);    // (0.05, 0.05), (0.15, 0.05), (0.05, 0.15)
    EXPECT_EQ(c2.particles.nFluid, 47u);
    EXPECT_EQ(describe(c2.regions[2]), "Region 2 (line 5): sphere, cut: removes 3 fluid particles");
}
