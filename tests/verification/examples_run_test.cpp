// Every example runs to completion (examples/*.toml: the paper examples, the demo, the
// oedometer, the periodic and walled ones) through the binary as written, made small with --set (fewer particles in a
// box shrunk to keep the gas's density, the test stopped after a fraction of its strain). Every
// stage reports its results and met its own stop criterion, not its step limit ("converged");
// each laboratory test stage closes its energy balance within 1e-5 of its boundary work
// (docs/theory/energy-ledger.md; consolidations from a gas are dynamic and are not held to it).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/scenario_text.hpp"
#include "support/scratch_dir.hpp"

namespace {

using json = nlohmann::json;

struct SmallExample {
    std::string file;                   // in examples/
    std::vector<std::string> settings;  // --set KEY=VALUE
    std::vector<std::string> tests;     // the stages held to the ledger tolerance
};

// A box face of the cube [0, side]^3 (paper 000's six mesh walls).
std::string box_face(const std::string& side, const char* axis, const char* end) {
    return "{ min = [0, 0, 0], max = [\"" + side + "\", \"" + side + "\", \"" + side +
           "\"], axis = \"" + axis + "\", side = \"" + end + "\" }";
}

// Paper 000's six mesh walls moved onto the cube [0, side]^3.
void add_cube_faces(SmallExample& example, const std::string& side) {
    const char* axes[] = {"x", "x", "y", "y", "z", "z"};
    for (int k = 0; k < 6; ++k)
        example.settings.push_back("meshes[" + std::to_string(k) + "].box_face=" +
                                   box_face(side, axes[k], k % 2 ? "high" : "low"));
}

class ExamplesRun : public grainlab::testing::ScratchDirTest {
  protected:
    void run_to_completion(const SmallExample& example) {
        std::string args =
            "run --no-report \"" GRAINLAB_SOURCE_DIR "/examples/" + example.file + "\" -o out";
        for (const std::string& s : example.settings) args += " --set '" + s + "'";
        ASSERT_EQ(grainlab::testing::run_grainlab(dir_, args, "log"), 0) << slurp(dir_ / "log");
        const json summary = json::parse(slurp(dir_ / "out/summary.json"));
        EXPECT_EQ(summary.at("status"), "complete");
        EXPECT_EQ(summary.value("overrides", json::array()).size(), example.settings.size());
        for (const json& stage : summary.at("stages")) {
            const std::string name = stage.at("name");
            EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / (name + ".csv"))) << name;
            EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / ("sample-" + name + ".state")));
            ASSERT_TRUE(stage.contains("results")) << name;
            // Every stage met its own end (its stop criterion, its equilibrium, its growth
            // target), not its step limit.
            EXPECT_EQ(stage.at("results").value("converged", false), true)
                << name << ": " << stage.at("results").value("convergence", "");
        }
        for (const std::string& name : example.tests) {
            const json* stage = nullptr;
            for (const json& s : summary.at("stages"))
                if (s.at("name") == name) stage = &s;
            ASSERT_NE(stage, nullptr) << name;
            const double error = stage->at("results").at("energy").at("energy_error_rel");
            EXPECT_LT(std::abs(error), 1e-5) << name;
        }
    }
};

// 250 of the 2000 spheres in a cylinder of half the radius and height, to 1% axial strain.
TEST_F(ExamplesRun, Paper001CylinderLinear) {
    run_to_completion(
        {"paper001_cylinder_linear.toml",
         {"sample.gas.count=250", "cylinders[0].radius=\"5 mm\"",
          "walls[1].point=[0, 0, \"20 mm\"]", "sample.gas.region_min=[\"-5 mm\", \"-5 mm\", 0]",
          "sample.gas.region_max=[\"5 mm\", \"5 mm\", \"20 mm\"]",
          "stages[2].stop.axial_strain=0.01"},
         {"shear"}});
}

