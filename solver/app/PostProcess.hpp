#pragma once
// Runs one function object of a case over its written times: what `sluicePostProcess -func NAME` does, as
// OpenFOAM's postProcess. The output is the file the solver writes during the run,
// postProcessing/<NAME>/<first selected time>/.
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

namespace sluice {

struct PostProcessOptions {
    std::string function;                 // an entry of controlDict `functions`, or a type that needs no parameters
    std::optional<std::string> times;     // -time: values and ranges (TimeSelection.hpp); absent: every time
    bool latestTime = false;              // -latestTime: the last time (besides those -time selects)
};

// Returns the exit status. Case errors (unknown function, no time selected, an unreadable time directory) are
// thrown as CaseError, bad options as std::invalid_argument.
int postProcess(const std::filesystem::path& caseDir, const PostProcessOptions& options, std::ostream& log);

} // namespace sluice
