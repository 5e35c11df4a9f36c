#pragma once
// A scratch-folder fixture that runs scenarios through the command line: NAME.toml in the
// folder, run into the folder NAME without a report, the run expected to succeed (its log is
// printed when it does not), and its summary.json read back.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

#include "support/scenario_text.hpp"
#include "support/scratch_dir.hpp"

namespace grainlab::testing {

class ScenarioRunTest : public ScratchDirTest {
protected:
    // Runs `scenario` as NAME; returns its summary.json (the output folder is dir_ / name).
    nlohmann::json run_scenario(const std::string& name, const std::string& scenario) {
        write(name + ".toml", scenario);
        EXPECT_EQ(run_grainlab(dir_, "run --no-report " + name + ".toml -o " + name, name + ".log"),
                  0)
            << slurp(dir_ / (name + ".log"));
        return nlohmann::json::parse(slurp(dir_ / name / "summary.json"));
    }
};

}  // namespace grainlab::testing
