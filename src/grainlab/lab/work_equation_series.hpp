#pragma once
// The work equations of critical-state models along a shear stage, accumulated from the rows
// of its time series and compared with the frictional dissipation of the ledger, and the
// plastic dilatancy (paper 002, eqs 15-26, Figs 14-16; analysis/work_equations.hpp,
// analysis/plastic_dilatancy.hpp). Written to OUTDIR/<stage>_work.csv (docs/output.md).
//
// One row per row of the stage's series. Strains and work count from the stage's first row;
// every W_* and E_friction is in J (each increment times the sample volume, eqs 12-14).
// The rates are per increment (between a row and the one before; NaN on the first row):
//   dilatancy                D^p = d eps_v^p / d eps_q^p of the smoothed plastic increments
//   M_minus_eta              Cam Clay flow rule M - eta (eta at the increment)
//   dE_friction_d_eps_a      smoothed d E_friction / smoothed d eps_a, J (Fig 14b)
//   D_plus_eta               dimensionless plastic dissipation rate D^p + eta (Fig 14c)
// smoothed by the centred moving average of analysis/moving_average.hpp over
// `smoothing_half_width` increments each side, as paper 002 smooths its increments.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "grainlab/io/series_row.hpp"

namespace grainlab::lab {

struct WorkEquationConstants {
    double critical_ratio = 0.0;          // M
    std::optional<double> shear_modulus;  // G, Pa; none: no elastic shear strain (G -> inf)
    double swelling_index = 0.0;          // kappa; 0: no elastic volumetric strain
    std::size_t smoothing_half_width = 5;
};

struct WorkEquationTable {
    std::vector<std::string> names;
    std::vector<std::vector<double>> columns;  // one per name, one value per row

    const std::vector<double>& column(const std::string& name) const;
};

// Throws std::invalid_argument where the path cannot be split (p' not positive).
WorkEquationTable work_equation_series(std::span<const io::SeriesRow> rows,
                                       const WorkEquationConstants& constants);

}  // namespace grainlab::lab
