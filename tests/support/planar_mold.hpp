#pragma once
// The mold of the tests in the plane (two_dimensions_test.cpp, biaxial_test.cpp): discs of unit
// thickness (1000 kg/m3 over 1 m, paper 003's 1000 kg/m2) with linear contacts of 1e5 N/m and
// friction 0.5, local damping 0.3, a floor and two frictionless sides 80 mm apart, and a lid
// at `lid_height`. `servo`: the right wall and the lid servo-controlled at that stress (with
// an automatic speed cap); `gravity`: along -y.
#include <string>

namespace grainlab::testing {

inline std::string planar_mold(const std::string& lid_height, const std::string& servo = "",
                               bool gravity = true) {
    const std::string servo_line =
        servo.empty() ? "" : "servo = { stress = \"" + servo + "\", max_speed = \"auto\" }\n";
    return std::string(R"(
[simulation]
dimension = 2
law = "linear"
)") + (gravity ? "gravity = [0, \"-9.81 m/s2\", 0]\n" : "") +
           R"(seed = 3
[damping]
local = 0.3
[[materials]]
name = "grain"
density = "1000 kg/m3"
normal_stiffness = "1e5 N/m"
shear_stiffness = "1e5 N/m"
friction = 0.5
[[materials]]
name = "wall"
density = "1000 kg/m3"
normal_stiffness = "1e5 N/m"
shear_stiffness = "1e5 N/m"
friction = 0.0
[[walls]]
name = "floor"
point = [0, 0, 0]
normal = [0, 1, 0]
material = "wall"
[[walls]]
name = "left"
point = [0, 0, 0]
normal = [1, 0, 0]
material = "wall"
[[walls]]
name = "right"
point = ["80 mm", 0, 0]
normal = [-1, 0, 0]
material = "wall"
)" + servo_line +
           R"([[walls]]
name = "lid"
point = [0, ")" +
           lid_height + R"(", 0]
normal = [0, -1, 0]
material = "wall"
)" + servo_line;
}

}  // namespace grainlab::testing
