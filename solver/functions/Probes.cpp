#include "functions/Probes.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>  // parallel_deterministic_reduce: the same CSV on every run

#include <cmath>
#include <limits>

namespace sluice {

template <int D>
Probes<D>::Probes(const Dict& entry, const std::string& name, const std::filesystem::path& caseDir,
                  const std::string& startName) :
    name_(name) {
    entry.allowOnly({"type", "points", "interval"});
    interval_ = entry.positive("interval");
    for (const auto& p : entry.pointList("points", D)) {
        Vec<D> x;
        for (int k = 0; k < D; ++k) x[k] = p[static_cast<std::size_t>(k)];
        points_.push_back(x);
    }
    const auto dir = caseDir / "postProcessing" / name / startName;
    std::filesystem::create_directories(dir);
    out_.open(dir / "probes.csv");
    if (!out_) throw std::runtime_error(fmt::format("cannot write {}", (dir / "probes.csv").string()));
    fmt::print(out_, "# probes '{}': Shepard-normalised kernel average over the fluid within 2h of each point, "
                     "sampled every {} s\n", name, interval_);
    for (std::size_t k = 0; k < points_.size(); ++k)
        fmt::print(out_, "# probe {}: [{}]\n", k, fmt::join(points_[k], ", "));
    out_ << "time";
    for (std::size_t k = 0; k < points_.size(); ++k) {
        out_ << ",p" << k;
        for (int a = 0; a < D; ++a) out_ << ",U" << "xyz"[a] << k;
    }
    out_ << "\n";
}

template <int D> void Probes<D>::execute(const Simulation<D>& sim) {
    if (nextTime_ < 0) nextTime_ = sim.time();
    if (sim.time() < nextTime_ - 1e-12 * std::max(1.0, sim.time())) return;
    nextTime_ += interval_ * std::max(1.0, std::floor((sim.time() - nextTime_) / interval_) + 1.0);
    const auto& P = sim.particles();
    const auto& W = sim.kernel();
    const double reach2 = W.support() * W.support();
    fmt::print(out_, "{:.9g}", sim.time());
    for (const auto& x : points_) {
        // sums: V W, p V W, U V W
        using Sums = Eigen::Matrix<double, D + 2, 1>;
        const Sums s = tbb::parallel_deterministic_reduce(
            tbb::blocked_range<std::size_t>(0, P.nFluid), Sums(Sums::Zero()),
            [&](const auto& r, Sums acc) {
                for (std::size_t j = r.begin(); j != r.end(); ++j) {
                    const Vec<D> d = sim.grid().separation(x, P.pos[j]);
                    if (d.squaredNorm() >= reach2) continue;
                    const double w = P.mass[j] / P.rho[j] * W.W(d.norm());
                    acc[0] += w;
                    acc[1] += w * P.p[j];
                    acc.template tail<D>() += w * P.vel[j];
                }
                return acc;
            },
            [](const Sums& a, const Sums& b) { return Sums(a + b); });
        const double nan = std::numeric_limits<double>::quiet_NaN();
        fmt::print(out_, ",{:.9g}", s[0] > 0 ? s[1] / s[0] : nan);
        for (int a = 0; a < D; ++a) fmt::print(out_, ",{:.9g}", s[0] > 0 ? s[2 + a] / s[0] : nan);
    }
    out_ << "\n";
    out_.flush();
}

template class Probes<2>;
template class Probes<3>;

} // namespace sluice
