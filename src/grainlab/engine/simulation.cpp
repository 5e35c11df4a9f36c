#include "grainlab/engine/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <fmt/format.h>

#include "grainlab/core/errors.hpp"
#include "grainlab/engine/cell_deformation.hpp"
#include "grainlab/engine/contact_forces.hpp"
#include "grainlab/engine/integrator.hpp"
#include "grainlab/engine/servo_area.hpp"
#include "grainlab/engine/particle_removal.hpp"
#include "grainlab/neighbor/wall_candidates.hpp"

namespace grainlab::engine {

namespace {
bool any_dashpot(const std::vector<contact::Material>& materials) {
    return std::any_of(materials.begin(), materials.end(),
                       [](const contact::Material& m) { return m.restitution < 1.0; });
}

double mean_diameter(const ParticleStore& p) {
    if (p.size() == 0) return 0.0;
    return 2.0 * std::accumulate(p.radius.begin(), p.radius.end(), 0.0) / p.size();
}
// 2D: everything in the x-y plane, where contact forces between discs and with walls whose
// normals lie in it keep the motion; anything out of it would be a 3D motion of discs.
void require_planar(const ParticleStore& p, const Vec3& gravity,
                    const std::vector<boundary::PlaneWall>& walls) {
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.position[i].z != 0.0 || p.velocity[i].z != 0.0 || p.angular_velocity[i].x != 0.0 ||
            p.angular_velocity[i].y != 0.0)
            throw InputError(fmt::format(
                "particle {}: a 2D sample lies in the x-y plane: z = 0, no velocity along z and "
                "spin about z only; found z = {} m, v_z = {} m/s, spin ({}, {}) rad/s about x, y",
                p.id[i], p.position[i].z, p.velocity[i].z, p.angular_velocity[i].x,
                p.angular_velocity[i].y));
    if (gravity.z != 0.0)
        throw InputError(fmt::format("gravity of a 2D sample lies in the x-y plane, found "
                                     "{} m/s2 along z", gravity.z));
    for (const auto& w : walls)
        if (w.normal.z != 0.0 || w.velocity.z != 0.0)
            throw InputError(fmt::format("wall '{}': a wall of a 2D sample is a line in the x-y "
                                         "plane: its normal and velocity without z",
                                         w.name));
}

// 2D ellipses have the plane walls and the linear law's forces so far (two-dimensions.md).
void require_ellipse_support(contact::LawKind law,
                             const std::vector<boundary::CylinderWall>& cylinders,
                             const std::vector<boundary::MeshWall>& meshes) {
    if (law != contact::LawKind::linear)
        throw InputError("ellipses (the sample's column b) take the linear law: expected "
                         "[simulation] law = \"linear\" with them");
    if (!cylinders.empty())
        throw InputError("ellipses (the sample's column b) touch plane walls and 2D mesh walls "
                         "(polylines and discs) only so far: expected no [[cylinders]] with them");
    for (const auto& m : meshes)
        if (!m.outline())
            throw InputError(fmt::format("ellipses (the sample's column b) touch 2D mesh walls "
                                         "(polylines and discs): mesh wall '{}' is a 3D mesh",
                                         m.name));
}

}  // namespace

