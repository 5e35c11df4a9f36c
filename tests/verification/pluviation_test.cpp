// Mesh walls of the plane and paper 003's pluviation (issue 21; docs/theory/two-dimensions.md,
// "Segments and fixed discs", "Multiple sieve pluviation"). Closed forms: a disc rolls down a
// segment slope at a = 2/3 g sin(theta) (I = m r^2 / 2), and a disc launched sliding on a
// segment ends rolling at 2/3 of its speed, friction having dissipated a third of its energy;
// an ellipse on a segment moves as on the plane of that segment; a disc bouncing off a fixed
// disc (a sieve wire) keeps its speed and leaves reflected about the line of centres. The
// apparatus rains grains through the sieves into the mold once its plug is removed, the plug's
// contacts' strain energy leaving with it (E_removed); the files are alike on 1 and 2 threads
// and a state saved after the plug went keeps it away; bad input exits with 2 naming the key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>

#include "support/scenario_run.hpp"
#include "support/series_csv.hpp"

namespace {

using json = nlohmann::json;
using grainlab::testing::SeriesCsv;

constexpr double g = 9.81, r = 0.003;

std::string head(double friction, const std::string& stiffness = "1e7 N/m") {
    return "[simulation]\ndimension = 2\nlaw = \"linear\"\ngravity = [0, \"-9.81 m/s2\", 0]\n"
           "[[materials]]\nname = \"grain\"\ndensity = \"1000 kg/m3\"\nnormal_stiffness = \"" +
           stiffness + "\"\nshear_stiffness = \"" + stiffness +
           "\"\nfriction = " + std::to_string(friction) + "\n";
}

std::string segment_wall(double x0, double y0, double x1, double y1) {
    std::ostringstream s;
    s << std::setprecision(17) << "[[meshes]]\nname = \"slope\"\nmaterial = \"grain\"\n"
      << "polylines = [[[" << x0 << ", " << y0 << "], [" << x1 << ", " << y1 << "]]]\n";
    return s.str();
}

std::string one_stage(const std::string& time, int interval) {
    return "[sample]\ncsv = \"body.csv\"\n[[stages]]\nname = \"run\"\ntime = \"" + time +
           "\"\noutput_interval = " + std::to_string(interval) + "\n";
}

std::string body(double x, double y, double vx = 0.0, const std::string& ellipse = "") {
    std::ostringstream s;
    s << std::setprecision(17) << "x,y,z,r" << (ellipse.empty() ? "" : ",b,angle") << ",vx\n"
      << x << ',' << y << ",0," << r << (ellipse.empty() ? "" : "," + ellipse) << ',' << vx << '\n';
    return s.str();
}

class Pluviation : public grainlab::testing::ScenarioRunTest {};

TEST_F(Pluviation, ADiscRollsDownASegmentAtTwoThirdsOfGSinTheta) {
    const double theta = 20.0 * std::numbers::pi / 180.0;
    // The slope through the origin, falling to the right; the disc touching it at the origin.
    write("body.csv", body(r * std::sin(theta), r * std::cos(theta)));
    const json summary = run_scenario(
        "roll", head(0.5) +
                    segment_wall(-0.05, 0.05 * std::tan(theta), 0.3, -0.3 * std::tan(theta)) +
                    one_stage("0.3 s", 1000));
    const SeriesCsv end(dir_ / "roll" / "sample-run.csv"), series(dir_ / "roll" / "run.csv");
    const double t = series.back("time");
    const double a = 2.0 / 3.0 * g * std::sin(theta);  // mu = 0.5 > tan(theta) / 3: no slip
    const double along = (end.back("x") - r * std::sin(theta)) / std::cos(theta);
    EXPECT_NEAR(along / (0.5 * a * t * t), 1.0, 2e-4);
    EXPECT_NEAR(-end.back("wz") * r / (a * t), 1.0, 5e-4);  // rolling: v = omega r
    EXPECT_LT(std::abs(series.back("energy_error")) / series.back("W_gravity"), 1e-6);
    EXPECT_LT(series.back("E_friction"), 1e-4 * series.back("W_gravity"));
}

TEST_F(Pluviation, ASlidingDiscOnASegmentEndsRollingAtTwoThirdsOfItsSpeed) {
    const double v0 = 1.0, mu = 0.3, mass = 1000.0 * std::numbers::pi * r * r;
    write("body.csv", body(0.0, r, v0));
    run_scenario("slide", head(mu) + segment_wall(-0.05, 0.0, 0.5, 0.0) + one_stage("0.3 s", 1000));
    const SeriesCsv end(dir_ / "slide" / "sample-run.csv"), series(dir_ / "slide" / "run.csv");
    // Rolling from t = v0 / (3 mu g) = 0.11 s on; friction took m v0^2 / 6.
    EXPECT_NEAR(end.back("vx") / v0, 2.0 / 3.0, 1e-3);
    EXPECT_NEAR(-end.back("wz") * r / end.back("vx"), 1.0, 1e-3);
    EXPECT_NEAR(series.back("E_friction") / (mass * v0 * v0 / 6.0), 1.0, 2e-3);
    EXPECT_LT(std::abs(series.back("energy_error")) / (0.5 * mass * v0 * v0), 1e-5);
}

TEST_F(Pluviation, AnEllipseOnASegmentMovesAsOnAPlane) {
    // Released tilted on a frictional floor, it rocks and rolls: the same trajectory on a
    // segment and on the plane y = 0 (the penetration depth of an ellipse and a segment is
    // its support distance when it touches the face).
    const std::string ellipse = "0.003,0.5";
    const double h = std::sqrt(0.004 * 0.004 * std::sin(0.5) * std::sin(0.5) +
                               0.003 * 0.003 * std::cos(0.5) * std::cos(0.5));
    std::ostringstream csv;
    csv << std::setprecision(17) << "x,y,z,r,b,angle\n0," << h << ",0,0.004," << ellipse << "\n";
    write("body.csv", csv.str());
    const std::string plane =
        "[[walls]]\nname = \"slope\"\nmaterial = \"grain\"\npoint = [0, 0, 0]\nnormal = [0, 1, "
        "0]\n";
    run_scenario("on_plane", head(0.5, "1e6 N/m") + plane + one_stage("0.2 s", 1000));
    run_scenario("on_segment", head(0.5, "1e6 N/m") + segment_wall(-0.1, 0.0, 0.1, 0.0) +
                                   one_stage("0.2 s", 1000));
    const SeriesCsv a(dir_ / "on_plane" / "sample-run.csv"),
        b(dir_ / "on_segment" / "sample-run.csv");
    for (const char* c : {"x", "y", "angle"}) EXPECT_NEAR(a.back(c), b.back(c), 1e-11) << c;
    for (const char* c : {"vx", "vy", "wz"}) EXPECT_NEAR(a.back(c), b.back(c), 1e-8) << c;
    EXPECT_GT(std::abs(a.back("x")), 1e-4);  // it rolled
}

TEST_F(Pluviation, ADiscBouncesOffASieveWireReflectedAboutTheLineOfCentres) {
    // A disc falling at 1 m/s onto a wire of radius 1 mm, 1.5 mm off its axis: a frictionless
    // elastic collision with a fixed disc keeps the speed and reflects the velocity about the
    // normal at impact, sin(beta) = 1.5 / (r + 1 mm); a stiff contact is nearly a hard one.
    // The onset forces (energy-ledger.md) keep the speed to round-off; the law's force at
    // onset would lose 1.8e-3 of it here.
    const double b = 0.0015, reach = r + 0.001;
    write("body.csv",
          "x,y,z,r,vy\n" + std::to_string(b) + ",0.0045,0," + std::to_string(r) + ",-1\n");
    run_scenario("wire",
                 "[simulation]\ndimension = 2\nlaw = \"linear\"\ncontact_onset = "
                 "\"balanced\"\n[[materials]]\nname = "
                 "\"grain\"\ndensity = \"1000 kg/m3\"\nnormal_stiffness = \"1e8 N/m\"\n"
                 "shear_stiffness = \"1e8 N/m\"\nfriction = 0\n"
                 "[[meshes]]\nname = \"sieve\"\nmaterial = \"grain\"\n"
                 "discs = [[0, 0, \"1 mm\"]]\n" +
                     one_stage("5 ms", 100));
    const SeriesCsv end(dir_ / "wire" / "sample-run.csv");
    const double vx = end.back("vx"), vy = end.back("vy");
    EXPECT_NEAR(std::hypot(vx, vy), 1.0, 1e-9);
    const double beta = std::asin(b / reach);  // v' = v - 2 (v . n) n, n = (sin, cos)
    EXPECT_NEAR(std::atan2(vy, vx),
                std::atan2(-1.0 + 2.0 * std::cos(beta) * std::cos(beta),
                           2.0 * std::cos(beta) * std::sin(beta)),
                2e-2);
}

// A small apparatus: 60 ellipses settle in the hopper against the plug, which is removed, and
// rain through the sieves into a 60 mm mold.
const std::string apparatus = R"([simulation]
dimension = 2
law = "linear"
gravity = [0, "-9.81 m/s2", 0]
seed = 5
[damping]
viscous = "2.5 /s"
[[materials]]
name = "grain"
density = "1000 kg/m3"
normal_stiffness = "2e6 N/m"
shear_stiffness = "2e6 N/m"
friction = 0.1
restitution = 0.5
[[materials]]
name = "apparatus"
density = "1000 kg/m3"
normal_stiffness = "2e6 N/m"
shear_stiffness = "2e6 N/m"
friction = 0.0
restitution = 0.5
[pluviation]
hopper_width = "50 mm"
opening = "20 mm"
drop_height = "200 mm"
mold_width = "60 mm"
mold_height = "60 mm"
hopper_height = "60 mm"
material = "apparatus"
density_heights = 10
[pluviation.sieves]
wire_diameter = "2 mm"
spacing = "10 mm"
heights = ["100 mm", "110 mm"]
width = "30 mm"
[sample.gas]
count = 60
semi_axes = ["2 mm", "1.5 mm"]
layout = "rows"
[[stages]]
name = "fill"
time = "0.25 s"
output_interval = 2000
[[stages]]
name = "rain"
time = "1 s"
output_interval = 200
remove_walls = ["plug"]
)";

