// sluicePostProcess: runs a function object of system/controlDict over the written times, as OpenFOAM's
// postProcess -func NAME; it writes the files the solver writes during the run.
#include "app/PostProcess.hpp"
#include "case/Arguments.hpp"
#include "functions/FunctionObject.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iostream>

int main(int argc, char** argv) {
    sluice::Arguments args(
        "sluicePostProcess", "Runs a function object (system/controlDict functions) over the written times.",
        {{"case", "DIR", "case directory (default: the current directory)"},
         {"func", "NAME", "an entry of controlDict functions, or a type without parameters (energy, surgeFront)"},
         {"time", "LIST", "times and ranges, as 0.5, 0.1:0.5, :0.5 or 0,1:2 (default: every time)"},
         {"latestTime", "", "the latest time only"},
         {"listFunctions", "", "list every function type and what it samples, then exit"}});
    try {
        if (!args.parse(argc, argv)) return 0;
        if (args.has("listFunctions")) {
            for (const auto* t : sluice::FunctionRegistry::sorted()) fmt::print("{:<12} {}\n", t->name, t->description);
            return 0;
        }
        if (!args.has("func")) throw std::invalid_argument("give the function to run: -func NAME (see sluicePostProcess -help)");
        sluice::PostProcessOptions options;
        options.function = args.get("func");
        if (args.has("time")) options.times = args.get("time");
        options.latestTime = args.has("latestTime");
        return sluice::postProcess(args.get("case", "."), options, std::cout);
    } catch (const std::exception& e) {   // case errors, bad options, failed writes: one line each
        fmt::print(stderr, "error: {}\n", e.what());
    }
    return 1;
}
