#pragma once
// The reference cases that the validation report (validationCases) and the accuracy-cost study (accuracyCost)
// both run: how each is set up from a tutorial, and how its result is measured against the data of
// tests/validation/reference (copied from ../shared/reference) or an exact solution.
#include "../physics/TestCase.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace sluice::reference {

inline const std::filesystem::path dataDir = std::filesystem::path(SLUICE_SOURCE_DIR) / "tests/validation/reference";

using cases::readCsv;

// Linear interpolation of y(x) on sorted samples; NaN outside.
inline double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
    for (std::size_t k = 1; k < x.size(); ++k)
        if (x[k - 1] <= at && at <= x[k]) return y[k - 1] + (y[k] - y[k - 1]) * (at - x[k - 1]) / (x[k] - x[k - 1]);
    return std::nan("");
}

// Replaces everything from a case file's `functions:` key on by `functions`.
inline void setFunctions(cases::TestCase& c, const std::string& functions) {
    std::ifstream in(c.dir() / "system/controlDict");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    c.write("system/controlDict", text.substr(0, text.find("functions:")) + "functions:\n" + functions);
}

// ---- dam break, square column --------------------------------------------------------------------------------
// The damBreak2D tutorial with a water column a x a at a/dx = n in the corner of a frictionless tank (or, with
// `friction`, water of nu = 1e-6 m2/s on smooth walls with the law of the wall's shear stress), run to `end` s,
// with `functions` as its function objects. Umax = 2 sqrt(g a), the frictionless front's speed, puts c0 at
// 10 Umax.
inline void squareColumnSetUp(cases::TestCase& c, double a, int n, double tankLength, double tankHeight, bool friction,
                              double end, const std::string& functions) {
    constexpr double g = 9.81;
    c.write("system/particleDict", fmt::format("dx: {}\nregions:\n"
                                               "  - {{ type: tank, wall: tank, min: [0, 0], max: [{}, {}], layers: 3 }}\n"
                                               "  - {{ type: box, fluid: water, min: [0, 0], max: [{}, {}], hydrostatic: true }}\n",
                                               a / n, tankLength, tankHeight, a, a));
    c.write("constant/physicalProperties",
            fmt::format("dimension: 2\ngravity: [0, -{}]\nfluids:\n  water: {{ rho0: 1000, nu: {}, Umax: {}, eos: {{ type: linear }} }}\n"
                        "walls:\n  tank: {{ noSlip: false{} }}\n",
                        g, friction ? 1e-6 : 0.0, 2 * std::sqrt(g * a), friction ? ", friction: logLaw" : ""));
    c.set("system/controlDict", "endTime", fmt::format("{}", end));
    c.set("system/controlDict", "writeInterval", fmt::format("{}", end));
    setFunctions(c, functions);
}

