#include "app/PostProcess.hpp"

#include "app/CaseLoader.hpp"
#include "io/TimeSelection.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <ostream>

namespace sluice {

namespace fs = std::filesystem;

namespace {

// The entry `-func NAME` means: controlDict's entry of that name, else a type that runs with its defaults.
Dict functionEntry(const ControlDict& control, const std::string& name) {
    for (const auto& [entryName, entry] : control.functions)
        if (entryName == name) return entry;
    const FunctionType* type = FunctionRegistry::find(name);
    if (type && !type->needsParameters) return Dict::parse("type: " + name, "-func " + name);
    std::vector<std::string> valid;
    for (const auto& [entryName, entry] : control.functions)
        valid.push_back(fmt::format("{} ({})", entryName, entry.get<std::string>("type")));
    for (const auto& typeName : FunctionRegistry::names())
        if (!FunctionRegistry::find(typeName)->needsParameters &&
            std::none_of(control.functions.begin(), control.functions.end(),
                         [&](const auto& f) { return f.first == typeName; }))
            valid.push_back(typeName);
    if (type)
        throw CaseError(fmt::format("-func {}: a {} function needs parameters: give it an entry in system/controlDict "
                                    "functions, as NAME: {{ type: {}, ... }}; valid names: {}",
                                    name, name, name, fmt::join(valid, ", ")));
    throw CaseError(fmt::format("-func {}: no function '{}' in system/controlDict functions; valid names: {}", name,
                                name, fmt::join(valid, ", ")));
}

std::string timesText(const TimeList& times) {
    if (times.empty()) return "none";
    return times.size() == 1 ? times.front().second : times.front().second + " .. " + times.back().second;
}

template <int D>
int run(const fs::path& caseDir, const std::string& name, const Dict& entry, const CaseSetup& setup,
        const TimeList& times, std::ostream& log) {
    const auto function = makeFunction<D>(entry, {name, caseDir, times.front().second, &setup, true});
    for (const auto& [time, timeName] : times) {
        const CaseTime<D> t = readCaseTime<D>(caseDir, setup, timeName);
        const Kernel kernel = caseKernel(t.setup, D);
        const Snapshot<D> snapshot(t.state.info.time, t.state.particles, kernel, t.grid, t.setup, t.state.bodies);
        function->execute(snapshot);
        fmt::print(log, "Time = {}\n", timeName);
    }
    fmt::print(log, "Wrote {}\n", (caseDir / "postProcessing" / name / times.front().second).string());
    return 0;
}

} // namespace

int postProcess(const fs::path& caseDir, const PostProcessOptions& options, std::ostream& log) {
    const ControlDict control = ControlDict::read(caseDir);
    const CaseSetup setup = CaseSetup::read(caseDir);
    const Dict entry = functionEntry(control, options.function);

    const TimeList all = listTimes(caseDir);
    TimeList times = options.times ? selectTimes(all, *options.times) : options.latestTime ? TimeList{} : all;
    if (options.latestTime && !all.empty() && (times.empty() || times.back() != all.back())) times.push_back(all.back());
    if (times.empty()) {
        const std::string by = options.times ? fmt::format(" by -time '{}'", *options.times) : "";
        throw CaseError(fmt::format("{}: no time directory selected{} (times present: {})", caseDir.string(), by,
                                    timesText(all)));
    }
    fmt::print(log, "Function   : {} ({}) on {} time{}: {}\n", options.function, entry.get<std::string>("type"),
               times.size(), times.size() == 1 ? "" : "s", timesText(times));
    return setup.physics.dimension == 2 ? run<2>(caseDir, options.function, entry, setup, times, log)
                                        : run<3>(caseDir, options.function, entry, setup, times, log);
}

} // namespace sluice
