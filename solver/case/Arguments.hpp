#pragma once
// OpenFOAM-style command-line options (single dash: -case DIR, -threads N, -help). CLI11 and similar libraries
// insist on GNU double-dash long options, which OpenFOAM users do not type; the table here is all we need.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sluice {

class Arguments {
public:
    struct Option {
        std::string name;        // without the dash
        std::string argument;    // empty: a flag
        std::string help;
    };

    Arguments(std::string program, std::string purpose, std::vector<Option> options);

    // Parses argv; on -help prints the usage and returns false; on a bad option throws std::invalid_argument.
    bool parse(int argc, char** argv);
    bool has(const std::string& name) const { return values_.count(name) > 0; }
    std::string get(const std::string& name, const std::string& fallback = "") const;
    int getInt(const std::string& name, int fallback) const;
    std::string usage() const;

private:
    std::string program_, purpose_;
    std::vector<Option> options_;
    std::map<std::string, std::string> values_;
};

} // namespace sluice
