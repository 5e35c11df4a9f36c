// Issue 20, `grainlab campaign`: a full-factorial campaign of four variants of a small gas,
// one of them infeasible (more spheres than fit), run through the binary. The infeasible one
// is recorded with its exit status and error and the others complete (exit 4 says that some
// did not); results.csv and main_effects.csv are byte-identical with one job and with two;
// --resume reruns only what did not complete; --plan checks every variant without running;
// --set applies to every variant;
// a bad campaign file is exit 2 naming the key.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "support/scenario_text.hpp"
#include "support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;
using grainlab::testing::run_grainlab;

const std::string base = grainlab::testing::small_flying_gas(20, "1 m/s", 3000);

const std::string campaign = R"(
[campaign]
scenario = "base.toml"
design = "full_factorial"

[[factors]]
name = "friction"
key = "materials[0].friction"
levels = [0.1, 0.5]

[[factors]]
name = "count"
key = "sample.gas.count"
levels = [30, 100000]
)";

class Campaign : public grainlab::testing::ScratchDirTest {
  protected:
    void SetUp() override {
        ScratchDirTest::SetUp();
        write("base.toml", base);
        write("c.toml", campaign);
    }
};

TEST_F(Campaign, InfeasibleVariantsAreRecordedAndTheOthersComplete) {
    ASSERT_EQ(run_grainlab(dir_, "campaign c.toml -o one --jobs 1 >plan.txt", "one.log"), 4)
        << slurp(dir_ / "one.log");
    EXPECT_NE(slurp(dir_ / "plan.txt").find("full_factorial design, 4 variants"), std::string::npos);
    const std::string csv = slurp(dir_ / "one/results.csv");
    ASSERT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5) << csv;
    EXPECT_EQ(csv.substr(0, csv.find('\n')).substr(0, 45), "id,friction,count,status,exit_status,error,fl");
    // Rows 02 and 04 ask for 100,000 spheres in a 10 mm box.
    EXPECT_NE(csv.find("\n01,0.1,30,complete,0,,"), std::string::npos) << csv;
    EXPECT_NE(csv.find("\n02,0.1,100000,invalid,2,\""), std::string::npos) << csv;
    EXPECT_NE(csv.find("sample.gas: only"), std::string::npos);
    const auto state = nlohmann::json::parse(slurp(dir_ / "one/campaign.json"));
    EXPECT_EQ(state.at("variants").at(2).at("status"), "complete");
    EXPECT_EQ(state.at("variants").at(3).at("exit_status"), 2);
    EXPECT_EQ(state.at("variants").at(2).at("overrides").at(0), "materials[0].friction=0.5");
    // Each variant is an ordinary run with its overrides.
    const auto run = nlohmann::json::parse(slurp(dir_ / "one/runs/03/summary.json"));
    EXPECT_EQ(run.at("overrides"), nlohmann::json::parse(R"(["materials[0].friction=0.5", "sample.gas.count=30"])"));
    EXPECT_EQ(run.at("particle_count"), 30);
    // The friction's main effect on the stage's friction dissipation is in main_effects.csv.
    EXPECT_NE(slurp(dir_ / "one/main_effects.csv").find("fly.ledger.E_friction,friction,0.5,1,"),
              std::string::npos)
        << slurp(dir_ / "one/main_effects.csv");

    // The report: the variants, and per response its main effects, S/N and ANOVA shares.
    const std::string report = slurp(dir_ / "one/report.html");
    EXPECT_NE(report.find("Main effects on fly.ledger.E_friction"), std::string::npos);
    EXPECT_NE(report.find("2 complete, 2 invalid"), std::string::npos);
    EXPECT_TRUE(fs::exists(dir_ / "one/report/contributions-1.png"));

    // The same files with two jobs.
    ASSERT_EQ(run_grainlab(dir_, "campaign c.toml -o two --jobs 2 --no-report >/dev/null", "two.log"), 4);
    for (const char* file : {"results.csv", "main_effects.csv", "campaign.json"})
        EXPECT_EQ(slurp(dir_ / "one" / file), slurp(dir_ / "two" / file)) << file;

    // --resume keeps the complete variants (their logs untouched) and reruns the others.
    write("one/runs/01/run.log", "kept\n");
    write("one/runs/02/run.log", "replaced\n");
    ASSERT_EQ(run_grainlab(dir_, "campaign c.toml -o one --resume --no-report >/dev/null", "resume.log"), 4);
    EXPECT_EQ(slurp(dir_ / "one/runs/01/run.log"), "kept\n");
    EXPECT_NE(slurp(dir_ / "one/runs/02/run.log"), "replaced\n");
    EXPECT_NE(slurp(dir_ / "resume.log").find("2 variants to run (2 complete already)"),
              std::string::npos)
        << slurp(dir_ / "resume.log");
    EXPECT_EQ(slurp(dir_ / "one/results.csv"), slurp(dir_ / "two/results.csv"));
}

