#pragma once
// Checkpoints of a stage that can go on mid-stage (lab/stage_progress.hpp): the engine state
// and the stage's progress, saved every [output] checkpoint_interval (steps or wall-clock
// seconds) and when a signal stops the run, so that `grainlab run --resume` continues from
// the newest one, after Ctrl-C or after a kill -9 alike.
//
// Two slots, checkpoint-a and checkpoint-b, each a .state and a .progress written through
// .partial + rename, the state first. A save goes to the slot not holding the newest
// checkpoint, so a process killed while saving leaves the previous checkpoint whole; the
// progress names the CRC-32C of its state file, so a slot whose state was replaced but whose
// progress was not is never read as a checkpoint.
#include <chrono>
#include <filesystem>
#include <optional>
#include <string>

#include "grainlab/engine/simulation.hpp"
#include "grainlab/io/scenario.hpp"
#include "grainlab/lab/stage_progress.hpp"

namespace grainlab::lab {

struct StageCheckpoint {
    std::filesystem::path state;
    StageProgress progress;
};

class StageCheckpoints {
  public:
    explicit StageCheckpoints(std::filesystem::path outdir) : outdir_(std::move(outdir)) {}

    // Saves `sim` and `progress` (whose state_crc it sets) into the older slot.
    void save(const engine::Simulation& sim, StageProgress progress);
    // The newest whole checkpoint of the stage `stage`, if any (a damaged or unpaired slot is
    // skipped, as is one of another stage).
    std::optional<StageCheckpoint> newest(const std::string& stage) const;
    // Removes both slots (a stage completed, or a fresh run starts).
    void remove_all() const;

  private:
    std::filesystem::path state_file(int slot) const;
    std::filesystem::path progress_file(int slot) const;
    std::optional<StageCheckpoint> read_slot(int slot, const std::string& stage) const;

    std::filesystem::path outdir_;
    int next_slot_ = -1;  // -1: not known yet (the slot after the newest on disk)
};

// When a stage saves its periodic checkpoint: every `interval.steps` steps of the stage, or
// once `interval.wall_seconds` of wall-clock time have passed since the last one (the
// results do not depend on when: saving changes nothing in the simulation).
class CheckpointSchedule {
  public:
    explicit CheckpointSchedule(const io::CheckpointInterval& interval);
    // True after the step `stage_steps` when a checkpoint is due; restarts the clock.
    bool due(long long stage_steps);

  private:
    io::CheckpointInterval interval_;
    std::chrono::steady_clock::time_point last_;
};

}  // namespace grainlab::lab
