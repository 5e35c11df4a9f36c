// Ellipses in the plane (issue 21; docs/theory/two-dimensions.md, "Ellipses"): bodies of a 2D
// sample read from the columns b and angle of a particle CSV, touching each other and plane
// walls through contact/ellipse_geometry.hpp, with the normal force off the line of centres.
//
// Closed forms: an ellipse of semi-axes a > b rests flat on a floor (its centre at b less the
// weight's overlap m g / k), and one released tilted on a frictionless floor falls flat,
// its centre straight down (no horizontal force), the potential m g (h(phi0) - b + delta)
// dissipated by the damping, h the support distance; a collision keeps the linear and the
// angular momentum, spin included (the two bodies' forces act at one point); an "ellipse"
// with b = r follows the disc's trajectory. The ledger closes to second order in the step;
// the files are alike on 1 and 2 threads; bad ellipse input exits with 2.
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>

#include "support/scenario_run.hpp"
#include "support/series_csv.hpp"

namespace {

using json = nlohmann::json;
using grainlab::testing::SeriesCsv;

constexpr double a = 0.004, b = 0.003, density = 1000.0, g = 9.81;
constexpr double contact_stiffness = 5e5;  // the materials' 1e6 N/m in series
const double mass = density * M_PI * a * b;

std::string head(double friction, double local_damping, bool gravity) {
    std::ostringstream s;
    s << "[simulation]\ndimension = 2\nlaw = \"linear\"\n"
      << (gravity ? "gravity = [0, \"-9.81 m/s2\", 0]\n" : "")
      << "[damping]\nlocal = " << local_damping << R"(
[[materials]]
name = "grain"
density = "1000 kg/m3"
normal_stiffness = "1e6 N/m"
shear_stiffness = "1e6 N/m"
friction = )"
      << friction << "\n";
    return s.str();
}

const std::string floor_wall = R"(
[[walls]]
name = "floor"
point = [0, 0, 0]
normal = [0, 1, 0]
material = "grain"
)";

std::string stage(const std::string& length, int interval) {
    return "[sample]\ncsv = \"bodies.csv\"\n[[stages]]\nname = \"run\"\n" + length +
           "\noutput_interval = " + std::to_string(interval) + "\n";
}

// One particle row of a CSV with the columns x,y,z,r,b,angle,vx,vy,wz.
std::string row(double x, double y, double r, double minor, double angle, double vx = 0.0,
                double vy = 0.0, double wz = 0.0) {
    std::ostringstream s;
    s << std::setprecision(17) << x << ',' << y << ",0," << r << ',' << minor << ',' << angle << ','
      << vx << ',' << vy << ',' << wz << '\n';
    return s.str();
}
const std::string columns = "x,y,z,r,b,angle,vx,vy,wz\n";

class Ellipses : public grainlab::testing::ScenarioRunTest {
  protected:
    json run_bodies(const std::string& name, const std::string& csv, const std::string& scenario) {
        write("bodies.csv", csv);
        return run_scenario(name, scenario);
    }
};