Simulation::Simulation(ParticleStore particles, std::vector<contact::Material> materials,
                       contact::LawKind law, SimulationSettings settings,
                       std::optional<boundary::PeriodicBox> box,
                       std::vector<boundary::PlaneWall> walls,
                       std::vector<boundary::CylinderWall> cylinders,
                       std::vector<boundary::MeshWall> meshes)
    : particles_(std::move(particles)),
      materials_(std::move(materials)),
      law_(law),
      model_(contact::make_contact_model(law, materials_, settings.tangential_form,
                                         settings.dimension)),
      settings_(settings),
      box_(box),
      search_(settings.skin > 0.0 ? settings.skin : 0.1 * mean_diameter(particles_),
              settings.history_block_pairs) {
    settings_.skin = search_.skin();
    if (settings_.dimension != 2 && settings_.dimension != 3)
        throw InputError(fmt::format("dimension must be 2 or 3, found {}", settings_.dimension));
    particles_.discs = settings_.dimension == 2;
    if (particles_.discs) require_planar(particles_, settings_.gravity, walls);
    if (particles_.ellipses()) require_ellipse_support(law, cylinders, meshes);
    if (!(settings_.time_step > 0.0))
        throw InputError(fmt::format("time step must be positive, found {}", settings_.time_step));
    if (box_) {
        const double r_max = particles_.size() ? *std::max_element(particles_.radius.begin(),
                                                                   particles_.radius.end())
                                               : 0.0;
        const double cutoff = 2.0 * r_max + settings_.skin;
        for (int a = 0; a < 3; ++a)
            if (box_->periodic[a] && !(box_->perpendicular_width(a) > 2.0 * cutoff))
                throw InputError(fmt::format(
                    "periodic length along {} is {:.6g} m; it must exceed twice the largest "
                    "diameter plus the skin ({:.6g} m)",
                    "xyz"[a], box_->perpendicular_width(a), 2.0 * cutoff));
    }
    contact_dashpots_ = any_dashpot(materials_);
    planes_.walls = std::move(walls);
    cylinders_.walls = std::move(cylinders);
    meshes_.walls = std::move(meshes);
    validate_walls();
    initial_geometry_ = geometry();
    reset_ledger();
}

void Simulation::set_materials(std::vector<contact::Material> materials) {
    if (materials.size() != materials_.size())
        throw InputError(fmt::format("expected {} materials, found {}", materials_.size(),
                                     materials.size()));
    materials_ = std::move(materials);
    model_ = contact::make_contact_model(law_, materials_, settings_.tangential_form,
                                        settings_.dimension);
    contact_dashpots_ = any_dashpot(materials_);
}

void Simulation::set_damping(const DampingSettings& damping) {
    if (damping == settings_.damping) return;  // the same forces, the same bits
    settings_.damping = damping;
    redamp_present_forces();
}

// The velocities are those at the end of the last step rather than those its drift used:
// the damping forces differ from a regular step's by O(dt), and the kicks book whatever
// they apply, so the ledger stays closed.
void Simulation::redamp_present_forces() {
    share_dynamics();
    remove_body_damping(particles_, dissipative_);
    apply_body_damping(particles_, settings_.damping, dissipative_);
}

void Simulation::set_gravity(const Vec3& gravity) {
    if (gravity == settings_.gravity) return;
    if (particles_.discs && gravity.z != 0.0)
        throw InputError(fmt::format("gravity of a 2D sample lies in the x-y plane, found "
                                     "{} m/s2 along z", gravity.z));
    share_dynamics();
    remove_body_damping(particles_, dissipative_);
    const Vec3 change = gravity - settings_.gravity;
    for (std::size_t i = 0; i < particles_.size(); ++i)
        particles_.force[i] += change * particles_.mass(i);
    settings_.gravity = gravity;
    apply_body_damping(particles_, settings_.damping, dissipative_);
}

void Simulation::track_pair_friction(bool on) {
    pairs_.tracking_friction = on;
    pairs_.friction_total.assign(on ? pairs_.size() : 0, 0.0);
    pairs_.friction_total.shrink_to_fit();
}

void Simulation::reset_ledger() {
    refresh_forces();
    work_split_ = {};
    ledger_.open();
}

