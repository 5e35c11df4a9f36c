#include "grainlab/lab/protocol_stage.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <cmath>
#include <vector>

#include "grainlab/analysis/peak_strength.hpp"
#include "grainlab/analysis/steady_state.hpp"
#include "grainlab/analysis/stress_invariants.hpp"
#include "grainlab/core/errors.hpp"
#include "grainlab/lab/automatic_speeds.hpp"
#include "grainlab/engine/axial_direction.hpp"
#include "grainlab/lab/axial_test_control.hpp"
#include "grainlab/lab/isotropic_loading.hpp"

namespace grainlab::lab {
namespace {

using json = nlohmann::ordered_json;

// The columns the stop criteria read, counted from the start of the stage, as the stage's
// results read them (lab/stage_results.hpp), so that a stage stopped at steady state reports
// its critical state: q = sigma_axial - sigma_lateral (engine/axial_direction.hpp), signed, and
// both it and eps_a in the sense the test is driven (-q and -eps_a in extension), so that a
// peak, a drop and the stress ratio of a steady state mean the same as in compression.
struct ShearSeries {
    double sense = 1.0;  // +1 compression, -1 extension
    bool planar = false;
    std::vector<double> axial_strain, volumetric_strain, q, p;

    void add(const engine::Observation& o, const engine::Observation& start) {
        planar = o.planar;
        axial_strain.push_back(sense * (engine::axial_strain(o) - engine::axial_strain(start)));
        volumetric_strain.push_back(o.strain.volumetric() - start.strain.volumetric());
        q.push_back(sense * (axial_stress(o) - lateral_stress(o)));
        p.push_back(analysis::mean_stress(o.stress, o.planar));
    }
    analysis::TriaxialSeries view() const {
        analysis::TriaxialSeries s;
        s.axial_strain = axial_strain;
        s.volumetric_strain = volumetric_strain;
        s.q = q;
        s.p = p;
        s.planar = planar;
        return s;
    }
};

// The first stop criterion met by the series so far, if any.
const char* stop_reason(const io::StopCriteria& stop, const ShearSeries& s) {
    if (stop.axial_strain && std::abs(s.axial_strain.back()) >= *stop.axial_strain)
        return "axial_strain";
    if (stop.peak_drop && analysis::detect_peak_then_drop(s.q, *stop.peak_drop))
        return "peak_drop";
    if (stop.steady_state && s.p.back() > 0.0 &&
        analysis::check_steady_state(s.view(), stop.steady_criteria).reached)
        return "steady_state";
    return nullptr;
}

}  // namespace

json run_axial_test(engine::Simulation& sim, const io::Stage& stage, long long max_steps,
                    const RowWriter& write, std::ostream& progress, const StageProgress* resume,
                    const std::function<void(long long)>& after_step) {
    if (!sim.observation().has_stress)
        throw InputError("an axial test needs boundaries that define the sample's volume");
    const AxialTestControl control(
        sim, stage, resume ? AxialTestControl::Setup::attach : AxialTestControl::Setup::apply,
        resume ? resume->rows.front().time : sim.time());
    const engine::Observation start = resume ? resume->rows.front().observation : sim.observation();
    ShearSeries series;
    if (stage.loading->extension) series.sense = -1.0;
    if (resume) {
        for (const SeriesRow& row : resume->rows) series.add(row.observation, start);
    } else {
        series.add(start, start);
        write(SeriesRow::of(sim));
    }
    const char* reason = nullptr;
    const long long steps = advance(
        sim, stage.name, max_steps, stage.output_interval,
        [&](const engine::Simulation& s) {
            write(SeriesRow::of(s));
            series.add(s.observation(), start);
            reason = stop_reason(stage.stop, series);
            return reason != nullptr;
        },
        progress, [&](engine::Simulation& s) { control.before_step(s); },
        resume ? resume->steps_done : 0, after_step);
    json report = {{"protocol_steps", steps},
                   {"stopped_by", reason ? reason : "steps"},
                   {"axial_strain", series.sense * series.axial_strain.back()},
                   {"volumetric_strain", series.volumetric_strain.back()}};
    if (stage.loading->target_inertia_number) {
        report["inertia_number_target"] = *stage.loading->target_inertia_number;
        report["axial_strain_rate_final"] = std::abs(control.axial_rate(sim));
    }
    if (stage.protocol == io::Protocol::undrained_triaxial) {
        // Total stress path of a drained compression from the same start: sigma3 held, so
        // p_total = p0 + q/3 (in the plane p0 + q/2); the effective path is the sample's.
        const double p0 = series.p.front();
        const double q = series.sense * series.q.back();
        const double axes = series.planar ? 2.0 : 3.0;
        report["excess_pore_pressure_Pa"] = p0 + q / axes - series.p.back();
        report["volume_change_rel"] = sim.observation().volume / start.volume - 1.0;
    }
    return report;
}

json run_isotropic_test(engine::Simulation& sim, const io::Stage& stage, long long max_steps,
                        const RowWriter& write, std::ostream& progress) {
    if (!sim.observation().has_stress)
        throw InputError("an isotropic test needs boundaries that define the sample's volume");
    std::vector<double> pressures = stage.loading->pressures;
    if (stage.protocol == io::Protocol::isotropic_probe) {
        const engine::Observation& o = sim.observation();
        const double p = analysis::mean_stress(o.stress, o.planar);
        if (!(p > 0.0)) throw InputError("an isotropic probe needs a loaded sample (p > 0)");
        pressures = {p * (1.0 + stage.loading->probe_amplitude), p};
    }
    write(SeriesRow::of(sim));
    json path = json::array();
    for (double pressure : pressures) {
        load_isotropically(sim, stage.cell, pressure, default_consolidation_inertia_number);
        std::vector<SeriesRow> rows;
        const EquilibriumRun r =
            equilibrate(sim, stage, stage.loading->criteria, pressure, max_steps,
                        fmt::format("p = {:.6g} Pa", pressure), rows, progress);
        for (const SeriesRow& row : rows) write(row);
        path.push_back({{"pressure", pressure},
                        {"steps", r.steps},
                        {"void_ratio", sim.observation().void_ratio},
                        {"equilibrium", describe(r.state)}});
    }
    return {{"path", path}};
}

}  // namespace grainlab::lab
