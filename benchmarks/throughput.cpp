// Throughput of the time loop on the damBreak2D tutorial at a chosen size, in particle-steps per second
// (fluid particles x acoustic steps / wall seconds of the loop). One run per process, so that peak_rss_mb is
// this run's own; bytes_per_particle is the peak above the process's size before any particle was made, over
// all particles (fluid and wall). benchmarks/runThroughput runs the sizes and thread counts of the README.
#include "ParticleGenerator.hpp"
#include "app/CaseLoader.hpp"
#include "app/RunCase.hpp"
#include "case/Arguments.hpp"
#include "core/Simulation.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <tbb/global_control.h>

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

namespace fs = std::filesystem;
using namespace sluice;

namespace {
double peakRssMb() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0;
}
} // namespace

int main(int argc, char** argv) {
    const double baselineMb = peakRssMb();   // the process with its libraries loaded, before any particle
    Arguments args("sluiceThroughput", "Times the damBreak2D time loop at about N fluid particles.",
                   {{"particles", "N", "fluid particles (default 80000)"},
                    {"threads", "T", "threads (default 2)"},
                    {"steps", "S", "acoustic steps to time (default 400)"},
                    {"noLastGood", "", "leave out the copy of the state that sluice keeps every lastGoodEvery "
                                       "advection steps for its stability monitors"},
                    {"tutorial", "DIR", "the damBreak2D case to size (default tutorials/damBreak2D)"}});
    try {
        if (!args.parse(argc, argv)) return 0;
        const int target = args.getInt("particles", 80000), threads = args.getInt("threads", 2);
        const long steps = args.getInt("steps", 400);
        const bool keepLastGood = !args.has("noLastGood");
        const fs::path tutorial = args.get("tutorial", "tutorials/damBreak2D");
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));

        // The column is 2H x H = 1.2 m x 0.6 m: N = 0.72 / dx^2.
        const fs::path dir = fs::temp_directory_path() / fmt::format("sluiceThroughput.{}", ::getpid());
        fs::create_directories(dir);
        fs::copy(tutorial / "system", dir / "system");
        fs::copy(tutorial / "constant", dir / "constant");
        const double dx = std::sqrt(0.72 / target);
        std::ifstream in(tutorial / "system/particleDict");
        std::string text((std::istreambuf_iterator<char>(in)), {});
        const auto at = text.find("\ndx:");
        text.replace(at + 1, text.find('\n', at + 1) - at - 1, fmt::format("dx: {}", dx));
        std::ofstream(dir / "system/particleDict") << text;

        // The case is loaded as sluice loads it: its 0/ written, then read back with the case's own checks.
        auto loaded = [&] {
            try {
                const auto generated = generateParticles<2>(dir);
                writeTimeDirectory<2>(dir, "0", {{0.0, 0, 0.0, generated.dx}, generated.particles, std::nullopt, {}});
                std::ostringstream warnings;
                auto c = loadCase<2>(dir, ControlDict::read(dir), CaseSetup::read(dir), "0", warnings);
                fs::remove_all(dir);
                return c;
            } catch (...) {
                fs::remove_all(dir);
                throw;
            }
        }();
        Simulation<2>& sim = *loaded.simulation;
        const std::size_t nFluid = sim.particles().nFluid;
        std::vector<std::string> effects;
        for (const auto& e : sim.effects()) effects.push_back(e->name());
        fmt::print("effects: {}\n", fmt::join(effects, ", "));

        Particles<2> lastGood;
        const auto start = std::chrono::steady_clock::now();
        while (sim.statistics().acousticSteps < steps && sim.statistics().finite) {
            if (keepLastGood && sim.step() % lastGoodEvery == 0) lastGood = sim.particles();
            sim.advance(1e9);
        }
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

        if (!sim.statistics().finite) throw std::runtime_error("the solution became non-finite");
        const double peakMb = peakRssMb();
        const long done = sim.statistics().acousticSteps;
        fmt::print("throughput case=damBreak2D particles={} threads={} keepLastGood={} steps={} seconds={:.3f} "
                   "particle_steps_per_s={:.4g} peak_rss_mb={:.1f} bytes_per_particle={:.0f}\n",
                   nFluid, threads, int(keepLastGood), done, seconds, static_cast<double>(nFluid) * static_cast<double>(done) / seconds,
                   peakMb, (peakMb - baselineMb) * 1024.0 * 1024.0 / static_cast<double>(sim.particles().size()));
        return 0;
    } catch (const std::exception& e) {
        fmt::print(stderr, "error: {}\n", e.what());
        return 1;
    }
}
