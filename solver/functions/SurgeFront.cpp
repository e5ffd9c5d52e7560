// surgeFront: the position of the front of the fluid along an axis, as the dam-break experiments measure it
// (Martin & Moyce 1952; Koshizuka & Oka 1996). A single splashed particle must not count as the front, so the
// front is the furthest fluid particle that has at least `minNeighbours` fluid neighbours within the kernel
// support 2h, plus half a particle spacing (a particle stands for the cell of width dx around it):
//   front = max_i { s x_i[axis] : i fluid, n_i >= minNeighbours } * s + s dx / 2,   s = direction (+1 or -1)
//   front: { type: surgeFront, axis: x, direction: 1, minNeighbours: 3, interval: 0.01 }
#include "core/ParallelLoops.hpp"
#include "functions/FunctionObject.hpp"

#include <fmt/format.h>

#include <limits>

namespace sluice {

template <int D> class SurgeFront : public FunctionObject<D> {
public:
    SurgeFront(const Dict& entry, const FunctionContext& context) : FunctionObject<D>(entry, context) {
        entry.allowOnly({"type", "axis", "direction", "minNeighbours", "interval"});
        const std::string axis = entry.getOr<std::string>("axis", "x");
        axis_ = axis == "x" ? 0 : axis == "y" ? 1 : axis == "z" ? 2 : 3;
        if (axis_ >= D) entry.fail("axis", fmt::format("unknown axis '{}'; valid axes: {}", axis, D == 2 ? "x, y" : "x, y, z"));
        direction_ = entry.getOr<int>("direction", 1);
        if (direction_ != 1 && direction_ != -1) entry.fail("direction", fmt::format("must be 1 or -1, got {}", direction_));
        minNeighbours_ = entry.getOr<int>("minNeighbours", 3);
        if (minNeighbours_ < 0) entry.fail("minNeighbours", fmt::format("must not be negative, got {}", minNeighbours_));
    }

private:
    void sample(const Snapshot<D>& s) override {
        const char name = "xyz"[axis_];
        auto& out = this->csv(
            "surgeFront.csv",
            fmt::format("# surgeFront '{}': the {} front of the fluid along {} (m): the {} {} of the fluid particles "
                        "that have at least {} fluid neighbours within the kernel support 2h, {} dx/2 (dx = {} m); "
                        "NaN when no particle qualifies; {}\n",
                        this->name(), direction_ > 0 ? "+" : "-", name, direction_ > 0 ? "largest" : "smallest", name,
                        minNeighbours_, direction_ > 0 ? "plus" : "minus", s.setup().dx, this->sampling()),
            "time,front");
        const auto& P = s.particles();
        const auto& ns = s.neighbours();
        const double none = -std::numeric_limits<double>::infinity();
        const double best = parallelReduce(
            P.nFluid, none,
            [&](std::size_t i, double acc) {
                const bool inside = ns.wallBegin(i) - ns.rowBegin(i) >= static_cast<std::size_t>(minNeighbours_);
                return inside ? std::max(acc, direction_ * P.pos[i][axis_]) : acc;
            },
            [](double a, double b) { return std::max(a, b); });   // a maximum: the same whatever the split
        const double front = best == none ? std::numeric_limits<double>::quiet_NaN()
                                          : direction_ * (best + 0.5 * s.setup().dx);
        out.row(fmt::format("{:.9g},{:.9g}", s.time(), front));
    }

    int axis_ = 0;
    int direction_ = 1;
    int minNeighbours_ = 3;
};

namespace {
const RegisterFunction<SurgeFront> registered{
    "surgeFront", "front position along an axis: furthest fluid particle with neighbours, + dx/2", false};
}

} // namespace sluice
