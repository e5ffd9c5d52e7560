#include "core/BodyLoads.hpp"

#include <algorithm>
#include <bit>
#include <tuple>

namespace sluice {

namespace {
constexpr std::size_t termSize = 9;   // id, other, body, force, moment, as doubles (the ids bit for bit)
}

std::vector<BodyLoad> OrderedBodyLoads::total(const Communicator* world) const {
    std::vector<Term> terms = terms_;
    if (world && world->size() > 1) {
        std::vector<double> mine;
        mine.reserve(terms.size() * termSize);
        for (const Term& t : terms) {
            mine.insert(mine.end(), {std::bit_cast<double>(t.id), std::bit_cast<double>(t.other), double(t.body)});
            mine.insert(mine.end(), t.load.force.data(), t.load.force.data() + 3);
            mine.insert(mine.end(), t.load.moment.data(), t.load.moment.data() + 3);
        }
        const std::vector<double> all = world->gatherAll(mine);
        terms.resize(all.size() / termSize);
        for (std::size_t k = 0; k < terms.size(); ++k) {
            const double* v = &all[k * termSize];
            terms[k] = {std::bit_cast<std::int64_t>(v[0]), std::bit_cast<std::int64_t>(v[1]), static_cast<int>(v[2]),
                        {Eigen::Vector3d(v[3], v[4], v[5]), Eigen::Vector3d(v[6], v[7], v[8])}};
        }
    }
    std::sort(terms.begin(), terms.end(), [](const Term& a, const Term& b) {
        return std::tie(a.id, a.other, a.body) < std::tie(b.id, b.other, b.body);
    });
    std::vector<BodyLoad> loads(bodies_);
    for (const Term& t : terms) {
        BodyLoad& load = loads[static_cast<std::size_t>(t.body)];
        load.force += t.load.force;
        load.moment += t.load.moment;
    }
    return loads;
}

} // namespace sluice
