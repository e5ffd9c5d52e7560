// The load balance of a decomposition (parallel/Balance.hpp): with time balance a process's share of the pairs is
// its share of the measured speed, so a partition whose loads follow the speeds has no imbalance, and the
// imbalance is the slowest process's time over the time of a perfect share; with pairs balance, or while a speed
// is unmeasured, the shares are equal and the imbalance is the largest load over the mean.
#include "parallel/Balance.hpp"

#include <gtest/gtest.h>

using sluice::Balance;

TEST(Balance, TimeSharesFollowTheMeasuredSpeeds) {
    const auto share = sluice::loadShares(Balance::time, {3.0, 1.0});
    ASSERT_EQ(share.size(), 2u);
    EXPECT_DOUBLE_EQ(share[0], 0.75);
    EXPECT_DOUBLE_EQ(share[1], 0.25);
}

TEST(Balance, SharesAreEqualForPairsOrWhileASpeedIsUnmeasured) {
    for (const auto& share : {sluice::loadShares(Balance::pairs, {3.0, 1.0, 2.0}),
                              sluice::loadShares(Balance::time, {3.0, 0.0, 2.0})})
        for (const double s : share) EXPECT_DOUBLE_EQ(s, 1.0 / 3.0);
}

TEST(Balance, LoadsInProportionToTheSpeedsAreBalancedByTime) {
    EXPECT_NEAR(sluice::partitionImbalance(Balance::time, {200, 100}, {2.0, 1.0}), 0.0, 1e-15);
    // The same loads on equal processes: the first holds 4/3 of the mean.
    EXPECT_NEAR(sluice::partitionImbalance(Balance::pairs, {200, 100}, {2.0, 1.0}), 1.0 / 3.0, 1e-15);
}

TEST(Balance, TimeImbalanceIsTheSlowestTimeOverTheSharedTime) {
    // Speeds 1 and 3 share 400 pairs in 100 s each at 100 / 300; at 200 / 200 the first takes 200 s.
    EXPECT_NEAR(sluice::partitionImbalance(Balance::time, {200, 200}, {1.0, 3.0}), 1.0, 1e-15);
    EXPECT_DOUBLE_EQ(sluice::partitionImbalance(Balance::time, {0, 0}, {1.0, 3.0}), 0.0);
}
