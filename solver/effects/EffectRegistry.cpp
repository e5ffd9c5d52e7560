#include "effects/Effect.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace sluice {

std::vector<EffectType>& EffectRegistry::types() {
    static std::vector<EffectType> all;
    return all;
}

std::vector<std::string> EffectRegistry::names() {
    std::vector<std::string> out;
    for (const auto& t : types()) out.push_back(t.name);
    std::sort(out.begin(), out.end());
    return out;
}

const EffectType* EffectRegistry::find(const std::string& name) {
    for (const auto& t : types())
        if (t.name == name) return &t;
    return nullptr;
}

template <int D> std::vector<std::unique_ptr<Effect<D>>> EffectRegistry::build(const CaseSetup& setup) {
    // Registration order depends on static initialisation; sorting by name makes the order of effects fixed.
    std::vector<const EffectType*> sorted;
    for (const auto& t : types()) sorted.push_back(&t);
    std::sort(sorted.begin(), sorted.end(), [](auto a, auto b) { return a->name < b->name; });
    std::vector<std::unique_ptr<Effect<D>>> out;
    for (const EffectType* type : sorted) {
        const EffectType& t = *type;
        const bool named = std::find(setup.physics.effects.begin(), setup.physics.effects.end(), t.name) !=
                           setup.physics.effects.end();
        const bool implied = t.implied(setup);
        if (named && !implied)
            throw CaseError(fmt::format("constant/physicalProperties: key 'effects': effect '{}' cannot run in this "
                                        "case: {}", t.name, t.description));
        if (!implied) continue;
        if constexpr (D == 2) out.push_back(t.make2(setup));
        else out.push_back(t.make3(setup));
    }
    return out;
}

template std::vector<std::unique_ptr<Effect<2>>> EffectRegistry::build<2>(const CaseSetup&);
template std::vector<std::unique_ptr<Effect<3>>> EffectRegistry::build<3>(const CaseSetup&);

} // namespace sluice
