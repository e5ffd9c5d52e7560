#pragma once
// Runs a case directory from its start time to its end: what the `sluice` application does.
#include <filesystem>
#include <iosfwd>

namespace sluice {

struct RunOptions {
    int threads = 0;            // 0: all cores
};

// Returns the exit status: 0 on success. Case errors are thrown as CaseError before any work starts.
int runCase(const std::filesystem::path& caseDir, const RunOptions& options, std::ostream& log);

// The run keeps a copy of the state every this many advection steps: when a stability check fails, it writes
// the copy, the last good time, at most this many steps before the failure. A copy every step cost a few
// percent of the throughput (benchmarks/throughput.cpp with and without -noLastGood).
constexpr long lastGoodEvery = 10;

// Set by SIGINT/SIGTERM: the run writes the current time and stops.
void requestStop(int signal);

} // namespace sluice
