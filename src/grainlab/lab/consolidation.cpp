#include "grainlab/lab/consolidation.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <cmath>

#include "grainlab/core/errors.hpp"
#include "grainlab/lab/isotropic_loading.hpp"
#include "grainlab/lab/preparation_friction.hpp"

namespace grainlab::lab {
namespace {

using json = nlohmann::ordered_json;

struct Trial {
    std::vector<SeriesRow> rows;
    json report;
    double void_ratio = 0.0;
};

// One consolidation of `sim`: to equilibrium with mu_prep (when given), then with the test
// friction.
Trial consolidate_once(engine::Simulation& sim, const io::Stage& stage, long long max_steps,
                       std::optional<double> mu_prep, std::ostream& progress) {
    const io::Consolidation& c = *stage.consolidate;
    Trial t;
    t.rows.push_back(SeriesRow::of(sim));
    const nlohmann::ordered_json speeds =
        load_isotropically(sim, stage.cell, c.pressure, c.inertia_number);
    const std::vector<contact::Material> test_materials = sim.materials();
    json phases = json::array();
    if (mu_prep) {
        sim.set_materials(with_particle_friction(sim, *mu_prep));
        const EquilibriumRun r = equilibrate(sim, stage, c.criteria, c.pressure, max_steps,
                                             fmt::format("mu_prep {:.4g}", *mu_prep), t.rows, progress);
        phases.push_back({{"friction", *mu_prep}, {"steps", r.steps}, {"equilibrium", describe(r.state)}});
        sim.set_materials(test_materials);
    }
    const EquilibriumRun r =
        equilibrate(sim, stage, c.criteria, c.pressure, max_steps, "test friction", t.rows, progress);
    phases.push_back({{"friction", "test"}, {"steps", r.steps}, {"equilibrium", describe(r.state)}});
    const auto& o = sim.observation();
    t.void_ratio = o.void_ratio;
    t.report = {{"pressure", c.pressure},
                {"friction_prep", mu_prep ? json(*mu_prep) : json(nullptr)},
                {"phases", phases},
                {"void_ratio", o.void_ratio},
                {"porosity", o.void_ratio / (1.0 + o.void_ratio)},
                {"Z", o.coordination},
                {"Zm", o.mechanical_coordination}};
    if (!speeds.empty()) t.report["automatic_speeds"] = speeds;
    return t;
}

}  // namespace

ConsolidationRun consolidate(engine::Simulation& sim, const io::Stage& stage, long long max_steps,
                             std::ostream& progress) {
    const io::Consolidation& c = *stage.consolidate;
    if (!c.target_void_ratio) {
        Trial t = consolidate_once(sim, stage, max_steps, c.friction, progress);
        return {std::move(t.rows), std::move(t.report)};
    }
    // Density control: e(mu_prep) rises with mu_prep. Both ends of the range are tried, then
    // mu_prep is narrowed down, each trial from the state the stage started in.

    const double target = *c.target_void_ratio, tolerance = c.void_ratio_tolerance;
    const engine::Simulation start = sim;
    json trials = json::array();
    auto run_trial = [&](double mu, engine::Simulation& into) {
        into = start;
        fmt::print(progress, "stage '{}': trial {} with mu_prep = {:.6g}\n", stage.name,
                   trials.size() + 1, mu);
        Trial t = consolidate_once(into, stage, max_steps, mu, progress);
        trials.push_back({{"friction_prep", mu}, {"void_ratio", t.void_ratio}});
        fmt::print(progress, "stage '{}': mu_prep = {:.6g} gives e = {:.5f} (target {:.5f})\n",
                   stage.name, mu, t.void_ratio, target);
        return t;
    };
    auto accept = [&](Trial t, engine::Simulation& state) {
        sim = std::move(state);
        t.report["target_void_ratio"] = target;
        t.report["void_ratio_tolerance"] = tolerance;
        t.report["trials"] = trials;
        return ConsolidationRun{std::move(t.rows), std::move(t.report)};
    };
    double lo = c.friction_range[0], hi = c.friction_range[1];
    engine::Simulation dense = start, loose = start;
    Trial at_lo = run_trial(lo, dense);
    if (std::abs(at_lo.void_ratio - target) <= tolerance) return accept(std::move(at_lo), dense);
    Trial at_hi = run_trial(hi, loose);
    if (std::abs(at_hi.void_ratio - target) <= tolerance) return accept(std::move(at_hi), loose);
    const double e_min = std::min(at_lo.void_ratio, at_hi.void_ratio);
    const double e_max = std::max(at_lo.void_ratio, at_hi.void_ratio);
    if (target < e_min || target > e_max)
        throw InputError(fmt::format(
            "stages.{}.consolidate.target_void_ratio: expected a void ratio this grading reaches "
            "at {:.6g} Pa, found {}: mu_prep from {} to {} gives e from {:.4f} to {:.4f} "
            "(tolerance {}); widen friction_range, or change the grading or the pressure",
            stage.name, c.pressure, target, lo, hi, e_min, e_max, tolerance));
    // Regula falsi on f = e - target as a function of s = sqrt(mu_prep), Illinois variant (an
    // end kept twice in a row has its f halved, so a curved f cannot stall the bracket). e
    // rises steeply at small friction and flattens later; in sqrt(mu_prep) it is close to a
    // straight line, so the first interpolation usually lands within the tolerance.
    double s_lo = std::sqrt(lo), s_hi = std::sqrt(hi);
    double f_lo = at_lo.void_ratio - target, f_hi = at_hi.void_ratio - target;
    int kept = 0;  // +1: hi was kept last time, -1: lo was
    for (int trial = 2; trial < c.max_trials; ++trial) {
        const double s_mid = s_lo + f_lo / (f_lo - f_hi) * (s_hi - s_lo);
        const double mu = s_mid * s_mid;
        engine::Simulation state = start;
        Trial t = run_trial(mu, state);
        const double f = t.void_ratio - target;
        if (std::abs(f) <= tolerance) return accept(std::move(t), state);
        if ((f < 0.0) == (f_lo < 0.0)) {  // replaces lo, keeps hi
            s_lo = s_mid;
            f_lo = f;
            if (kept == 1) f_hi *= 0.5;
            kept = 1;
        } else {
            s_hi = s_mid;
            f_hi = f;
            if (kept == -1) f_lo *= 0.5;
            kept = -1;
        }
        lo = s_lo * s_lo;
        hi = s_hi * s_hi;
    }
    throw NumericalError(fmt::format(
        "stage '{}': target void ratio {} not reached within {} of it in {} trials (mu_prep "
        "narrowed to [{:.6g}, {:.6g}]): e does not vary smoothly enough with mu_prep for this "
        "sample; raise max_trials, the tolerance, or the number of particles",
        stage.name, target, tolerance, c.max_trials, lo, hi));
}

}  // namespace grainlab::lab
