#pragma once
// One row of a stage's time series (OUTDIR/<stage>.csv), captured from the simulation at an
// observed step. Everything the row prints is taken here, at once: the rows of a
// consolidation trial are kept in memory and written only if the trial is accepted, by which
// time the simulation has moved on.
#include <array>
#include <vector>

#include "grainlab/energy/energy_ledger.hpp"
#include "grainlab/energy/work_split.hpp"
#include "grainlab/engine/simulation.hpp"

namespace grainlab::io {

struct SeriesRow {
    long long step = 0;
    double time = 0.0;  // s
    engine::Observation observation;
    energy::EnergyLedger ledger;
    energy::WorkSplit work_split;     // booked by the deforming periodic cell only
    double fabric_dev = 0.0;          // deviatoric fabric of all particle contacts
    double fabric_dev_sliding = 0.0;  // the same over the sliding contacts
    std::array<double, 3> fabric{};          // eigenvalues of Phi, largest first (sum 1)
    std::array<double, 3> fabric_sliding{};  // the same over the sliding contacts (0 if none)
    // Coefficient of variation of the 36 x-z and y-z rose-diagram bins (paper 002, Fig 9):
    // of the contact counts, and of the frictional dissipation of the per-contact ledger.
    double rose_cv = 0.0;
    double rose_cv_dissipation = 0.0;
    std::vector<engine::WallReading> walls;  // every wall, as engine::Simulation lists them

    // The present state of `sim` (its last step must have been observed). The fabric is that
    // of the contact normals of engine::contact_snapshot (paper 002, eq 38); the roses bin
    // the branch vectors (analysis/rose_diagram.hpp).
    static SeriesRow of(const engine::Simulation& sim);
};

}  // namespace grainlab::io
