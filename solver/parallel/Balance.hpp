#pragma once
// The balance of a partition over processes, from each process's load (its fluid rows' pairs) and speed (load
// per second of its work, waits left out; 0 where not measured). Balanced by time, a process's share of the load is
// its share of the speed, so that the processes, which wait for each other at every exchange, finish together;
// balanced by pairs, or where a speed is missing, the shares are equal.
#include "case/CaseFiles.hpp"

#include <algorithm>
#include <numeric>
#include <vector>

namespace sluice {

// The share of the load each process should hold, summing to 1.
inline std::vector<double> loadShares(Balance balance, const std::vector<double>& speed) {
    const bool timed = balance == Balance::time && !speed.empty() &&
                       std::all_of(speed.begin(), speed.end(), [](double s) { return s > 0; });
    std::vector<double> share(speed.size(), 1.0 / static_cast<double>(speed.size()));
    if (!timed) return share;
    const double total = std::accumulate(speed.begin(), speed.end(), 0.0);
    for (std::size_t r = 0; r < speed.size(); ++r) share[r] = speed[r] / total;
    return share;
}

// The most any process's load exceeds its share, relative to the share: with time balance, the slowest
// process's time over the time every process would take with its share, minus 1.
inline double partitionImbalance(Balance balance, const std::vector<double>& load, const std::vector<double>& speed) {
    const double total = std::accumulate(load.begin(), load.end(), 0.0);
    if (total <= 0) return 0;
    const std::vector<double> share = loadShares(balance, speed);
    double worst = 0;
    for (std::size_t r = 0; r < load.size(); ++r) worst = std::max(worst, load[r] / (share[r] * total));
    return worst - 1.0;
}

} // namespace sluice