// ---- dam break, square column: Martin & Moyce (1952), n^2 = 1 --------------------------------------------------
namespace squareColumn {
constexpr double a = 0.05715, g = 9.81;   // the experiment's column: a = 2.25 in
inline double timeScale() { return std::sqrt(a / g); }
inline const std::filesystem::path frontFile = dataDir / "martin_moyce_1952_front_n2_1_a2p25in.csv";
inline const std::filesystem::path heightFile = dataDir / "martin_moyce_1952_height_n2_1_a2p25in.csv";
constexpr double heightStation = 0.1;   // x / a of the column-height gauge: off the back wall by 2h at a/dx = 20

// The walls of the run: frictionless (the inviscid flow), or water (nu = 1e-6 m2/s) on walls with the shear
// stress of a smooth wall by the law of the wall.
enum class Walls { slip, logLawFriction };

// The column at a/dx = n in a tank 8a x 2a (the record ends at Z = 5), run to T = t sqrt(g/a) = Tend, with the
// surge front and the column height at the back wall sampled every 0.02 T.
inline void setUp(cases::TestCase& c, int n, double Tend, Walls walls) {
    squareColumnSetUp(c, a, n, 8 * a, 2 * a, walls == Walls::logLawFriction, Tend * timeScale(),
                      fmt::format("  front: {{ type: surgeFront, axis: x, interval: {0} }}\n"
                                  "  height: {{ type: waterHeight, points: [[{1}]], interval: {0} }}\n",
                                  0.02 * timeScale(), heightStation * a));
}

struct Front {
    std::vector<double> T, Z;   // Z = x_front / a (or the column height eta / a) against T
    double maxDeviation, rms;   // from the experiment, over its measured T
};

// A simulated series in units of a against T, and its deviation from an experimental file's (T, Z) columns.
inline Front compared(const std::filesystem::path& csv, int column, const std::filesystem::path& experiment) {
    Front f{};
    for (const auto& r : readCsv(csv)) f.T.push_back(r[0] / timeScale()), f.Z.push_back(r[column] / a);
    double sum2 = 0;
    int count = 0;
    for (const auto& r : readCsv(experiment)) {
        const double z = interpolate(f.T, f.Z, r[0]);
        if (std::isnan(z)) continue;
        f.maxDeviation = std::max(f.maxDeviation, std::abs(z - r[1]));
        sum2 += (z - r[1]) * (z - r[1]);
        ++count;
    }
    f.rms = count ? std::sqrt(sum2 / count) : std::nan("");
    return f;
}

inline Front front(const cases::TestCase& c) { return compared(c.dir() / "postProcessing/front/0/surgeFront.csv", 1, frontFile); }
inline Front height(const cases::TestCase& c) { return compared(c.dir() / "postProcessing/height/0/waterHeight.csv", 1, heightFile); }
} // namespace squareColumn

// ---- dam break, square column at a large scale: Lobovsky et al. (2014), H = 600 mm, n^2 = 1 ----------------------
// The record's tip position Z = x_tip / H from the upstream wall (its 1 + x/H, x from the gate) against
// t* = t sqrt(g/H) from the gate's first motion; the tank's downstream wall is at Z = 2.683, 1.61 m from the
// upstream one. The experiment lifts its gate at about 4.5 m/s; the simulation releases the column at t = 0.
namespace lobovsky {
constexpr double H = 0.6, g = 9.81, tankLength = 1.61;
inline double timeScale() { return std::sqrt(H / g); }
inline const std::filesystem::path frontFile = dataDir / "lobovsky2014_H600_front_secondary.csv";
// The gate's lower edge, lifted at about 4.5 m/s, clears the column's height 0.6 m after 0.133 s, t* = 0.54:
// the time over which the experiment's release differs from the simulation's instantaneous one, and so the
// most, either way, by which it can shift the front in time (validationCases says why either way).
constexpr double gateSpeed = 4.5;
inline double gateClearance() { return H / gateSpeed / timeScale(); }

// The column H x H at H/dx = n in the tank 1.61 m x 3H (the tutorial's height: the splash up the downstream wall
// comes after the record ends), frictionless, run to t* = Tend with the surge front sampled every 0.01 t*.
inline void setUp(cases::TestCase& c, int n, double Tend) {
    squareColumnSetUp(c, H, n, tankLength, 3 * H, false, Tend * timeScale(),
                      fmt::format("  front: {{ type: surgeFront, axis: x, interval: {} }}\n", 0.01 * timeScale()));
}

struct Comparison {
    std::vector<double> T, Z;             // the simulated front, Z = x_front / H against t*
    std::vector<double> TExp, ZExp, lag;  // the record's points compared, and t*_exp - t*_sim at their Z
    double minLag = 0, maxLag = 0;        // of the points compared: the record's greatest lead (negative) and lag
    double rms = 0;                       // RMS of Z_sim(t*_exp) - Z_exp over the points compared, in H
    double Z1 = 0, speedExp = 0, speed = 0;   // the mean front speeds dZ/dt* from Z1 = Z_exp(gateClearance) to lastZ
};

// The time at which a rising series first reaches z (linear between samples); NaN if it never does.
inline double firstReaching(const std::vector<double>& T, const std::vector<double>& Z, double z) {
    for (std::size_t k = 1; k < T.size(); ++k)
        if (Z[k - 1] < z && z <= Z[k]) return T[k - 1] + (T[k] - T[k - 1]) * (z - Z[k - 1]) / (Z[k] - Z[k - 1]);
    return std::nan("");
}

// The record's points are compared from Z = 1.1 (0.1 H out: past the tip's first few particle spacings, where
// the simulated front's definition jumps by dx/2 and the lag is a small distance over a slow start) until the
// tip nears the downstream wall at Z = 1.61 / 0.6 = 2.683 (Z < lastZ: the record's last points sit on the wall,
// where the simulated front stops too).
constexpr double firstZ = 1.1, lastZ = 2.65;

inline Comparison compare(const cases::TestCase& c) {
    Comparison out;
    for (const auto& r : readCsv(c.dir() / "postProcessing/front/0/surgeFront.csv"))
        out.T.push_back(r[0] / timeScale()), out.Z.push_back(r[1] / H);
    std::vector<double> recordT, recordZ;
    for (const auto& r : readCsv(frontFile)) recordT.push_back(r[0]), recordZ.push_back(r[1]);
    double sum2 = 0;
    for (std::size_t k = 0; k < recordT.size(); ++k) {
        if (recordZ[k] < firstZ || recordZ[k] >= lastZ) continue;
        // A simulated front that never reaches the record's Z is infinitely far behind it, and one whose run
        // ended early has no position: both fail the bounds instead of dropping out of the comparison.
        const double tSim = firstReaching(out.T, out.Z, recordZ[k]), zSim = interpolate(out.T, out.Z, recordT[k]);
        out.TExp.push_back(recordT[k]), out.ZExp.push_back(recordZ[k]);
        out.lag.push_back(std::isnan(tSim) ? -std::numeric_limits<double>::infinity() : recordT[k] - tSim);
        sum2 += (zSim - recordZ[k]) * (zSim - recordZ[k]);
    }
    if (out.lag.empty()) throw std::runtime_error("no point of the record to compare");
    out.minLag = *std::min_element(out.lag.begin(), out.lag.end());
    out.maxLag = *std::max_element(out.lag.begin(), out.lag.end());
    out.rms = std::sqrt(sum2 / static_cast<double>(out.lag.size()));
    out.Z1 = interpolate(recordT, recordZ, gateClearance());
    out.speedExp = (lastZ - out.Z1) / (firstReaching(recordT, recordZ, lastZ) - gateClearance());
    out.speed = (lastZ - out.Z1) / (firstReaching(out.T, out.Z, lastZ) - firstReaching(out.T, out.Z, out.Z1));
    return out;
}
} // namespace lobovsky

