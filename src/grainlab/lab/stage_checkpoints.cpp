#include "grainlab/lab/stage_checkpoints.hpp"

#include <fstream>
#include <iterator>
#include <sstream>

#include "grainlab/core/checked_record.hpp"
#include "grainlab/core/errors.hpp"
#include "grainlab/io/atomic_file.hpp"
#include "grainlab/parallel/rank_team.hpp"

namespace grainlab::lab {
namespace {

constexpr const char* slot_names[2] = {"checkpoint-a", "checkpoint-b"};

std::string slurp(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

std::filesystem::path StageCheckpoints::state_file(int slot) const {
    return outdir_ / (std::string(slot_names[slot]) + ".state");
}

std::filesystem::path StageCheckpoints::progress_file(int slot) const {
    return outdir_ / (std::string(slot_names[slot]) + ".progress");
}

void StageCheckpoints::save(const engine::Simulation& sim, StageProgress progress) {
    if (next_slot_ < 0) {
        // After the slot of the newest checkpoint of this stage already on disk (a resumed
        // stage keeps the one it started from until a newer one is whole).
        const auto a = read_slot(0, progress.stage), b = read_slot(1, progress.stage);
        next_slot_ = a && (!b || a->progress.steps_done > b->progress.steps_done) ? 1 : 0;
    }
    std::ostringstream state;
    sim.save_state(state);
    const std::string bytes = std::move(state).str();
    progress.state_crc = crc32c(bytes);
    io::write_file_atomically(state_file(next_slot_), bytes);
    io::AtomicFile record(progress_file(next_slot_));
    write_stage_progress(record.stream(), progress);
    record.commit();
    next_slot_ = 1 - next_slot_;
}

std::optional<StageCheckpoint> StageCheckpoints::read_slot(int slot, const std::string& stage) const {
    std::ifstream in(progress_file(slot), std::ios::binary);
    if (!in) return std::nullopt;
    try {
        StageCheckpoint c{state_file(slot), read_stage_progress(in, progress_file(slot).string())};
        if (c.progress.stage != stage || crc32c(slurp(c.state)) != c.progress.state_crc)
            return std::nullopt;
        return c;
    } catch (const InputError&) {
        return std::nullopt;  // damaged: the other slot, or the stage's start, is the fallback
    }
}

std::optional<StageCheckpoint> StageCheckpoints::newest(const std::string& stage) const {
    auto a = read_slot(0, stage), b = read_slot(1, stage);
    if (a && b) return a->progress.steps_done >= b->progress.steps_done ? a : b;
    return a ? a : b;
}

void StageCheckpoints::remove_all() const {
    for (int slot : {0, 1})
        for (const auto& file : {state_file(slot), progress_file(slot)}) {
            std::filesystem::remove(file);
            std::filesystem::remove(file.string() + ".partial");
        }
}

CheckpointSchedule::CheckpointSchedule(const io::CheckpointInterval& interval)
    : interval_(interval), last_(std::chrono::steady_clock::now()) {}

// By the clock, the first rank's decides for all (parallel/rank_team.hpp): a checkpoint shares
// the contact histories between the ranks, which they must all do at the same step.
bool CheckpointSchedule::due(long long stage_steps) {
    if (interval_.steps > 0) return stage_steps % interval_.steps == 0;
    if (!(interval_.wall_seconds > 0.0)) return false;
    const auto now = std::chrono::steady_clock::now();
    const parallel::RankTeam& team = parallel::RankTeam::world();
    const bool elapsed =
        std::chrono::duration<double>(now - last_).count() >= interval_.wall_seconds;
    if (!team.max_of(team.root() && elapsed ? 1 : 0)) return false;
    last_ = now;
    return true;
}

}  // namespace grainlab::lab
