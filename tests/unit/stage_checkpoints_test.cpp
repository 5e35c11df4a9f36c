// The two checkpoint slots of a stage (lab/stage_checkpoints.hpp): saves alternate between
// them, the newest whole one is found, and a slot left half-written by a kill (its state
// replaced, its progress not) or damaged is skipped in favour of the other, never read as a
// checkpoint. The schedule in steps is exact.
#include "grainlab/lab/stage_checkpoints.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "support/lattice_simulation.hpp"
#include "support/scratch_dir.hpp"
#include "support/test_materials.hpp"

namespace grainlab::lab {
namespace {

class StageCheckpointsTest : public testing::ScratchDirTest {
  protected:
    engine::Simulation sim = testing::periodic_lattice_simulation(
        2.1, 0.05, testing::grain({}), contact::LawKind::hertz_mindlin, 0.1);

    StageProgress progress(long long steps) {
        StageProgress p;
        p.stage = "shear";
        p.steps_done = steps;
        p.rows.resize(2);
        return p;
    }
};

TEST_F(StageCheckpointsTest, SavesAlternateAndTheNewestWholeOneIsRead) {
    StageCheckpoints slots(dir_);
    EXPECT_FALSE(slots.newest("shear"));
    slots.save(sim, progress(100));
    ASSERT_TRUE(slots.newest("shear"));
    EXPECT_EQ(slots.newest("shear")->progress.steps_done, 100);
    EXPECT_EQ(slots.newest("shear")->state, dir_ / "checkpoint-a.state");
    sim.step(false);
    slots.save(sim, progress(200));
    EXPECT_EQ(slots.newest("shear")->state, dir_ / "checkpoint-b.state");
    slots.save(sim, progress(300));  // over the older slot, a
    EXPECT_EQ(slots.newest("shear")->progress.steps_done, 300);
    EXPECT_EQ(slots.newest("shear")->state, dir_ / "checkpoint-a.state");
    EXPECT_FALSE(slots.newest("consolidate")) << "a checkpoint of another stage";
    // A new writer (a resumed run) goes on after the newest slot on disk.
    StageCheckpoints resumed(dir_);
    resumed.save(sim, progress(400));
    EXPECT_EQ(resumed.newest("shear")->state, dir_ / "checkpoint-b.state");
    resumed.remove_all();
    EXPECT_FALSE(resumed.newest("shear"));
    EXPECT_FALSE(std::filesystem::exists(dir_ / "checkpoint-a.state"));
}

TEST_F(StageCheckpointsTest, AHalfWrittenOrDamagedSlotIsSkipped) {
    StageCheckpoints slots(dir_);
    slots.save(sim, progress(100));  // a
    slots.save(sim, progress(200));  // b
    // Killed between the two renames of the next save: a's state is new, its progress old.
    sim.step(false);
    std::ofstream(dir_ / "checkpoint-b.state", std::ios::binary | std::ios::trunc)
        << slurp(dir_ / "checkpoint-a.state") + "x";
    ASSERT_TRUE(slots.newest("shear"));
    EXPECT_EQ(slots.newest("shear")->progress.steps_done, 100);
    // A flipped byte of a's progress: no checkpoint is whole.
    std::string bytes = slurp(dir_ / "checkpoint-a.progress");
    bytes[10] = static_cast<char>(bytes[10] ^ 1);
    std::ofstream(dir_ / "checkpoint-a.progress", std::ios::binary | std::ios::trunc) << bytes;
    EXPECT_FALSE(slots.newest("shear"));
}

TEST(CheckpointSchedule, EveryGivenNumberOfStepsOrNever) {
    CheckpointSchedule every_400(io::CheckpointInterval{400, 0.0});
    EXPECT_FALSE(every_400.due(399));
    EXPECT_TRUE(every_400.due(400));
    EXPECT_TRUE(every_400.due(800));
    CheckpointSchedule never(io::CheckpointInterval{0, 0.0});
    EXPECT_FALSE(never.due(400));
    CheckpointSchedule hourly(io::CheckpointInterval{0, 3600.0});
    EXPECT_FALSE(hourly.due(1));
}

}  // namespace
}  // namespace grainlab::lab
