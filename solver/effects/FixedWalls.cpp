// Fixed walls, at rest or sliding along their own surface: wall particles answer each fluid particle with the mirrored state of a one-sided Riemann problem
// (velocity mirrored, pressure extrapolated hydrostatically). That state is built inside the core pair loops,
// over the wall part of each neighbour row, which is empty when a case has no walls; this effect records the
// walls and their no-slip setting for the log and the viscous term.
#include "core/Simulation.hpp"

#include <fmt/format.h>

namespace sluice {

template <int D> class FixedWalls : public Effect<D> {
public:
    FixedWalls(const CaseSetup& s, const EffectDict&) : walls_(s.physics.walls) {}
    std::string name() const override { return "fixedWalls"; }
    std::string parameters() const override {
        std::vector<std::string> items;
        for (const auto& w : walls_) {
            const bool sliding = w.velocity != std::array<double, 3>{0, 0, 0};
            items.push_back(fmt::format("{} ({}{})", w.name, w.noSlip ? "no-slip" : "slip",
                                        sliding ? fmt::format(", sliding at ({}) m/s", fmt::join(w.velocity.begin(), w.velocity.begin() + D, ", ")) : ""));
        }
        return fmt::format("one-sided Riemann problem, hydrostatic pressure extrapolation; {}", fmt::join(items, ", "));
    }

private:
    std::vector<PhysicalProperties::Wall> walls_;
};

namespace {
const RegisterEffect<FixedWalls> registered{{
    .name = "fixedWalls",
    .description = "wall particles that stay in place, at rest or sliding along their surface (implied by wall particles)",
    .implied = [](const CaseSetup& s) { return s.hasWalls; }}};
}

} // namespace sluice