TEST_F(Ellipses, ATiltedEllipseFallsFlatOnAFrictionlessFloor) {
    const double tilt = 0.5;
    const double h = std::sqrt(a * a * std::sin(tilt) * std::sin(tilt) +
                               b * b * std::cos(tilt) * std::cos(tilt));  // touching the floor
    const json summary =
        run_bodies("tilt", columns + row(0.0, h, a, b, tilt),
                   head(0.0, 0.3, true) + floor_wall + "[output]\nvtk_interval = 5000\n" +
                                        stage("time = \"3 s\"", 5000));
    const SeriesCsv csv(dir_ / "tilt" / "run.csv");
    const SeriesCsv end(dir_ / "tilt" / "sample-run.csv");
    const double overlap = mass * g / contact_stiffness;
    EXPECT_NEAR(end.back("y"), b - overlap, 1e-3 * overlap);  // flat: on its minor semi-axis
    EXPECT_EQ(end.back("x"), 0.0);  // a frictionless floor pushes straight up
    EXPECT_LT(std::abs(std::remainder(end.back("angle"), M_PI)), 1e-4);
    // The gravity work of the kicks is m g times the drop less the start-up term of the
    // velocity Verlet sum, m g (dt/2)^2 g / 2 (1.4e-5 of it here: the landing's final kicks
    // do not cancel it as a free flight's would).
    EXPECT_NEAR(csv.back("W_gravity") / (mass * g * (h - end.back("y"))), 1.0, 3e-5);
    EXPECT_NEAR(csv.back("E_damp_local") / csv.back("W_gravity"), 1.0, 1e-2);  // less E_strain
    EXPECT_LT(std::abs(csv.back("energy_error")) / csv.back("W_gravity"), 1e-5);
    // The snapshots carry the ellipse (its other semi-axis and orientation), and the wall
    // contact's line ends on the floor (y = 0), half the overlap below the contact point.
    const std::string particles = slurp(dir_ / "tilt" / "vtk" / "run_particles_5000.vtu");
    for (const char* name : {"Name=\"semi_minor\"", "Name=\"orientation\""})
        EXPECT_NE(particles.find(name), std::string::npos) << name;
    const std::string contacts = slurp(dir_ / "tilt" / "vtk" / "run_contacts_5000.vtp");
    const auto points = contacts.find("<Points>");
    ASSERT_NE(points, std::string::npos);
    std::istringstream line(contacts.substr(contacts.find("ascii\">", points) + 7));
    double x0, y0, z0, x1, y1, z1;
    line >> x0 >> y0 >> z0 >> x1 >> y1 >> z1;
    EXPECT_NEAR(y1, 0.0, 1e-15);
    EXPECT_GT(y0, 0.0);
}

// The same ellipse on a frictional floor, undamped, rocks by rolling: its spring turns with
// the contact frame every step, and the ledger's error falls as the square of the step (its
// start-frame term, ellipse_frames.hpp; without it the error was of first order, 2.9e-4 of
// the gravity work at the default step).
TEST_F(Ellipses, AnEllipseRockingOnAFrictionalFloorClosesItsLedgerToSecondOrder) {
    const double tilt = 0.5;
    const double h = std::sqrt(a * a * std::sin(tilt) * std::sin(tilt) +
                               b * b * std::cos(tilt) * std::cos(tilt));
    const auto largest_error = [&](const std::string& name, double safety) {
        std::string scenario = head(0.5, 0.0, true) + floor_wall + stage("time = \"0.3 s\"", 50);
        scenario.replace(scenario.find("law = \"linear\"\n"), 15,
                         "law = \"linear\"\ntime_step_safety = " + std::to_string(safety) + "\n");
        run_bodies(name, columns + row(0.0, h, a, b, tilt), scenario);
        const SeriesCsv csv(dir_ / name / "run.csv");
        double error = 0.0;
        for (std::size_t k = 1; k < csv.rows(); ++k) {
            error = std::max(error, std::abs(csv.at(k, "energy_error")));
            EXPECT_GE(csv.at(k, "wall_floor_contacts"), 1.0) << k;  // it rocks, never jumps
        }
        EXPECT_GT(csv.back("E_strain_t"), 0.0);  // the spring holds it
        return error / csv.back("W_gravity");
    };
    const double coarse = largest_error("coarse", 0.2), fine = largest_error("fine", 0.1);
    EXPECT_LT(coarse, 1e-4);
    EXPECT_GT(coarse / fine, 3.0) << coarse << " " << fine;
}

