#pragma once
// Loads a case to run: the start time directory checked against the case files, the simulation built from it,
// and the function objects of controlDict. What `sluice` and the test runners start from.
#include "core/Simulation.hpp"
#include "functions/FunctionObject.hpp"

#include <filesystem>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace sluice {

// The case's setup, with the spacing, the walls and the fixed step of the start time, is the simulation's.
template <int D> struct LoadedCase {
    std::string startName;      // the start time directory
    std::unique_ptr<Simulation<D>> simulation;
    std::vector<std::unique_ptr<FunctionObject<D>>> functions;
};

// The time directory to start from, as controlDict's startFrom and startTime say.
std::string startDirectory(const std::filesystem::path& caseDir, const ControlDict& control);
// "system/controlDict:LINE: key 'k'", for errors found after reading.
std::string controlKey(const std::filesystem::path& caseDir, const std::string& key);

// Every check of the start time against the case comes before any work: a CaseError. Warnings go to `log`.
template <int D>
LoadedCase<D> loadCase(const std::filesystem::path& caseDir, const ControlDict& control, const CaseSetup& setup,
                       const std::string& startName, std::ostream& log);

} // namespace sluice
