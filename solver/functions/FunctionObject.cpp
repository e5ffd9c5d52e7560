#include "functions/FunctionObject.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sluice {

template <int D>
Snapshot<D>::Snapshot(double time, const Particles<D>& particles, const Kernel& kernel, const Box<D>& grid,
                      const CaseSetup& setup, const std::vector<RigidBodyState>& bodies,
                      std::optional<std::vector<Region<D>>> reads) :
    time_(time), particles_(particles), kernel_(kernel), grid_(grid), setup_(setup), bodies_(bodies),
    eos_(setup.physics.equationsOfState()), reads_(std::move(reads)) {
    for (int k = 0; k < D; ++k) gravity_[k] = setup.physics.gravity[k];
}

template <int D> const NeighbourSearch<D>& Snapshot<D>::neighbours() const {
    std::call_once(neighboursBuilt_, [&] {
        neighbours_ = std::make_unique<NeighbourSearch<D>>(grid_, kernel_.support());
        neighbours_->build(particles_);
    });
    return *neighbours_;
}

template <int D> const WallModel<D>& Snapshot<D>::walls() const {
    std::call_once(wallsBuilt_, [&] {
        wallNormals(particles_, neighbours(), kernel_, wallNormal_);
        accPrior_.assign(particles_.nFluid, gravity_);
        walls_ = WallModel<D>{&particles_, fluidStates(), accPrior_.data(), wallNormal_.data()};
    });
    return walls_;
}

template <int D> const PointSearch<D>& Snapshot<D>::fluid() const {
    std::call_once(fluidBuilt_, [&] {
        fluid_ = std::make_unique<PointSearch<D>>(grid_, kernel_.support(), particles_.pos, particles_.nFluid,
                                                  reads_ ? &*reads_ : nullptr);
    });
    return *fluid_;
}

template <int D>
FunctionObject<D>::FunctionObject(const Dict& entry, const FunctionContext& context) : context_(context) {
    if (!context.setup) throw std::invalid_argument("a function object needs the case (FunctionContext::setup)");
    if (!context.everyTime || entry.has("interval")) interval_ = entry.positive("interval");
}

template <int D> bool FunctionObject<D>::due(double t) {
    if (!context_.everyTime) {
        if (!started_) nextTime_ = t;
        if (t < nextTime_ - 1e-12 * std::max(1.0, std::abs(t))) return false;
        // The next instant on the grid start + k interval after t: a long step skips instants, never piles them up.
        nextTime_ += interval_ * std::max(1.0, std::floor((t - nextTime_) / interval_) + 1.0);
    }
    started_ = true;
    return true;
}

template <int D> std::filesystem::path FunctionObject<D>::outputDirectory() const {
    const auto dir = context_.caseDir / "postProcessing" / context_.name / context_.startName;
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw std::runtime_error(fmt::format("{}: cannot create the directory: {}", dir.string(), ec.message()));
    return dir;
}

template <int D> std::string FunctionObject<D>::sampling() const {
    return context_.everyTime ? "sampled at each time directory given to sluicePostProcess"
                              : fmt::format("sampled every {} s (at the end of the first advection step at or "
                                            "after each instant; the time column has the exact times)", interval_);
}

template <int D>
CsvFile& FunctionObject<D>::csv(const std::string& file, const std::string& header, const std::string& columns) {
    if (!csv_.isOpen()) csv_.open(outputDirectory() / file, header, columns);
    return csv_;
}

template <> std::vector<FunctionType>& Registry<FunctionType>::all() {
    static std::vector<FunctionType> types;
    return types;
}

template <int D> std::unique_ptr<FunctionObject<D>> makeFunction(const Dict& entry, const FunctionContext& context) {
    const auto type = entry.get<std::string>("type");
    const FunctionType* t = FunctionRegistry::find(type);
    if (!t) entry.fail("type", fmt::format("unknown type '{}'; valid types: {}", type,
                                           fmt::join(FunctionRegistry::names(), ", ")));
    if constexpr (D == 2) return t->make2(entry, context);
    else return t->make3(entry, context);
}

template <int D> std::string pointText(const Vec<D>& x) { return fmt::format("[{}]", fmt::join(x, ", ")); }

