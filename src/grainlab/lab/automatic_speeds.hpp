#pragma once
// Servo speed caps given as "auto": a wall servo's `max_speed` and the periodic cell's
// `max_strain_rate` set from a target inertia number I = strain_rate d50 sqrt(rho / p)
// (GDR MiDi 2004; analysis/inertia_number.hpp) at the servo's target stress p, instead of
// the user's guess:
//   cell:  max_strain_rate = I sqrt(p / rho) / d50
//   wall:  max_speed = I L sqrt(p / rho) / d50,   L the sample's extent along the wall's
//          servo direction (the particles' extent, or a cylinder's radius), so that the wall
//          alone strains the sample at the cell's rate.
// d50 and rho are those of the grading by mass (prep/grain_scale.hpp). A consolidation is not
// a test: its end is decided by the equilibrium criteria, not by the rate, so its default I
// is 1e-2, ten times the quasi-static limit of shear (docs/protocols.md measures what it
// costs in steps and changes in the consolidated void ratio).
#include <nlohmann/json.hpp>

#include "grainlab/boundary/cell_loading.hpp"
#include "grainlab/engine/simulation.hpp"

namespace grainlab::lab {

inline constexpr double default_consolidation_inertia_number = 1e-2;

// Sets max_speed of every active servo marked automatic from its target stress; returns
// {wall name: max_speed (m/s)} of those it set.
nlohmann::ordered_json set_automatic_servo_speeds(engine::Simulation& sim, double inertia_number);

// The cell's max_strain_rate for stress targets up to `pressure`, when marked automatic.
void set_automatic_strain_rate(const engine::Simulation& sim, boundary::CellLoading& loading,
                               double pressure, double inertia_number);

}  // namespace grainlab::lab
