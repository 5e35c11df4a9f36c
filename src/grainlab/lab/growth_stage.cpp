#include "grainlab/lab/growth_stage.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "grainlab/analysis/stress_invariants.hpp"
#include "grainlab/boundary/servo_rule.hpp"
#include "grainlab/core/errors.hpp"
#include "grainlab/lab/equilibrium.hpp"
#include "grainlab/lab/isotropic_loading.hpp"
#include "grainlab/lab/preparation_friction.hpp"
#include "grainlab/lab/stage_runner.hpp"
#include "grainlab/prep/random_close_packing.hpp"

namespace grainlab::lab {
namespace {

using json = nlohmann::ordered_json;
using Target = io::Growth::Target;

double porosity_of(const engine::Simulation& sim) {
    return 1.0 - sim.solid_volume() / *sim.geometry().volume();
}

// The growth rate for the next step (the header's rules).
double servo_growth_rate(const engine::Simulation& sim, const io::Growth& g) {
    const double dt = sim.settings().time_step;
    if (g.target == Target::porosity) {
        const double solids = sim.solid_volume();
        const double factor = std::cbrt((1.0 - g.porosity) * *sim.geometry().volume() / solids);
        return std::clamp((factor - 1.0) / dt, -g.rate, g.rate);
    }
    const auto response = sim.growth_response();
    if (!response) return g.rate;  // the first step, before a stress was summed
    const double excess = g.pressure - response->mean_stress;
    if (!(response->stiffness > 0.0)) return excess > 0.0 ? g.rate : 0.0;  // no contacts
    return boundary::servo_rate(excess, response->stiffness, dt, g.relaxation, g.rate);
}

// The equilibrium state at the target: a porosity target judges the stress error on the
// porosity instead of a mean stress.
EquilibriumState state_at_target(const engine::Simulation& sim, const io::Growth& g,
                                 IsotropyMeasure measure) {
    const engine::Observation& o = sim.observation();
    if (g.target == Target::pressure) return equilibrium_state(o, sim.ledger(), g.pressure, measure);
    const double p = analysis::mean_stress(o.stress, o.planar);
    EquilibriumState s = equilibrium_state(o, sim.ledger(), p > 0.0 ? p : 1.0, measure);
    s.stress_error = 0.0;
    return s;
}

bool at_target(const engine::Simulation& sim, const io::Growth& g, const EquilibriumState& s) {
    if (g.target == Target::porosity &&
        !(std::abs(porosity_of(sim) - g.porosity) <= g.porosity_tolerance))
        return false;
    return s.meets(g.criteria);
}

// The common factor the radii grew by (all grow alike; clamping at the start radius or the
// ceiling is the only way they could differ), as the mean of r / r_start.
double applied_factor(const engine::Simulation& sim) {
    const ParticleStore& p = sim.particles();
    double sum = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) sum += p.radius[i] / sim.growth().start_radius(p.id[i]);
    return p.size() ? sum / double(p.size()) : 1.0;
}

}  // namespace

void check_growth_target(const engine::Simulation& sim, const io::Stage& stage,
                         const std::string& where, bool from_this_state) {
    const io::Growth& g = *stage.grow;
    if (g.target == Target::factor) {
        // r_k = r_0 (1 + g dt)^k: the steps to the factor are known before the run.
        const double dt = sim.settings().time_step;
        const long long steps = stage_steps(stage, dt);
        const double needed = std::ceil(std::log(g.factor) / std::log1p(g.rate * dt));
        if (double(steps) < needed)
            throw InputError(fmt::format(
                "{}.grow.rate: expected a growth that reaches its factor {} within the stage's {} "
                "steps, found {:.6g} /s, which needs {:.0f} steps at the time step {:.4g} s; "
                "raise the stage's steps to {:.0f} or the rate to {:.4g} /s",
                where, g.factor, steps, g.rate, needed, dt, needed,
                std::expm1(std::log(g.factor) / double(steps)) / dt));
        return;
    }
    const std::string key = fmt::format("{}.grow.{}", where,
                                        g.target == Target::pressure ? "pressure" : "porosity");
    if (!sim.geometry().volume())
        throw InputError(fmt::format(
            "{}: expected a sample whose boundaries enclose a volume (walls on every axis, a "
            "cylinder with platens or a periodic box) to measure its {}, found none",
            key, g.target == Target::pressure ? "mean stress" : "porosity"));
    if (g.target != Target::porosity) return;
    // A common growth factor leaves the grading's shape, and so its densest packing, as is.
    const double densest = prep::random_close_packing_fraction(sim.particles().radius);
    if (1.0 - g.porosity > densest)
        throw InputError(fmt::format(
            "{}: expected a porosity of at least {:.4f}, that of random close packing for this "
            "grading (solid fraction {:.4f}, Desmond & Weeks 2014), found {:.4f}: the grains "
            "would have to be forced into one another",
            key, 1.0 - densest, densest, g.porosity));
    if (!from_this_state) return;
    const double present = porosity_of(sim);
    if (!(g.porosity < present))
        throw InputError(fmt::format(
            "{}: expected a porosity below the sample's present {:.4f} (growth only densifies), "
            "found {:.4f}",
            key, present, g.porosity));
}