// Two ellipses meet off their line of centres without friction or damping: the normal force
// at the contact point sets both spinning, while the linear momentum and the angular momentum
// about the origin, sum m x * v + I w, are kept to round-off, and the kinetic energy comes back
// to the onset error of the law's force (energy-ledger.md; at a tenth of the usual step).
TEST_F(Ellipses, AnOffCentreCollisionKeepsMomentumAndAngularMomentum) {
    const double speed = 0.1;
    std::string scenario = head(0.0, 0.0, false) + stage("time = \"0.1 s\"", 100);
    scenario.replace(scenario.find("law = \"linear\"\n"), 15,
                     "law = \"linear\"\ntime_step_safety = 0.02\n");
    const json summary = run_bodies(
        "collide", columns + row(0.0, 0.0, a, b, 0.3, speed) + row(0.0085, 0.002, a, b, 1.2),
        scenario);
    const SeriesCsv end(dir_ / "collide" / "sample-run.csv");
    const double inertia = 0.25 * mass * (a * a + b * b);
    double px = 0.0, py = 0.0, angular = 0.0, kinetic = 0.0;
    for (std::size_t k = 0; k < end.rows(); ++k) {
        const double x = end.at(k, "x"), y = end.at(k, "y"), vx = end.at(k, "vx"),
                     vy = end.at(k, "vy");
        const double w = end.at(k, "wz");
        EXPECT_GT(std::abs(w), 1e-3) << k;  // set spinning
        px += mass * vx;
        py += mass * vy;
        angular += mass * (x * vy - y * vx) + inertia * w;
        kinetic += 0.5 * mass * (vx * vx + vy * vy) + 0.5 * inertia * w * w;
    }
    const SeriesCsv csv(dir_ / "collide" / "run.csv");
    EXPECT_EQ(csv.back("Z"), 0.0);  // apart again
    EXPECT_NEAR(px / (mass * speed), 1.0, 1e-12);
    EXPECT_NEAR(py / (mass * speed), 0.0, 1e-12);
    EXPECT_NEAR(angular / (mass * speed * a), 0.0, 1e-12);  // it started with none
    EXPECT_NEAR(kinetic / (0.5 * mass * speed * speed), 1.0, 1e-4);
}

// The same collision at the default step, with the law's force at the onset and with the
// balanced onset (energy-ledger.md, "Contacts that start or end within a step"; the onset
// force of an ellipse acts at the contact point, so it turns the bodies too): the kinetic
// energy comes back to the onset's error, which the balanced onset takes away.
TEST_F(Ellipses, TheBalancedOnsetReturnsAnOffCentreCollisionsEnergy) {
    const double speed = 0.1;
    const auto kinetic_after = [&](const std::string& name, bool balanced) {
        std::string scenario = head(0.0, 0.0, false) + stage("time = \"0.1 s\"", 100);
        if (balanced)
            scenario.replace(scenario.find("law = \"linear\"\n"), 15,
                             "law = \"linear\"\ncontact_onset = \"balanced\"\n");
        run_bodies(name,
                   columns + row(0.0, 0.0, a, b, 0.3, speed) + row(0.0085, 0.002, a, b, 1.2),
                   scenario);
        const SeriesCsv end(dir_ / name / "sample-run.csv");
        const double inertia = 0.25 * mass * (a * a + b * b);
        double kinetic = 0.0;
        for (std::size_t k = 0; k < end.rows(); ++k) {
            const double vx = end.at(k, "vx"), vy = end.at(k, "vy"), w = end.at(k, "wz");
            kinetic += 0.5 * mass * (vx * vx + vy * vy) + 0.5 * inertia * w * w;
        }
        return kinetic / (0.5 * mass * speed * speed) - 1.0;
    };
    const double law = kinetic_after("law", false), balanced = kinetic_after("balanced", true);
    // Measured: -6.4e-3 with the law's force, 3.4e-6 balanced (what is left is of higher
    // order: the normal and the levers turn over the drifts the onset force is solved on).
    EXPECT_GT(std::abs(law), 1e-3);
    EXPECT_LT(std::abs(balanced), 1e-5);
}

// 100 ellipses of random orientations dropped in rows between two walls onto a floor.
std::string pile_csv(double minor) {
    std::mt19937_64 random(5);
    std::uniform_real_distribution<double> angle(0.0, M_PI);
    std::string csv = columns;
    for (int j = 0; j < 10; ++j)
        for (int i = 0; i < 10; ++i)
            csv += row(0.0045 + 0.0091 * i + 0.0003 * (j % 2), 0.0045 + 0.0091 * j, a, minor,
                       angle(random));
    return csv;
}

