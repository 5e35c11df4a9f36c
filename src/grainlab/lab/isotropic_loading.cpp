#include "grainlab/lab/isotropic_loading.hpp"

#include <fmt/format.h>

#include "grainlab/core/errors.hpp"
#include "grainlab/lab/automatic_speeds.hpp"

namespace grainlab::lab {

bool fully_periodic_without_walls(const engine::Simulation& sim) {
    const auto& box = sim.box();
    // In 2D the cell is the plane's: periodic along x and y (z is the unit thickness).
    return box && box->periodic[0] && box->periodic[1] &&
           (box->periodic[2] || sim.dimension() == 2) && sim.walls().empty() &&
           sim.cylinders().empty() && sim.meshes().empty();
}

nlohmann::ordered_json load_isotropically(engine::Simulation& sim,
                                          const std::optional<boundary::CellLoading>& cell_rates,
                                          double pressure, double inertia_number) {
    if (fully_periodic_without_walls(sim)) {
        boundary::CellLoading loading = cell_rates.value_or(boundary::CellLoading{});
        for (auto& axis : loading.axes) axis = {boundary::AxisControl::stress, 0.0, pressure};
        // Isotropic in the full tensor: the cell's shear stresses are servoed to zero too.
        loading.shear_servo = {true, true, true};
        if (sim.dimension() == 2) {  // the plane's stresses only: z stays the unit thickness
            loading.axes[2] = {boundary::AxisControl::fixed, 0.0, 0.0};
            loading.shear_servo = {true, false, false};
        }
        loading.target_shear_stress = {};
        loading.shear_rate = {};
        set_automatic_strain_rate(sim, loading, pressure, inertia_number);
        sim.set_cell_loading(loading);
        nlohmann::ordered_json set = nlohmann::ordered_json::object();
        if (loading.automatic_max_strain_rate) set["cell"] = loading.max_strain_rate;
        return set;
    }
    auto target = [&](auto& walls) {
        for (auto& w : walls)
            if (w.servo.active) w.servo.target_stress = pressure;
    };
    target(sim.walls());
    target(sim.cylinders());
    target(sim.meshes());
    sim.validate_walls();
    return set_automatic_servo_speeds(sim, inertia_number);
}

IsotropyMeasure isotropy_measure(const engine::Simulation& sim) {
    return fully_periodic_without_walls(sim) ? IsotropyMeasure::full_tensor
           : sim.cylinders().empty()         ? IsotropyMeasure::normal_stresses
                                             : IsotropyMeasure::axisymmetric;
}

EquilibriumRun equilibrate(engine::Simulation& sim, const io::Stage& stage,
                           const io::EquilibriumCriteria& criteria, double pressure,
                           long long max_steps, const std::string& label,
                           std::vector<SeriesRow>& rows, std::ostream& progress) {
    EquilibriumRun run;
    bool reached = false;
    const IsotropyMeasure measure = isotropy_measure(sim);
    run.steps = advance(
        sim, label, max_steps, stage.output_interval,
        [&](const engine::Simulation& s) {
            rows.push_back(SeriesRow::of(s));
            run.state = equilibrium_state(s.observation(), s.ledger(), pressure, measure);
            reached = run.state.meets(criteria);
            return reached;
        },
        progress);
    if (!reached)
        throw NumericalError(fmt::format(
            "stage '{}' ({}): no static equilibrium at {:.6g} Pa within {} steps: stress error "
            "{:.3g} (limit {}), anisotropy {:.3g} (limit {}), unbalanced force ratio {:.3g} "
            "(limit {}), kinetic/strain energy {:.3g} (limit {}); allow more steps or relax the "
            "equilibrium criteria",
            stage.name, label, pressure, max_steps, run.state.stress_error,
            criteria.stress_tolerance, run.state.anisotropy, criteria.isotropy_tolerance,
            run.state.unbalanced_force_ratio, criteria.unbalanced_force_ratio,
            run.state.kinetic_ratio, criteria.kinetic_ratio));
    return run;
}

nlohmann::ordered_json describe(const EquilibriumState& s) {
    return {{"stress_error", s.stress_error},
            {"anisotropy", s.anisotropy},
            {"unbalanced_force_ratio", s.unbalanced_force_ratio},
            {"kinetic_ratio", s.kinetic_ratio}};
}

}  // namespace grainlab::lab
