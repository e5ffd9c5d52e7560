#pragma once
// Loads a case: a written time checked against the case files (what sluicePostProcess reads), and for a run the
// simulation built from its start time with the function objects of controlDict (what `sluice`, the benchmark
// and the test runners start from).
#include "core/Simulation.hpp"
#include "functions/FunctionObject.hpp"
#include "io/TimeDirectory.hpp"

#include <filesystem>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace sluice {

// A written time as the solver sees it: its state, the case's setup completed from it (the spacing, whether there
// are walls), and the grid the particles are binned in (physicalProperties' domain, else the one the time keeps).
template <int D> struct CaseTime {
    CaseSetup setup;
    TimeState<D> state;
    Box<D> grid;
};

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

// Reads time `timeName` of the case and checks its particles' materials against the case: a CaseError.
template <int D>
CaseTime<D> readCaseTime(const std::filesystem::path& caseDir, const CaseSetup& setup, const std::string& timeName);

// Every check of the start time against the case comes before any work: a CaseError. Warnings go to `log`. With
// `world`, the simulation is decomposed over its processes as `decomposition` says.
template <int D>
LoadedCase<D> loadCase(const std::filesystem::path& caseDir, const ControlDict& control, const CaseSetup& setup,
                       const std::string& startName, std::ostream& log, const Communicator* world = nullptr,
                       const DecomposeParDict& decomposition = {});

} // namespace sluice
