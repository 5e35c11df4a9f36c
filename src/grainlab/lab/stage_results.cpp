#include "grainlab/lab/stage_results.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "grainlab/analysis/dilatancy_angle.hpp"
#include "grainlab/analysis/dilation_rates.hpp"
#include "grainlab/analysis/earth_pressure_at_rest.hpp"
#include "grainlab/analysis/elastic_moduli.hpp"
#include "grainlab/analysis/friction_angles.hpp"
#include "grainlab/analysis/initial_modulus.hpp"
#include "grainlab/analysis/peak_strength.hpp"
#include "grainlab/analysis/secant_modulus.hpp"
#include "grainlab/analysis/steady_state.hpp"
#include "grainlab/analysis/stress_invariants.hpp"
#include "grainlab/analysis/triaxial_series.hpp"
#include "grainlab/energy/stage_balance.hpp"
#include "grainlab/engine/axial_direction.hpp"

namespace grainlab::lab {

using json = nlohmann::ordered_json;

namespace {

// The stage's rows as the columns the extractions read, strains from the first row, along
// the axial direction of engine/axial_direction.hpp (z, in the plane y). An extension test is
// read in the sense it is driven: eps_a is the axial stretch, sigma1 the lateral and sigma3
// the axial stress, so q = sigma1 - sigma3 and the peak grow as it shears, as in compression.
struct StageColumns {
    bool planar = false;
    std::vector<double> axial_strain, volumetric_strain, deviatoric_strain;
    std::vector<double> sigma1, sigma3, q, p, void_ratio;

    StageColumns(std::span<const io::SeriesRow> rows, AxialSense sense)
        : planar(rows.front().observation.planar) {
        const engine::Observation& start = rows.front().observation;
        const bool extension = sense == AxialSense::extension;
        for (const io::SeriesRow& row : rows) {
            const auto& o = row.observation;
            const double axial = engine::axial_strain(o) - engine::axial_strain(start);
            axial_strain.push_back(extension ? -axial : axial);
            volumetric_strain.push_back(o.strain.volumetric() - start.strain.volumetric());
            deviatoric_strain.push_back(o.strain.deviatoric(planar) -
                                        start.strain.deviatoric(planar));
            sigma1.push_back(extension ? lateral_stress(o) : axial_stress(o));
            sigma3.push_back(extension ? axial_stress(o) : lateral_stress(o));
            q.push_back(sigma1.back() - sigma3.back());
            p.push_back(analysis::mean_stress(o.stress, planar));
            void_ratio.push_back(o.void_ratio);
        }
    }

