// Issue 22 #16: grainlab chooses how its threads wait (engine/threads.hpp): the process that
// runs has OMP_WAIT_POLICY = passive in its environment whatever the user's shell holds,
// and keeps the user's own policy where one is set.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "support/scenario_text.hpp"
#include "support/scratch_dir.hpp"

namespace {

class WaitPolicy : public grainlab::testing::ScratchDirTest {
  protected:
    // The environment of a `grainlab run` started with `environment` (env(1) arguments),
    // read from /proc while it runs.
    std::string environment_of_run(const std::string& environment) {
        write("s.toml", grainlab::testing::small_flying_gas(20, "1 m/s", 2000000));
        const std::string command = "cd \"" + dir_.string() + "\" && (env " + environment +
                                    " \"" GRAINLAB_BINARY "\" run --no-report s.toml -o out "
                                    "2>log & echo $! > pid; wait) >/dev/null 2>&1 &";
        EXPECT_EQ(std::system(command.c_str()), 0);
        std::string pid;
        for (int k = 0; k < 200 && (pid.empty() || slurp(dir_ / "log").find("stage 'fly'") ==
                                                       std::string::npos);
             ++k) {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            pid = slurp(dir_ / "pid");
            while (!pid.empty() && pid.back() == '\n') pid.pop_back();
        }
        std::string text = slurp("/proc/" + pid + "/environ");
        std::replace(text.begin(), text.end(), '\0', '\n');
        std::system(("kill -INT " + pid).c_str());
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
        return "\n" + text;
    }
};

TEST_F(WaitPolicy, GrainlabSetsAPassiveWait) {
    const std::string env = environment_of_run("-u GOMP_SPINCOUNT -u KMP_BLOCKTIME -u OMP_WAIT_POLICY");
    EXPECT_NE(env.find("\nOMP_WAIT_POLICY=passive\n"), std::string::npos) << env;
}

TEST_F(WaitPolicy, TheUsersPolicyIsKept) {
    const std::string env = environment_of_run("-u GOMP_SPINCOUNT -u KMP_BLOCKTIME OMP_WAIT_POLICY=active");
    EXPECT_NE(env.find("\nOMP_WAIT_POLICY=active\n"), std::string::npos) << env;
    EXPECT_EQ(env.find("OMP_WAIT_POLICY=passive"), std::string::npos) << env;
}

}  // namespace
