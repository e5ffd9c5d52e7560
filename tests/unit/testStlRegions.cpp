// sluiceParticles' geometry files: the fluid volume (count x dx^d) of a filled cube and sphere STL against the
// exact volume, wall layers at their intended distances inside and outside a surface, placement (scale, rotate,
// translate), the tank-minus-obstacle combination, 2-D polygons and STL sections against exact areas, and the
// one-line errors for files that are not closed surfaces or not STL at all.
#include "GeneratorFixture.hpp"

#include <fmt/format.h>
#include <vtkCubeSource.h>
#include <vtkSTLWriter.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTriangleFilter.h>

#include <cmath>
#include <cstdint>
#include <numbers>

using namespace sluice;
namespace fs = std::filesystem;

namespace {

void writeStl(vtkAlgorithm* source, const fs::path& file, bool binary) {
    auto triangles = vtkSmartPointer<vtkTriangleFilter>::New();
    triangles->SetInputConnection(source->GetOutputPort());
    auto writer = vtkSmartPointer<vtkSTLWriter>::New();
    writer->SetInputConnection(triangles->GetOutputPort());
    writer->SetFileName(file.c_str());
    binary ? writer->SetFileTypeToBinary() : writer->SetFileTypeToASCII();
    writer->Write();
}

void writeBox(const fs::path& file, const Vec<3>& lo, const Vec<3>& hi, bool binary = false) {
    auto cube = vtkSmartPointer<vtkCubeSource>::New();
    cube->SetBounds(lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]);
    writeStl(cube, file, binary);
}

void writeSphere(const fs::path& file, const Vec<3>& centre, double radius) {
    auto sphere = vtkSmartPointer<vtkSphereSource>::New();
    sphere->SetCenter(centre.data());
    sphere->SetRadius(radius);
    sphere->SetThetaResolution(180);
    sphere->SetPhiResolution(90);
    writeStl(sphere, file, true);
}

// Distance from x to the box [lo, hi] from outside, and the number of axes on which x lies outside.
std::pair<double, int> outsideDistance(const Vec<3>& x, const Vec<3>& lo, const Vec<3>& hi) {
    const Vec<3> excess = (lo - x).cwiseMax(x - hi).cwiseMax(0.0);
    return {excess.norm(), int((excess.array() > 0).count())};
}

} // namespace

TEST_F(Generator, CubeAndSphereStlVolumesWithinOnePercentAtThirtyParticlesAcross) {
    writeBox(dir / "constant/geometry/cube.stl", {0.1, 0.1, 0.1}, {0.4, 0.4, 0.4});
    write(3, "dx: 0.01\nregions:\n  - { type: stl, file: constant/geometry/cube.stl, fluid: water }\n");
    EXPECT_NEAR(generateParticles<3>(dir).particles.nFluid * 1e-6 / 0.027, 1.0, 0.01);

    // 180 x 90 facets: the polyhedron holds 99.9% of the sphere's volume; the test compares with the sphere.
    // 30.7 particles across: a diameter of exactly 30 dx puts the centre midway between lattice points, the one
    // placement where the lattice's count errors add up in all octants (+1.35%); other placements stay within 0.2%.
    const double radius = 0.1535;
    writeSphere(dir / "constant/geometry/sphere.stl", {0.5, 0.5, 0.5}, radius);
    write(3, "dx: 0.01\nregions:\n  - { type: stl, file: constant/geometry/sphere.stl, fluid: water }\n");
    const auto sphere = generateParticles<3>(dir);
    EXPECT_NEAR(sphere.particles.nFluid * 1e-6 / (4.0 / 3.0 * std::numbers::pi * std::pow(radius, 3)), 1.0, 0.01);
    for (std::size_t i = 0; i < sphere.particles.nFluid; ++i)
        EXPECT_LE((sphere.particles.pos[i] - Vec<3>(0.5, 0.5, 0.5)).norm(), radius);
}

TEST_F(Generator, StlWallLayersLieAtTheirDistancesOutsideAndInside) {
    const Vec<3> lo(0, 0, 0), hi(1, 1, 1);
    writeBox(dir / "constant/geometry/tank.stl", lo, hi, true);
    writeBox(dir / "constant/geometry/obstacle.stl", {0.2, 0.2, 0.2}, {0.8, 0.8, 0.8});
    write(3, "dx: 0.1\nregions:\n"
             "  - { type: stl, file: constant/geometry/tank.stl, wall: tank, layers: 3, side: outside }\n"
             "  - { type: box, fluid: water, min: [0, 0, 0], max: [1, 1, 0.2] }\n"
             "  - { type: stl, file: constant/geometry/obstacle.stl, wall: obstacle, layers: 2, side: inside }\n");
    const auto c = generateParticles<3>(dir);
    const auto& P = c.particles;
    std::size_t faceParticles = 0, obstacle = 0;
    for (std::size_t w = P.nFluid; w < P.size(); ++w) {
        const Vec<3>& x = P.pos[w];
        if (P.material[w] == 1) {   // inside the obstacle, 0.05 or 0.15 deep
            ++obstacle;
            const double depth = std::min((x - Vec<3>(0.2, 0.2, 0.2)).minCoeff(), (Vec<3>(0.8, 0.8, 0.8) - x).minCoeff());
            EXPECT_TRUE(std::abs(depth - 0.05) < 1e-6 || std::abs(depth - 0.15) < 1e-6) << x.transpose();
            continue;
        }
        const auto [distance, axesOutside] = outsideDistance(x, lo, hi);
        EXPECT_GT(distance, 0.0);
        EXPECT_LE(distance, 0.3 + 1e-6);
        if (axesOutside == 1) {   // beside a face: the lattice's layers at dx/2, 3 dx/2, 5 dx/2
            ++faceParticles;
            const double layer = (distance - 0.05) / 0.1;
            EXPECT_NEAR(layer, std::round(layer), 1e-6);
        }
    }
    EXPECT_EQ(faceParticles, 6u * 100u * 3u);
    EXPECT_EQ(obstacle, 6u * 6u * 6u - 2u * 2u * 2u);
    // The water layer (z < 0.2) does not reach the obstacle: all 10 x 10 x 2 particles remain.
    EXPECT_EQ(P.nFluid, 200u);
}