// ---- dam break 2H x H: Zhou (1999) / Buchner (2002), pressure sensor P1 ---------------------------------------
namespace buchner {
constexpr double H = 0.6, g = 9.81, rhogH = 1000 * g * H;
inline double timeScale() { return std::sqrt(H / g); }
inline const std::filesystem::path file = dataDir / "buchner2002_zhou1999_dambreak_wall_pressure.csv";
inline const std::vector<std::string> digitisations = {"pysph_P1", "trixi_P1"};

// The damBreak2D tutorial (its P1 probe: a Shepard kernel average at 1 kHz) at H/dx = n, run to T = Tend.
inline void setUp(cases::TestCase& c, int n, double Tend) {
    c.set("system/particleDict", "dx", fmt::format("{}", H / n));
    c.set("system/controlDict", "endTime", fmt::format("{}", Tend * timeScale()));
    c.set("system/controlDict", "writeInterval", fmt::format("{}", Tend * timeScale()));
}

struct Series {
    std::vector<double> T, p;   // p / (rho g H) against T = t sqrt(g/H)
};

// `probes` (P1: the Shepard average within 2h) or `wallPressure` (P1sensor: the wall state over the sensor's face).
inline Series simulated(const cases::TestCase& c, const std::string& function = "P1") {
    Series s;
    const std::string file = function == "P1" ? "probes.csv" : "wallPressure.csv";
    for (const auto& r : readCsv(c.dir() / "postProcessing" / function / "0" / file))
        if (!std::isnan(r[1])) s.T.push_back(r[0] / timeScale()), s.p.push_back(r[1] / rhogH);
    return s;
}

inline Series measured(const std::string& digitisation) {
    Series s;
    for (const auto& r : readCsv(file, digitisation)) s.T.push_back(r[0]), s.p.push_back(r[1]);
    return s;
}

// The centred moving average over a window of `width` in T: what a record sampled that coarsely can show.
inline Series smoothed(const Series& s, double width) {
    Series out{s.T, {}};
    std::size_t lo = 0, hi = 0;
    double sum = 0;
    for (std::size_t k = 0; k < s.T.size(); ++k) {
        while (hi < s.T.size() && s.T[hi] <= s.T[k] + width / 2) sum += s.p[hi++];
        while (s.T[lo] < s.T[k] - width / 2) sum -= s.p[lo++];
        out.p.push_back(sum / static_cast<double>(hi - lo));
    }
    return out;
}

struct Features {
    double impact, firstPeak, quasiStatic, secondPeak;
};

// First impact: the first T > 2 with p > 0.2 rho g H; the peaks: maxima over T 2.4-3.2 and 5.5-6.3; the
// quasi-static level: the mean over T 3.3-5.
inline Features features(const Series& s) {
    Features f{std::nan(""), 0, 0, 0};
    double sum = 0;
    int n = 0;
    for (std::size_t k = 0; k < s.T.size(); ++k) {
        const double T = s.T[k], p = s.p[k];
        if (std::isnan(f.impact) && T > 2 && p > 0.2) f.impact = T;
        if (T >= 2.4 && T <= 3.2) f.firstPeak = std::max(f.firstPeak, p);
        if (T >= 3.3 && T <= 5.0) sum += p, ++n;
        if (T >= 5.5 && T <= 6.3) f.secondPeak = std::max(f.secondPeak, p);
    }
    f.quasiStatic = n ? sum / n : std::nan("");
    return f;
}
} // namespace buchner

