#pragma once
// The particle-pair contacts of the present state as the columns the micromechanical measures
// read (analysis::ContactSet): branch vectors, unit normals, |F_n|, |F_t| and sliding from
// engine::contact_snapshot, and each contact's accumulated frictional dissipation E_f,j
// (paper 002, eq 30) from the per-contact ledger the engine keeps in the contact history.
// Wall contacts are left out.
#include <cstdint>
#include <vector>

#include "grainlab/analysis/contact_set.hpp"
#include "grainlab/engine/contact_snapshot.hpp"
#include "grainlab/engine/simulation.hpp"

namespace grainlab::io {

struct ContactColumns {
    std::vector<engine::ContactRecord> records;  // in the order of the contact store
    std::vector<Vec3> branch, normal;
    std::vector<double> normal_force, tangential_force, friction_dissipation;
    std::vector<std::uint8_t> sliding;

    std::size_t size() const { return records.size(); }
    // A view with `direction` the branch vectors (rose diagrams) or the normals (fabric).
    analysis::ContactSet set(bool by_branch = true) const;

    static ContactColumns of(const engine::Simulation& sim);
};

}  // namespace grainlab::io
