#include "grainlab/io/series_row.hpp"

#include "grainlab/analysis/fabric_tensor.hpp"
#include "grainlab/analysis/rose_diagram.hpp"
#include "grainlab/io/contact_columns.hpp"

namespace grainlab::io {

SeriesRow SeriesRow::of(const engine::Simulation& sim) {
    SeriesRow row;
    row.step = sim.step_count();
    row.time = sim.time();
    row.observation = sim.observation();
    row.ledger = sim.ledger();
    row.work_split = sim.work_split();
    row.walls = sim.wall_readings();
    const ContactColumns contacts = ContactColumns::of(sim);
    const analysis::Fabric all = analysis::fabric(contacts.normal);
    const analysis::Fabric sliding = analysis::sliding_fabric(contacts.set(false));
    // In the plane: the deviator of the plane's two eigenvalues, the roses of the x-y plane.
    const bool planar = sim.dimension() == 2;
    row.fabric_dev = planar ? analysis::planar_deviatoric(all) : all.deviatoric;
    row.fabric_dev_sliding = planar ? analysis::planar_deviatoric(sliding) : sliding.deviatoric;
    row.fabric = all.eigenvalues;
    row.fabric_sliding = sliding.eigenvalues;
    const auto roses = analysis::rose_diagrams(contacts.set());
    const std::span<const analysis::RoseDiagram> planes =
        planar ? std::span<const analysis::RoseDiagram>(roses.data(), 1)
               : std::span<const analysis::RoseDiagram>(roses.data() + 1, 2);
    row.rose_cv = analysis::contact_anisotropy(planes);
    row.rose_cv_dissipation = analysis::dissipation_anisotropy(planes);
    return row;
}

}  // namespace grainlab::io