std::string pile_scenario() {
    return head(0.5, 0.1, true) + floor_wall + R"(
[[walls]]
name = "left"
point = [0, 0, 0]
normal = [1, 0, 0]
material = "grain"
[[walls]]
name = "right"
point = [0.0913, 0, 0]
normal = [-1, 0, 0]
material = "grain"
)" + stage("time = \"0.25 s\"", 500);
}

TEST_F(Ellipses, APileSettlesAlikeOnAnyThreadCountAndClosesItsLedgerToSecondOrder) {
    write("bodies.csv", pile_csv(b));
    write("pile.toml", pile_scenario());
    ASSERT_EQ(grainlab::testing::run_grainlab(dir_, "run --no-report pile.toml -o one --threads 1",
                                              "one.log"),
              0)
        << slurp(dir_ / "one.log");
    ASSERT_EQ(grainlab::testing::run_grainlab(dir_, "run --no-report pile.toml -o two --threads 2",
                                              "two.log"),
              0);
    for (const char* file : {"run.csv", "sample-run.csv"})
        EXPECT_TRUE(slurp(dir_ / "one" / file) == slurp(dir_ / "two" / file)) << file;
    const SeriesCsv csv(dir_ / "one" / "run.csv");
    EXPECT_GT(csv.back("Z"), 2.5);  // a pile of touching ellipses
    // The file reads back as the sample: r, b and angle per ellipse.
    const SeriesCsv end(dir_ / "one" / "sample-run.csv");
    for (std::size_t k = 0; k < end.rows(); ++k) {
        EXPECT_EQ(end.at(k, "r"), a);
        EXPECT_EQ(end.at(k, "b"), b);
        EXPECT_GT(end.at(k, "y"), b * 0.99);  // above the floor
    }
    // A collision-dominated drop: the onset error of the law's force, of second order.
    const double error = std::abs(csv.back("energy_error")) / csv.back("W_gravity");
    std::string half = pile_scenario();
    half.replace(half.find("law = \"linear\"\n"), 15, "law = \"linear\"\ntime_step_safety = 0.1\n");
    write("half.toml", half);
    ASSERT_EQ(
        grainlab::testing::run_grainlab(dir_, "run --no-report half.toml -o half", "half.log"), 0);
    const SeriesCsv finer(dir_ / "half" / "run.csv");
    const double finer_error = std::abs(finer.back("energy_error")) / finer.back("W_gravity");
    EXPECT_LT(error, 5e-3);
    EXPECT_LT(finer_error, error / 3.0) << error << " " << finer_error;
}

