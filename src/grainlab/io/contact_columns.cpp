#include "grainlab/io/contact_columns.hpp"

#include <stdexcept>

namespace grainlab::io {

analysis::ContactSet ContactColumns::set(bool by_branch) const {
    analysis::ContactSet s;
    s.direction = by_branch ? branch : normal;
    s.normal_force = normal_force;
    s.tangential_force = tangential_force;
    s.sliding = sliding;
    s.friction_dissipation = friction_dissipation;
    return s;
}

ContactColumns ContactColumns::of(const engine::Simulation& sim) {
    ContactColumns c;
    c.records = engine::contact_snapshot(sim);
    const std::size_t n = c.records.size();
    c.branch.reserve(n);
    c.normal.reserve(n);
    c.normal_force.reserve(n);
    c.tangential_force.reserve(n);
    c.sliding.reserve(n);
    c.friction_dissipation.reserve(n);
    // The snapshot lists the touching pairs of the contact store in store order: walking
    // the store alongside it finds each record's history (its per-contact ledger).
    const neighbor::PairContacts& pairs = sim.pair_contacts();
    std::size_t k = 0;
    std::uint32_t row = 0;  // the first body of pair k
    for (const engine::ContactRecord& r : c.records) {
        for (; k < pairs.size(); ++k) {
            while (pairs.row_start[row + 1] <= k) ++row;
            if (row == r.first && pairs.second(k) == r.second) break;
        }
        if (k == pairs.size())
            throw std::logic_error("contact snapshot out of the contact store's order");
        c.friction_dissipation.push_back(pairs.tracking_friction ? pairs.friction_total[k] : 0.0);
        ++k;
        c.branch.push_back(r.branch);
        c.normal.push_back(r.normal);
        c.normal_force.push_back(r.normal_force);
        c.tangential_force.push_back(r.tangential_force);
        c.sliding.push_back(r.sliding ? 1 : 0);
    }
    return c;
}

}  // namespace grainlab::io
