#include "effects/Effect.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace sluice {

template <> std::vector<EffectType>& Registry<EffectType>::all() {
    static std::vector<EffectType> types;
    return types;
}

namespace {

Dict defaultsOf(const std::vector<EffectKey>& keys) {
    std::string text;
    for (const auto& k : keys)
        if (!k.defaultValue.empty()) text += fmt::format("{}: {}\n", k.name, k.defaultValue);
    return Dict::parse(text, "defaults");
}

// The case's entry for an effect at home in sphSchemes or physicalProperties `effects`: a dictionary, or
// true/false (a switch with every key at its default); nullopt when the case does not name it.
std::optional<Dict> entryOf(const CaseSetup& setup, const EffectType& t) {
    if (t.home == EffectHome::implied) return std::nullopt;
    const Dict home = t.home == EffectHome::sphSchemes ? setup.schemesDict : setup.physicsDict.subOrEmpty("effects");
    if (!home.has(t.key)) return std::nullopt;
    if (home.isMapAt(t.key)) return home.sub(t.key);
    if (!home.get<bool>(t.key)) return std::nullopt;
    return home.emptyAt(t.key);
}

std::string homeText(const EffectType& t) {
    switch (t.home) {
    case EffectHome::sphSchemes: return fmt::format("system/sphSchemes '{}'", t.key);
    case EffectHome::physicalProperties: return fmt::format("constant/physicalProperties 'effects.{}'", t.key);
    case EffectHome::implied: break;
    }
    return "implied by the case";
}

} // namespace

EffectDict::EffectDict(Dict own, const std::vector<EffectKey>& keys, std::optional<Dict> preset) :
    own_(std::move(own)), preset_(std::move(preset)), defaults_(defaultsOf(keys)) {
    std::vector<std::string> names;
    for (const auto& k : keys) names.push_back(k.name);
    own_.allowOnly(names);
}

const Dict& EffectDict::layer(const std::string& key) const {
    if (own_.has(key)) return own_;
    if (preset_ && preset_->has(key)) return *preset_;
    if (defaults_.has(key)) return defaults_;
    return own_;   // a required key: own_ names it missing
}

template <int D> std::vector<std::unique_ptr<Effect<D>>> buildEffects(const CaseSetup& setup) {
    std::vector<std::unique_ptr<Effect<D>>> out;
    for (const EffectType* type : EffectRegistry::sorted()) {
        const EffectType& t = *type;
        std::optional<Dict> entry = entryOf(setup, t);
        std::optional<Dict> preset;
        for (const auto& [key, text] : setup.schemes.presetEffects)
            if (t.home == EffectHome::sphSchemes && key == t.key)
                preset = Dict::parse(fmt::format("{}: {}", key, text), "preset " + setup.schemes.preset).sub(key);
        if (!entry && !preset && !t.implied(setup)) continue;
        const EffectDict dict(entry ? *entry : setup.schemesDict.emptyAt(t.key), t.keys, preset);
        std::unique_ptr<Effect<D>> effect;
        if constexpr (D == 2) effect = t.make2(setup, dict);
        else effect = t.make3(setup, dict);
        if (effect->active()) out.push_back(std::move(effect));
    }
    return out;
}

template std::vector<std::unique_ptr<Effect<2>>> buildEffects<2>(const CaseSetup&);
template std::vector<std::unique_ptr<Effect<3>>> buildEffects<3>(const CaseSetup&);

std::vector<std::string> effectKeys(EffectHome home) {
    std::vector<std::string> out;
    for (const EffectType* t : EffectRegistry::sorted())
        if (t->home == home) out.push_back(t->key);
    return out;
}

std::string effectListing() {
    std::string out;
    for (const EffectType* t : EffectRegistry::sorted()) {
        out += fmt::format("{}\n    {}\n    dictionary: {}\n", t->name, t->description, homeText(*t));
        for (const auto& k : t->keys)
            out += fmt::format("      {:<14} {:<22} {}\n", k.name, k.defaultValue.empty() ? "(required)" : k.defaultValue,
                               k.meaning);
    }
    return out;
}

CaseSetup CaseSetup::parse(const Dict& physics, const Dict& schemes, const std::filesystem::path& caseDir) {
    CaseSetup setup;
    setup.caseDir = caseDir;
    setup.physics = PhysicalProperties::parse(physics);
    setup.schemes = SphSchemes::parse(schemes);
    setup.physicsDict = physics;
    setup.schemesDict = schemes;
    // Every effect the case names reads its dictionary now, so that its errors come before any work.
    if (setup.physics.dimension == 2) buildEffects<2>(setup);
    else buildEffects<3>(setup);
    return setup;
}

CaseSetup CaseSetup::read(const std::filesystem::path& caseDir) {
    return parse(Dict::read(caseDir / "constant/physicalProperties", "constant/physicalProperties"),
                 Dict::read(caseDir / "system/sphSchemes", "system/sphSchemes"), caseDir);
}

} // namespace sluice