// 250 of the 1000 spheres in a cell of 14 mm / 4^(1/3) = 8.8 mm, to 1% axial strain. As in
// paper 002 the shear runs without damping: friction is its only dissipation.
TEST_F(ExamplesRun, Paper002PeriodicMuPrep) {
    run_to_completion({"paper002_periodic_mu_prep.toml",
                       {"sample.gas.count=250", "box.max=[\"8.8 mm\", \"8.8 mm\", \"8.8 mm\"]",
                        "stages[1].stop.axial_strain=0.01"},
                       {"shear"}});
    const json summary = json::parse(slurp(dir_ / "out/summary.json"));
    const json& shear = summary.at("stages").at(1);
    EXPECT_EQ(shear.at("damping").at("local"), 0.0);
    EXPECT_EQ(shear.at("gravity"), json::array({0.0, 0.0, 0.0}));
    EXPECT_EQ(summary.at("scenario").at("stages").at(1).at("stop").at("axial_strain"), 0.01);
    const json& first = summary.at("stages").at(0).at("ledger");
    EXPECT_EQ(shear.at("ledger").at("E_damp_local"), first.at("E_damp_local"));
    EXPECT_EQ(shear.at("ledger").at("E_damp_viscous"), 0.0);
}

// 250 of the 500 spheres in a cell of 14 mm / 2^(1/3) = 11.1 mm; loading and unloading.
TEST_F(ExamplesRun, OedometerK0) {
    run_to_completion({"oedometer_k0.toml",
                       {"sample.gas.count=250", "box.max=[\"11.1 mm\", \"11.1 mm\", \"11.1 mm\"]"},
                       {"load", "unload"}});
}

// Paper 000: 300 of the 600 spheres in a cube of 12 mm / 2^(1/3) = 9.5 mm, the platen at
// its 1 mm/s cap, to 0.1% axial strain.
TEST_F(ExamplesRun, Paper000CubeMeshWalls) {
    SmallExample cube{
        "paper000_cube_mesh_walls.toml",
        // The 300 grains have reached equilibrium within the example's 300,000 steps of
        // consolidation and also only after 342,000: the count follows the round-off of the
        // growth stage before it (a granular flow amplifies it), so the test allows 600,000.
        {"sample.gas.count=300", "sample.gas.region_max=[\"9.4 mm\", \"9.4 mm\", \"9.4 mm\"]",
         "stages[1].steps=600000", "stages[2].stop.axial_strain=0.001"},
        {"shear"}};
    add_cube_faces(cube, "9.5 mm");
    run_to_completion(cube);
}

// Paper 000's L9 base scenario, row 8's grading and void ratio (Cu = 1, e_ini = 0.8: 494
// spheres in a 9.5 mm cube), to 0.1 % axial strain.
TEST_F(ExamplesRun, Paper000L9Base) {
    SmallExample cube{"paper000_L9_base.toml",
                      {"sample.gas.grading.cu=1.0", "sample.gas.void_ratio=0.8",
                       "sample.gas.region_max=[\"9.4 mm\", \"9.4 mm\", \"9.4 mm\"]",
                       "stages[2].stop.axial_strain=0.001"},
                      {"shear"}};
    add_cube_faces(cube, "9.5 mm");
    run_to_completion(cube);
}

// The demo: 250 of its 2000 spheres in a cell of 18 mm / 2 = 9 mm, to 1 % axial strain.
TEST_F(ExamplesRun, Demo) {
    run_to_completion({"demo.toml",
                       {"sample.gas.count=250", "box.max=[\"9 mm\", \"9 mm\", \"9 mm\"]",
                        "stages[1].stop.axial_strain=0.01"},
                       {"shear"}});
}

// 250 of the 500 spheres in a cell of 14 mm / 2^(1/3) = 11.1 mm, as written otherwise.
TEST_F(ExamplesRun, PeriodicTriaxial) {
    run_to_completion({"periodic_triaxial.toml",
                       {"sample.gas.count=250", "box.max=[\"11.1 mm\", \"11.1 mm\", \"11.1 mm\"]"},
                       {}});
}

// 250 of the 1000 spheres in a cell of 13 mm / 4^(1/3) = 8.2 mm, sheared for a tenth of the
// time (gamma_xy = 0.06).
TEST_F(ExamplesRun, PeriodicSimpleShear) {
    run_to_completion({"periodic_simple_shear.toml",
                       {"sample.gas.count=250", "box.max=[\"8.2 mm\", \"8.2 mm\", \"8.2 mm\"]",
                        "stages[1].time=\"0.03 s\""},
                       {}});
}

// 250 of the 1000 spheres dropped from a region of a quarter of the height.
TEST_F(ExamplesRun, SettleAndPush) {
    run_to_completion({"settle_and_push.toml",
                       {"sample.gas.count=250", "sample.gas.region_max=[\"30 mm\", \"30 mm\", \"5 mm\"]"},
                       {}});
}