TEST_F(Campaign, PlanChecksEveryVariantWithoutRunning) {
    ASSERT_EQ(run_grainlab(dir_, "campaign c.toml --plan >plan.txt", "plan.log"), 4);
    const std::string plan = slurp(dir_ / "plan.txt");
    EXPECT_NE(plan.find("  01: valid: 30 particles"), std::string::npos) << plan;
    EXPECT_NE(plan.find("  02: invalid: "), std::string::npos) << plan;
    EXPECT_NE(plan.find("2 of 4 variants valid"), std::string::npos) << plan;
    EXPECT_FALSE(fs::exists(dir_ / "runs"));
}

// --set gives every variant the same value before its factors' own (the base scenario's 20
// spheres become 40 in both variants), and a key a factor varies is refused: the design
// would no longer be the one written.
TEST_F(Campaign, SetAppliesToEveryVariantAndMayNotOverrideAFactor) {
    // The campaign above without its count factor: friction alone.
    write("two.toml", campaign.substr(0, campaign.find("\n[[factors]]\nname = \"count\"")));
    ASSERT_EQ(run_grainlab(dir_, "campaign two.toml --plan --set sample.gas.count=40 >plan.txt",
                           "plan.log"),
              0)
        << slurp(dir_ / "plan.log");
    const std::string plan = slurp(dir_ / "plan.txt");
    EXPECT_NE(plan.find("every variant: --set sample.gas.count=40"), std::string::npos) << plan;
    EXPECT_NE(plan.find("  01: valid: 40 particles"), std::string::npos) << plan;
    EXPECT_NE(plan.find("  02: valid: 40 particles"), std::string::npos) << plan;
    ASSERT_EQ(run_grainlab(dir_, "campaign two.toml --plan --set materials[0].friction=0.3 "
                                 ">/dev/null",
                           "varied.log"),
              2);
    EXPECT_NE(slurp(dir_ / "varied.log")
                  .find("--set materials[0].friction=0.3: the key is varied by factor 'friction'"),
              std::string::npos)
        << slurp(dir_ / "varied.log");
}

// Paper 000's Table 1 as a campaign: row 1 (Cu = 1 at e_ini = 0.4, below random close
// packing of equal spheres) is refused before it runs, the eight others are valid.
TEST_F(Campaign, Paper000sL9PlanRefusesRowOne) {
    ASSERT_EQ(run_grainlab(dir_,
                           "campaign \"" GRAINLAB_SOURCE_DIR
                           "/examples/paper000_L9.toml\" --plan >plan.txt",
                           "plan.log"),
              4)
        << slurp(dir_ / "plan.log");
    const std::string plan = slurp(dir_ / "plan.txt");
    EXPECT_NE(plan.find("table design, 9 variants"), std::string::npos) << plan;
    EXPECT_NE(plan.find("  01: invalid: "), std::string::npos) << plan;
    EXPECT_NE(plan.find("sample.gas.void_ratio: expected a void ratio a random packing of this "
                        "grading can reach, at least 0.577"),
              std::string::npos)
        << plan;
    EXPECT_NE(plan.find("  08: valid: 1009 particles"), std::string::npos) << plan;
    EXPECT_NE(plan.find("8 of 9 variants valid"), std::string::npos) << plan;
}

TEST_F(Campaign, ABadCampaignFileNamesTheKey) {
    std::string bad = campaign;
    bad.replace(bad.find("full_factorial"), 14, "fractional");
    write("bad.toml", bad);
    EXPECT_EQ(run_grainlab(dir_, "campaign bad.toml --plan >/dev/null", "bad.log"), 2);
    EXPECT_NE(slurp(dir_ / "bad.log").find("bad.toml:4: campaign.design: expected \"taguchi\", "
                                           "\"full_factorial\", \"latin_hypercube\" or \"table\", "
                                           "found \"fractional\""),
              std::string::npos)
        << slurp(dir_ / "bad.log");
    std::string taguchi = campaign;
    taguchi.replace(taguchi.find("full_factorial"), 14, "taguchi");
    taguchi.replace(taguchi.find("levels = [30, 100000]"), 21, "levels = [30, 40, 50, 60]");
    write("t.toml", taguchi);
    EXPECT_EQ(run_grainlab(dir_, "campaign t.toml --plan >/dev/null", "t.log"), 2);
    EXPECT_NE(slurp(dir_ / "t.log").find("factors 'count': expected 2 or 3 levels for a taguchi "
                                         "design, found 4"),
              std::string::npos)
        << slurp(dir_ / "t.log");
}

}  // namespace
