// sluice: runs the case in the current directory (or -case DIR) from its start time to endTime; under mpirun with
// -parallel, decomposed over the processes.
#include "app/RunCase.hpp"
#include "case/Arguments.hpp"
#include "effects/Effect.hpp"
#include "parallel/MpiSession.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <csignal>
#include <iostream>

int main(int argc, char** argv) {
    sluice::Arguments args("sluice", "Runs an SPH case directory (system/, constant/, time directories) to endTime.",
                           {{"case", "DIR", "case directory (default: the current directory)"},
                            {"threads", "N", "number of threads (default: all cores), per process"},
                            {"parallel", "", "run decomposed over the processes that mpirun starts (MPI)"},
                            {"listEffects", "", "list every effect, where its dictionary lives and its keys with their defaults, then exit"}});
    try {
        if (!args.parse(argc, argv)) return 0;
        if (args.has("listEffects")) {
            fmt::print("{}", sluice::effectListing());
            return 0;
        }
        std::signal(SIGINT, sluice::requestStop);
        std::signal(SIGTERM, sluice::requestStop);
        std::signal(SIGXFSZ, SIG_IGN);   // past a file-size limit, a write fails with an error instead of a kill
        if (!args.has("parallel")) return sluice::runCase(args.get("case", "."), {args.getInt("threads", 0)}, std::cout);
        const sluice::MpiSession mpi(argc, argv);
        return sluice::runCase(args.get("case", "."), {args.getInt("threads", 0), &mpi.world()}, std::cout);
    } catch (const std::exception& e) {   // case errors, bad options, failed writes: one line each
        fmt::print(stderr, "error: {}\n", e.what());
    }
    return 1;
}
