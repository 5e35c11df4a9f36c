#include "grainlab/lab/work_equation_series.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "grainlab/analysis/moving_average.hpp"
#include "grainlab/analysis/plastic_dilatancy.hpp"
#include "grainlab/analysis/stress_invariants.hpp"
#include "grainlab/analysis/work_equations.hpp"
#include "grainlab/engine/axial_direction.hpp"

namespace grainlab::lab {

const std::vector<double>& WorkEquationTable::column(const std::string& name) const {
    const auto at = std::find(names.begin(), names.end(), name);
    if (at == names.end()) throw std::out_of_range("no work-equation column " + name);
    return columns[static_cast<std::size_t>(at - names.begin())];
}

WorkEquationTable work_equation_series(std::span<const io::SeriesRow> rows,
                                       const WorkEquationConstants& constants) {
    const std::size_t n = rows.size();
    std::vector<double> step, axial, eps_v, eps_q, p, q, eta, e, volume, friction;
    const engine::Observation& start = rows.front().observation;
    const double friction_start = rows.front().ledger.E_friction;
    for (const io::SeriesRow& row : rows) {
        const engine::Observation& o = row.observation;
        step.push_back(static_cast<double>(row.step));
        axial.push_back(axial_strain(o) - axial_strain(start));
        eps_v.push_back(o.strain.volumetric() - start.strain.volumetric());
        eps_q.push_back(o.strain.deviatoric(o.planar) - start.strain.deviatoric(o.planar));
        p.push_back(analysis::mean_stress(o.stress, o.planar));
        q.push_back(analysis::deviator_stress(o.stress, o.planar));
        eta.push_back(analysis::stress_ratio(o.stress, o.planar));
        e.push_back(o.void_ratio);
        volume.push_back(o.volume);
        friction.push_back(row.ledger.E_friction - friction_start);
    }
    analysis::ElasticParameters elastic;
    elastic.shear_modulus =
        constants.shear_modulus.value_or(std::numeric_limits<double>::infinity());  // eq 22
    elastic.swelling_index = constants.swelling_index;                             // eq 21
    const auto increments = analysis::split_path({p, q, e, eps_v, eps_q, volume}, elastic);
    const auto work = analysis::cumulative_work(increments, constants.critical_ratio);
    const auto dilatancy = analysis::dilatancy_series(increments, constants.critical_ratio,
                                                      constants.smoothing_half_width);

    // Fig 14b: the same smoothing of the increments of E_friction and of eps_a.
    std::vector<double> d_friction, d_axial;
    for (std::size_t i = 1; i < n; ++i) {
        d_friction.push_back(friction[i] - friction[i - 1]);
        d_axial.push_back(axial[i] - axial[i - 1]);
    }
    const auto smooth_friction = analysis::moving_average(d_friction, constants.smoothing_half_width);
    const auto smooth_axial = analysis::moving_average(d_axial, constants.smoothing_half_width);

    WorkEquationTable t;
    const auto add = [&](const char* name, std::vector<double> values) {
        t.names.emplace_back(name);
        t.columns.push_back(std::move(values));
    };
    const auto accumulated = [&](double analysis::WorkTerms::*term) {
        std::vector<double> v;
        for (const auto& w : work) v.push_back(w.*term);
        return v;
    };
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const auto rate = [&](auto value) {  // NaN on the first row: no increment ends there
        std::vector<double> v{nan};
        for (std::size_t i = 0; i + 1 < n; ++i) v.push_back(value(i));
        return v;
    };
    add("step", step);
    add("axial_strain", axial);
    add("eps_v", eps_v);
    add("eps_q", eps_q);
    add("p", p);
    add("q", q);
    add("eta", eta);
    add("W_input", accumulated(&analysis::WorkTerms::input));                          // eq 15
    add("W_plastic", accumulated(&analysis::WorkTerms::plastic));                      // eq 16
    add("W_cam_clay", accumulated(&analysis::WorkTerms::cam_clay));                    // eq 17
    add("W_cam_clay_total_shear", accumulated(&analysis::WorkTerms::cam_clay_total_shear));
    add("W_modified_cam_clay", accumulated(&analysis::WorkTerms::modified_cam_clay));  // eq 18
    add("W_free_energy", accumulated(&analysis::WorkTerms::free_energy));              // eq 23
    add("W_dissipation", accumulated(&analysis::WorkTerms::dissipation));              // eq 24
    add("W_thermodynamic", accumulated(&analysis::WorkTerms::thermodynamic));          // eq 25
    add("E_friction", friction);                                                       // eq 29
    add("dilatancy", rate([&](std::size_t i) { return dilatancy[i].dilatancy; }));
    add("M_minus_eta", rate([&](std::size_t i) { return dilatancy[i].flow_rule; }));
    add("dE_friction_d_eps_a", rate([&](std::size_t i) {
            return smooth_axial[i] != 0.0 ? smooth_friction[i] / smooth_axial[i] : nan;
        }));
    add("D_plus_eta", rate([&](std::size_t i) { return dilatancy[i].dissipation_rate; }));
    return t;
}

}  // namespace grainlab::lab
