// Materials: a case with two fluids of equal properties is the one-fluid case. The dam break (walls, the
// free-surface reinitialisation, particle collisions) runs once with one fluid and once with the column's
// upper half made a second fluid of the same rho0, viscosity and EOS: every particle's material then takes the
// per-material path of the pair loops, and the states must agree bit for bit.
#include "TestCase.hpp"

using namespace sluice;

namespace {

const std::string twoFluids = "dimension: 2\ngravity: [0, -9.81]\nfluids:\n"
                              "  water: { rho0: 1000, nu: 1e-6, Umax: 3.43, eos: { type: linear } }\n"
                              "  water2: { rho0: 1000, nu: 1e-6, Umax: 3.43, eos: { type: linear } }\n"
                              "walls:\n  tank: { noSlip: false }\n";

} // namespace

TEST(TwoFluids, EqualFluidsGiveTheOneFluidResult) {
    cases::TestCase one("damBreak2D", "oneFluid"), two("damBreak2D", "twoFluids");
    for (auto* c : {&one, &two}) {
        c->set("system/particleDict", "dx", "0.03");
        c->set("system/controlDict", "endTime", "0.2");
        c->set("system/controlDict", "writeInterval", "0.1");
    }
    one.write("constant/physicalProperties", twoFluids.substr(0, twoFluids.find("  water2")) + "walls:\n  tank: { noSlip: false }\n");
    two.write("constant/physicalProperties", twoFluids);
    one.generate<2>();
    two.generate<2>();
    // The same particles, the upper half of the column of the second fluid.
    auto start = two.read<2>("0");
    std::size_t second = 0;
    for (std::size_t i = 0; i < start.particles.nFluid; ++i)
        if (start.particles.pos[i].y() > 0.3) start.particles.material[i] = 1, ++second;
    ASSERT_GT(second, 100u);
    writeTimeDirectory<2>(two.dir(), "0", start);
    ASSERT_EQ(one.run(), 0) << one.log();
    ASSERT_EQ(two.run(), 0) << two.log();
    ASSERT_NE(two.log().find("Fluid      : water2"), std::string::npos) << two.log();

    const auto a = one.latest<2>(), b = two.latest<2>();
    ASSERT_EQ(a.info.time, b.info.time);
    ASSERT_EQ(a.particles.size(), b.particles.size());
    std::size_t materials = 0;
    for (std::size_t i = 0; i < a.particles.size(); ++i) {
        ASSERT_EQ(a.particles.id[i], b.particles.id[i]) << "the particles are in another order at " << i;
        EXPECT_EQ(a.particles.pos[i], b.particles.pos[i]) << "particle " << a.particles.id[i];
        EXPECT_EQ(a.particles.vel[i], b.particles.vel[i]) << "particle " << a.particles.id[i];
        EXPECT_EQ(a.particles.rho[i], b.particles.rho[i]) << "particle " << a.particles.id[i];
        if (i < b.particles.nFluid) materials += static_cast<std::size_t>(b.particles.material[i]);
    }
    EXPECT_EQ(materials, second) << "the written state keeps each particle's material";
}
