// The pieces of a Slurm campaign that need no cluster (tests/tools/slurm_campaign_test.sh runs
// the rest against a real one): the shell quoting of the task scripts, checked by a real
// /bin/sh, and the exit status a finished task leaves in its run folder.
#include "grainlab/campaign/slurm_array.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "support/scratch_dir.hpp"

namespace grainlab::campaign {
namespace {

// What /bin/sh makes of `printf %s <quoted>`.
std::string through_the_shell(const std::string& quoted) {
    FILE* pipe = popen(("printf %s " + quoted).c_str(), "r");
    std::string out;
    char buffer[256];
    while (pipe && fgets(buffer, sizeof buffer, pipe)) out += buffer;
    if (pipe) pclose(pipe);
    return out;
}

TEST(SlurmArray, QuotedArgumentsReachTheCommandUnchanged) {
    for (const std::string text :
         {"plain", "stages[2].stop.axial_strain=0.02", "it's", "a b  c", "$HOME `id` \"x\"",
          "materials[0].name=\"wheat's\"", "*"})
        EXPECT_EQ(through_the_shell(shell_quoted(text)), text) << text;
}

class SlurmTaskStatus : public grainlab::testing::ScratchDirTest {};

TEST_F(SlurmTaskStatus, IsReadOnlyWhenTheTaskWroteIt) {
    EXPECT_EQ(task_exit_status(dir_), std::nullopt);  // queued or running
    write("exit_status", "3\n");
    EXPECT_EQ(task_exit_status(dir_), 3);
    write("exit_status", "");
    EXPECT_EQ(task_exit_status(dir_), std::nullopt);
}

}  // namespace
}  // namespace grainlab::campaign