void check_growth_targets(const io::Scenario& scenario, const engine::Simulation& sim) {
    bool removed = false;  // a removal changes the grading: later targets are checked later
    for (std::size_t k = 0; k < scenario.stages.size(); ++k) {
        const io::Stage& stage = scenario.stages[k];
        removed = removed || stage.remove.has_value();
        if (stage.grow && (!removed || stage.grow->target == Target::factor))
            check_growth_target(sim, stage, fmt::format("stages[{}]", k), k == 0);
    }
}

json grow_to_target(engine::Simulation& sim, const io::Stage& stage, long long max_steps,
                    const RowWriter& write, std::ostream& progress) {
    const io::Growth& g = *stage.grow;
    check_growth_target(sim, stage, "stage", true);
    const std::vector<contact::Material> test_materials = sim.materials();
    if (g.friction) sim.set_materials(with_particle_friction(sim, *g.friction));
    // The ceiling of every radius: the factor at which the solids would fill the volume.
    const ParticleStore& p = sim.particles();
    const double ceiling = std::cbrt(*sim.geometry().volume() / p.solid_volume());
    std::vector<double> target_by_id(
        p.size() ? *std::max_element(p.id.begin(), p.id.end()) + 1 : 0, 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) target_by_id[p.id[i]] = ceiling * p.radius[i];
    sim.set_growth(target_by_id, g.rate);
    sim.track_stress(g.target == Target::pressure);
    write(SeriesRow::of(sim));
    const std::string goal = g.target == Target::pressure
                                 ? fmt::format("mean stress {:.6g} Pa", g.pressure)
                                 : fmt::format("porosity {:.4f}", g.porosity);
    fmt::print(progress, "stage '{}': radius growth to a {}, at most {} steps, checked every {} "
                         "steps\n",
               stage.name, goal, max_steps, stage.output_interval);
    const IsotropyMeasure measure = isotropy_measure(sim);
    EquilibriumState state;
    bool reached = false;
    const long long steps = advance(
        sim, stage.name, max_steps, stage.output_interval,
        [&](const engine::Simulation& s) {
            write(SeriesRow::of(s));
            state = state_at_target(s, g, measure);
            reached = at_target(s, g, state);
            return reached;
        },
        progress, [&](engine::Simulation& s) { s.set_growth_rate(servo_growth_rate(s, g)); });
    const double factor = applied_factor(sim);
    sim.stop_growth();
    sim.track_stress(false);
    const engine::Observation& o = sim.observation();
    const double mean_stress = analysis::mean_stress(o.stress, o.planar);
    const double porosity = porosity_of(sim);
    if (!reached)
        throw NumericalError(fmt::format(
            "stage '{}': the {} was not reached in static equilibrium within {} steps: grown by "
            "{:.6g}, mean stress {:.6g} Pa, porosity {:.4f}, unbalanced force ratio {:.3g} (limit "
            "{}), kinetic/strain energy {:.3g} (limit {}); allow more steps, a higher rate or "
            "looser criteria",
            stage.name, goal, max_steps, factor, mean_stress, porosity,
            state.unbalanced_force_ratio, g.criteria.unbalanced_force_ratio, state.kinetic_ratio,
            g.criteria.kinetic_ratio));
    if (g.friction) sim.set_materials(test_materials);
    json report = {{"target", g.target == Target::pressure ? "pressure" : "porosity"}};
    if (g.target == Target::pressure)
        report["target_pressure"] = g.pressure;
    else
        report["target_porosity"] = g.porosity;
    report["factor"] = factor;
    report["mean_stress"] = mean_stress;
    report["porosity"] = porosity;
    report["void_ratio"] = porosity / (1.0 - porosity);
    report["steps"] = steps;
    report["friction_prep"] = g.friction ? json(*g.friction) : json(nullptr);
    report["equilibrium"] = describe(state);
    report["Z"] = o.coordination;
    report["Zm"] = o.mechanical_coordination;
    return report;
}

}  // namespace grainlab::lab
