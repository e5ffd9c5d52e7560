// Periodic boundaries: the neighbour search and the pair loops use the minimum image on the periodic axes, and
// particles are wrapped into the domain when the neighbour lists are refreshed.
#include "core/Simulation.hpp"

#include <fmt/format.h>

namespace sluice {

template <int D> class Periodic : public Effect<D> {
public:
    Periodic(const CaseSetup& s, const EffectDict&) {
        for (int k = 0; k < D; ++k)
            if (s.physics.periodic[k])
                axes_.push_back(fmt::format("{} in [{}, {}]", "xyz"[k], (*s.physics.domainMin)[k], (*s.physics.domainMax)[k]));
    }
    std::string name() const override { return "periodic"; }
    std::string parameters() const override { return fmt::format("{}", fmt::join(axes_, ", ")); }

private:
    std::vector<std::string> axes_;
};

namespace {
const RegisterEffect<Periodic> registered{{
    .name = "periodic",
    .description = "periodic boundaries on the axes listed in physicalProperties 'periodic'",
    .implied = [](const CaseSetup& s) { return s.physics.periodic[0] || s.physics.periodic[1] || s.physics.periodic[2]; }}};
}

} // namespace sluice
