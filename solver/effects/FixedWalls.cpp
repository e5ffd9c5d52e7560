// Fixed wall bodies, at rest or sliding along their own surface (a plate along itself, a cylinder about its axis),
// which leaves their shape in place. A body owns its particles' velocity and acceleration, the state the wall
// model (interaction/WallModel.hpp) reads in the pair loops: these bodies set it once, from the case (not from
// the written time), and it stays; a moving body sets it in the sub-step stage.
#include "core/Simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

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
                                        w.moving ? ", moving (bodyMotion)" : w.floating ? ", floating (floatingBodies)"
                                        : sliding ? fmt::format(", sliding at ({}) m/s", fmt::join(w.velocity.begin(), w.velocity.begin() + D, ", "))
                                                  : ""));
        }
        return fmt::format("one-sided Riemann problem, hydrostatic pressure extrapolation; {}", fmt::join(items, ", "));
    }

    double maxWallSpeed() const override {
        double speed = 0;
        for (const auto& w : walls_) speed = std::max(speed, std::hypot(w.velocity[0], w.velocity[1], w.velocity[2]));
        return speed;
    }

    void initialise(Simulation<D>& sim) override {
        auto& P = sim.mutableParticles();
        for (std::size_t w = 0; w < P.size(); ++w) {
            if (P.kind[w] != Kind::wall) continue;
            const auto& wall = walls_.at(static_cast<std::size_t>(P.material[w]));
            if (wall.moving || wall.floating) continue;   // bodyMotion or floatingBodies sets their kinematics
            for (int k = 0; k < D; ++k) P.vel[w][k] = wall.velocity[k];
            P.acc[w].setZero();
        }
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
