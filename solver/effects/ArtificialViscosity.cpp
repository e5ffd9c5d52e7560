// Monaghan's artificial viscosity of the weighted scheme. It is part of that scheme's pair pressure
// (interaction/Schemes.hpp), so it costs nothing here; the effect states it in the log.
#include "core/Simulation.hpp"

#include <fmt/format.h>

namespace sluice {

template <int D> class ArtificialViscosity : public Effect<D> {
public:
    ArtificialViscosity(const CaseSetup& s, const EffectDict&) : alpha_(s.schemes.alpha) {}
    std::string name() const override { return "artificialViscosity"; }
    std::string parameters() const override { return fmt::format("alpha = {} (in the weighted pair pressure)", alpha_); }

private:
    double alpha_;
};

namespace {
const RegisterEffect<ArtificialViscosity> registered{{
    .name = "artificialViscosity",
    .description = "Monaghan's artificial viscosity (implied by interaction scheme weighted, alpha > 0)",
    .implied = [](const CaseSetup& s) { return s.schemes.scheme == SchemeType::weighted && s.schemes.alpha > 0; }}};
}

} // namespace sluice
