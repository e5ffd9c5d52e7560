// Gravity: a uniform body force, part of the prior acceleration (and so of the hydrostatic wall pressure).
#include "core/Simulation.hpp"

#include <fmt/format.h>

namespace sluice {

template <int D> class Gravity : public Effect<D> {
public:
    explicit Gravity(const CaseSetup& s) {
        for (int k = 0; k < D; ++k) g_[k] = s.physics.gravity[k];
    }
    std::string name() const override { return "gravity"; }
    std::string parameters() const override { return fmt::format("g = [{}] m/s2", fmt::join(g_, ", ")); }
    void addPriorAcceleration(Simulation<D>& sim) override {
        for (auto& a : sim.priorAcceleration()) a += g_;
    }

private:
    Vec<D> g_;
};

namespace {
const RegisterEffect<Gravity> registered{"gravity", "uniform body force (implied by a non-zero gravity)",
                                         [](const CaseSetup& s) {
                                             return s.physics.gravity != std::array<double, 3>{0, 0, 0};
                                         }};
}

} // namespace sluice
