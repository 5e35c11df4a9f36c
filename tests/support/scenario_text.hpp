#pragma once
// Pieces of scenario text that the scenario-driven tests share, and running the binary.
// Soft grains (G = 1 GPa) keep those runs short; what they test does not depend on it.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace grainlab::testing {

// [simulation] (Hertz-Mindlin, the seed), [damping] (local 0.3) and two materials: "sand"
// (the particles, with `friction`) and a frictionless "wall" with the same elasticity.
inline std::string soft_sand_scenario_head(int seed = 3, double friction = 0.3) {
    const std::string elastic = "density = \"2670 kg/m3\"\nshear_modulus = \"1 GPa\"\n"
                                "poisson_ratio = 0.2\n";
    return "\n[simulation]\nlaw = \"hertz_mindlin\"\nseed = " + std::to_string(seed) +
           "\n\n[damping]\nlocal = 0.3\n\n[[materials]]\nname = \"sand\"\n" + elastic +
           "friction = " + std::to_string(friction) + "\n\n[[materials]]\nname = \"wall\"\n" +
           elastic + "friction = 0.0\n";
}

// A periodic cube [0, side]^3 with a random gas of `count` spheres of a narrow sand grading
// (d50 = 1.2 mm, Cu = 1.5).
inline std::string periodic_sand_gas(const std::string& side, int count) {
    return "\n[box]\nmin = [0, 0, 0]\nmax = [\"" + side + "\", \"" + side + "\", \"" + side +
           "\"]\n\n[sample.gas]\ncount = " + std::to_string(count) +
           "\ngrading = { d50 = \"1.2 mm\", cu = 1.5 }\n";
}

// A 10 mm box (periodic) with a gas of `count` spheres of 0.5 mm at `speed`, and one stage
// "fly" of `steps` steps: the smallest run the campaign and calibration tests vary.
inline std::string small_flying_gas(int count, const std::string& speed, int steps) {
    return soft_sand_scenario_head() +
           "\n[box]\nmin = [0, 0, 0]\nmax = [\"10 mm\", \"10 mm\", \"10 mm\"]\n\n[sample.gas]\n"
           "count = " + std::to_string(count) + "\nradius = \"0.5 mm\"\nspeed = \"" + speed +
           "\"\n\n[[stages]]\nname = \"fly\"\nsteps = " + std::to_string(steps) + "\n";
}

// A stage "consolidate" that loads the sample isotropically to 100 kPa with the preparation
// friction `mu_prep`, at most `steps` per equilibrium: by the periodic cell (its strain rate
// capped at 40 /s) or by the scenario's servo walls.
enum class Loader { cell, servo_walls };
inline std::string consolidation_stage(double mu_prep, long long steps = 200000,
                                       Loader loader = Loader::cell) {
    return "\n[[stages]]\nname = \"consolidate\"\nsteps = " + std::to_string(steps) +
           "\noutput_interval = 500\n" +
           (loader == Loader::cell ? "[stages.cell]\nmax_strain_rate = \"40 /s\"\n" : "") +
           "[stages.consolidate]\npressure = \"100 kPa\"\nfriction = " +
           std::to_string(mu_prep) + "\n";
}

// A cube [0, side]^3 in six plane walls of material "wall"; the upper wall of each axis
// (maxx, maxy, maxz) has a servo at `servo`.
inline std::string servo_wall_cube(const std::string& side = "12 mm",
                                   const std::string& servo =
                                       "{ stress = \"100 kPa\", max_speed = \"0.2 m/s\" }") {
    std::string walls = "\n[box]\nmin = [0, 0, 0]\nmax = [\"" + side + "\", \"" + side + "\", \"" +
                        side + "\"]\nperiodic = [false, false, false]\n";
    const char* axes = "xyz";
    for (int a = 0; a < 3; ++a) {
        std::string n = "[0, 0, 0]", m = "[0, 0, 0]";
        n[1 + 3 * a] = '1';
        m.replace(1 + 3 * a, 1, "-1");
        walls += std::string("\n[[walls]]\nname = \"min") + axes[a] +
                 "\"\npoint = [0, 0, 0]\nnormal = " + n + "\nmaterial = \"wall\"\n";
        walls += std::string("\n[[walls]]\nname = \"max") + axes[a] + "\"\npoint = [\"" + side +
                 "\", \"" + side + "\", \"" + side + "\"]\nnormal = " + m +
                 "\nmaterial = \"wall\"\nservo = " + servo + "\n";
    }
    return walls;
}

