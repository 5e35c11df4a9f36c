#include "grainlab/io/series_row.hpp"

#include <cstdint>
#include <vector>

#include "grainlab/analysis/fabric_tensor.hpp"
#include "grainlab/engine/contact_snapshot.hpp"

namespace grainlab::io {

SeriesRow SeriesRow::of(const engine::Simulation& sim) {
    SeriesRow row;
    row.step = sim.step_count();
    row.time = sim.time();
    row.observation = sim.observation();
    row.ledger = sim.ledger();
    row.work_split = sim.work_split();
    const std::vector<engine::ContactRecord> contacts = engine::contact_snapshot(sim);
    std::vector<Vec3> normals;
    std::vector<std::uint8_t> sliding;
    normals.reserve(contacts.size());
    sliding.reserve(contacts.size());
    for (const auto& c : contacts) {
        normals.push_back(c.normal);
        sliding.push_back(c.sliding ? 1 : 0);
    }
    row.fabric_dev = analysis::fabric(normals).deviatoric;
    analysis::ContactSet set;
    set.direction = normals;
    set.sliding = sliding;
    row.fabric_dev_sliding = analysis::sliding_fabric(set).deviatoric;
    return row;
}

}  // namespace grainlab::io