// ---- start-up channel flows: Morris, Fox & Zhu (1997) -----------------------------------------------------------
// Water between plates y = 0 and y = L (no-slip walls), periodic along x, set moving from rest; the profile
// u(y, t), averaged over each lattice row, against the series solution at the reference file's times.
namespace channel {
constexpr double L = 1e-3, nu = 1e-6;
inline const std::vector<double> times = {0.0225, 0.045, 0.1125, 0.225, 1.0};   // s, those of the reference files

// The schemes and the run of both flows, to `end` s, written at every reference time.
inline void setRun(cases::TestCase& c, double end) {
    c.write("system/sphSchemes", "interaction: { scheme: riemann, limiter: lowDissipation, eta: 3 }\n"
                                 "kernel: { type: wendlandC2, hOverDx: 1.3 }\ndensityFilter: { type: none }\n"
                                 "timeStepping: { scheme: dualCriteria }\n");
    c.set("system/controlDict", "endTime", fmt::format("{}", end));
    c.set("system/controlDict", "writeInterval", "0.0225");
}

struct Row {
    double y, u, uExact;
};

// The written time `t`, u averaged over each lattice row of spacing dx, beside exact(y, t).
template <class Exact> std::vector<Row> profile(const cases::TestCase& c, double dx, double t, const Exact& exact) {
    const auto s = c.read<2>(timeName(t, 6));
    std::map<long, std::pair<double, int>> rows;
    for (std::size_t i = 0; i < s.particles.nFluid; ++i) {
        auto& row = rows[std::lround(s.particles.pos[i].y() / dx - 0.5)];
        row.first += s.particles.vel[i].x(), row.second += 1;
    }
    std::vector<Row> out;
    for (const auto& [k, row] : rows) {
        const double y = (k + 0.5) * dx;
        out.push_back({y, row.first / row.second, exact(y, s.info.time)});
    }
    return out;
}
} // namespace channel