TEST_F(Pluviation, TheGrainsRainThroughTheSievesIntoTheMoldOnceThePlugIsRemoved) {
    const json summary = run_scenario("msp", apparatus);
    const SeriesCsv fill(dir_ / "msp" / "fill.csv"), rain(dir_ / "msp" / "rain.csv");
    EXPECT_GT(fill.back("wall_plug_contacts"), 3.0);  // the grains rest on it
    EXPECT_GT(fill.back("wall_hopper_contacts"), 3.0);
    EXPECT_EQ(rain.back("wall_plug_contacts"), 0.0);
    EXPECT_GT(rain.max("wall_sieves_contacts"), 0.0);
    // The plug took its contacts' strain energy away with it: booked once, at the start, the
    // balance unchanged by it to round-off.
    const double removed = rain.at(0, "E_removed") - fill.back("E_removed");
    EXPECT_GT(removed, 0.0);
    EXPECT_NEAR(rain.at(0, "E_strain_n") + rain.at(0, "E_strain_t") + removed,
                fill.back("E_strain_n") + fill.back("E_strain_t"), 1e-10 * fill.back("E_strain_n"));
    EXPECT_NEAR(rain.at(0, "energy_error"), fill.back("energy_error"),
                1e-9 * fill.back("W_gravity"));
    EXPECT_EQ(rain.back("E_removed"), rain.at(0, "E_removed"));
    EXPECT_LT(removed, fill.back("E_strain_n"));
    // The deposit: the hopper emptied; the grains the wires threw past the mold fell on (the
    // apparatus is open), the others are in the mold, at the density of a loose 2D packing.
    EXPECT_EQ(rain.back("wall_hopper_contacts"), 0.0);
    const SeriesCsv end(dir_ / "msp" / "sample-rain.csv");
    const json& results = summary["stages"][1]["results"];
    std::size_t below = 0;
    for (std::size_t k = 0; k < end.rows(); ++k) below += end.at(k, "y") < 0.0;
    EXPECT_EQ(results["deposit_particles"].get<std::size_t>() + below, 60u);
    EXPECT_GT(results["deposit_particles"].get<int>(), 30);
    EXPECT_GT(results["deposit_solids_fraction"].get<double>(), 0.7);
    EXPECT_LT(results["deposit_solids_fraction"].get<double>(), 0.92);
    EXPECT_EQ(summary["stages"][0]["results"].value("deposit_particles", 0), 0);
    // The balance: impacts without onset forces, of order (omega dt)^2 each (measured 8.1e-3
    // of the filling's largest term, 1.3e-3 of the rain's); with the balanced onset, at the
    // contact points of the ellipses, their walls and the wires, 1.1e-5 and 3.2e-6.
    EXPECT_LT(std::abs(rain.back("energy_error")) / rain.back("W_gravity"), 1e-2);
    std::string balanced = apparatus;
    balanced.replace(balanced.find("law = \"linear\"\n"), 15,
                     "law = \"linear\"\ncontact_onset = \"balanced\"\n");
    const json onset = run_scenario("balanced", balanced);
    write("balanced2.toml", balanced);
    ASSERT_EQ(grainlab::testing::run_grainlab(
                  dir_, "run --no-report --threads 2 balanced2.toml -o balanced2", "b2.log"),
              0);
    for (const char* f : {"fill.csv", "rain.csv", "sample-rain.csv"})
        EXPECT_EQ(slurp(dir_ / "balanced" / f), slurp(dir_ / "balanced2" / f)) << f;
    EXPECT_LT(std::abs(onset["stages"][0]["energy_error_rel"].get<double>()), 1e-4);
    EXPECT_LT(std::abs(onset["stages"][1]["energy_error_rel"].get<double>()), 3e-5);
    EXPECT_LT(std::abs(summary["stages"][0]["energy_error_rel"].get<double>()), 2e-2);
    // Same files on two threads; a state saved after the plug went keeps it away.
    write("msp2.toml", apparatus);
    ASSERT_EQ(grainlab::testing::run_grainlab(dir_, "run --no-report --threads 2 msp2.toml -o msp2",
                                              "msp2.log"),
              0)
        << slurp(dir_ / "msp2.log");
    for (const char* f : {"fill.csv", "rain.csv", "sample-rain.csv"})
        EXPECT_EQ(slurp(dir_ / "msp" / f), slurp(dir_ / "msp2" / f)) << f;
    // A state saved just after the plug went, the grains still over the opening, goes on
    // without it: they fall through.
    std::string opened = apparatus;
    opened.replace(opened.find("time = \"1 s\""), 12, "steps = 50");
    run_scenario("opened", opened);
    std::string resumed = apparatus.substr(0, apparatus.find("[sample.gas]")) +
                          "[sample]\nstate = \"opened/sample-rain.state\"\n[[stages]]\nname = "
                          "\"more\"\nsteps = 3000\noutput_interval = 100\n";
    run_scenario("more", resumed);
    const SeriesCsv more(dir_ / "more" / "more.csv");
    EXPECT_GT(more.front("wall_hopper_contacts"), 3.0);  // still in the hopper
    EXPECT_EQ(more.max("wall_plug_contacts"), 0.0);
    const SeriesCsv at_start(dir_ / "opened" / "sample-rain.csv"),
        later(dir_ / "more" / "sample-more.csv");
    double lowest_before = 1.0, lowest_after = 1.0;
    for (std::size_t k = 0; k < at_start.rows(); ++k)
        lowest_before = std::min(lowest_before, at_start.at(k, "y"));
    for (std::size_t k = 0; k < later.rows(); ++k)
        lowest_after = std::min(lowest_after, later.at(k, "y"));
    EXPECT_GT(lowest_before, 0.19);                 // none below the opening yet
    EXPECT_LT(lowest_after, lowest_before - 0.01);  // they fell through it
}