    analysis::TriaxialSeries triaxial() const {
        return {axial_strain, volumetric_strain, sigma1, sigma3, q, p, planar};
    }
};

bool all_positive(std::span<const double> values) {
    return std::all_of(values.begin(), values.end(), [](double v) { return v > 0.0; });
}

bool shears(io::Protocol protocol, const StageColumns& c) {
    if (protocol == io::Protocol::drained_triaxial || protocol == io::Protocol::undrained_triaxial)
        return true;
    if (protocol != io::Protocol::generic) return false;
    // An isotropic compression strains axially too, but hardly deviatorically: a servo's
    // drift in eps_q is small beside the volume change.
    for (std::size_t i = 0; i < c.deviatoric_strain.size(); ++i) {
        const double shear = c.deviatoric_strain[i];
        if (shear >= generic_shear_strain &&
            shear >= generic_shear_to_volume_ratio * std::abs(c.volumetric_strain[i]))
            return true;
    }
    return false;
}

void add_shear_parameters(json& out, io::Protocol protocol, const ResultsReading& reading,
                          const StageColumns& c) {
    const analysis::TriaxialSeries series = c.triaxial();
    const bool extension = reading.sense == AxialSense::extension;
    // E50, nu50 and psi read the radial strain as (eps_v - eps_a) / 2 and the dilatancy of
    // compression (paper 001, eq 3): compression only.
    if (!extension) {
        if (const auto e50 = analysis::secant_modulus_at_half_peak(series)) {
            out["E50_Pa"] = e50->young_modulus;
            out["nu50"] = e50->poisson_ratio;
        }
    }
    // The stress ratios need a confined sample throughout.
    if (!all_positive(c.sigma3) || !all_positive(c.p)) return;
    const analysis::PeakStrength peak = analysis::peak_strength(series);
    // As in the time series: signed, so an extension test's peak has q < 0 and eps_a < 0.
    const double sign = extension ? -1.0 : 1.0;
    out["q_peak_Pa"] = sign * peak.deviator_stress;
    out["axial_strain_at_peak"] = sign * peak.axial_strain;
    out["phi_peak_deg"] = analysis::degrees(peak.friction_angle);  // paper 001, eq 2
    if (!extension)
        if (const auto initial = analysis::initial_young_modulus(series, peak.axial_strain))
            out["E_initial_Pa"] = initial->young_modulus;  // paper 003, Table 6.2
    // Undrained: the volume is held, so there is no dilation to measure.
    if (protocol != io::Protocol::undrained_triaxial && !extension) {
        // The raw DEM rate is noisy: a five-row centred average where there are rows for it.
        const std::size_t smoothing = series.size() >= 10 ? 2 : 0;
        if (const auto psi = analysis::steepest_dilatancy_angle(series, smoothing))
            out["psi_dilatancy_deg"] = analysis::degrees(psi->angle);  // paper 001, eq 3
        if (const auto d = analysis::dilation_rates(series, peak.index, smoothing)) {
            out["dilation_rate_at_peak"] = d->at_peak;  // paper 003, Table 6.4
            out["dilation_rate_max"] = d->maximum;
            out["dilation_rate_end"] = d->at_end;
        }
    }
    if (const auto cs = analysis::critical_state_at_end(series, reading.steady_state)) {
        // M_cs = |q| / p' at steady state; in extension sin phi = 3 M / (6 - M).
        // In the plane sin phi = M / 2 either way (cs->friction_angle reads it so).
        out["phi_cs_deg"] = analysis::degrees(
            extension && !c.planar
                ? analysis::friction_angle_from_extension_stress_ratio(cs->stress_ratio)
                : cs->friction_angle);
        out["M_cs"] = cs->stress_ratio;
    }
}

void add_earth_pressure(json& out, const StageColumns& c) {
    // Seating (the first tenth of the largest vertical stress) is left out of the average.
    analysis::VerticalStressRange range;
    range.min = 0.1 * *std::max_element(c.sigma1.begin(), c.sigma1.end());
    if (const auto k0 = analysis::earth_pressure_at_rest(c.sigma1, c.sigma3, range)) {
        out["K0"] = k0->k0;
        out["phi_K0_deg"] = analysis::degrees(k0->friction_angle);  // Jaky
    }
}

void add_shear_modulus(json& out, const StageColumns& c) {
    const auto& strain = c.deviatoric_strain;
    const auto [lo, hi] = std::minmax_element(strain.begin(), strain.end());
    if (strain.size() < 2 || *lo == *hi) return;  // the probe has not moved
    out["G_Pa"] = analysis::shear_modulus_from_probe(c.q, strain, c.planar);
}

void add_swelling_index(json& out, const StageColumns& c) {
    if (const auto line = analysis::swelling_line_from_unloading(c.p, c.void_ratio))
        out["kappa"] = line->kappa;
}

json energy_of(std::span<const io::SeriesRow> rows) {
    const energy::EnergyLedger& first = rows.front().ledger;
    const energy::EnergyLedger& last = rows.back().ledger;
    json ledger = json::object();
    const auto values = last.values();
    for (std::size_t k = 0; k < values.size(); ++k)
        ledger[std::string(energy::EnergyLedger::column_names[k])] = values[k];
    // The ledger is cumulative since the run started: the stage's share is the difference.
    const energy::StageBalance balance = energy::stage_balance(first, last);
    json energy = {{"ledger", ledger},
                   {"W_boundary_stage", last.W_boundary - first.W_boundary},
                   {"energy_error_stage", balance.error}};
    if (balance.scale > 0.0) energy["energy_error_rel"] = balance.relative();
    return energy;
}

}  // namespace

json stage_results(io::Protocol protocol, std::span<const io::SeriesRow> rows,
                   const ResultsReading& reading) {
    json out = json::object();
    if (rows.empty()) return out;
    if (rows.front().observation.has_stress) {
        const StageColumns c(rows, reading.sense);
        out["void_ratio_initial"] = c.void_ratio.front();
        out["void_ratio_final"] = c.void_ratio.back();
        if (shears(protocol, c)) add_shear_parameters(out, protocol, reading, c);
        if (protocol == io::Protocol::oedometer) add_earth_pressure(out, c);
        if (protocol == io::Protocol::shear_probe) add_shear_modulus(out, c);
        if (protocol == io::Protocol::isotropic_probe) add_swelling_index(out, c);
    }
    out["energy"] = energy_of(rows);
    return out;
}

void merge_results(json& results, const json& extra) {
    for (const auto& [key, value] : extra.items())
        if (!results.contains(key)) results[key] = value;
}

}  // namespace grainlab::lab