TEST_F(Generator, TankMinusObstacleHoldsTheWaterOutsideTheObstacle) {
    // A column 0.6 high in a unit tank, an obstacle 0.2 x 0.2 x 0.3 on the floor on an offset lattice.
    writeBox(dir / "constant/geometry/tank.stl", {0, 0, 0}, {1, 1, 1});
    writeBox(dir / "constant/geometry/obstacle.stl", {0.333, 0.417, 0}, {0.533, 0.617, 0.3});
    write(3, "dx: 0.02\nregions:\n"
             "  - { type: stl, file: constant/geometry/tank.stl, wall: tank, layers: 3, side: outside }\n"
             "  - { type: box, fluid: water, min: [0, 0, 0], max: [1, 1, 0.6], hydrostatic: true }\n"
             "  - { type: stl, file: constant/geometry/obstacle.stl, wall: obstacle, layers: 3, side: inside }\n");
    const auto c = generateParticles<3>(dir);
    const auto& P = c.particles;
    for (std::size_t i = 0; i < P.nFluid; ++i) {
        const auto [distance, axes] = outsideDistance(P.pos[i], {0.333, 0.417, 0}, {0.533, 0.617, 0.3});
        EXPECT_GE(distance, 0.499 * 0.02) << P.pos[i].transpose();
    }
    // The water volume is the column minus the obstacle, less the dx/2 clearance shell the obstacle takes on its
    // four sides and top where the lattices do not line up: within that shell's volume.
    const double exact = 0.6 - 0.2 * 0.2 * 0.3, shell = 0.01 * (4 * 0.2 * 0.3 + 0.2 * 0.2);
    const double volume = P.nFluid * std::pow(0.02, 3);
    EXPECT_LT(volume, exact + 1e-9);
    EXPECT_GT(volume, exact - shell);
}

TEST_F(Generator, StlPlacementScalesRotatesAndTranslates) {
    // A 100 x 200 x 300 mm block, in metres, turned 90 degrees about z and moved 1 m along x:
    // it spans x in [0.8, 1], y in [0, 0.1], z in [0, 0.3].
    writeBox(dir / "constant/geometry/block.stl", {0, 0, 0}, {100, 200, 300});
    write(3, "dx: 0.01\nregions:\n  - { type: stl, file: constant/geometry/block.stl, fluid: water, scale: 0.001,\n"
             "      rotate: { axis: [0, 0, 1], angle: 90 }, translate: [1, 0, 0] }\n");
    const auto c = generateParticles<3>(dir);
    const auto& P = c.particles;
    EXPECT_EQ(P.nFluid, 20u * 10u * 30u);
    Vec<3> lo = P.pos[0], hi = P.pos[0];
    for (const auto& x : P.pos) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
    EXPECT_NEAR(lo[0], 0.805, 1e-6);
    EXPECT_NEAR(hi[0], 0.995, 1e-6);
    EXPECT_NEAR(hi[1], 0.095, 1e-6);
    EXPECT_NEAR(hi[2], 0.295, 1e-6);
}

TEST_F(Generator, PolygonAndStlSectionAreasWithinOnePercentAtThirtyParticlesAcross) {
    // A regular 12-gon of circumradius 0.15 (area 3 R^2), and the section of a sphere through its centre, where
    // the plane holds two meridians' edges (30.7 particles across, as in the 3-D test).
    const double radius = 0.1535;
    std::string points;
    for (int k = 0; k < 12; ++k)
        points += fmt::format("{}[{:.12g}, {:.12g}]", k ? ", " : "", 0.5 + 0.15 * std::cos(k * std::numbers::pi / 6),
                              0.5 + 0.15 * std::sin(k * std::numbers::pi / 6));
    write(2, "dx: 0.01\nregions:\n  - { type: polygon, fluid: water, points: [" + points + "] }\n");
    EXPECT_NEAR(generateParticles<2>(dir).particles.nFluid * 1e-4 / (3 * 0.15 * 0.15), 1.0, 0.01);

    writeSphere(dir / "constant/geometry/sphere.stl", {0.5, 0.3, 0.5}, radius);
    write(2, "dx: 0.01\nregions:\n  - { type: stl, file: constant/geometry/sphere.stl, fluid: water,\n"
             "      section: { axis: y, at: 0.3 } }\n");
    const auto c = generateParticles<2>(dir);
    EXPECT_NEAR(c.particles.nFluid * 1e-4 / (std::numbers::pi * radius * radius), 1.0, 0.01);
    for (std::size_t i = 0; i < c.particles.nFluid; ++i)   // (x, z) of the section
        EXPECT_LE((c.particles.pos[i] - Vec<2>(0.5, 0.5)).norm(), radius);
}

