#include "grainlab/io/stage_series_csv.hpp"

#include <fmt/format.h>

#include <iterator>

#include "grainlab/analysis/stress_invariants.hpp"

namespace grainlab::io {

StageSeriesCsv::StageSeriesCsv(const std::filesystem::path& path, bool with_stress)
    : file_(path), with_stress_(with_stress) {
    const auto names = columns(with_stress);
    file_.stream() << fmt::format("{}\n", fmt::join(names, ","));
}

std::vector<std::string> StageSeriesCsv::columns(bool with_stress) {
    std::vector<std::string> c{"step", "time"};
    // Where the boundaries define the sample's volume: strains (compression positive, z the
    // axial direction; docs/theory/boundaries.md) and the Love-Weber stress.
    if (with_stress)
        c.insert(c.end(), {"axial_strain", "eps_x", "eps_y", "eps_z", "eps_v", "eps_q", "sxx",
                           "syy", "szz", "sxy", "sxz", "syz", "p", "q", "eta", "void_ratio"});
    c.insert(c.end(), {"Z", "Zm", "sliding_fraction"});
    for (auto name : energy::EnergyLedger::column_names) c.emplace_back(name);
    return c;
}

void StageSeriesCsv::write_row(long long step, double time, const engine::Observation& o,
                               const energy::EnergyLedger& ledger) {
    // fmt's "{}" is the shortest round-trip form: full precision, locale-independent.
    fmt::memory_buffer row;
    fmt::format_to(std::back_inserter(row), "{},{}", step, time);
    if (with_stress_) {
        const auto& e = o.strain;
        fmt::format_to(std::back_inserter(row), ",{},{},{},{},{},{}", e.normal.z, e.normal.x,
                       e.normal.y, e.normal.z, e.volumetric(), e.deviatoric());
        const auto& s = o.stress;
        using analysis::shear;
        fmt::format_to(std::back_inserter(row), ",{},{},{},{},{},{},{},{},{},{}", s[0], s[4], s[8],
                       shear(s, 0, 1), shear(s, 0, 2), shear(s, 1, 2), analysis::mean_stress(s),
                       analysis::deviator_stress(s), analysis::stress_ratio(s), o.void_ratio);
    }
    fmt::format_to(std::back_inserter(row), ",{},{},{}", o.coordination, o.mechanical_coordination,
                   o.sliding_fraction);
    for (double v : ledger.values()) fmt::format_to(std::back_inserter(row), ",{}", v);
    row.push_back('\n');
    file_.stream().write(row.data(), static_cast<std::streamsize>(row.size()));
    ++rows_;
}

}  // namespace grainlab::io