// Plane Poiseuille flow, driven by the body force F (entered as gravity).
namespace poiseuille {
using channel::L, channel::nu, channel::times;
constexpr double F = 2e-4;

// From the hydrostaticTank2D tutorial: a channel L wide and 8 dx long at L/dx = n, run to `end` s.
inline void setUp(cases::TestCase& c, int n, double end) {
    const double dx = L / n, length = 8 * dx;
    c.write("constant/physicalProperties",
            fmt::format("dimension: 2\ngravity: [{}, 0]\nfluids:\n  water: {{ rho0: 1000, nu: {}, Umax: {}, eos: {{ type: linear }} }}\n"
                        "walls:\n  plates: {{ noSlip: true }}\nperiodic: [x]\ndomain: {{ min: [0, {}], max: [{}, {}] }}\n",
                        F, nu, F * L * L / (8 * nu), -4 * dx, length, L + 4 * dx));
    c.write("system/particleDict",
            fmt::format("dx: {}\nregions:\n  - {{ type: tank, wall: plates, min: [0, 0], max: [{}, {}], layers: 3, open: [xmin, xmax] }}\n"
                        "  - {{ type: box, fluid: water, min: [0, 0], max: [{}, {}] }}\n", dx, length, L, length, L));
    channel::setRun(c, end);
}

inline double exact(double y, double t) {
    constexpr double pi = std::numbers::pi;
    double u = F / (2 * nu) * y * (L - y);
    for (int k = 0; k < 200; ++k) {
        const double m = 2 * k + 1;
        u -= 4 * F * L * L / (nu * pi * pi * pi * m * m * m) * std::sin(m * pi * y / L) * std::exp(-m * m * pi * pi * nu * t / (L * L));
    }
    return u;
}

inline std::vector<channel::Row> profile(const cases::TestCase& c, int n, double t) { return channel::profile(c, L / n, t, exact); }
} // namespace poiseuille

// Start-up Couette flow (Morris, Fox & Zhu 1997): the plate y = L set sliding at V0 at t = 0 over water at rest.
namespace couette {
using channel::L, channel::nu, channel::times;
constexpr double V0 = 2.5e-5;

// From the hydrostaticTank2D tutorial: a channel L wide and 8 dx long at L/dx = n between a plate at rest
// below and one sliding at V0 above, no gravity, run to `end` s.
inline void setUp(cases::TestCase& c, int n, double end) {
    const double dx = L / n, length = 8 * dx;
    c.write("constant/physicalProperties",
            fmt::format("dimension: 2\ngravity: [0, 0]\nfluids:\n  water: {{ rho0: 1000, nu: {}, Umax: {}, eos: {{ type: linear }} }}\n"
                        "walls:\n  bottom: {{ noSlip: true }}\n  top: {{ noSlip: true, velocity: [{}, 0] }}\n"
                        "periodic: [x]\ndomain: {{ min: [0, {}], max: [{}, {}] }}\n",
                        nu, V0, V0, -4 * dx, length, L + 4 * dx));
    c.write("system/particleDict",
            fmt::format("dx: {}\nregions:\n  - {{ type: box, wall: bottom, min: [0, {}], max: [{}, 0] }}\n"
                        "  - {{ type: box, wall: top, min: [0, {}], max: [{}, {}] }}\n"
                        "  - {{ type: box, fluid: water, min: [0, 0], max: [{}, {}] }}\n",
                        dx, -3 * dx, length, L, length, L + 3 * dx, length, L));
    channel::setRun(c, end);
}

// u(y, t) = V0 y / L + sum_n 2 V0 / (n pi) (-1)^n sin(n pi y / L) exp(-n^2 pi^2 nu t / L^2)
inline double exact(double y, double t) {
    constexpr double pi = std::numbers::pi;
    double u = V0 * y / L;
    for (int k = 1; k <= 400; ++k)
        u += 2 * V0 / (k * pi) * (k % 2 ? -1 : 1) * std::sin(k * pi * y / L) * std::exp(-k * k * pi * pi * nu * t / (L * L));
    return u;
}

inline std::vector<channel::Row> profile(const cases::TestCase& c, int n, double t) { return channel::profile(c, L / n, t, exact); }
} // namespace couette

