// A run split in two by a restart (startFrom latestTime) gives the same particles as one straight run: the
// written state is the whole state, so with the same thread count the two agree bit for bit.
#include "TestCase.hpp"

using namespace sluice;

TEST(Restart, SplitRunEqualsStraightRun) {
    cases::TestCase straight("damBreak2D", "straight"), split("damBreak2D", "split");
    for (auto* c : {&straight, &split}) {
        c->set("system/particleDict", "dx", "0.03");
        c->set("system/controlDict", "writeInterval", "0.05");
        c->set("system/controlDict", "endTime", "0.2");
        c->generate<2>();
    }
    ASSERT_EQ(straight.run(2), 0) << straight.log();
    split.set("system/controlDict", "endTime", "0.1");
    ASSERT_EQ(split.run(2), 0) << split.log();
    split.set("system/controlDict", "endTime", "0.2");
    ASSERT_EQ(split.run(2), 0) << split.log();
    EXPECT_NE(split.log().find("Start time : 0.1"), std::string::npos) << split.log();

    const auto a = straight.latest<2>(), b = split.latest<2>();
    ASSERT_EQ(a.info.time, b.info.time);
    ASSERT_EQ(a.particles.size(), b.particles.size());
    for (std::size_t i = 0; i < a.particles.size(); ++i) {
        ASSERT_EQ(a.particles.id[i], b.particles.id[i]);
        ASSERT_EQ(a.particles.pos[i], b.particles.pos[i]) << "particle " << a.particles.id[i];
        ASSERT_EQ(a.particles.vel[i], b.particles.vel[i]) << "particle " << a.particles.id[i];
        ASSERT_EQ(a.particles.rho[i], b.particles.rho[i]) << "particle " << a.particles.id[i];
    }
}
