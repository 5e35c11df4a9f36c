#pragma once
// Touching particle pairs gathered in structure-of-arrays form, so that the contact law runs
// over several pairs at once, one pair per SIMD lane. The pair loop (contact_forces.hpp)
// gathers the pairs in list order, `evaluate` runs the law over the batch, and the loop then
// scatters the forces and ledger terms in the same order. Every lane does the operations a
// pair-by-pair loop would do (the law is written with selects, not branches), and the sums
// are added in pair order, so the results are those of that loop, bit for bit.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "grainlab/contact/contact_state.hpp"
#include "grainlab/contact/start_frame.hpp"
#include "grainlab/core/particles.hpp"
#include "grainlab/core/vec3f.hpp"
#include "grainlab/neighbor/history_pool.hpp"

namespace grainlab::engine {

// Lanes per batch: enough for the loop to run at full SIMD width with a short tail, few
// enough that a batch (about 12 KB) stays in the L1 cache.
inline constexpr std::size_t contact_batch_capacity = 32;

template <class Law>
struct ContactBatch {
    static constexpr std::size_t capacity = contact_batch_capacity;
    // Only the total tangential form books a W_kt; the incremental laws' lanes skip it.
    static constexpr bool books_stiffness_work =
        Law::tangential_form == contact::TangentialForm::total;
    using Column = double[capacity];
    using Columns3 = double[3][capacity];  // x, y, z of a vector per lane
    using FloatColumns3 = float[3][capacity];

    // Lane l of a vector column, read or written.
    static Vec3 lane(const Columns3& c, std::size_t l) { return {c[0][l], c[1][l], c[2][l]}; }
    static Vec3f lane(const FloatColumns3& c, std::size_t l) { return {c[0][l], c[1][l], c[2][l]}; }
    static void set_lane(Columns3& c, std::size_t l, const Vec3& v) {
        c[0][l] = v.x;
        c[1][l] = v.y;
        c[2][l] = v.z;
    }
    // Rounded to single precision.
    static void set_lane(FloatColumns3& c, std::size_t l, const Vec3& v) {
        c[0][l] = static_cast<float>(v.x);
        c[1][l] = static_cast<float>(v.y);
        c[2][l] = static_cast<float>(v.z);
    }

    std::size_t count = 0;
    // The law's parameters, the same for every lane (a pair of other materials starts a
    // new batch).
    const typename Law::PairParams* params = nullptr;
    double density_i = 0.0, density_j = 0.0;  // of the two materials (the masses follow)
    bool discs = false;                         // 2D (core/particles.hpp)

    // Gathered per pair.
    alignas(64) Columns3 branch;        // x_j + shift - x_i
    alignas(64) Columns3 velocity_gap;  // v_i - v_j
    alignas(64) Columns3 spin_i, spin_j;
    alignas(64) Columns3 affine_velocity;  // of j relative to i in a deforming cell
    alignas(64) Column radius_i, radius_j;
    alignas(64) Columns3 spring;   // history: tangential spring force, in and out
    alignas(64) Column spring_energy;  // history: E_st, in and out
    std::uint32_t first[capacity], second[capacity], pair[capacity];
    bool starts[capacity];  // the contact is new this step (its history was taken now)
    // Where the pair's history lives: a pool and a slot, not an address, since a later pair
    // of the batch may take a slot that moves the pool's storage.
    neighbor::HistoryPool* pool[capacity];
    neighbor::HistoryPool::Slot slot[capacity];

    // Computed per pair.
    alignas(64) Columns3 normal, force, torque_i, torque_j;  // force on i, moments on i, j
    // The dashpot part of the force on i and its moments, rounded to single precision as the
    // per-particle dashpot sums take them (dissipative_forces.hpp).
    alignas(64) FloatColumns3 dashpot, dashpot_torque_i, dashpot_torque_j;
    alignas(64) Column overlap, effective_radius, dashpot_power, normal_force, normal_stiffness,
        normal_strain_energy, friction_step, stiffness_work;
    bool sliding[capacity];