// Forces, stored energies and the walls' and cell's previous sums at the present state, with
// the lists rebuilt. A zero kinematic step leaves the history untouched, except for a spring
// above a Coulomb limit that changed (the dashpot now sees the full-step velocities), whose
// slip is booked as friction.
void Simulation::refresh_forces() {
    rebuild_lists();  // with every rank's dynamics brought in first
    compute_forces(0.0, true);
    planes_.keep_as_previous();
    cylinders_.keep_as_previous();
    meshes_.keep_as_previous();
    previous_stress_sum_ = tally_.stress_sum;
    update_kinetic_energy(particles_, ledger_);
    ledger_.E_strain_n = tally_.strain_normal;
    ledger_.E_strain_t = tally_.strain_tangential;
    ledger_.E_friction += tally_.friction_step;
    ledger_.W_tangential_stiffness += tally_.stiffness_work;
    finish_observation();
}

void Simulation::set_growth(std::span<const double> target_by_id, double rate) {
    if (particles_.ellipses())  // a growth scales radii: an ellipse's two axes are to come
        throw InputError("a growth of ellipses (the sample's column b) is not there yet: "
                         "expected no [stages.grow] with them");
    growth_.start(particles_, target_by_id, rate);
    if (box_) {
        double r_max = 0.0;
        for (const ParticleId id : particles_.id) r_max = std::max(r_max, target_by_id[id]);
        const double cutoff = 2.0 * r_max + settings_.skin;
        for (int a = 0; a < 3; ++a)
            if (box_->periodic[a] && !(box_->perpendicular_width(a) > 2.0 * cutoff)) {
                growth_.stop();
                throw InputError(fmt::format(
                    "periodic length along {} is {:.6g} m; grown to their targets, the particles "
                    "need more than twice the largest diameter plus the skin ({:.6g} m)",
                    "xyz"[a], box_->perpendicular_width(a), 2.0 * cutoff));
            }
    }
    refresh_forces();
}

void Simulation::set_growth_factor(double factor, double rate) {
    if (!(factor >= 1.0) || !std::isfinite(factor))
        throw InputError(fmt::format("growth factor must be at least 1, found {}", factor));
    std::vector<double> target_by_id(
        particles_.size() ? *std::max_element(particles_.id.begin(), particles_.id.end()) + 1 : 0,
        0.0);
    for (std::size_t i = 0; i < particles_.size(); ++i)
        target_by_id[particles_.id[i]] = factor * particles_.radius[i];
    set_growth(target_by_id, rate);
}

void Simulation::remove_particles(std::span<const ParticleId> ids) {
    const RemovalPlan plan = plan_removal(particles_, ids);
    if (plan.kept.size() == particles_.size()) return;
    share_contact_histories();
    share_dynamics();
    double leaving = removed_kinetic_energy(particles_, plan);
    const auto shifts = box_ ? box_->shift_table() : std::array<Vec3, 27>{};
    std::visit(
        [&](const auto& table) {
            leaving += removed_pair_strain_energy(table, particles_, pairs_, shifts, plan);
            leaving += removed_wall_strain_energy(table, particles_, planes_, plan);
            leaving += removed_wall_strain_energy(table, particles_, cylinders_, plan);
            leaving += removed_wall_strain_energy(table, particles_, meshes_, plan);
        },
        model_);
    compact_contacts(pairs_, plan);
    compact_contacts(planes_.contacts, plan);
    compact_contacts(cylinders_.contacts, plan);
    compact_contacts(meshes_.contacts, plan);
    particles_.select(plan.kept);
    ledger_.E_removed += leaving;
    refresh_forces();
}

