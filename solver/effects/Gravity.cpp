// Gravity: a uniform body force, part of the prior acceleration (and so of the hydrostatic wall pressure).
#include "core/Simulation.hpp"

#include <fmt/format.h>

namespace sluice {

template <int D> class Gravity : public Effect<D> {
public:
    Gravity(const CaseSetup& s, const EffectDict&) {
        for (int k = 0; k < D; ++k) g_[k] = s.physics.gravity[k];
    }
    std::string name() const override { return "gravity"; }
    std::string parameters() const override { return fmt::format("g = [{}] m/s2", fmt::join(g_, ", ")); }
    void addBodyForce(Simulation<D>& sim, const StepContext&) override {
        for (auto& a : sim.priorAcceleration()) a += g_;
    }

private:
    Vec<D> g_;
};

namespace {
const RegisterEffect<Gravity> registered{{
    .name = "gravity",
    .description = "uniform body force (implied by a non-zero physicalProperties gravity)",
    .implied = [](const CaseSetup& s) { return s.physics.gravity != std::array<double, 3>{0, 0, 0}; }}};
}

} // namespace sluice