    bool full() const { return count == capacity; }

    // Runs the law over every lane. With `Affine` the relative velocity the law sees is less
    // the affine velocity (the kicks' contact-point velocity, with which the dashpots' power
    // is booked, keeps it); with `Dashpots` the dashpot force, moments and power are kept.
    // `Discs` (2D, core/particles.hpp) is a template argument, not the member `discs` read in
    // the loop: a run-time choice of the mass formula there keeps the loop scalar.
    template <bool Affine, bool Dashpots, bool Discs>
    void evaluate(double time_step) {
        const typename Law::PairParams law = *params;
        // The lanes are independent (no lane reads what another writes): vectorise without
        // run-time alias checks. `-fopt-info-vec` on simulation.cpp shows that this loop is
        // vectorised; a branch in the law (rather than a select) would keep it scalar.
#if defined(__clang__)
#pragma clang loop vectorize(assume_safety)
#elif defined(__GNUC__)
#pragma GCC ivdep
#endif
        for (std::size_t l = 0; l < count; ++l) {
            const Vec3 b = lane(branch, l);
            const double ri = radius_i[l], rj = radius_j[l];
            const double reach = ri + rj;
            const double dist = std::sqrt(norm2(b));
            const double a = reach - dist;
            const double inverse_dist = 1.0 / dist;
            const Vec3 n = b * inverse_dist;
            const double arm_i = ri - 0.5 * a, arm_j = rj - 0.5 * a;
            const Vec3 wi = lane(spin_i, l), wj = lane(spin_j, l);
            const Vec3 spin_lever = wi * arm_i + wj * arm_j;
            const Vec3 v_points = lane(velocity_gap, l) + cross(spin_lever, n);
            Vec3 v_rel = v_points, centre_approach = lane(velocity_gap, l);
            if constexpr (Affine) {
                v_rel -= lane(affine_velocity, l);
                centre_approach -= lane(affine_velocity, l);
            }
            const double mi = ParticleStore::body_mass(density_i, ri, Discs);
            const double mj = ParticleStore::body_mass(density_j, rj, Discs);
            const double rs = ri * rj / reach;
            const contact::ContactKinematics kin{
                n, a, rs, mi * mj / (mi + mj), v_rel, time_step,
                contact::start_frame_velocity_change(n, inverse_dist, centre_approach, spin_lever,
                                                     wi + wj, v_rel, time_step),
                ri, rj};
            contact::ContactHistory h{lane(spring, l), spring_energy[l]};
            const contact::ContactResponse r = Law::evaluate(law, kin, h);
            const Vec3 moment = cross(n, r.force_on_i);
            set_lane(normal, l, n);
            set_lane(force, l, r.force_on_i);
            set_lane(torque_i, l, moment * arm_i);
            set_lane(torque_j, l, moment * arm_j);
            set_lane(spring, l, h.tangential_force);
            if constexpr (Dashpots) {
                const Vec3 dashpot_moment = cross(n, r.dashpot_on_i);
                set_lane(dashpot, l, r.dashpot_on_i);
                set_lane(dashpot_torque_i, l, dashpot_moment * arm_i);
                set_lane(dashpot_torque_j, l, dashpot_moment * arm_j);
                dashpot_power[l] = dot(r.dashpot_on_i, v_points);
            }
            spring_energy[l] = h.tangential_strain_energy;
            overlap[l] = a;
            effective_radius[l] = rs;
            normal_force[l] = r.normal_force;
            normal_stiffness[l] = r.normal_stiffness;
            normal_strain_energy[l] = r.normal_strain_energy;
            friction_step[l] = r.friction_step;
            if constexpr (books_stiffness_work) stiffness_work[l] = r.stiffness_work;
            sliding[l] = r.sliding;
        }
    }
};

}  // namespace grainlab::engine