void Simulation::compute_forces(double kinematic_step, bool observe, bool forces_started) {
    tally_ = {};
    if (observe) contact_count_.assign(particles_.size(), 0);
    DashpotSums* dashpots = nullptr;
    if (contact_dashpots_) {
        dissipative_.dashpot.force.resize(particles_.size());
        dissipative_.dashpot.torque.resize(particles_.size());
        dashpots = &dissipative_.dashpot;
    } else {
        dissipative_.dashpot.disable();
    }
    // A dashpot array that was empty until now is zero as resized; one that was not, the
    // started kick zeroed (the particle count does not change within a step).
    if (!forces_started) {
#pragma omp parallel for schedule(static) if (particles_.size() > 4096)
        for (std::size_t i = 0; i < particles_.size(); ++i)
            start_force_sums(particles_, i, particles_.mass(i), settings_.gravity, dashpots);
    }
    const auto shifts = box_ ? box_->shift_table() : std::array<Vec3, 27>{};
    const bool deforming = cell_loading_.deforms();
    const bool stress = observe || deforming || stress_every_step_;
    tally_has_stress_ = stress;
    const boundary::VelocityGradient contact_gradient = contact_velocity_gradient();
    std::vector<double>* growth_force = nullptr;
    if (growth_.needs_growth_force()) {
        growth_force_.assign(particles_.size(), 0.0);
        growth_force = &growth_force_;
    } else {
        growth_force_.clear();
    }
    // A step that moves the bodies sets the onset forces (contact_onset.hpp): the pairs'
    // first, chunk by chunk, then the walls'.
    const bool onsets = kinematic_step > 0.0 && settings_.onset_forces;
    const parallel::RankTeam& team = parallel::RankTeam::world();
    std::visit(
        [&](const auto& table) {
            auto sweep = [&]<SweepOptions Options>() {
                pair_forces<Options>(table, particles_, pairs_, shifts, contact_gradient,
                                     kinematic_step, dashpots,
                                     Options.observe ? &contact_count_ : nullptr, chunk_sweep_,
                                     growth_force, onsets, chunk_share_);
            };
            // The shear product only where the cell shears: the diagonal and rigid cells
            // keep their kernels.
            const bool shearing = deforming && velocity_gradient_.has_shear();
            if (observe && shearing)
                sweep.template operator()<SweepOptions{true, true, true, true}>();
            else if (shearing)
                sweep.template operator()<SweepOptions{false, true, true, true}>();
            else if (observe && deforming)
                sweep.template operator()<SweepOptions{true, true, true}>();
            else if (observe)
                sweep.template operator()<SweepOptions{true, true, false}>();
            else if (deforming)
                sweep.template operator()<SweepOptions{false, true, true}>();
            else if (stress)
                sweep.template operator()<SweepOptions{false, true, false}>();
            else
                sweep.template operator()<SweepOptions{false, false, false}>();
            std::vector<ContactOnset>* wall_onsets = onsets ? &wall_onsets_.items : nullptr;
            wall_onsets_.items.clear();
            if (onsets)
                growth_.increments(particles_, kinematic_step, onset_last_increment_,
                                   onset_next_increment_);
            else  // a re-evaluation in place applies the law's forces: no onsets to report
                for (auto& pair_onsets : chunk_sweep_.onsets) pair_onsets.clear();
            const OnsetMotion motion{kinematic_step, &onset_last_increment_,
                                     &onset_next_increment_, settings_.damping};
            // Before the sweep's share, which then carries the walls' part of the growth
            // forces too.
            const bool split_walls = walls_split(onsets);
            // A sweep of every contact after one split by ranks reads the others' histories.
            if (!split_walls) share_wall_histories();
            const WallChunks chunks = wall_chunks(split_walls);
            engine::wall_forces(table, particles_, planes_, kinematic_step, chunks, dashpots,
                                stress, 0, growth_force, nullptr, wall_onsets, &motion);
            engine::wall_forces(table, particles_, cylinders_, kinematic_step, chunks, dashpots,
                                stress, static_cast<std::uint32_t>(planes_.size()), growth_force,
                                nullptr, wall_onsets, &motion);
            engine::wall_forces(table, particles_, meshes_, kinematic_step, chunks, dashpots,
                                stress,
                                static_cast<std::uint32_t>(planes_.size() + cylinders_.size()),
                                growth_force, nullptr, wall_onsets, &motion);
            rank_exchange_.share_sweep(team, chunk_share_, pairs_, particles_,
                                       {dashpots, growth_force, observe ? &contact_count_ : nullptr,
                                        onsets},
                                       chunk_sweep_);
            if (split_walls) {
                rank_exchange_.share_wall_sweep(team, chunk_share_, wall_tallies_,
                                                {{&planes_.chunk_sums, planes_.size()},
                                                 {&cylinders_.chunk_sums, cylinders_.size()},
                                                 {&meshes_.chunk_sums, meshes_.size()}},
                                                meshes_.size() > 0 ? &meshes_.touched : nullptr);
                wall_histories_split_ = true;
            }
            if (!team.alone()) histories_shared_ = false;
            if (kick_pieces_.split()) dynamics_shared_ = false;  // the others' sums partial
            planes_.add_chunk_sums();
            cylinders_.add_chunk_sums();
            meshes_.add_chunk_sums();
            chunk_sweep_.add_tallies(tally_);
            for (const ContactTally& t : wall_tallies_) tally_.add(t);
            if (onsets) {
                using Law = typename std::decay_t<decltype(table)>::Law_t;
                const double exponent = Law::strain_overlap_exponent - 1.0;
                for (auto& pair_onsets : chunk_sweep_.onsets)
                    solve_onset_forces(pair_onsets, exponent, motion, particles_);
                solve_onset_forces(wall_onsets_.items, exponent, motion, particles_);
                for (const auto& pair_onsets : chunk_sweep_.onsets)
                    apply_onset_forces(pair_onsets, particles_, growth_force, tally_, stress);
                apply_onset_forces(wall_onsets_.items, particles_, growth_force, tally_, stress);
            }
        },
        model_);
    if (dashpots) {
        dashpots->power = tally_.dashpot_power;
        dashpots->kicks_since_forces = 0;
    }
    // Of this rank's particles: the others' forces are partial here (rank_exchange.hpp).
    apply_body_damping(particles_, settings_.damping, dissipative_, kick_pieces_.begin(),
                       kick_pieces_.end());
}

