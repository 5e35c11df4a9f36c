#pragma once
// The force loops over particle pairs and particle-wall contacts, written once for any
// contact law (template), with the ledger terms booked as each force is computed.
#include <array>
#include <cmath>
#include <vector>

#include "grainlab/boundary/periodic_box.hpp"
#include "grainlab/boundary/velocity_gradient.hpp"
#include "grainlab/contact/contact_model.hpp"
#include "grainlab/core/particles.hpp"
#include "grainlab/engine/chunk_share.hpp"
#include "grainlab/engine/chunk_sweep.hpp"
#include "grainlab/engine/contact_batch.hpp"
#include "grainlab/engine/contact_onset.hpp"
#include "grainlab/engine/contact_tally.hpp"
#include "grainlab/engine/dissipative_forces.hpp"
#include "grainlab/engine/ellipse_pair_forces.hpp"
#include "grainlab/engine/growth_force.hpp"
#include "grainlab/engine/threads.hpp"
#include "grainlab/engine/wall_set.hpp"
#include "grainlab/neighbor/contact_lists.hpp"

namespace grainlab::engine {

// What a sweep must do besides forces and energies, fixed at compile time.
struct SweepOptions {
    bool observe;        // count contacts and sliding, per-particle contact numbers
    bool stress;         // accumulate the Love-Weber sum and the servo stiffness
    bool affine;         // add the affine part of a deforming cell to relative velocities
    bool shear = false;  // that part has shear components (else the diagonal product alone)
};

// Keeps lane l of `batch` for the onset forces (contact_onset.hpp) if its contact
// started this step or, at its present rate, would open within two steps.
template <SweepOptions Options, class Law>
void note_onset(const ContactBatch<Law>& batch, std::size_t l, double time_step,
                std::vector<ContactOnset>& onsets) {
    using Batch = ContactBatch<Law>;
    const Vec3 n = Batch::lane(batch.normal, l);
    Vec3 affine{};
    if constexpr (Options.affine) affine = Batch::lane(batch.affine_velocity, l);
    const double overlap = batch.overlap[l];
    const double closing = dot(n, Batch::lane(batch.velocity_gap, l) - affine);
    if (!batch.starts[l] && overlap + 2.0 * time_step * closing >= 0.0) return;
    // E_sn = F a / (exponent), exponent = 2 (linear) or 5/2 (Hertz).
    const double elastic = Law::strain_overlap_exponent * batch.normal_strain_energy[l] / overlap;
    onsets.push_back({batch.first[l], batch.second[l], n, Batch::lane(batch.branch, l), affine,
                      overlap, elastic, batch.starts[l]});
}

// Books the pairs of `batch` (evaluated) in lane order, which is list order: forces,
// torques, history and ledger terms as a pair-by-pair loop would.
template <SweepOptions Options, class Law>
void book_contact_batch(const ContactBatch<Law>& batch, ParticleStore& p, ContactTally& tally,
                        double* friction_total, DashpotSums* dashpots,
                        std::vector<std::uint8_t>* contact_count,
                        std::vector<double>* growth_force, std::vector<ContactOnset>* onsets,
                        double time_step) {
    using Batch = ContactBatch<Law>;
    for (std::size_t l = 0; l < batch.count; ++l) {
        const std::uint32_t i = batch.first[l], j = batch.second[l];
        const Vec3 force = Batch::lane(batch.force, l);
        if (onsets) note_onset<Options>(batch, l, time_step, *onsets);
        p.force[i] += force;
        p.force[j] -= force;
        p.torque[i] += Batch::lane(batch.torque_i, l);
        p.torque[j] += Batch::lane(batch.torque_j, l);
        if (dashpots) {
            dashpots->add_pair(i, j, Batch::lane(batch.dashpot, l),
                               Batch::lane(batch.dashpot_torque_i, l),
                               Batch::lane(batch.dashpot_torque_j, l));
            tally.dashpot_power += batch.dashpot_power[l];
        }
        contact::ContactHistory& history = (*batch.pool[l])[batch.slot[l]];
        history.tangential_force = Batch::lane(batch.spring, l);
        history.tangential_strain_energy = batch.spring_energy[l];
        const double overlap = batch.overlap[l];
        const double ri = batch.radius_i[l], rj = batch.radius_j[l];
        tally.strain_normal += batch.normal_strain_energy[l];
        tally.strain_tangential += history.tangential_strain_energy;
        tally.friction_step += batch.friction_step[l];
        if constexpr (Batch::books_stiffness_work) tally.stiffness_work += batch.stiffness_work[l];
        if (friction_total) friction_total[batch.pair[l]] += batch.friction_step[l];
        tally.note_overlap(overlap, std::min(ri, rj), i, j, false);
        if (growth_force) {
            const double e = batch.normal_strain_energy[l], rs = batch.effective_radius[l];
            (*growth_force)[i] += strain_radius_derivative<Law>(e, overlap, rs, ri);
            (*growth_force)[j] += strain_radius_derivative<Law>(e, overlap, rs, rj);
        }
        if constexpr (Options.stress) {
            const Vec3 branch = Batch::lane(batch.branch, l);
            tally.add_pair_stress(-force, branch, Batch::lane(batch.normal, l),
                                  batch.normal_stiffness[l]);
            // Both radii grow by eps r: the overlap by eps (ri + rj).
            tally.growth_stiffness_sum += batch.normal_stiffness[l] * (ri + rj) * norm(branch);
        }
        if constexpr (Options.observe)
            tally.add_pair_observation(batch.sliding[l], batch.normal_force[l], i, j,
                                       *contact_count);
    }
}

// The law over a batch, with or without its dashpot parts, for spheres or discs.
template <bool Affine, bool Discs, class Batch>
void evaluate_batch(Batch& batch, bool dashpots, double time_step) {
    if (dashpots)
        batch.template evaluate<Affine, true, Discs>(time_step);
    else
        batch.template evaluate<Affine, false, Discs>(time_step);
}

// The pairs of chunk `chunk` in list order (row by row of its bodies, block by block of its
// history pools), booked into `tally`. Touching pairs are gathered into batches and the law
// runs over a batch at once (contact_batch.hpp); a batch is booked before anything else
// enters the tally (a pair's release, a pair of other materials), so that every sum is
// added in list order.
// `velocity_gradient` is the cell's velocity gradient (1/s), read only with Options.affine;
// `growth_force`, when given (radii growing), receives each particle's dE_sn/dr.
// `Beside`: a chunk beside a rank's own, of whose pairs it sweeps those `swept` keeps (a
// compile-time choice, so that the loop over its own chunks has no test more).
template <SweepOptions Options, bool Beside, class Table>
void pair_forces_in_chunk(const Table& table, ParticleStore& p, neighbor::PairContacts& pairs,
                          std::size_t chunk, const std::array<Vec3, 27>& shifts,
                          const boundary::VelocityGradient& velocity_gradient, double time_step,
                          ContactTally& out, DashpotSums* dashpots,
                          std::vector<std::uint8_t>* contact_count,
                          std::vector<double>* growth_force, std::vector<ContactOnset>* onsets,
                          SweptPairs swept) {
    using Law = typename Table::Law_t;
    ContactTally tally;  // a local, so that its sums can stay in registers
    ContactBatch<Law> batch;
    double* const friction_total = pairs.tracking_friction ? pairs.friction_total.data() : nullptr;
    const bool ellipses = p.ellipses();
    const auto book_batch = [&] {
        if (batch.count == 0) return;
        if (batch.discs)
            evaluate_batch<Options.affine, true>(batch, dashpots != nullptr, time_step);
        else
            evaluate_batch<Options.affine, false>(batch, dashpots != nullptr, time_step);
        book_contact_batch<Options>(batch, p, tally, friction_total, dashpots, contact_count,
                                    growth_force, onsets, time_step);
        batch.count = 0;
    };
    neighbor::BlockPools<neighbor::HistoryPool> pools = pairs.block_pools(chunk);
    const std::uint32_t bodies_end = pairs.chunks.first_body[chunk + 1];
    for (std::uint32_t i = pairs.chunks.first_body[chunk]; i < bodies_end; ++i) {
        const std::uint32_t row_end = pairs.row_start[i + 1];
        // Body i's data, read once for its row (the batch's stores might otherwise, for all
        // the compiler knows, change it between pairs).
        const Vec3 position_i = p.position[i], velocity_i = p.velocity[i];
        const Vec3 spin_i = p.angular_velocity[i];
        const double ri = p.radius[i];
        const std::uint16_t material_i = p.material[i];
        for (std::uint32_t k = pairs.row_start[i]; k < row_end; ++k) {
            const std::uint32_t partner = pairs.partner[k];
            const std::uint32_t j = neighbor::partner_index(partner);
            neighbor::HistoryPool& pool = pools.at(k);
            if constexpr (Beside)
                if (!swept.keeps(i, j)) continue;
            neighbor::PairContacts::Slot& slot = pairs.history_slot[k];
            const Vec3& shift = shifts[neighbor::partner_image(partner)];
            const Vec3 branch = p.position[j] + shift - position_i;
            const double rj = p.radius[j];
            const double reach = ri + rj;
            // A pair that has come apart gives its history back.
            const auto release = [&] {
                if (slot == neighbor::PairContacts::no_slot) return;
                contact::ContactHistory& history = pool[slot];
                if (history.tangential_force != Vec3{} || history.tangential_strain_energy != 0.0) {
                    book_batch();
                    // The contact points' relative displacement over the drift (the arms at
                    // full radius: the overlap is gone; ellipses at their support points
                    // along the line of centres).
                    const Vec3 n = branch * (1.0 / std::sqrt(norm2(branch)));
                    Vec3 slip = velocity_i - p.velocity[j];
                    if (ellipses)
                        slip += ellipse_release_turning(p, i, j, position_i + branch, n);
                    else
                        slip += cross(spin_i * ri + p.angular_velocity[j] * rj, n);
                    if constexpr (Options.affine)
                        slip -= Options.shear ? velocity_gradient.velocity(branch)
                                              : velocity_gradient.normal_velocity(branch);
                    release_contact(history, tally, release_work(history, slip, time_step));
                    if (friction_total) friction_total[k] = 0.0;
                }
                pool.free(slot);
                slot = neighbor::PairContacts::no_slot;
            };
            if (ellipses) {  // scalar, in list order (ellipse_pair_forces.hpp)
                const auto g = norm2(branch) < reach * reach ? touching_pair(p, i, j, shift)
                                                             : std::nullopt;
                if (!g) {
                    release();
                    continue;
                }
                book_batch();
                const bool starts = slot == neighbor::PairContacts::no_slot;
                if (starts) slot = pool.take();
                book_ellipse_pair<Options.stress, Options.observe, Law>(
                    table(material_i, p.material[j]), p, i, j, *g, pool[slot],
                    Options.affine ? &velocity_gradient : nullptr, time_step, tally,
                    friction_total ? &friction_total[k] : nullptr, dashpots, contact_count,
                    onsets, starts);
                continue;
            }
            if (norm2(branch) >= reach * reach) {
                release();
                continue;
            }
            const auto* params = &table(material_i, p.material[j]);
            if (params != batch.params) {
                book_batch();
                batch.params = params;
                batch.density_i = p.material_density[material_i];
                batch.density_j = p.material_density[p.material[j]];
                batch.discs = p.discs;
            }
            const bool starts = slot == neighbor::PairContacts::no_slot;
            if (starts) slot = pool.take();
            contact::ContactHistory& history = pool[slot];
            const std::size_t l = batch.count++;
            batch.starts[l] = starts;
            if constexpr (Options.affine) {  // j moves by L l relative to i in the affine field
                const Vec3 affine = Options.shear ? velocity_gradient.velocity(branch)
                                                  : velocity_gradient.normal_velocity(branch);
                batch.set_lane(batch.affine_velocity, l, affine);
            }
            batch.set_lane(batch.branch, l, branch);
            batch.set_lane(batch.velocity_gap, l, velocity_i - p.velocity[j]);
            batch.set_lane(batch.spin_i, l, spin_i);
            batch.set_lane(batch.spin_j, l, p.angular_velocity[j]);
            batch.set_lane(batch.spring, l, history.tangential_force);
            batch.spring_energy[l] = history.tangential_strain_energy;
            batch.radius_i[l] = ri;
            batch.radius_j[l] = rj;
            batch.first[l] = i;
            batch.second[l] = j;
            batch.pair[l] = k;
            batch.pool[l] = &pool;
            batch.slot[l] = slot;
            if (batch.full()) book_batch();
        }
    }
    book_batch();
    out.add(tally);
}

// All pairs, or the chunks `share` gives this rank (chunk_share.hpp), chunk by chunk in the
// order of chunk_sweep.hpp: conflicting chunks in colour order, each chunk into its own tally
// in `sweep.tallies`, which the caller sums in chunk order (ChunkSweep::add_tallies), once
// the ranks have shared theirs. Forces, torques and ledger terms are the same for any number
// of threads and ranks (and the same as sweeping the colours one after the other).
// `sweep` is scratch, kept by the caller so that a step allocates nothing.
template <SweepOptions Options, class Table>
void pair_forces(const Table& table, ParticleStore& p, neighbor::PairContacts& pairs,
                 const std::array<Vec3, 27>& shifts,
                 const boundary::VelocityGradient& velocity_gradient, double time_step,
                 DashpotSums* dashpots, std::vector<std::uint8_t>* contact_count,
                 ChunkSweep& sweep,
                 std::vector<double>* growth_force, bool keep_onsets, const ChunkShare& share) {
    const std::size_t count = pairs.chunks.count();
    sweep.prepare(count, pairs.chunks.colours);
    sweep.tallies.assign(count, ContactTally{});
    // `keep_onsets`: the contacts that start or may end are kept for the onset forces
    // (contact_onset.hpp), in a step that moves the bodies.
    if (keep_onsets) sweep.onsets.resize(count);
    const auto run = [&](std::size_t c) {
        std::vector<ContactOnset>* onsets = nullptr;
        if (keep_onsets) {
            onsets = &sweep.onsets[c];
            onsets->clear();
        }
        const SweptPairs swept = share.swept_pairs(c, pairs.chunks.first_body);
        if (share.owns(c))
            pair_forces_in_chunk<Options, false>(table, p, pairs, c, shifts, velocity_gradient,
                                                 time_step, sweep.tallies[c], dashpots,
                                                 contact_count, growth_force, onsets, swept);
        else
            pair_forces_in_chunk<Options, true>(table, p, pairs, c, shifts, velocity_gradient,
                                                time_step, sweep.tallies[c], dashpots,
                                                contact_count, growth_force, onsets, swept);
    };
    const int threads = count > 1 ? max_threads() : 1;
    if (threads == 1) {
        for (const std::uint32_t c : sweep.order())
            if (share.sweeps(c)) run(c);
    } else {
        sweep.start_sweep();
#pragma omp parallel num_threads(threads)
        {
            std::size_t first = 0, last = 0;  // the team may be smaller than asked for
            sweep.owned_run(thread_number(), team_size(), share, first, last);
            const auto owns = [&](std::size_t c) {
                const std::size_t at = share.offset(c);
                return at >= first && at < last;
            };
            for (const std::uint32_t c : sweep.order()) {
                if (!share.sweeps(c) || !owns(c)) continue;
                for (const std::uint32_t* q = sweep.predecessors_begin(c);
                     q != sweep.predecessors_end(c); ++q)
                    if (share.sweeps(*q) && !owns(*q)) sweep.wait_for(*q);
                run(c);
                sweep.mark_done(c);
            }
        }
    }
}

}  // namespace grainlab::engine
