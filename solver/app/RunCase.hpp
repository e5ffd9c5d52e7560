#pragma once
// Runs a case directory from its start time to its end: what the `sluice` application does.
#include "parallel/Communicator.hpp"

#include <filesystem>
#include <iosfwd>

namespace sluice {

struct RunOptions {
    int threads = 0;                        // 0: all cores, per process
    const Communicator* world = nullptr;    // -parallel: the processes the domain is decomposed over
};

// Returns the exit status: 0 on success. Case errors are thrown as CaseError before any work starts; in a
// decomposed run by the root alone (the other processes return 1), and a failure during the run ends every
// process at once (Communicator::abort). Only the root writes the log.
int runCase(const std::filesystem::path& caseDir, const RunOptions& options, std::ostream& log);

// The run keeps a copy of the state every this many advection steps: when a stability check fails, it writes
// the copy, the last good time, at most this many steps before the failure. A copy every step cost a few
// percent of the throughput (benchmarks/throughput.cpp with and without -noLastGood).
constexpr long lastGoodEvery = 10;

// Set by SIGINT/SIGTERM: the run writes the current time and stops.
void requestStop(int signal);

} // namespace sluice