void Simulation::step(bool observe) {
    const double dt = settings_.time_step;
    const bool deforming = cell_loading_.deforms();
    if (deforming)
        velocity_gradient_ = cell_velocity_gradient(cell_loading_, tally_.stress_sum,
                                                    tally_.axis_stiffness_sum, cell_volume(), dt);
    // A step that keeps every radius starts the next force sums in the first kick's pass.
    const bool start_forces_in_kick = !growth_.growing();
    const parallel::RankTeam& team = parallel::RankTeam::world();
    half_kick(particles_, dt, settings_.gravity, dissipative_, ledger_,
              start_forces_in_kick ? AfterKick::drift_and_restart_forces : AfterKick::drift,
              kick_pieces_, team);
    share_drifted_motion();
    growth_.grow(particles_, dt, growth_force_, ledger_);
    Vec3 stretch{1.0, 1.0, 1.0};
    bool cell_flipped = false;
    if (deforming) {
        stretch = deform_cell(particles_, *box_, velocity_gradient_, dt);
        strain_.add_stretch(stretch);
        strain_.add_shear(velocity_gradient_.shear, dt);
        // The same lattice with a tilt within half an edge: the image codes change.
        cell_flipped = box_->reduce_tilt();
    }
    update_wall_servos();
    const double wall_move =
        std::max({planes_.advance(dt), cylinders_.advance(dt), meshes_.advance(dt)});
    // The kick started the sums of its own particles only: a new cut may give this rank
    // others, or every particle (a list no longer split), whose sums start again.
    bool forces_started = start_forces_in_kick;
    if (cell_flipped || lists_outdated(wall_move)) {
        forces_started = forces_started && !kick_pieces_.split();
        rebuild_lists();
    }
    compute_forces(dt, observe, forces_started);
    growth_.book_strain_work(particles_, growth_force_, ledger_);
    planes_.book_work(ledger_);
    cylinders_.book_work(ledger_);
    meshes_.book_work(ledger_);
    if (deforming) book_cell_work();
    ledger_.E_strain_n = tally_.strain_normal;
    ledger_.E_strain_t = tally_.strain_tangential;
    ledger_.E_friction += tally_.friction_step;
    ledger_.W_tangential_stiffness += tally_.stiffness_work;
    half_kick(particles_, dt, settings_.gravity, dissipative_, ledger_, AfterKick::kinetic_energy,
              kick_pieces_, team);
    ++step_count_;
    time_ += dt;
    check_health();
    if (observe) finish_observation();
}

