#pragma once
// A scratch case directory for particle-generation tests: physical properties with one fluid (water) and two
// walls (tank, obstacle), and the particleDict a test writes.
#include "ParticleGenerator.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace sluice {

class Generator : public ::testing::Test {
protected:
    std::filesystem::path dir = std::filesystem::temp_directory_path() / ("sluiceGenerator." + std::to_string(::getpid()));
    void SetUp() override {
        std::filesystem::create_directories(dir / "system");
        std::filesystem::create_directories(dir / "constant/geometry");
    }
    void TearDown() override { std::filesystem::remove_all(dir); }
    void write(int dimension, const std::string& particleDict) {
        const std::string g = dimension == 2 ? "[0, -9.81]" : "[0, 0, -9.81]";
        std::ofstream(dir / "constant/physicalProperties")
            << "dimension: " << dimension << "\ngravity: " << g
            << "\nfluids:\n  water: { rho0: 1000, eos: { type: linear, c0: 20 } }\nwalls:\n  tank: {}\n  obstacle: {}\n";
        std::ofstream(dir / "system/particleDict") << particleDict;
    }
    std::string error(int dimension, const std::string& particleDict) {
        write(dimension, particleDict);
        try {
            dimension == 2 ? (void)generateParticles<2>(dir) : (void)generateParticles<3>(dir);
        } catch (const CaseError& e) {
            return e.what();
        }
        return "";
    }
};

} // namespace sluice
