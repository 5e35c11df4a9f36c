#pragma once
// VTK snapshots of one stage for ParaView, in OUTDIR/vtk: <stage>_particles_<step>.vtu (the
// particles), <stage>_contacts_<step>.vtp (the contact network), <step> the global step
// count, both listed with their simulated time in <stage>.pvd. Each file is written
// atomically and the collection is rewritten after each snapshot, so it lists only complete
// files. Snapshots are taken at the stage's first step, on its observed steps whose stage
// step count is a multiple of the interval, and at its last step.
#include <filesystem>
#include <string>

#include "grainlab/engine/simulation.hpp"
#include "grainlab/io/pvd_collection.hpp"

namespace grainlab::lab {

class VtkSnapshots {
  public:
    // `first_step` is the global step count at the start of the stage. Creates `folder`.
    VtkSnapshots(std::filesystem::path folder, std::string stage, long long interval,
                 long long first_step);

    // Takes a snapshot when the stage's step count is a multiple of the interval.
    void at_observed_step(const engine::Simulation& sim);

    // Takes a snapshot now, unless one was taken at this step.
    void take(const engine::Simulation& sim);

  private:
    std::filesystem::path folder_;
    std::string stage_;
    long long interval_, first_step_;
    long long last_taken_ = -1;
    io::PvdCollection collection_;
};

// Removes the snapshot files and collection of `stage` in `folder` left by an earlier run
// (complete or partial), so that none of them passes for this run's.
void remove_vtk_snapshots(const std::filesystem::path& folder, const std::string& stage);

}  // namespace grainlab::lab