// An ellipse whose two semi-axes are equal is a disc: an oblique frictional collision of two
// of them, one spinning, gives the discs' velocities and spins (a CSV without the column b).
// The overlap agrees to round-off (the support-function minimum against r_i + r_j - d); the
// spring's start-frame terms are two first-order reconstructions of the old frame (the
// discs' from the centres' motion, start_frame.hpp; the ellipses' from the contact found
// again a drift back, ellipse_frames.hpp), so they differ at second order: 2e-8 of the
// velocities and 7e-8 of the spin here, against 3e-5 and 8e-4 without the ellipses' term.
TEST_F(Ellipses, EqualSemiAxesCollideAsDiscs) {
    std::string scenario = head(0.5, 0.0, false) + stage("time = \"0.05 s\"", 100);
    run_bodies("round",
               columns + row(0.0, 0.0, a, a, 0.3, 0.1, 0.0, 5.0) + row(0.0085, 0.003, a, a, 1.2),
               scenario);
    run_bodies("discs", "x,y,z,r,vx,vy,wz\n0,0,0,0.004,0.1,0,5\n0.0085,0.003,0,0.004,0,0,0\n",
               scenario);
    const SeriesCsv round(dir_ / "round" / "sample-run.csv"),
        disc(dir_ / "discs" / "sample-run.csv");
    ASSERT_EQ(disc.rows(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
        for (const char* c : {"vx", "vy"})
            EXPECT_NEAR(round.at(k, c), disc.at(k, c), 1e-8) << k << c;
        EXPECT_NEAR(round.at(k, "wz"), disc.at(k, "wz"), 2e-6) << k;
        EXPECT_GT(std::abs(disc.at(k, "vy")), 1e-3) << k;  // an oblique one
        EXPECT_GT(std::abs(disc.at(k, "wz") - (k == 0 ? 5.0 : 0.0)), 0.1)
            << k;  // friction turned them
    }
}

TEST_F(Ellipses, BadEllipseInputExitsWithTwoNamingIt) {
    struct Case {
        std::string csv, scenario, expected;
    };
    const std::string flat = head(0.0, 0.3, true) + floor_wall + stage("steps = 10", 10);
    const std::vector<Case> cases{
        {columns + row(0.0, 0.01, a, 0.0, 0.0), flat,
         "bodies.csv:2: an ellipse's semi-axis b must be positive, found 0"},
        {"x,y,z,r,angle\n0,0.01,0,0.004,0.3\n", flat,
         "bodies.csv:1: column 'angle' turns an ellipse"},
        {columns + row(0.0, 0.01, a, b, 0.0),
         "[simulation]\nlaw = \"linear\"\n[[materials]]\nname = \"grain\"\ndensity = \"1000 "
         "kg/m3\"\nnormal_stiffness = \"1e6 N/m\"\n"
         "shear_stiffness = \"1e6 N/m\"\nfriction = 0.5\n" +
             floor_wall + stage("steps = 10", 10),
         "bodies.csv:1: the column 'b' makes ellipses, bodies of the plane: expected [simulation] "
         "dimension = 2"},
        {columns + row(0.0, 0.01, a, b, 0.0),
         head(0.0, 0.3, true) + floor_wall +
             "[[cylinders]]\nname = \"drum\"\naxis_point = [0, 0, 0]\n"
             "radius = \"50 mm\"\nmaterial = \"grain\"\n" +
             stage("steps = 10", 10),
         "expected no [[cylinders]] with them"},
    };
    // A gas of ellipses: semi-axes in 3D, a bad layout, rows that do not fit.
    const auto gas = [&](const std::string& keys, bool planar) {
        std::string text =
            planar ? head(0.0, 0.3, true)
                   : "[simulation]\nlaw = \"linear\"\n" +
                         head(0.0, 0.3, true).substr(head(0.0, 0.3, true).find("[[materials]]"));
        return text + floor_wall + "[sample.gas]\n" + keys +
               "region_min = [0, 0, \"-1 mm\"]\nregion_max = [\"50 mm\", \"50 mm\", \"1 mm\"]\n"
               "[[stages]]\nname = \"run\"\nsteps = 10\n";
    };
    const std::string axes = "count = 10\nsemi_axes = [\"2 mm\", \"1.5 mm\"]\n";
    const std::vector<Case> gases{
        {"", gas(axes, false),
         "sample.gas.semi_axes: ellipses and rows are bodies and layouts of the plane"},
        {"", gas(axes + "layout = \"grid\"\n", true),
         "sample.gas.layout: expected \"random\" or \"rows\", found \"grid\""},
        {"", gas("count = 200\nsemi_axes = [\"2 mm\", \"1.5 mm\"]\nlayout = \"rows\"\n", true),
         "200 bodies in rows of pitch 0.0042 m"},
        {"", gas("count = 10\nsemi_axes = [\"2 mm\"]\n", true),
         "sample.gas.semi_axes: expected two lengths"},
    };
    std::vector<Case> all = cases;
    all.insert(all.end(), gases.begin(), gases.end());
    for (std::size_t k = 0; k < all.size(); ++k) {
        SCOPED_TRACE(all[k].expected);
        if (!all[k].csv.empty()) write("bodies.csv", all[k].csv);
        const std::string name = "bad" + std::to_string(k);
        write(name + ".toml", all[k].scenario);
        EXPECT_EQ(grainlab::testing::run_grainlab(
                      dir_, "run --no-report " + name + ".toml -o " + name, name + ".log"),
                  2);
        EXPECT_NE(slurp(dir_ / (name + ".log")).find(all[k].expected), std::string::npos)
            << slurp(dir_ / (name + ".log"));
    }
}

}  // namespace