// The ranks' cuts follow the list's chunks, which change only when the list is built or a
// state restored. Said on the first rank's standard error whenever the number of ranks that
// share the pair loop changes: a list of few chunks (a small sample) leaves some without.
void Simulation::split_pair_loop() {
    const parallel::RankTeam& team = parallel::RankTeam::world();
    if (!team.alone()) chunk_share_ = share_chunks(pairs_, team.rank(), team.size());
    kick_pieces_ = kick_pieces(particles_.size(), pairs_.chunks.first_body, chunk_share_,
                               team.size());
    if (team.alone() || chunk_share_.owners == reported_owners_) return;
    reported_owners_ = chunk_share_.owners;
    const int ranks = static_cast<int>(chunk_share_.first_chunk.size()) - 1;
    if (parallel::RankTeam::world().root())
        fmt::print(stderr,
                   "grainlab: the pair loop is split over {} of {} ranks ({} chunks, slabs of "
                   "the cell grid, at most one rank per three){}\n",
                   chunk_share_.owners, ranks, pairs_.chunks.count(),
                   chunk_share_.whole()           ? "; every rank runs it whole, nothing exchanged"
                   : chunk_share_.owners < ranks ? "; the other ranks take their results"
                                                  : "");
}

// What the rest of the step reads of the particles other ranks kicked: the motion of those
// beside its own chunks for the sweep (each rank sweeps its own particles' wall contacts),
// every particle's where a growth or onset forces read them (rank_exchange.hpp).
void Simulation::share_drifted_motion() {
    if (!kick_pieces_.split()) return;
    const parallel::RankTeam& team = parallel::RankTeam::world();
    const bool sweep_alone_reads = !growth_.growing() && !settings_.onset_forces;
    if (sweep_alone_reads)
        rank_exchange_.share_boundary_motion(team, chunk_share_, pairs_, particles_);
    else
        rank_exchange_.share_motion(team, kick_pieces_, particles_);
    motion_shared_ = !sweep_alone_reads;
    dynamics_shared_ = false;
}

// Each rank sweeps the walls' contacts of its own particles, except where a growth or the
// onset forces read every particle's (then every rank sweeps them all, the same bits).
bool Simulation::walls_split(bool onsets) const {
    const bool walls = planes_.size() + cylinders_.size() + meshes_.size() > 0;
    return walls && kick_pieces_.split() && !onsets && !growth_.growing();
}

WallChunks Simulation::wall_chunks(bool split) {
    const auto& first_body = pairs_.chunks.first_body;
    if (first_body.empty()) {  // no pairs: one chunk of every particle
        whole_chunk_ = {0, static_cast<std::uint32_t>(particles_.size())};
        wall_tallies_.assign(1, ContactTally{});
        return {whole_chunk_, 0, 1, wall_tallies_};
    }
    wall_tallies_.assign(first_body.size() - 1, ContactTally{});
    if (!split) return {first_body, 0, wall_tallies_.size(), wall_tallies_};
    return {first_body, chunk_share_.own_begin(), chunk_share_.own_end(), wall_tallies_};
}

void Simulation::share_dynamics() const {
    if (dynamics_shared_) return;
    rank_exchange_.share_dynamics(parallel::RankTeam::world(), kick_pieces_, particles_,
                                  dissipative_, !motion_shared_);
    dynamics_shared_ = motion_shared_ = true;
}

