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

// Set by SIGINT/SIGTERM: the run writes the current time and stops.
void requestStop(int signal);

} // namespace sluice