// After the rain the hopper and the sieves go, and with them the grains outside the mold; a
// plate absent until then is put in above the deposit and seated on it, and the oedometer
// follows in the mold (its side walls the lateral boundaries, its floor the base).
TEST_F(Pluviation, TheMoldTakesAnOedometerTestOnceTheApparatusIsCleared) {
    std::string scenario = apparatus;
    scenario.replace(scenario.find("[sample.gas]"), 12, R"([[meshes]]
name = "plate"
polylines = [[["60 mm", "30 mm"], [0, "30 mm"]]]
material = "apparatus"
present = false
[sample.gas])");
    scenario += R"([[stages]]
name = "clear"
time = "0.1 s"
output_interval = 1000
remove_walls = ["hopper", "sieves"]
remove = { outside = { min = [0, 0, -1], max = ["60 mm", "60 mm", 1] } }
damping = { viscous = "300 /s" }
[[stages]]
name = "seat"
time = "0.4 s"
output_interval = 1000
add_walls = ["plate"]
damping = { viscous = "300 /s" }
wall_servo = { plate = { stress = "20 Pa", max_speed = "200 mm/s" } }
[[stages]]
name = "compress"
steps = 20000
output_interval = 500
protocol = "oedometer"
damping = { viscous = "300 /s" }
[stages.loading]
axial_strain_rate = "0.2 /s"
max_platen_speed = "10 mm/s"
[stages.stop]
axial_strain = 0.01
[[stages]]
name = "hold"
steps = 200
output_interval = 100
damping = { viscous = "300 /s" }
wall_servo = { mold_right = { stress = "100 Pa", max_speed = "1 mm/s" } }
)";
    const json summary = run_scenario("cleared", scenario);
    const json& stages = summary["stages"];
    const int in_mold = stages[1]["results"]["deposit_particles"];
    EXPECT_EQ(stages[2]["results"]["removed_particles"], 60 - in_mold);
    EXPECT_EQ(stages[2]["results"]["deposit_particles"], in_mold);
    const SeriesCsv seat(dir_ / "cleared" / "seat.csv"),
        compress(dir_ / "cleared" / "compress.csv");
    EXPECT_EQ(seat.front("wall_plate_contacts"), 0.0);  // put in clear of the deposit
    EXPECT_GT(seat.back("wall_plate_contacts"), 0.0);
    EXPECT_NEAR(seat.back("wall_plate_stress") / 20.0, 1.0, 0.1);
    const json& oedometer = stages[4]["results"];
    EXPECT_EQ(oedometer.value("stopped_by", ""), "axial_strain");
    ASSERT_TRUE(oedometer.contains("K0"));
    EXPECT_GT(oedometer["K0"].get<double>(), 0.2);
    EXPECT_LT(oedometer["K0"].get<double>(), 1.2);
    EXPECT_EQ(compress.back("wall_mold_left_position"), compress.front("wall_mold_left_position"));
    // A stage's servo of a mold wall without its own `area` loads the sample's face, as the
    // mold wall's own: the plate's height over the unit thickness.
    const auto wall = [&](const std::string& name) {
        for (const json& w : stages[5]["walls"])
            if (w["name"] == name) return w;
        return json();
    };
    EXPECT_NEAR(
        wall("mold_right")["area"].get<double>(),
        wall("plate")["position"].get<double>() - wall("mold_floor")["position"].get<double>(),
        1e-12);
    // A plate that would cut the deposit, or added twice, is refused.
    const auto replaced = [&](const std::string& from, const std::string& to) {
        std::string text = scenario;
        text.replace(text.find(from), from.size(), to);
        return text;
    };
    write("cutting.toml", replaced("[[[\"60 mm\", \"30 mm\"], [0, \"30 mm\"]]]",
                                   "[[[\"60 mm\", \"3 mm\"], [0, \"3 mm\"]]]"));
    EXPECT_EQ(grainlab::testing::run_grainlab(dir_, "run --no-report cutting.toml -o cutting",
                                              "cutting.log"),
              2);
    EXPECT_NE(slurp(dir_ / "cutting.log")
                  .find("mesh wall 'plate', put in at the start of the stage, cuts"),
              std::string::npos)
        << slurp(dir_ / "cutting.log");
    write("twice.toml", replaced("add_walls = [\"plate\"]", "add_walls = [\"mold_left\"]"));
    EXPECT_EQ(grainlab::testing::run_grainlab(dir_, "check twice.toml", "twice.log"), 2);
    EXPECT_NE(
        slurp(dir_ / "twice.log").find("stages[3].add_walls: expected walls that are absent here"),
        std::string::npos)
        << slurp(dir_ / "twice.log");
}