// ---- SPHERIC 10, sloshing at the low fill: lateral impacts on sensor 1 ------------------------------------------
// The sloshingTank2D (tank moving) and sloshingTankFrame2D (the tank's frame) tutorials, whose sensor 1 sits on
// the left wall at the still level, read twice: `sensor1` (probes, the Shepard average within 2h) and
// `sensor1face` (wallPressure, the solver's wall state over the sensor's face). The experiment (Souto-Iglesias &
// Botia-Vera, 100 repeats) gives the mean and standard deviation of the raw peak of each of the first four
// impacts there.
namespace sloshing {

inline const std::filesystem::path file = dataDir / "spheric_test10_sloshing_parameters.csv";
inline constexpr double period = 1.6295, firstImpact = 3.8;   // s: the roll's period; the tutorials' first impact

struct Peak {
    double mean, std;   // mbar
};
// The experiment's first four peaks, from the rows exp_first4_peaks_water_lateral_mean_mbar_k (value: the mean;
// note: "... std S, ...").
inline std::vector<Peak> experimentPeaks() {
    std::ifstream in(file);
    if (!in) throw std::runtime_error("cannot read " + file.string());
    std::vector<Peak> peaks;
    const std::string key = "exp_first4_peaks_water_lateral_mean_mbar_";
    for (std::string line; std::getline(in, line);) {
        if (line.rfind(key, 0) != 0) continue;
        const auto comma = line.find(','), stdAt = line.find("std ", comma);
        if (stdAt == std::string::npos) throw std::runtime_error(file.string() + ": no std in the row " + line);
        peaks.push_back({std::stod(line.substr(comma + 1)), std::stod(line.substr(stdAt + 4))});
    }
    if (peaks.size() != 4) throw std::runtime_error(file.string() + ": expected four impact peaks");
    return peaks;
}

struct Impact {
    double time, peak, mean20ms;   // s, mbar (the raw peak), mbar (the highest 20 ms mean)
};
// Sensor 1's pressure (mbar) against time, from the CSV `file` of a run's function `function` (above); a dry
// sensor (no fluid in reach) reads 0.
inline std::vector<std::pair<double, double>> sensor(const std::filesystem::path& caseDir, const std::string& function,
                                                     const std::string& file) {
    std::vector<std::pair<double, double>> out;
    for (const auto& r : readCsv(caseDir / "postProcessing" / function / "0" / file))
        out.emplace_back(r[0], std::isnan(r[1]) ? 0.0 : r[1] / 100);
    return out;
}
// The first four impacts: the highest pressure within a third of a period of firstImpact + (k - 1) T, and the
// highest mean over 20 ms (centred) in the same window.
inline std::vector<Impact> impacts(const std::vector<std::pair<double, double>>& p) {
    std::vector<Impact> out;
    for (int k = 0; k < 4; ++k) {
        const double centre = firstImpact + k * period;
        Impact best{std::nan(""), -1, -1};
        for (std::size_t i = 0, lo = 0, hi = 0; i < p.size(); ++i) {
            if (std::abs(p[i].first - centre) > period / 3) continue;
            while (p[lo].first < p[i].first - 0.01) ++lo;
            while (hi + 1 < p.size() && p[hi + 1].first <= p[i].first + 0.01) ++hi;
            double sum = 0;
            for (std::size_t j = lo; j <= hi; ++j) sum += p[j].second;
            if (p[i].second > best.peak) best.peak = p[i].second, best.time = p[i].first;
            best.mean20ms = std::max(best.mean20ms, sum / static_cast<double>(hi - lo + 1));
        }
        out.push_back(best);
    }
    return out;
}

} // namespace sloshing

