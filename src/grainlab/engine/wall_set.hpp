#pragma once
// All walls of one shape with their contact list and the per-wall sums the ledger and the
// servos need, and the force loop over their contacts. Shapes (plane_wall.hpp,
// cylinder_wall.hpp) provide gap(), contact(), motion(), move() and the servo hooks.
#include <vector>

#include "grainlab/boundary/wall_motion.hpp"
#include "grainlab/contact/contact_model.hpp"
#include "grainlab/core/particles.hpp"
#include "grainlab/energy/energy_ledger.hpp"
#include "grainlab/engine/contact_tally.hpp"
#include "grainlab/engine/dissipative_forces.hpp"
#include "grainlab/neighbor/contact_lists.hpp"

namespace grainlab::engine {

// A contact that has opened hands its residual tangential strain energy to friction
// (paper 002, after eq 36) and forgets its history.
inline void release_contact(contact::ContactHistory& h, ContactTally& tally) {
    tally.friction_step += h.tangential_strain_energy;
    h = {};
}

template <class Wall>
struct WallSet {
    std::vector<Wall> walls;
    neighbor::WallContacts contacts;
    std::vector<boundary::GeneralizedForce> force, previous_force;      // on the particles
    std::vector<boundary::GeneralizedForce> dashpot, previous_dashpot;  // its dashpot part
    std::vector<double> stiffness;       // sum of contact normal stiffnesses (servo gain)
    std::vector<std::size_t> contact_count;
    std::vector<boundary::WallMotion> displacement;  // of the last step
    std::vector<Vec3> reference;         // reference_point() at the last list build

    std::size_t size() const { return walls.size(); }

    // Moves every wall by its velocity over one step; returns the largest surface move
    // since the last list build.
    double advance(double time_step) {
        displacement.resize(walls.size());
        double largest = 0.0;
        for (std::size_t w = 0; w < walls.size(); ++w) {
            const boundary::WallMotion v = walls[w].motion();
            displacement[w] = {v.velocity * time_step, v.radial_velocity * time_step};
            walls[w].move(displacement[w]);
            if (w < reference.size())
                largest = std::max(largest, norm(walls[w].reference_point() - reference[w]));
        }
        return largest;
    }

    void mark_built() {
        reference.clear();
        for (const auto& w : walls) reference.push_back(w.reference_point());
    }

    // Books the work of the step (midpoint rule) and the wall side of the dashpots, then
    // keeps this step's sums for the next one.
    void book_work(energy::EnergyLedger& ledger) {
        for (std::size_t w = 0; w < walls.size(); ++w) {
            const auto& d = displacement[w];
            ledger.W_boundary += boundary::GeneralizedForce::work(previous_force[w], force[w],
                                                                  d.velocity, d.radial_velocity);
            // The kicks book -F_d . dx_particle; the wall adds F_d . dx_wall, so a wall
            // dashpot dissipates -F_d . (relative displacement) in all.
            ledger.E_damp_contact += boundary::GeneralizedForce::work(
                previous_dashpot[w], dashpot[w], d.velocity, d.radial_velocity);
        }
        previous_force = force;
        previous_dashpot = dashpot;
    }

    void keep_as_previous() {
        previous_force = force;
        previous_dashpot = dashpot;
        displacement.assign(walls.size(), {});
    }
};

// Forces between particles and the walls of one shape.
template <class Table, class Wall>
void wall_forces(const Table& table, ParticleStore& p, WallSet<Wall>& set, double time_step,
                 ContactTally& tally, ForceTorque* dashpots, bool stress,
                 std::uint32_t wall_number_offset) {
    using Law = typename Table::Law_t;
    const std::size_t n = set.walls.size();
    set.force.assign(n, {});
    set.dashpot.assign(n, {});
    set.stiffness.assign(n, 0.0);
    set.contact_count.assign(n, 0);
    auto& contacts = set.contacts;
    for (std::size_t k = 0; k < contacts.size(); ++k) {
        const std::uint32_t i = contacts.particle[k];
        const std::uint16_t w = contacts.wall[k];
        const Wall& wall = set.walls[w];
        contact::ContactHistory& history = contacts.history[k];
        const double ri = p.radius[i];
        const auto point = wall.contact(p.position[i], ri);
        if (!point) {
            if (history.tangential_force != Vec3{} || history.tangential_strain_energy != 0.0)
                release_contact(history, tally);
            else
                history.friction_dissipated = 0.0;
            continue;
        }
        const Vec3 n_pw = point->normal;  // from the particle towards the wall
        const double arm = ri - 0.5 * point->overlap;
        const Vec3 v_rel =
            p.velocity[i] - point->surface_velocity + cross(p.angular_velocity[i] * arm, n_pw);
        const contact::ContactKinematics kin{n_pw, point->overlap, ri, p.mass[i], v_rel, time_step};
        const contact::ContactResponse r =
            Law::evaluate(table(p.material[i], wall.material), kin, history);
        p.force[i] += r.force_on_i;
        p.torque[i] += cross(n_pw, r.force_on_i) * arm;
        set.force[w] += {r.force_on_i, dot(r.force_on_i, point->radial)};
        set.stiffness[w] += r.normal_stiffness;
        ++set.contact_count[w];
        if (dashpots) {
            dashpots->force[i] += r.dashpot_on_i;
            dashpots->torque[i] += cross(n_pw, r.dashpot_on_i) * arm;
            set.dashpot[w] += {r.dashpot_on_i, dot(r.dashpot_on_i, point->radial)};
        }
        tally.strain_normal += r.normal_strain_energy;
        tally.strain_tangential += history.tangential_strain_energy;
        tally.friction_step += r.friction_step;
        tally.note_overlap(point->overlap / ri, i, wall_number_offset + w, true);
        if (stress) {
            // Love's formula with the branch from the particle centre to the contact point.
            const Vec3 f_on_wall = -r.force_on_i, branch = n_pw * arm;
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b) tally.stress_sum[3 * a + b] += f_on_wall[a] * branch[b];
        }
    }
}

// Servo update of the walls of one shape: each active servo sets its wall's compression
// speed from the last step's force and stiffness; `area_of(w)` gives the loaded area.
template <class Wall, class AreaOf>
void update_servos(WallSet<Wall>& set, double time_step, AreaOf&& area_of) {
    for (std::size_t w = 0; w < set.walls.size(); ++w) {
        Wall& wall = set.walls[w];
        if (!wall.servo.active) continue;
        const double target = wall.servo.target_stress * area_of(w);
        const double measured = wall.compression_force(set.force[w]);
        wall.set_compression_speed(wall.servo.speed(measured, target, set.stiffness[w], time_step));
    }
}

}  // namespace grainlab::engine