TEST_F(Pluviation, BadPlanarWallInputExitsWithTwoNamingTheKey) {
    struct Case {
        std::string scenario, expected;
    };
    const std::string planar = head(0.5);
    const std::string three_d =
        "[simulation]\nlaw = \"linear\"\n" + planar.substr(planar.find("[[materials]]"));
    const std::string rest = one_stage("1 ms", 10);
    const std::string mold = apparatus.substr(0, apparatus.find("[sample.gas]"));
    const auto replaced = [&](const std::string& from, const std::string& to) {
        std::string s = apparatus;
        s.replace(s.find(from), from.size(), to);
        return s;
    };
    const std::vector<Case> cases{
        {planar + "[[meshes]]\nname = \"w\"\npolylines = [[[0, 0], [0, 0]]]\n" + rest,
         "meshes[0].polylines: expected segments of non-zero length and discs of positive "
         "radius, found polyline 0: segment 0 from (0, 0) m to (0, 0) m has zero length"},
        {planar + "[[meshes]]\nname = \"w\"\ndiscs = [[0, 0, 0]]\n" + rest,
         "meshes[0].discs[0]: expected a disc [x, y, radius] of radius above zero"},
        {planar + "[[meshes]]\nname = \"w\"\npolylines = [[[0, 0]]]\n" + rest,
         "meshes[0].polylines[0]: expected a polyline of two or more points"},
        {planar +
             "[[meshes]]\nname = \"w\"\nbox_face = { min = [0, 0, 0], max = [1, 1, 1], "
             "axis = \"z\", side = \"low\" }\n" +
             rest,
         "meshes[0].box_face: expected in 2D a mesh wall of polylines"},
        {three_d + "[[meshes]]\nname = \"w\"\npolylines = [[[0, 0], [1, 0]]]\n" + rest,
         "meshes[0].polylines: expected in 3D a mesh of stl"},
        {three_d + mold.substr(mold.find("[pluviation]")) + rest,
         "pluviation: expected [simulation] dimension = 2"},
        {replaced("remove_walls = [\"plug\"]", "remove_walls = [\"plgu\"]"),
         "stages[1].remove_walls[0]: expected one of the mesh walls (of [[meshes]] or "
         "[pluviation]; plane and cylinder walls stay) [mold_floor, mold_left, mold_right, hopper, "
         "plug, sieves] (did you "
         "mean \"plug\"?), found \"plgu\""},
        {replaced("opening = \"20 mm\"", "opening = \"60 mm\""),
         "pluviation.opening: expected an opening narrower than the hopper"},
        {replaced("heights = [\"100 mm\", \"110 mm\"]", "heights = [\"50 mm\"]"),
         "pluviation.sieves.heights[0]: expected a height between the mold's walls"},
        {replaced("heights = [\"100 mm\", \"110 mm\"]",
                  "heights = [\"100 mm\", \"110 mm\", \"100.5 mm\"]"),
         "pluviation.sieves.heights[2]: expected a layer whose wires clear the other layers'"},
        {apparatus + "[[stages]]\nname = \"again\"\nsteps = 10\nwall_servo = { plug = { stress "
                     "= \"1 Pa\" } }\n",
         "stages[2].wall_servo: expected no setting for wall 'plug', absent in this stage "
         "(removed, or not yet added)"},
        {planar + segment_wall(-0.1, 0.0, 0.1, 0.0) + rest,  // body.csv overlaps the segment
         "the particle overlaps mesh wall 'slope'"},
    };
    write("body.csv", body(0.0, 0.002));
    for (std::size_t k = 0; k < cases.size(); ++k) {
        SCOPED_TRACE(cases[k].expected);
        const std::string name = "bad" + std::to_string(k);
        write(name + ".toml", cases[k].scenario);
        EXPECT_EQ(grainlab::testing::run_grainlab(
                      dir_, "run --no-report " + name + ".toml -o " + name, name + ".log"),
                  2);
        EXPECT_NE(slurp(dir_ / (name + ".log")).find(cases[k].expected), std::string::npos)
            << slurp(dir_ / (name + ".log"));
    }
}

}  // namespace
