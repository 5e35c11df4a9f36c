#pragma once
// Body damping: local non-viscous damping (Cundall 1987, PFC's "local damping") and global
// mass-proportional viscous damping. Contact dashpots belong to the contact laws. Both are
// evaluated once per step, with the forces of the step and the velocities the drift used,
// and act in the two half kicks around it (see integrator.hpp for why).
#include <algorithm>
#include <cmath>

#include "grainlab/core/particles.hpp"
#include "grainlab/engine/dissipative_forces.hpp"

namespace grainlab::engine {

struct DampingSettings {
    double local_coefficient = 0.0;  // Cundall coefficient, 0..1
    double viscous_rate = 0.0;       // global viscous damping, 1/s: F = -rate m v
    bool operator==(const DampingSettings&) const = default;
};

// F_d = -local |F| sign(v), component by component.
inline Vec3 local_damping_force(const Vec3& unbalanced, const Vec3& velocity, double coefficient) {
    auto one = [coefficient](double f, double v) {
        return v > 0.0 ? -coefficient * std::abs(f) : (v < 0.0 ? coefficient * std::abs(f) : 0.0);
    };
    return {one(unbalanced.x, velocity.x), one(unbalanced.y, velocity.y),
            one(unbalanced.z, velocity.z)};
}

// Computes the body damping of this step from the undamped forces in `p`, stores it in
// `dissipative` and adds it to the particles' forces and torques: of the particles
// [begin, end) (a rank's own, engine/kick_pieces.hpp; the others' damping left zero).
inline void apply_body_damping(ParticleStore& p, const DampingSettings& s,
                               DissipativeForces& dissipative, std::size_t begin = 0,
                               std::size_t end = std::size_t(-1)) {
    const bool local = s.local_coefficient > 0.0, viscous = s.viscous_rate > 0.0;
    // A mechanism switched off since the last step (a stage without damping after one with
    // it) must not leave its last forces for the kicks to book.
    if (local) dissipative.local.reset(p.size());
    else dissipative.local.disable();
    if (viscous) dissipative.viscous.reset(p.size());
    else dissipative.viscous.disable();
    if (!local && !viscous) return;
    end = std::min(end, p.size());
#pragma omp parallel for schedule(static) if (end - begin > 4096)
    for (std::size_t i = begin; i < end; ++i) {
        Vec3 f{}, t{};
        if (local) {
            dissipative.local.force[i] = local_damping_force(p.force[i], p.velocity[i], s.local_coefficient);
            dissipative.local.torque[i] =
                local_damping_force(p.torque[i], p.angular_velocity[i], s.local_coefficient);
            f += dissipative.local.force[i];
            t += dissipative.local.torque[i];
        }
        if (viscous) {
            dissipative.viscous.force[i] = p.velocity[i] * (-s.viscous_rate * p.mass(i));
            dissipative.viscous.torque[i] = p.angular_velocity[i] * (-s.viscous_rate * p.inertia(i));
            f += dissipative.viscous.force[i];
            t += dissipative.viscous.torque[i];
        }
        p.force[i] += f;
        p.torque[i] += t;
    }
}

// Takes the body damping of the last evaluation out of the particles' forces and torques
// (the inverse of apply_body_damping, before new settings are applied to the same forces).
inline void remove_body_damping(ParticleStore& p, DissipativeForces& dissipative) {
    for (const ForceTorque* part : {&dissipative.local, &dissipative.viscous}) {
        if (!part->enabled()) continue;
        for (std::size_t i = 0; i < p.size(); ++i) {
            p.force[i] -= part->force[i];
            p.torque[i] -= part->torque[i];
        }
    }
}

}  // namespace grainlab::engine
