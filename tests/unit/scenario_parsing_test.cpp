// Scenario parsing: every section of a good file read into SI values, defaults, and the
// errors that need the parsed document (the CLI corpus covers the rest through the binary).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "grainlab/core/errors.hpp"
#include "grainlab/io/scenario.hpp"
#include "support/scratch_dir.hpp"

namespace grainlab::io {
namespace {

namespace fs = std::filesystem;

class ScenarioParsing : public testing::ScratchDirTest {
  protected:
    std::string error_of(const std::string& text) {
        try {
            read_scenario(write("bad.toml", text));
        } catch (const InputError& e) {
            return e.what();
        }
        return "no error";
    }
};

const char* good = R"(
[simulation]
law = "linear"
time_step = "2e-7 s"
time_step_safety = 0.3
force_time_step = true
skin = "0.2 mm"
gravity = [0, 0, "-9.81 m/s2"]
seed = 42
failure_overlap_ratio = 0.4

[damping]
local = 0.7
viscous = "5 /s"

[[materials]]
name = "glass"
density = "2.5 g/cm3"
friction = 0.3
restitution = 0.9
normal_stiffness = "3e6 N/m"
shear_stiffness = "2 kN/mm"

[[materials]]
name = "steel"
density = 7850
friction = 0.1
normal_stiffness = 1e7
shear_stiffness = 1e7

[box]
min = [0, 0, 0]
max = ["40 mm", "40 mm", "4 cm"]
periodic = [true, true, false]

[[walls]]
name = "floor"
point = [0, 0, 0]
normal = [0, 0, 2]
material = "steel"

[[walls]]
name = "lid"
point = [0, 0, "40 mm"]
normal = [0, 0, -1]
velocity = [0, 0, "-1 mm/s"]

[sample.gas]
count = 50
radius_min = "1 mm"
radius_max = "1.5 mm"
speed = "0.1 m/s"
material = "glass"

[output]
interval = 20

[[stages]]
name = "fill"
steps = 1000

[[stages]]
name = "press"
time = "1 ms"
output_interval = 7
wall_velocity = { lid = [0, 0, "-2 mm/s"] }
)";

TEST_F(ScenarioParsing, ReadsEverySectionInSi) {
    const Scenario s = read_scenario(write("good.toml", good));
    EXPECT_EQ(s.simulation.law, contact::LawKind::linear);
    ASSERT_TRUE(s.simulation.time_step.has_value());
    EXPECT_EQ(*s.simulation.time_step, 2e-7);
    EXPECT_EQ(s.simulation.time_step_safety, 0.3);
    EXPECT_TRUE(s.simulation.force_time_step);
    EXPECT_EQ(s.simulation.skin, 2e-4);
    EXPECT_EQ(s.simulation.gravity, (Vec3{0, 0, -9.81}));
    EXPECT_EQ(s.simulation.seed, 42u);
    EXPECT_EQ(s.simulation.failure_overlap_ratio, 0.4);
    EXPECT_EQ(s.simulation.damping.local_coefficient, 0.7);
    EXPECT_EQ(s.simulation.damping.viscous_rate, 5.0);

    // Two materials, plus the default wall material for the lid: a frictionless glass.
    ASSERT_EQ(s.materials.size(), 3u);
    EXPECT_EQ(s.materials[0].name, "glass");
    EXPECT_EQ(s.materials[0].density, 2500.0);
    EXPECT_EQ(s.materials[0].normal_stiffness, 3e6);
    EXPECT_EQ(s.materials[0].shear_stiffness, 2e6);
    EXPECT_EQ(s.materials[0].restitution, 0.9);
    EXPECT_EQ(s.materials[1].density, 7850.0);
    EXPECT_EQ(s.materials[2].name, "glass_wall");
    EXPECT_EQ(s.materials[2].friction, 0.0);
    EXPECT_EQ(s.materials[2].normal_stiffness, 3e6);

    ASSERT_TRUE(s.box.has_value());
    EXPECT_EQ(s.box->max, (Vec3{0.04, 0.04, 0.04}));
    EXPECT_EQ(s.box->periodic, (std::array<bool, 3>{true, true, false}));

    ASSERT_EQ(s.walls.size(), 2u);
    EXPECT_EQ(s.walls[0].normal, (Vec3{0, 0, 1}));  // normalised
    EXPECT_EQ(s.walls[0].material, 1);
    EXPECT_EQ(s.walls[1].material, 2);
    EXPECT_EQ(s.walls[1].velocity, (Vec3{0, 0, -1e-3}));

    const auto* gas = std::get_if<GasSample>(&s.sample);
    ASSERT_NE(gas, nullptr);
    EXPECT_EQ(gas->count, 50u);
    EXPECT_EQ(gas->radius_min, 1e-3);
    EXPECT_EQ(gas->radius_max, 1.5e-3);
    EXPECT_EQ(gas->region_min, (Vec3{0, 0, 0}));  // the box by default
    EXPECT_EQ(gas->region_max, (Vec3{0.04, 0.04, 0.04}));
    EXPECT_EQ(gas->speed, 0.1);
    EXPECT_EQ(gas->material, 0);

    ASSERT_EQ(s.stages.size(), 2u);
    EXPECT_EQ(s.stages[0].name, "fill");
    EXPECT_EQ(s.stages[0].steps.value_or(0), 1000);
    EXPECT_EQ(s.stages[0].output_interval, 20);  // from [output]
    EXPECT_FALSE(s.stages[1].steps.has_value());
    EXPECT_EQ(s.stages[1].duration.value_or(0), 1e-3);
    EXPECT_EQ(s.stages[1].output_interval, 7);
    ASSERT_EQ(s.stages[1].wall_velocities.size(), 1u);
    EXPECT_EQ(s.stages[1].wall_velocities[0].first, 1u);
    EXPECT_EQ(s.stages[1].wall_velocities[0].second, (Vec3{0, 0, -2e-3}));

    // The echo keeps what the user wrote.
    EXPECT_EQ(s.echo["simulation"]["time_step"], "2e-7 s");
    EXPECT_EQ(s.echo["simulation"]["seed"], 42);
    EXPECT_EQ(s.echo["stages"][1]["name"], "press");
}

TEST_F(ScenarioParsing, AppliesDefaults) {
    write("p.csv", "x,y,z,r\n0,0,0,1e-3\n");
    const Scenario s = read_scenario(write("minimal.toml", R"(
[simulation]
law = "hertz_mindlin"
[[materials]]
name = "sand"
density = 2650
shear_modulus = 29e9
poisson_ratio = 0.2
friction = 0.5
[sample]
csv = "p.csv"
[[stages]]
name = "run"
steps = 1
)"));
    EXPECT_FALSE(s.simulation.time_step.has_value());  // "auto"
    EXPECT_EQ(s.simulation.time_step_safety, 0.2);
    EXPECT_FALSE(s.simulation.force_time_step);
    EXPECT_EQ(s.simulation.skin, 0.0);
    EXPECT_EQ(s.simulation.gravity, Vec3{});
    EXPECT_EQ(s.simulation.seed, 1u);
    EXPECT_EQ(s.simulation.failure_overlap_ratio, 0.5);
    EXPECT_EQ(s.simulation.damping.local_coefficient, 0.0);
    EXPECT_EQ(s.materials.size(), 1u);  // no wall, no wall material
    EXPECT_EQ(s.materials[0].restitution, 1.0);
    EXPECT_FALSE(s.box.has_value());
    EXPECT_EQ(s.stages[0].output_interval, 100);
}

// Servo caps may be "auto" (lab/automatic_speeds.hpp): read as a flag, the speed left to the
// stage; anything else must be a speed or a rate.
TEST_F(ScenarioParsing, ServoCapsMayBeAuto) {
    std::string text = good;
    text.replace(text.find("velocity = [0, 0, \"-1 mm/s\"]"), 28,
                 "servo = { stress = \"100 kPa\", max_speed = \"auto\" }");
    text += R"(
[[stages]]
name = "cell"
steps = 10
[stages.cell]
x = { stress = "100 kPa" }
max_strain_rate = "auto"
[[stages]]
name = "squeeze"
steps = 10
wall_servo = { lid = { stress = "200 kPa", max_speed = "2 mm/s" } }
)";
    const Scenario s = read_scenario(write("auto.toml", text));
    EXPECT_TRUE(s.walls[1].servo.automatic_speed);
    EXPECT_FALSE(s.walls[0].servo.automatic_speed);
    ASSERT_TRUE(s.stages[2].cell.has_value());
    EXPECT_TRUE(s.stages[2].cell->automatic_max_strain_rate);
    EXPECT_FALSE(s.stages[3].wall_servos.at(0).second.automatic_speed);
    EXPECT_DOUBLE_EQ(s.stages[3].wall_servos.at(0).second.max_speed, 2e-3);

    std::string bad = text;
    bad.replace(bad.find("max_speed = \"auto\""), 18, "max_speed = \"fast\"");
    const std::string e = error_of(bad);
    EXPECT_NE(e.find("walls[1].servo.max_speed: expected \"auto\" or a speed (m/s) > 0, found "
                     "\"fast\""),
              std::string::npos)
        << e;
}

TEST_F(ScenarioParsing, ReadsACsvSampleRelativeToTheScenario) {
    write("p.csv", "x,y,z,r\n0,0,0,1e-3\n");
    std::string text = good;
    text.replace(text.find("[sample.gas]"), text.find("[output]") - text.find("[sample.gas]"),
                 "[sample]\ncsv = \"p.csv\"\nallow_overlap = true\nmaterial = \"steel\"\n\n");
    const Scenario s = read_scenario(write("csv.toml", text));
    const auto* csv = std::get_if<CsvSample>(&s.sample);
    ASSERT_NE(csv, nullptr);
    EXPECT_EQ(csv->path, dir_ / "p.csv");
    EXPECT_TRUE(csv->allow_overlap);
    EXPECT_EQ(csv->material, 1);
}

TEST_F(ScenarioParsing, ErrorsNameFileLineKeyExpectedAndFound) {
    std::string text = good;
    text.replace(text.find("restitution = 0.9"), 17, "restitution = 1.5");
    const std::string e = error_of(text);
    EXPECT_NE(
        e.find("bad.toml:20: materials[0].restitution: expected a number in (0, 1], found 1.5"),
        std::string::npos)
        << e;
}

TEST_F(ScenarioParsing, HertzNeedsItsElasticConstantsAndLinearItsStiffnesses) {
    std::string hertz = good;
    hertz.replace(hertz.find("law = \"linear\""), 14, "law = \"hertz_mindlin\"");
    EXPECT_NE(
        error_of(hertz).find("materials[0].shear_modulus: missing; expected a pressure (Pa) > 0"),
        std::string::npos)
        << error_of(hertz);
    std::string linear = good;
    linear.replace(linear.find("shear_stiffness = \"2 kN/mm\""), 27, "");
    EXPECT_NE(error_of(linear).find("materials[0].shear_stiffness: missing"), std::string::npos)
        << error_of(linear);
}

TEST_F(ScenarioParsing, GasWithoutBoxNeedsARegion) {
    std::string text = good;
    text.replace(text.find("[box]"), text.find("[[walls]]") - text.find("[box]"), "");
    EXPECT_NE(error_of(text).find("sample.gas.region_min: missing; expected a point"),
              std::string::npos)
        << error_of(text);
}

TEST_F(ScenarioParsing, UnknownKeysAreReportedBeforeMissingOnes) {
    // "nam" would otherwise first surface as a missing "name".
    std::string text = good;
    text.replace(text.find("name = \"fill\""), 13, "nam = \"fill\"");
    EXPECT_NE(error_of(text).find("stages[0].nam: unknown key (did you mean 'name'?)"),
              std::string::npos)
        << error_of(text);
}

TEST_F(ScenarioParsing, AMeshThatFailsItsOwnChecksIsNamedByItsKey) {
    // Found by the scenario fuzz target: the mesh's message named neither file nor key.
    const std::string degenerate = std::string(good) + R"(
[[meshes]]
name = "lid"
box_face = { min = [0, 0, 0], max = ["1e48 m", "12 mm", "12 mm"], axis = "z", side = "high" }
)";
    EXPECT_NE(error_of(degenerate)
                  .find("meshes[0].box_face: expected a mesh of finite, non-degenerate facets, "
                        "found triangle mesh: facet 0 is degenerate"),
              std::string::npos)
        << error_of(degenerate);
    const std::string infinite = std::string(good) + R"(
[[meshes]]
name = "lid"
box_face = { min = ["-1e308 m", 0, 0], max = ["1e308 m", "12 mm", "12 mm"], axis = "z", side = "high" }
)";
    EXPECT_NE(error_of(infinite).find("bad.toml:"), std::string::npos) << error_of(infinite);
    EXPECT_NE(error_of(infinite).find("meshes[0].box_face: expected a mesh of finite"),
              std::string::npos)
        << error_of(infinite);
}

TEST_F(ScenarioParsing, MissingFileIsAnInputError) {
    EXPECT_THROW(read_scenario(dir_ / "absent.toml"), InputError);
}

}  // namespace
}  // namespace grainlab::io