// The largest displacement over every rank's own particles: a maximum, exact in any split.
bool Simulation::lists_outdated(double wall_move) const {
    const double growth = growth_.growth_since_build();
    if (!kick_pieces_.split()) return search_.needs_rebuild(particles_, box_, wall_move, growth);
    const double move2 = parallel::RankTeam::world().max_of(
        search_.largest_move2(particles_, box_, kick_pieces_.begin(), kick_pieces_.end()));
    return search_.needs_rebuild_after(move2, box_, wall_move, growth);
}

void Simulation::share_contact_histories() const {
    share_wall_histories();
    if (histories_shared_) return;
    rank_exchange_.share_histories(parallel::RankTeam::world(), chunk_share_, pairs_);
    histories_shared_ = true;
}

void Simulation::share_wall_histories() const {
    if (!wall_histories_split_) return;
    for (neighbor::WallContacts* contacts :
         {&planes_.contacts, &cylinders_.contacts, &meshes_.contacts})
        rank_exchange_.share_wall_histories(parallel::RankTeam::world(), chunk_share_, pairs_,
                                            *contacts);
    wall_histories_split_ = false;
}

void Simulation::rebuild_lists() {
    share_contact_histories();  // the build carries every pair's history over
    share_dynamics();        // and sorts every particle (the new cut may give this rank any)
    neighbor::SavedWallHistory saved_planes, saved_cylinders, saved_meshes;
    saved_planes.save(particles_, planes_.contacts);
    saved_cylinders.save(particles_, cylinders_.contacts);
    saved_meshes.save(particles_, meshes_.contacts);
    // Each rank searches a part of the cells, the parts joined in rank order (the list of one
    // process), and carries the histories of the chunks it sweeps: the others' come from
    // their owners when read.
    const parallel::RankTeam& team = parallel::RankTeam::world();
    search_.begin_build(particles_, box_, pairs_);
    std::vector<std::uint32_t> found =
        search_.search_part(particles_, box_, static_cast<std::size_t>(team.rank()),
                            static_cast<std::size_t>(team.size()));
    rank_exchange_.join_found_pairs(team, found);
    search_.list_pairs(particles_, found, pairs_);
    std::vector<std::uint32_t>().swap(found);  // freed before the carry takes its pools
    split_pair_loop();
    search_.carry_histories(particles_, box_, pairs_,
                            [this](std::size_t c) { return chunk_share_.sweeps(c); });
    histories_shared_ = chunk_share_.whole();
    neighbor::build_wall_candidates(particles_, planes_.walls, search_.skin(), saved_planes,
                                    planes_.contacts);
    neighbor::build_wall_candidates(particles_, cylinders_.walls, search_.skin(), saved_cylinders,
                                    cylinders_.contacts);
    neighbor::build_wall_candidates(particles_, meshes_.walls, search_.skin(), saved_meshes,
                                    meshes_.contacts);
    planes_.mark_built();
    cylinders_.mark_built();
    meshes_.mark_built();
    growth_.mark_built();
}

std::size_t Simulation::bytes() const {
    const auto& p = particles_;
    std::size_t b = p.id.capacity() * sizeof(ParticleId) +
                    p.material.capacity() * sizeof(std::uint16_t) +
                    (p.radius.capacity() + p.material_density.capacity()) * sizeof(double) +
                    (p.position.capacity() + p.velocity.capacity() + p.angular_velocity.capacity() +
                     p.force.capacity() + p.torque.capacity()) * sizeof(Vec3);
    b += pairs_.bytes() + search_.bytes() + growth_force_.capacity() * sizeof(double);
    // The dissipative forces kept apart for the kicks' booking (contact dashpots: 24 B per
    // particle), the contact numbers of observed steps and the pair loop's scratch.
    b += dissipative_.bytes() + contact_count_.capacity() * sizeof(std::uint8_t) +
         chunk_sweep_.bytes();
    for (const auto* c : {&planes_.contacts, &cylinders_.contacts, &meshes_.contacts})
        b += c->bytes();
    return b;
}

}  // namespace grainlab::engine