// As written: 800 discs in the plane (the 2D mode).
TEST_F(ExamplesRun, Discs2d) { run_to_completion({"discs_2d.toml", {}, {}}); }

// Paper 003: 150 of the 800 ellipses in 7 rows, the plate above them, to 1 % vertical strain.
TEST_F(ExamplesRun, Paper003Oedometer) {
    run_to_completion({"paper003_oedometer.toml",
                       {"sample.gas.count=150", "walls[3].point=[0, \"45 mm\", 0]",
                        "sample.gas.region_max=[\"100 mm\", \"44 mm\", \"1 mm\"]",
                        "stages[0].time=\"0.25 s\"", "stages[1].time=\"0.2 s\"",
                        "stages[2].stop.axial_strain=0.01"},
                       {}});  // the ledger of ellipses: ellipses_test.cpp (the plate's onset
                              // collisions leave 1e-5 to 2e-5 here)
}

// Paper 003: the same 150 ellipses, confined at 570 N/m and sheared to 1 % vertical strain.
TEST_F(ExamplesRun, Paper003Biaxial) {
    run_to_completion({"paper003_biaxial.toml",
                       {"sample.gas.count=150", "walls[3].point=[0, \"45 mm\", 0]",
                        "sample.gas.region_max=[\"100 mm\", \"44 mm\", \"1 mm\"]",
                        "stages[0].time=\"0.25 s\"", "stages[1].time=\"0.2 s\"",
                        "stages[2].stop.axial_strain=0.01"},
                       {}});
}

// Paper 003: 100 of the 800 ellipses fill the hopper against its plug and rain through the
// sieves once it is removed.
TEST_F(ExamplesRun, Paper003Pluviation) {
    run_to_completion({"paper003_pluviation.toml",
                       {"sample.gas.count=100", "stages[0].time=\"0.3 s\"",
                        "stages[1].time=\"0.8 s\""},
                       {}});
    const json summary = json::parse(slurp(dir_ / "out/summary.json"));
    const json& results = summary.at("stages").at(1).at("results");
    EXPECT_GT(results.at("deposit_particles").get<int>(), 50);
    EXPECT_GT(results.at("deposit_solids_fraction").get<double>(), 0.6);
}

// Paper 003: 100 ellipses pluviated, the apparatus cleared, the plate seated, to 1 % strain.
TEST_F(ExamplesRun, Paper003MspOedometer) {
    run_to_completion({"paper003_msp_oedometer.toml",
                       {"sample.gas.count=100", "stages[0].time=\"0.3 s\"",
                        "stages[1].time=\"0.8 s\"", "stages[4].stop.axial_strain=0.01"},
                       {}});
}

// Paper 003's chapter 6 on a pluviated sample: 100 ellipses pluviated, the apparatus cleared,
// 5 of them removed, the plate (put in lower, above the shallower deposit) seated and loaded,
// the side walls servoed, to 1 % strain.
TEST_F(ExamplesRun, Paper003MspBiaxial) {
    run_to_completion({"paper003_msp_biaxial.toml",
                       {"sample.gas.count=100", "stages[0].time=\"0.3 s\"",
                        "stages[1].time=\"0.8 s\"", "stages[3].remove.count=5",
                        "meshes[0].polylines=[[[\"100 mm\", \"30 mm\"], [0, \"30 mm\"]]]",
                        "stages[6].stop.axial_strain=0.01"},
                       {}});
    const json summary = json::parse(slurp(dir_ / "out/summary.json"));
    EXPECT_EQ(summary.at("stages").at(3).at("results").at("removed_particles"), 5);
    const json& biaxial = summary.at("stages").at(6).at("results");
    for (const char* key : {"E_initial_Pa", "dilation_rate_at_peak", "dilation_rate_max",
                            "dilation_rate_end", "phi_peak_deg"})
        EXPECT_TRUE(biaxial.contains(key)) << key;
}

// As written: 400 spheres, 300 spheres and two spheres.
TEST_F(ExamplesRun, CubeMeshWalls) { run_to_completion({"cube_mesh_walls.toml", {}, {}}); }
TEST_F(ExamplesRun, PeriodicGas) { run_to_completion({"periodic_gas.toml", {}, {}}); }
TEST_F(ExamplesRun, HeadOnImpact) { run_to_completion({"head_on_impact.toml", {}, {}}); }

}  // namespace