TEST_F(Generator, GeometryFileErrorsNameFileLineAndKey) {
    const auto geometry = dir / "constant/geometry";
    const std::string prefix = "system/particleDict:3: key 'regions[0].file': constant/geometry/";
    auto stlError = [&](const std::string& name) {
        return error(3, "dx: 0.1\nregions:\n  - { type: stl, fluid: water, file: constant/geometry/" + name + " }\n");
    };
    EXPECT_EQ(stlError("missing.stl"), prefix + "missing.stl: cannot read the STL file (No such file or directory)");
    std::ofstream(geometry / "empty.stl");
    EXPECT_EQ(stlError("empty.stl"), prefix + "empty.stl: the STL file is empty");
    std::ofstream(geometry / "text.stl") << "this is not an STL file at all, but it is long enough to be one: "
                                            "eighty-four bytes make a binary header with a count.\n";
    EXPECT_EQ(stlError("text.stl").find(prefix + "text.stl: not an STL file: no 'solid' line of an ASCII STL"), 0u);

    // A binary cube cut short, and one whose header claims four billion triangles.
    writeBox(geometry / "cube.stl", {0, 0, 0}, {1, 1, 1}, true);
    fs::resize_file(geometry / "cube.stl", 84 + 50 * 7);
    EXPECT_EQ(stlError("cube.stl"), prefix + "cube.stl: not an STL file: no 'solid' line of an ASCII STL, and as a "
                                             "binary STL its header announces 12 triangles (684 bytes) but the file "
                                             "has 434 bytes");
    {
        std::fstream huge(geometry / "cube.stl", std::ios::in | std::ios::out | std::ios::binary);
        const std::uint32_t count = 4000000000u;
        huge.seekp(80);
        huge.write(reinterpret_cast<const char*>(&count), 4);
    }
    EXPECT_EQ(stlError("cube.stl"), prefix + "cube.stl: not an STL file: no 'solid' line of an ASCII STL, and as a "
                                             "binary STL its header announces 4000000000 triangles (200000000084 "
                                             "bytes) but the file has 434 bytes");

    // Three faces of a tetrahedron: not closed.
    std::ofstream(geometry / "open.stl") << "solid open\n"
        "facet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nendloop\nendfacet\n"
        "facet normal 0 -1 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 1\nendloop\nendfacet\n"
        "facet normal -1 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 1\nvertex 0 1 0\nendloop\nendfacet\n"
        "endsolid open\n";
    EXPECT_EQ(stlError("open.stl"), prefix + "open.stl: the surface is not closed: 3 open or non-manifold edge(s), "
                                             "one near [0, 1, 0]; particles need a closed surface to tell inside "
                                             "from outside");
    // An ASCII cube cut in the middle of a facet.
    writeBox(geometry / "cut.stl", {0, 0, 0}, {1, 1, 1});
    fs::resize_file(geometry / "cut.stl", fs::file_size(geometry / "cut.stl") / 2);
    const std::string cut = stlError("cut.stl");
    EXPECT_EQ(cut.substr(0, prefix.size() + 9), prefix + "cut.stl: ") << cut;
    EXPECT_EQ(cut.find('\n'), std::string::npos);

    EXPECT_EQ(error(3, "dx: 0.1\nregions:\n  - { type: polygon, fluid: water, points: [[0, 0], [1, 0], [0, 1]] }\n"),
              "system/particleDict:3: key 'regions[0].type': a polygon is a 2-D shape; in 3-D use an STL surface");
    EXPECT_EQ(error(2, "dx: 0.1\nregions:\n  - { type: stl, fluid: water, file: constant/geometry/open.stl }\n"),
              "system/particleDict:3: a 2-D case takes the section of an STL surface: give 'section: { axis: z, "
              "at: 0 }' in 'regions[0]'");
    writeBox(geometry / "cube.stl", {0, 0, 0}, {1, 1, 1});
    EXPECT_EQ(error(2, "dx: 0.1\nregions:\n  - { type: stl, fluid: water, file: constant/geometry/cube.stl, "
                       "section: { axis: z, at: 2 } }\n"),
              "system/particleDict:3: key 'regions[0].section.at': the plane z = 2 does not cut the surface");
    EXPECT_EQ(error(2, "dx: 0.1\nregions:\n  - { type: polygon, fluid: water, points: [[0, 0], [1, 1], [2, 2]] }\n"),
              "system/particleDict:3: key 'regions[0].points': a loop encloses no area");
}