// ---- SPHERIC 2: a dam break on a box (Kleefsman et al. 2005) ----------------------------------------------------
// The damBreakObstacle3D tutorial at spacing dx, run to `end` s. Its transducers P1-P4 (function `front`) sit on
// the box's face towards the water and its gauges H1-H4 (`height`) on the tank's centre line, where the
// experiment's were. The record is the official one in 10 ms bin averages; the raw 1 kHz record's peaks and
// arrivals (first p > 500 Pa) are in the sensors' file.
namespace spheric2 {

inline const std::filesystem::path recordFile = dataDir / "spheric_test2_kleefsman2005_exp_10ms.csv";
inline const std::filesystem::path sensorsFile = dataDir / "spheric_test2_probes_and_peaks.csv";
inline constexpr double arrivalPressure = 500;   // Pa: the sensors' file's definition of the arrival
inline constexpr double arrivalHeight = 0.02;    // m: the same for the gauges
inline constexpr double impactWindow = 0.2;      // s from each sensor's own arrival: the first impact's impulse
inline constexpr double recordEnd = 6;           // s: the experiment's run

inline void setUp(cases::TestCase& c, double dx, double end) {
    c.set("system/particleDict", "dx", fmt::format("{}", dx));
    c.set("system/controlDict", "endTime", fmt::format("{}", end));
    c.set("system/controlDict", "writeInterval", fmt::format("{}", end));
}

// A signal sampled in time: columns of one CSV.
struct Series {
    std::vector<double> t;
    std::vector<std::vector<double>> values;   // [sensor][sample]
};

inline Series columns(const std::vector<std::vector<double>>& rows, std::size_t first, std::size_t count) {
    Series s{{}, std::vector<std::vector<double>>(count)};
    for (const auto& r : rows) {
        s.t.push_back(r[0]);
        for (std::size_t k = 0; k < count; ++k) s.values[k].push_back(r[first + k]);
    }
    return s;
}
// The record: P1-P4 (Pa) and H1-H4 (m), 10 ms bin averages at the bins' centres.
inline Series recordPressures() { return columns(readCsv(recordFile), 1, 4); }
inline Series recordHeights() { return columns(readCsv(recordFile), 9, 4); }
inline Series recordTopPressures() { return columns(readCsv(recordFile), 5, 4); }   // P5-P8 on the box's top
// A run's P1-P4 and P5-P8 (Pa, every 1 ms) and H1-H4 (m, every 10 ms; a dry gauge reads 0, as the experiment's).
inline Series pressures(const cases::TestCase& c) { return columns(readCsv(c.dir() / "postProcessing/front/0/wallPressure.csv"), 1, 4); }
inline Series topPressures(const cases::TestCase& c) { return columns(readCsv(c.dir() / "postProcessing/top/0/wallPressure.csv"), 1, 4); }
inline Series heights(const cases::TestCase& c) {
    Series s = columns(readCsv(c.dir() / "postProcessing/height/0/waterHeight.csv"), 1, 4);
    for (auto& h : s.values)
        for (double& v : h) v = std::isnan(v) ? 0.0 : v;
    return s;
}

// The raw 1 kHz record's peak and arrival (s) of sensor `name`: P1-P4 (Pa; first p > arrivalPressure) or H1-H4
// (m; first H > arrivalHeight).
struct RawSensor {
    double peak, arrival;
};
inline RawSensor rawSensor(const std::string& name) {
    const auto rows = readCsv(sensorsFile, name);
    if (rows.size() != 1) throw std::runtime_error(sensorsFile.string() + ": no single row " + name);
    return {rows[0][3], rows[0][5]};   // x, y, z, max, t_max, t_arrival
}

// The integral of p over [from, from + impactWindow], p linear between samples.
inline double impulse(const std::vector<double>& t, const std::vector<double>& p, double from) {
    const double to = from + impactWindow;
    double sum = 0;
    for (std::size_t k = 1; k < t.size(); ++k) {
        const double a = std::max(t[k - 1], from), b = std::min(t[k], to);
        if (a >= b) continue;
        const double slope = (p[k] - p[k - 1]) / (t[k] - t[k - 1]);
        sum += (b - a) * (p[k - 1] + slope * (0.5 * (a + b) - t[k - 1]));
    }
    return sum;
}

// The column: its released face (the gate) at x = 1.992 m, the reservoir's back wall at 3.22 m; H4 stands 0.646 m
// behind the gate.
inline constexpr double gate = 1.992, backWall = 3.22, gaugeH4 = 2.638;
// The downward acceleration (m/s^2) of the column's surface at distance x behind the released face at the instant
// of release, for a column of height H and length a released at once from rest: incompressible potential flow,
// where the pressure solves Laplace's equation with p = 0 on the surface and on the released face and no normal
// acceleration on the floor and the back wall, (2 g / H) sum_n (-1)^n / k_n cosh(k_n (a - x)) / cosh(k_n a) with
// k_n = (n + 1/2) pi / H. The surface falls by a0 t^2 / 2 at small times; a gate that opens in finite time, or
// viscosity, only delays it.
inline double releaseAcceleration(double H, double a, double x, double g = 9.81) {
    double sum = 0;
    for (int n = 0; n < 400; ++n) {
        const double k = (n + 0.5) * std::numbers::pi / H;
        sum += (n % 2 ? -1 : 1) / k * (std::exp(-k * x) + std::exp(-k * (2 * a - x))) / (1 + std::exp(-2 * k * a));
    }
    return 2 * g / H * sum;
}
// How far the surface at a gauge has fallen at time t (m): from its first sample, the still level.
inline double dropAt(const std::vector<double>& t, const std::vector<double>& h, double at) { return h.front() - interpolate(t, h, at); }
// The median over the record's bins at 0.05-0.2 s of how much later the run's gauge falls as far as the record's
// (s): the time by which the run's collapse trails the record's.
inline double collapseLag(const Series& run, const Series& record, std::size_t k) {
    std::vector<double> lags;
    for (std::size_t i = 0; i < record.t.size(); ++i) {
        if (record.t[i] < 0.05 || record.t[i] > 0.2) continue;
        const double drop = record.values[k].front() - record.values[k][i];
        for (std::size_t j = 1; j < run.t.size(); ++j)
            if (run.values[k].front() - run.values[k][j] >= drop) {
                lags.push_back(run.t[j] - record.t[i]);
                break;
            }
    }
    if (lags.empty()) return std::nan("");
    std::nth_element(lags.begin(), lags.begin() + static_cast<std::ptrdiff_t>(lags.size() / 2), lags.end());
    return lags[lags.size() / 2];
}

// The first time at which a signal exceeds `threshold`; NaN if it never does.
inline double firstAbove(const std::vector<double>& t, const std::vector<double>& v, double threshold) {
    const auto first = std::find_if(v.begin(), v.end(), [threshold](double x) { return x > threshold; });
    return first == v.end() ? std::nan("") : t[static_cast<std::size_t>(first - v.begin())];
}

// The first impact on a pressure signal: its arrival (first p > arrivalPressure), its peak, and its impulse
// from the arrival.
struct Impact {
    double arrival, peak, impulse;
};
inline Impact impact(const std::vector<double>& t, const std::vector<double>& p) {
    const double arrival = firstAbove(t, p, arrivalPressure);
    return {arrival, *std::max_element(p.begin(), p.end()), std::isnan(arrival) ? std::nan("") : impulse(t, p, arrival)};
}

// The first impact in the record's 10 ms bins, from 50 ms before the record's raw arrival to impactWindow after
// it: the record's bins and the run's signal averaged over the same bins.
struct Bins {
    std::vector<double> run, record;
    double runPeak() const { return *std::max_element(run.begin(), run.end()); }
    double recordPeak() const { return *std::max_element(record.begin(), record.end()); }
    double rms() const {
        double e2 = 0;
        for (std::size_t i = 0; i < run.size(); ++i) e2 += (run[i] - record[i]) * (run[i] - record[i]);
        return std::sqrt(e2 / static_cast<double>(run.size()));
    }
};
inline Bins firstImpactBins(const Series& run, const Series& record, std::size_t k, double rawArrival) {
    Bins out;
    for (std::size_t i = 0; i < record.t.size(); ++i) {
        const double c = record.t[i];
        if (c < rawArrival - 0.05 || c > rawArrival + impactWindow) continue;
        double sum = 0;
        int n = 0;
        for (std::size_t j = 0; j < run.t.size(); ++j)
            if (run.t[j] >= c - 0.005 && run.t[j] < c + 0.005) sum += run.values[k][j], ++n;
        out.run.push_back(n ? sum / n : std::nan(""));
        out.record.push_back(record.values[k][i]);
    }
    return out;
}

// Mean absolute difference of a run's height at gauge k from the record's, at the record's times up to recordEnd.
inline double heightError(const Series& run, const Series& record, std::size_t k) {
    double sum = 0;
    int n = 0;
    for (std::size_t i = 0; i < record.t.size() && record.t[i] <= recordEnd; ++i) {
        const double h = interpolate(run.t, run.values[k], record.t[i]);
        if (std::isnan(h)) continue;
        sum += std::abs(h - record.values[k][i]), ++n;
    }
    return n ? sum / n : std::nan("");
}

} // namespace spheric2

} // namespace sluice::reference
