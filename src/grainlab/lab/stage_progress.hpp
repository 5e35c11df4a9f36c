#pragma once
// How far an interrupted axial test had got, so that `grainlab run --resume` continues it
// from the step it stopped at rather than from the stage's start: the steps it had taken and
// the rows it had written, whole (the stage's results and stop criteria read them). With the
// engine state saved at the same step (engine/simulation_state.cpp) the resumed test gives
// the numbers of an uninterrupted one, bit for bit.
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "grainlab/io/scenario.hpp"
#include "grainlab/io/series_row.hpp"
#include "grainlab/lab/shear_peak.hpp"

namespace grainlab::lab {

struct StageProgress {
    std::string stage;                // the stage's name
    std::uint32_t state_crc = 0;      // CRC-32C of the saved state it goes with (the whole file)
    long long steps_done = 0;         // steps of the stage taken (the state is after the last)
    std::vector<io::SeriesRow> rows;  // written so far, the first at the stage's start
    std::optional<ShearPeak> peak;    // of a shearing stage's micromechanics, once observed
};

// Axial tests on `sim` continue mid-stage in the periodic cell, whose loading the saved state
// holds. They restart from the stage's start with walls (the state no longer tells the
// platen and the lateral walls, whose servos the test switched, from the others), and when
// the stage also removes or grows particles (which it reports from its start) or writes VTK
// snapshots.
bool resumable_mid_stage(const io::Stage& stage, const engine::Simulation& sim);

void write_stage_progress(std::ostream& out, const StageProgress& progress);
// Throws InputError naming `file` when the stream is not a progress record of this build.
StageProgress read_stage_progress(std::istream& in, const std::string& file);

}  // namespace grainlab::lab
