#pragma once
// Radius growth to a target (paper 001: "a numerical servo-mechanism is applied iteratively
// to arrive at the radius expansion necessary to achieve the required mean stress"; "a FISH
// function ... ensures that the target porosity is obtained"). Every radius grows by a
// common factor (engine/radius_growth.hpp, the energy booked in W_growth), its rate g set
// before each step:
//  - to a mean stress p0: the servo rule of boundary/servo_rule.hpp on the Love-Weber mean
//    stress p of the last step, g = relaxation (p0 - p) / (K_g dt), capped at |g| <= rate,
//    where K_g = (1/3V) sum k (d overlap / d eps) |l| is the change of p per unit relative
//    growth eps at fixed centres (the contacts' stiffest response: the rate falls as p
//    nears p0 and the sample is never pushed past it by the servo's own gain);
//  - to a porosity n: g = (s - 1) / dt, capped at |g| <= rate, with s = cbrt((1 - n) V / V_s)
//    the factor that lands the solids V_s on it in the present volume V.
// A negative g shrinks the radii, never below their size at the stage start. The stage
// ends at the first observed step in static equilibrium (lab/equilibrium.hpp) at the
// target: p within stress_tolerance of p0, or n within porosity_tolerance; the unbalanced
// force and kinetic ratios below theirs; the isotropy when a tolerance is given.
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "grainlab/engine/simulation.hpp"
#include "grainlab/io/scenario.hpp"
#include "grainlab/lab/protocol_stage.hpp"

namespace grainlab::lab {

// Refuses (InputError naming `where`.grow.<key>) a growth the sample `sim` cannot finish: a
// factor the stage's steps do not reach at its rate (ln f / ln(1 + g dt) steps); a target
// without a volume to measure it in, a porosity below random close packing for the grading
// (prep/random_close_packing.hpp), and, `from_this_state`, a porosity at or above the present
// one.
void check_growth_target(const engine::Simulation& sim, const io::Stage& stage,
                         const std::string& where, bool from_this_state);
// Before the run: every growth against the sample as built (the present porosity for the
// first stage only; the grading of stages after a removal when they start).
void check_growth_targets(const io::Scenario& scenario, const engine::Simulation& sim);

// Grows `sim` as stage.grow (with a pressure or porosity target) says, in at most
// `max_steps`; returns what the summary reports (the factor applied, the stress and
// porosity reached, the steps, the equilibrium). Throws InputError, before any step, as
// check_growth_target does; NumericalError
// when `max_steps` do not reach the target in equilibrium (with what was reached).
nlohmann::ordered_json grow_to_target(engine::Simulation& sim, const io::Stage& stage,
                                      long long max_steps, const RowWriter& write,
                                      std::ostream& progress);

}  // namespace grainlab::lab
