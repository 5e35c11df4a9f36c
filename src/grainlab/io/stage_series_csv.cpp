#include "grainlab/io/stage_series_csv.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>

#include "grainlab/analysis/inertia_number.hpp"
#include "grainlab/analysis/stress_invariants.hpp"
#include "grainlab/engine/axial_direction.hpp"
#include "grainlab/prep/grain_scale.hpp"

namespace grainlab::io {

SeriesLayout SeriesLayout::of(const engine::Simulation& sim, Protocol protocol) {
    SeriesLayout layout;
    layout.stress = sim.observation().has_stress;
    const auto& box = sim.box();
    // Only the cell books the split; a fully periodic box is the one that can be a cell.
    layout.work_split = box && box->periodic[0] && box->periodic[1] && box->periodic[2];
    layout.earth_pressure = layout.stress && protocol == Protocol::oedometer;
    for (const engine::WallReading& w : sim.wall_readings()) layout.walls.push_back(w.name);
    const prep::GrainScale scale = prep::grain_scale(sim.particles());
    layout.d50 = scale.d50;
    layout.particle_density = scale.density;
    return layout;
}

StageSeriesCsv::StageSeriesCsv(const std::filesystem::path& path, const SeriesLayout& layout)
    : file_(path), layout_(layout) {
    const auto names = columns(layout);
    file_.stream() << fmt::format("{}\n", fmt::join(names, ","));
}

std::vector<std::string> StageSeriesCsv::columns(const SeriesLayout& layout) {
    std::vector<std::string> c{"step", "time"};
    // Where the boundaries define the sample's volume: strains (compression positive, z the
    // axial direction; docs/theory/boundaries.md) and the Love-Weber stress.
    if (layout.stress)
        c.insert(c.end(), {"axial_strain", "eps_x", "eps_y", "eps_z", "eps_v", "eps_q", "sxx",
                           "syy", "szz", "sxy", "sxz", "syz", "p", "q", "eta", "void_ratio"});
    c.insert(c.end(), {"Z", "Zm", "sliding_fraction"});
    for (auto name : energy::EnergyLedger::column_names) c.emplace_back(name);
    if (layout.work_split) c.insert(c.end(), {"W_distortional", "W_volumetric"});
    if (layout.stress) c.emplace_back("inertia_number");
    c.insert(c.end(), {"fabric_dev", "fabric_dev_sliding"});
    if (layout.earth_pressure) c.emplace_back("K0");
    // Appended after the columns earlier versions wrote, so readers by position still work.
    c.insert(c.end(), {"fabric_1", "fabric_2", "fabric_3", "fabric_sliding_1", "fabric_sliding_2",
                       "fabric_sliding_3", "rose_cv", "rose_cv_dissipation"});
    // Engineering shear strains of the cell (boundaries.md), positive along the shear rate.
    if (layout.stress) c.insert(c.end(), {"gamma_xy", "gamma_xz", "gamma_yz"});
    // The strains above are the stage's own; these run from the first stage on.
    if (layout.stress) c.insert(c.end(), {"axial_strain_cumulative", "eps_v_cumulative"});
    for (const std::string& wall : layout.walls)
        for (const char* part : {"fx", "fy", "fz", "stress", "area", "position", "contacts"})
            c.push_back(fmt::format("wall_{}_{}", wall, part));
    return c;
}

void StageSeriesCsv::write_row(const SeriesRow& r) {
    // fmt's "{}" is the shortest round-trip form: full precision, locale-independent.
    fmt::memory_buffer row;
    auto out = std::back_inserter(row);
    const engine::Observation& o = r.observation;
    fmt::format_to(out, "{},{}", r.step, r.time);
    const auto& s = o.stress;
    // Strains from the stage's first row (the first row written), the reference of its
    // results (E50, nu50, psi); the boundaries' strains since the first stage are cumulative.
    const boundary::StrainMeasures& start =
        written_.empty() ? o.strain : written_.front().observation.strain;
    const boundary::StrainMeasures e{o.strain.normal - start.normal, o.strain.shear - start.shear};
    if (layout_.stress) {
        // The axial strain is along z, in the plane along y (engine/axial_direction.hpp).
        const double axial = e.normal[engine::axial_axis(o.planar)];
        fmt::format_to(out, ",{},{},{},{},{},{}", axial, e.normal.x, e.normal.y, e.normal.z,
                       e.volumetric(), e.deviatoric(o.planar));
        using analysis::shear;
        fmt::format_to(out, ",{},{},{},{},{},{},{},{},{},{}", s[0], s[4], s[8], shear(s, 0, 1),
                       shear(s, 0, 2), shear(s, 1, 2), analysis::mean_stress(s, o.planar),
                       analysis::deviator_stress(s, o.planar), analysis::stress_ratio(s, o.planar),
                       o.void_ratio);
    }
    fmt::format_to(out, ",{},{},{}", o.coordination, o.mechanical_coordination, o.sliding_fraction);
    for (double v : r.ledger.values()) fmt::format_to(out, ",{}", v);
    if (layout_.work_split)
        fmt::format_to(out, ",{},{}", r.work_split.W_distortional, r.work_split.W_volumetric);
    if (layout_.stress) {
        // The axial natural strain rate since the previous row; none at a stage's first row.
        double rate = 0.0;
        if (!written_.empty() && r.time > written_.back().time)
            rate = (engine::axial_strain(o) - engine::axial_strain(written_.back().observation)) /
                   (r.time - written_.back().time);
        const double inertia = analysis::inertia_number(rate, layout_.d50, layout_.particle_density,
                                                        analysis::mean_stress(s, o.planar));
        peak_inertia_number_ = std::max(peak_inertia_number_, inertia);
        fmt::format_to(out, ",{}", inertia);
    }
    fmt::format_to(out, ",{},{}", r.fabric_dev, r.fabric_dev_sliding);
    // K0 = sigma_h / sigma_v (paper 003, eq 5.4), sigma_h the mean of the lateral stresses
    // (in the plane sxx).
    if (layout_.earth_pressure)
        fmt::format_to(out, ",{}", engine::lateral_stress(o) / engine::axial_stress(o));
    for (double v : r.fabric) fmt::format_to(out, ",{}", v);
    for (double v : r.fabric_sliding) fmt::format_to(out, ",{}", v);
    fmt::format_to(out, ",{},{}", r.rose_cv, r.rose_cv_dissipation);
    if (layout_.stress) {
        fmt::format_to(out, ",{},{},{}", e.shear.x, e.shear.y, e.shear.z);
        fmt::format_to(out, ",{},{}", engine::axial_strain(o), o.strain.volumetric());
    }
    for (const engine::WallReading& w : r.walls)
        fmt::format_to(out, ",{},{},{},{},{},{},{}", w.force.x, w.force.y, w.force.z, w.stress,
                       w.area, w.position, w.contacts);
    row.push_back('\n');
    file_.stream().write(row.data(), static_cast<std::streamsize>(row.size()));
    file_.check();
    written_.push_back(r);
}

}  // namespace grainlab::io