// Platens "bottom" (z = 0) and "top" (z = `height`) and a cylinder "cell" of `radius` about
// the z axis, all of material "wall"; `top_servo` and `cell_servo` (e.g. "{ stress = \"100
// kPa\", max_speed = \"0.2 m/s\" }") give the top platen and the cylinder a servo when not
// empty.
inline std::string platens_in_cylinder(const std::string& height, const std::string& radius,
                                       const std::string& top_servo,
                                       const std::string& cell_servo) {
    auto servo = [](const std::string& s) { return s.empty() ? std::string() : "servo = " + s + "\n"; };
    return "\n[[walls]]\nname = \"bottom\"\npoint = [0, 0, 0]\nnormal = [0, 0, 1]\nmaterial = "
           "\"wall\"\n\n[[walls]]\nname = \"top\"\npoint = [0, 0, \"" +
           height + "\"]\nnormal = [0, 0, -1]\nmaterial = \"wall\"\n" + servo(top_servo) +
           "\n[[cylinders]]\nname = \"cell\"\naxis_point = [0, 0, 0]\nradius = \"" + radius +
           "\"\nmaterial = \"wall\"\n" + servo(cell_servo);
}

// A stage "shear": drained triaxial at 100 kPa, at most 400,000 steps, a row every 250;
// `rate` is the [stages.loading] line(s) of the axial rate, `stop` the [stages.stop] lines.
inline std::string drained_shear_stage(const std::string& rate, const std::string& stop) {
    return "\n[[stages]]\nname = \"shear\"\nprotocol = \"drained_triaxial\"\nsteps = 400000\n"
           "output_interval = 250\n[stages.loading]\nconfining = \"100 kPa\"\n" +
           rate + "[stages.stop]\n" + stop;
}

// One steel sphere (the sample "ball.csv" the test writes) above a floor wall "floor" at z = 0,
// linear law (kn = ks = 1e6 N/m per body), gravity -9.81 m/s2 along z, a step of 2 us, local
// damping `local_damping` (none at 0); the stages follow.
inline std::string steel_ball_over_floor(double local_damping) {
    return std::string("\n[simulation]\nlaw = \"linear\"\ntime_step = \"2e-6 s\"\n"
                       "gravity = [0, 0, -9.81]\n") +
           (local_damping > 0.0 ? "[damping]\nlocal = " + std::to_string(local_damping) + "\n"
                                : std::string()) +
           "[[materials]]\nname = \"steel\"\ndensity = 7800\nfriction = 0.3\n"
           "normal_stiffness = \"1e6 N/m\"\nshear_stiffness = \"1e6 N/m\"\n"
           "[[walls]]\nname = \"floor\"\npoint = [0, 0, 0]\nnormal = [0, 0, 1]\n"
           "[sample]\ncsv = \"ball.csv\"\n";
}

// Runs `grainlab ARGS` in `dir` with stderr to `dir/log`; returns the exit status.
inline int run_grainlab(const std::filesystem::path& dir, const std::string& args,
                        const std::string& log) {
    const std::string command = "cd \"" + dir.string() + "\" && \"" GRAINLAB_BINARY "\" " + args +
                                " 2>" + log;
    const int raw = std::system(command.c_str());
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

}  // namespace grainlab::testing
