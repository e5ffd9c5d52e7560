#pragma once
// A tutorial copied into a scratch directory, edited, generated and run by the physics tests.
#include "ParticleGenerator.hpp"
#include "app/RunCase.hpp"
#include "io/TimeDirectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace sluice::cases {

// The least-squares line y = slope x + intercept through the points (x_k, y_k).
struct Line {
    double slope, intercept;
};
inline Line leastSquaresLine(const std::vector<double>& x, const std::vector<double>& y) {
    const double n = static_cast<double>(x.size());
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t k = 0; k < x.size(); ++k) sx += x[k], sy += y[k], sxx += x[k] * x[k], sxy += x[k] * y[k];
    const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    return {slope, (sy - slope * sx) / n};
}

class TestCase {
public:
    TestCase(const std::string& tutorial, const std::string& name) :
        dir_(std::filesystem::temp_directory_path() / ("sluiceTest." + name + "." + std::to_string(::getpid()))) {
        std::filesystem::remove_all(dir_);
        std::filesystem::create_directories(dir_);
        const std::filesystem::path source = std::filesystem::path(SLUICE_SOURCE_DIR) / "tutorials" / tutorial;
        std::filesystem::copy(source / "system", dir_ / "system", std::filesystem::copy_options::recursive);
        std::filesystem::copy(source / "constant", dir_ / "constant", std::filesystem::copy_options::recursive);   // with geometry/
    }
    ~TestCase() { std::filesystem::remove_all(dir_); }
    TestCase(const TestCase&) = delete;
    TestCase& operator=(const TestCase&) = delete;

    const std::filesystem::path& dir() const { return dir_; }

    // Replaces the value of a top-level `key:` line of a case file. A missing file or key throws: the stability,
    // validation and accuracy runners are plain programs, where a GoogleTest assertion would only return from
    // here and let the case run with the tutorial's value; in a GoogleTest test the exception fails the test.
    void set(const std::string& file, const std::string& key, const std::string& value) {
        std::ifstream in(dir_ / file);
        if (!in) throw std::runtime_error("TestCase::set: cannot read " + file + " of " + dir_.string());
        std::stringstream text;
        text << in.rdbuf();
        const std::regex line("(^|\\n)" + key + ":[^\\n]*");
        if (!std::regex_search(text.str(), line))
            throw std::runtime_error("TestCase::set: no top-level key '" + key + "' in " + file + " of " + dir_.string());
        std::ofstream(dir_ / file) << std::regex_replace(text.str(), line, "$1" + key + ": " + value);
    }

    // Replaces a case file, or adds lines at its end.
    void write(const std::string& file, const std::string& text) { std::ofstream(dir_ / file) << text; }
    void append(const std::string& file, const std::string& text) { std::ofstream(dir_ / file, std::ios::app) << text; }

    // Takes over another case's directory as it is now (dictionaries and written times).
    void copyFrom(const TestCase& other) {
        std::filesystem::remove_all(dir_);
        std::filesystem::copy(other.dir_, dir_, std::filesystem::copy_options::recursive);
    }
    void removeTimesAfter(double time) {
        for (const auto& [t, name] : times())
            if (t > time) std::filesystem::remove_all(dir_ / name);
        writeSeries(dir_);
    }

    // Writes 0/ and returns the number of fluid particles; `edit` may set an initial state the generator has no
    // words for (a velocity field) on the generated particles before they are written.
    template <int D, class Edit = void (*)(Particles<D>&)>
    std::size_t generate(Edit edit = [](Particles<D>&) {}) {
        auto generated = generateParticles<D>(dir_);
        edit(generated.particles);
        writeTimeDirectory<D>(dir_, "0", {{0.0, 0, 0.0, generated.dx}, generated.particles, std::nullopt, {}});
        writeSeries(dir_);
        return generated.particles.nFluid;
    }

    int run(int threads = 0) {
        log_.str("");
        return runCase(dir_, {threads}, log_);
    }
    std::string log() const { return log_.str(); }
    // Why the last run stopped early: the solver's one-line error, without its "error: " prefix.
    std::string stopReason() const {
        const std::string text = log_.str();
        const auto at = text.find("error: ");
        return at == std::string::npos ? "see the log" : text.substr(at + 7, text.find('\n', at) - at - 7);
    }

    template <int D> TimeState<D> read(const std::string& time) const { return readTimeDirectory<D>(dir_ / time); }
    template <int D> TimeState<D> latest() const { return read<D>(listTimes(dir_).back().second); }
    std::vector<std::pair<double, std::string>> times() const { return listTimes(dir_); }

    // The least-squares slope of ln max|u| against t over the written times t >= from (a 2-D case), and the
    // number of times it fits: the decay rate of a vortex.
    std::pair<double, int> decayRate(double from) const {
        std::vector<double> t, logUmax;
        for (const auto& [time, name] : times()) {
            if (time < from - 1e-9) continue;
            const auto state = read<2>(name);
            double umax = 0;
            for (std::size_t i = 0; i < state.particles.nFluid; ++i)
                umax = std::max(umax, state.particles.vel[i].norm());
            t.push_back(time), logUmax.push_back(std::log(umax));
        }
        return {leastSquaresLine(t, logUmax).slope, static_cast<int>(t.size())};
    }

private:
    std::filesystem::path dir_;
    std::stringstream log_;
};

// The numeric rows of a CSV (lines starting with '#' and the header skipped); a non-empty `firstField` keeps the
// rows whose first field it is, without that field.
inline std::vector<std::vector<double>> readCsv(const std::filesystem::path& file, const std::string& firstField = "") {
    std::ifstream in(file);
    if (!in) throw std::runtime_error("cannot read " + file.string());
    std::vector<std::vector<double>> rows;
    std::string line;
    bool header = true;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        if (header) { header = false; continue; }
        std::stringstream fields(line);
        std::string field;
        std::vector<double> row;
        bool first = true, keep = firstField.empty();
        while (std::getline(fields, field, ',')) {
            if (first && !firstField.empty()) keep = field == firstField;
            else row.push_back(field.empty() || field == "nan" ? std::nan("") : std::stod(field));
            first = false;
        }
        if (keep) rows.push_back(row);
    }
    return rows;
}

// The first harmonic at omega of column `column` over from <= t < to (t in column 0): a1 with
// y - mean = Re(a1) cos(omega t) + Im(a1) sin(omega t), by projection (least squares over whole periods).
inline std::complex<double> firstHarmonic(const std::vector<std::vector<double>>& rows, std::size_t column,
                                          double omega, double from, double to) {
    double mean = 0;
    int n = 0;
    for (const auto& r : rows)
        if (r[0] >= from && r[0] < to) mean += r[column], ++n;
    mean /= n;
    std::complex<double> a1 = 0;
    for (const auto& r : rows)
        if (r[0] >= from && r[0] < to) a1 += 2.0 / n * (r[column] - mean) * std::polar(1.0, omega * r[0]);
    return a1;
}

} // namespace sluice::cases