template <int D> std::vector<Vec<D>> readPoints(const Dict& entry, const std::string& key) {
    std::vector<Vec<D>> out;
    for (const auto& p : entry.pointList(key, D)) {
        Vec<D> x;
        for (int k = 0; k < D; ++k) x[k] = p[static_cast<std::size_t>(k)];
        out.push_back(x);
    }
    return out;
}

template <int D> KernelSums<D> kernelSums(const Snapshot<D>& s, const Vec<D>& x) {
    const auto& P = s.particles();
    const auto& W = s.kernel();
    KernelSums<D> sums;
    s.fluid().forEach(x, [&](std::uint32_t j, const Vec<D>& d) {
        const double w = P.mass[j] / P.rho[j] * W.W(d.norm());
        sums.w += w;
        sums.p += w * P.p[j];
        sums.rho += w * P.rho[j];
        sums.U += w * P.vel[j];
    });
    return sums;
}

template <int D> double kernelVolume(const Snapshot<D>& s, const Vec<D>& x) {
    const auto& P = s.particles();
    const auto& W = s.kernel();
    double sum = 0;
    s.fluid().forEach(x, [&](std::uint32_t j, const Vec<D>& d) { sum += P.mass[j] / P.rho[j] * W.W(d.norm()); });
    return sum;
}

template <int D> RigidPose bodyPose(const Snapshot<D>& s, const std::string& body, const RigidMotion* motion) {
    if (motion) return motion->at(s.time());
    RigidPose pose;
    for (const auto& b : s.bodies())
        if (b.name == body) {
            pose.origin = b.startCentre;
            pose.displacement = b.centre - b.startCentre;
            pose.rotation = b.orientation.toRotationMatrix();
            pose.velocity = b.velocity;
            pose.acceleration = b.acceleration;
            pose.omega = b.angularVelocity;
            pose.alpha = b.angularAcceleration;
        }
    return pose;
}

template class Snapshot<2>;
template class Snapshot<3>;
template class FunctionObject<2>;
template class FunctionObject<3>;
template std::unique_ptr<FunctionObject<2>> makeFunction<2>(const Dict&, const FunctionContext&);
template std::unique_ptr<FunctionObject<3>> makeFunction<3>(const Dict&, const FunctionContext&);
template std::string pointText<2>(const Vec<2>&);
template std::string pointText<3>(const Vec<3>&);
template std::vector<Vec<2>> readPoints<2>(const Dict&, const std::string&);
template std::vector<Vec<3>> readPoints<3>(const Dict&, const std::string&);
template KernelSums<2> kernelSums<2>(const Snapshot<2>&, const Vec<2>&);
template KernelSums<3> kernelSums<3>(const Snapshot<3>&, const Vec<3>&);
template double kernelVolume<2>(const Snapshot<2>&, const Vec<2>&);
template double kernelVolume<3>(const Snapshot<3>&, const Vec<3>&);
template RigidPose bodyPose<2>(const Snapshot<2>&, const std::string&, const RigidMotion*);
template RigidPose bodyPose<3>(const Snapshot<3>&, const std::string&, const RigidMotion*);

MovingBody readMovingBody(const Dict& entry, const CaseSetup& setup, int dimension) {
    const auto name = entry.get<std::string>("body");
    const auto& walls = setup.physics.walls;
    MovingBody body{setup.physics.wallIndex(name), nullptr};
    const auto* wall = body.index < 0 ? nullptr : &walls[static_cast<std::size_t>(body.index)];
    if (!wall || !(wall->moving || wall->floating)) {
        std::vector<std::string> valid;
        for (const auto& w : walls)
            if (w.moving || w.floating) valid.push_back(w.name);
        entry.fail("body", fmt::format("no moving or floating wall '{}' in constant/physicalProperties; they are: {}",
                                       name, valid.empty() ? "none" : fmt::format("{}", fmt::join(valid, ", "))));
    }
    body.motion = wallMotion(setup, static_cast<std::size_t>(body.index), dimension);
    return body;
}

std::unique_ptr<RigidMotion> wallMotion(const CaseSetup& setup, std::size_t wall, int dimension) {
    const auto& w = setup.physics.walls[wall];
    if (!w.moving) return nullptr;
    return readMotion(setup.physicsDict.sub("walls").sub(w.name).sub("motion"), dimension, setup.caseDir);
}

} // namespace sluice
