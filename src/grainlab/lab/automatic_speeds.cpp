#include "grainlab/lab/automatic_speeds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "grainlab/prep/grain_scale.hpp"

namespace grainlab::lab {
namespace {

// The strain rate of inertia number I at stress p (1/s).
double strain_rate_of(const prep::GrainScale& g, double inertia_number, double pressure) {
    return inertia_number * std::sqrt(pressure / g.density) / g.d50;
}

// The particles' extent along a unit direction (m).
double extent_along(const ParticleStore& p, const Vec3& direction) {
    double lo = std::numeric_limits<double>::max(), hi = std::numeric_limits<double>::lowest();
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double x = dot(p.position[i], direction);
        lo = std::min(lo, x - p.radius[i]);
        hi = std::max(hi, x + p.radius[i]);
    }
    return hi > lo ? hi - lo : 0.0;
}

template <class Wall, class LengthOf>
void set_speeds(std::vector<Wall>& walls, const prep::GrainScale& g, double inertia_number,
                LengthOf&& length_of, nlohmann::ordered_json& set) {
    for (Wall& w : walls)
        if (w.servo.active && w.servo.automatic_speed) {
            w.servo.max_speed =
                strain_rate_of(g, inertia_number, w.servo.target_stress) * length_of(w);
            set[w.name] = w.servo.max_speed;
        }
}

}  // namespace

nlohmann::ordered_json set_automatic_servo_speeds(engine::Simulation& sim, double inertia_number) {
    nlohmann::ordered_json set = nlohmann::ordered_json::object();
    const ParticleStore& p = sim.particles();
    if (p.size() == 0) return set;
    const prep::GrainScale g = prep::grain_scale(p);
    set_speeds(sim.walls(), g, inertia_number,
               [&](const boundary::PlaneWall& w) { return extent_along(p, w.normal); }, set);
    set_speeds(sim.meshes(), g, inertia_number,
               [&](const boundary::MeshWall& w) { return extent_along(p, w.servo_axis); }, set);
    set_speeds(sim.cylinders(), g, inertia_number,
               [](const boundary::CylinderWall& w) { return w.radius; }, set);
    return set;
}

void set_automatic_strain_rate(const engine::Simulation& sim, boundary::CellLoading& loading,
                               double pressure, double inertia_number) {
    if (!loading.automatic_max_strain_rate || sim.particles().size() == 0) return;
    loading.max_strain_rate =
        strain_rate_of(prep::grain_scale(sim.particles()), inertia_number, pressure);
}

}  // namespace grainlab::lab
