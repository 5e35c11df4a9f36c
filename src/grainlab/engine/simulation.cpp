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
      model_(contact::make_contact_model(law, materials_, settings.tangential_form)),
      settings_(settings),
      box_(box),
      search_(settings.skin > 0.0 ? settings.skin : 0.1 * mean_diameter(particles_),
              settings.history_block_pairs) {
    settings_.skin = search_.skin();
    if (settings_.dimension != 2 && settings_.dimension != 3)
        throw InputError(fmt::format("dimension must be 2 or 3, found {}", settings_.dimension));
    particles_.discs = settings_.dimension == 2;
    if (particles_.discs) require_planar(particles_, settings_.gravity, walls);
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
    model_ = contact::make_contact_model(law_, materials_, settings_.tangential_form);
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
    remove_body_damping(particles_, dissipative_);
    apply_body_damping(particles_, settings_.damping, dissipative_);
}

void Simulation::set_gravity(const Vec3& gravity) {
    if (gravity == settings_.gravity) return;
    if (particles_.discs && gravity.z != 0.0)
        throw InputError(fmt::format("gravity of a 2D sample lies in the x-y plane, found "
                                     "{} m/s2 along z", gravity.z));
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
    rebuild_lists();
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
    std::vector<double>* growth_force = nullptr;
    if (growth_.needs_growth_force()) {
        growth_force_.assign(particles_.size(), 0.0);
        growth_force = &growth_force_;
    } else {
        growth_force_.clear();
    }
    std::visit(
        [&](const auto& table) {
            auto sweep = [&]<SweepOptions Options>() {
                pair_forces<Options>(table, particles_, pairs_, shifts, velocity_gradient_,
                                     kinematic_step, tally_, dashpots,
                                     Options.observe ? &contact_count_ : nullptr, chunk_sweep_,
                                     growth_force);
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
            engine::wall_forces(table, particles_, planes_, kinematic_step, tally_, dashpots, stress, 0,
                                growth_force);
            engine::wall_forces(table, particles_, cylinders_, kinematic_step, tally_, dashpots, stress,
                                static_cast<std::uint32_t>(planes_.size()), growth_force);
            engine::wall_forces(table, particles_, meshes_, kinematic_step, tally_, dashpots, stress,
                                static_cast<std::uint32_t>(planes_.size() + cylinders_.size()),
                                growth_force);
        },
        model_);
    if (dashpots) {
        dashpots->power = tally_.dashpot_power;
        dashpots->kicks_since_forces = 0;
    }
    apply_body_damping(particles_, settings_.damping, dissipative_);
}

void Simulation::step(bool observe) {
    const double dt = settings_.time_step;
    const bool deforming = cell_loading_.deforms();
    if (deforming)
        velocity_gradient_ = cell_velocity_gradient(cell_loading_, tally_.stress_sum,
                                                    tally_.axis_stiffness_sum, cell_volume(), dt);
    // A step that keeps every radius starts the next force sums in the first kick's pass.
    const bool start_forces_in_kick = !growth_.growing();
    half_kick(particles_, dt, settings_.gravity, dissipative_, ledger_,
              start_forces_in_kick ? AfterKick::drift_and_restart_forces : AfterKick::drift);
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
    if (cell_flipped ||
        search_.needs_rebuild(particles_, box_, wall_move, growth_.growth_since_build()))
        rebuild_lists();
    compute_forces(dt, observe, start_forces_in_kick);
    growth_.book_strain_work(particles_, growth_force_, ledger_);
    planes_.book_work(ledger_);
    cylinders_.book_work(ledger_);
    meshes_.book_work(ledger_);
    if (deforming) book_cell_work(stretch);
    ledger_.E_strain_n = tally_.strain_normal;
    ledger_.E_strain_t = tally_.strain_tangential;
    ledger_.E_friction += tally_.friction_step;
    ledger_.W_tangential_stiffness += tally_.stiffness_work;
    half_kick(particles_, dt, settings_.gravity, dissipative_, ledger_,
              AfterKick::kinetic_energy);
    ++step_count_;
    time_ += dt;
    check_health();
    if (observe) finish_observation();
}

void Simulation::rebuild_lists() {
    neighbor::SavedWallHistory saved_planes, saved_cylinders, saved_meshes;
    saved_planes.save(particles_, planes_.contacts);
    saved_cylinders.save(particles_, cylinders_.contacts);
    saved_meshes.save(particles_, meshes_.contacts);
    search_.rebuild(particles_, box_, pairs_);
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

void Simulation::validate_walls() const {
    auto check = [&](const auto& walls) {
        for (const auto& w : walls) {
            if (w.material >= materials_.size())
                throw InputError(fmt::format("wall '{}' refers to an unknown material", w.name));
            if (w.servo.active && !(w.servo.target_stress > 0.0))
                throw InputError(fmt::format(
                    "wall '{}': the servo's target stress must be positive (compression), "
                    "found {} Pa",
                    w.name, w.servo.target_stress));
            if (w.servo.active && !(w.servo.max_speed > 0.0 && w.servo.relaxation > 0.0 &&
                                    w.servo.relaxation <= 1.0))
                throw InputError(fmt::format(
                    "wall '{}': the servo needs max_speed > 0 and relaxation in (0, 1]", w.name));
        }
    };
    check(planes_.walls);
    check(cylinders_.walls);
    check(meshes_.walls);
    constexpr std::size_t max_walls = std::numeric_limits<std::uint16_t>::max() + std::size_t{1};
    if (std::max({planes_.size(), cylinders_.size(), meshes_.size()}) > max_walls)
        throw InputError(fmt::format("at most {} walls of one kind are supported", max_walls));
    if (cylinders_.size() > 1)
        throw InputError("at most one cylinder wall is supported");
    const SampleGeometry g = geometry();
    for (const auto& w : planes_.walls) {
        int sign = 0;
        const auto axis = aligned_axis(w.normal, sign);
        if (w.servo.active && (!axis || !g.face_area(*axis)))
            throw InputError(fmt::format(
                "servo wall '{}' needs an axis-aligned normal and a sample cross-section: add "
                "the walls (or periodic axes, or a cylinder) that bound the other two axes",
                w.name));
    }
    for (const auto& c : cylinders_.walls)
        if (c.servo.active && !g.extent[2])
            throw InputError(fmt::format(
                "servo cylinder '{}' needs its height: add platens (plane walls normal to z)",
                c.name));
    for (const auto& m : meshes_.walls)
        if (m.servo.active && !(std::abs(norm(m.servo_axis) - 1.0) < 1e-12))
            throw InputError(fmt::format(
                "servo mesh wall '{}' needs a unit servo axis (the direction it compresses the "
                "sample in), found length {}; it can be left out only for a flat, axis-aligned "
                "mesh (a box face)",
                m.name, norm(m.servo_axis)));
}

void Simulation::update_wall_servos() {
    auto any_active = [](const auto& set) {
        return std::any_of(set.walls.begin(), set.walls.end(),
                           [](const auto& w) { return w.servo.active; });
    };
    if (!any_active(planes_) && !any_active(cylinders_) && !any_active(meshes_)) return;
    const SampleGeometry g = geometry();
    const double dt = settings_.time_step;
    // How far an idle servo may travel: the diagonal of the box around the particles and
    // its wall (a cylinder's reference point lies on its surface, so this covers the radius).
    auto reach_of = [&](const auto& wall) {
        Vec3 lo = wall.reference_point(), hi = lo;
        for (std::size_t i = 0; i < particles_.size(); ++i)
            for (int a = 0; a < 3; ++a) {
                lo[a] = std::min(lo[a], particles_.position[i][a] - particles_.radius[i]);
                hi[a] = std::max(hi[a], particles_.position[i][a] + particles_.radius[i]);
            }
        return norm(hi - lo);
    };
    update_servos(planes_, dt, [&](std::size_t w) { return servo_area(planes_, w, g); }, reach_of);
    update_servos(cylinders_, dt, [&](std::size_t w) { return servo_area(cylinders_, w, g); },
                  reach_of);
    update_servos(meshes_, dt, [&](std::size_t w) { return servo_area(meshes_, w, g); }, reach_of);
}

std::vector<Vec3> Simulation::wall_forces() const {
    std::vector<Vec3> out;
    for (const auto& f : planes_.force) out.push_back(f.force);
    return out;
}

void Simulation::book_cell_work(const Vec3& stretch) {
    // Paper 002 eqs 5 and 12: dW = V sigma : d(eps), the stress at the middle of the step
    // (mean of its two ends) and the affine strain increment the contacts felt, 1 - stretch.
    double work = 0.0, mean_stress_sum = 0.0, volumetric_increment = 0.0;
    for (int a = 0; a < 3; ++a) {
        const double mid = 0.5 * (previous_stress_sum_[4 * a] + tally_.stress_sum[4 * a]);
        const double increment = 1.0 - stretch[a];  // compression positive
        work += mid * increment;
        mean_stress_sum += mid / 3.0;
        volumetric_increment += increment;
    }
    // Shear: the affine motion L_ab l_b dt of a contact's branch works against f_a, so the
    // entry S_ab = sum f_a l_b (row a, column b) pairs with L_ab; compression positive,
    // dW = -S_ab L_ab dt. It is deviatoric (trace free) and goes to W_distortional.
    if (velocity_gradient_.has_shear()) {
        constexpr int entry[3] = {1, 2, 5};  // xy, xz, yz in the row-major 3x3 sum
        for (int k = 0; k < 3; ++k) {
            const double mid =
                0.5 * (previous_stress_sum_[entry[k]] + tally_.stress_sum[entry[k]]);
            work -= mid * velocity_gradient_.shear[k] * settings_.time_step;
        }
    }
    ledger_.W_boundary += work;
    work_split_.W_volumetric += mean_stress_sum * volumetric_increment;   // eq 7, eq 14
    work_split_.W_distortional += work - mean_stress_sum * volumetric_increment;  // eq 6, 13
    previous_stress_sum_ = tally_.stress_sum;
}

void Simulation::set_cell_loading(const boundary::CellLoading& loading) {
    for (int a = 0; a < 3; ++a) {
        const auto& axis = loading.axes[a];
        if (axis.mode == boundary::AxisControl::fixed) continue;
        if (!box_ || !box_->periodic[a])
            throw InputError(fmt::format(
                "axis {} of the cell is loaded but the sample has no periodic box along it",
                "xyz"[a]));
        if (axis.mode == boundary::AxisControl::stress && !(axis.target_stress > 0.0))
            throw InputError(fmt::format(
                "target stress along {} must be positive (compression), found {} Pa", "xyz"[a],
                axis.target_stress));
    }
    for (int k = 0; k < 3; ++k) {
        const boundary::ShearPlane& plane = boundary::shear_planes[k];
        if (loading.shear_rate[k] == 0.0) continue;
        if (!box_ || !box_->periodic[plane.first_axis] || !box_->periodic[plane.second_axis])
            throw InputError(fmt::format(
                "shear {} of the cell needs a periodic box along both {} and {}", plane.name,
                "xyz"[plane.first_axis], "xyz"[plane.second_axis]));
    }
    if (!(loading.servo_relaxation > 0.0 && loading.servo_relaxation <= 1.0))
        throw InputError(fmt::format("servo relaxation must be in (0, 1], found {}",
                                     loading.servo_relaxation));
    if (!(loading.max_strain_rate > 0.0))
        throw InputError(fmt::format("maximum strain rate must be positive, found {} 1/s",
                                     loading.max_strain_rate));
    cell_loading_ = loading;
    velocity_gradient_ = {};
    // The cell work needs the stress of the step before the first deformed one.
    if (!tally_has_stress_) {
        compute_forces(0.0, true);
        finish_observation();
    }
    previous_stress_sum_ = tally_.stress_sum;
}

std::optional<Simulation::GrowthResponse> Simulation::growth_response() const {
    const auto volume = geometry().volume();
    if (!tally_has_stress_ || !volume) return std::nullopt;
    const auto& s = tally_.stress_sum;
    if (particles_.discs)  // the plane's mean stress (analysis/stress_invariants.hpp)
        return GrowthResponse{(s[0] + s[4]) / (2.0 * *volume),
                              tally_.growth_stiffness_sum / (2.0 * *volume)};
    return GrowthResponse{(s[0] + s[4] + s[8]) / (3.0 * *volume),
                          tally_.growth_stiffness_sum / (3.0 * *volume)};
}

void Simulation::set_cell_axis_strain_rate(int axis, double rate) {
    boundary::AxisLoading& a = cell_loading_.axes.at(axis);
    if (a.mode != boundary::AxisControl::strain_rate)
        throw InputError(fmt::format("axis {} of the cell is not strain-rate controlled", "xyz"[axis]));
    a.strain_rate = rate;
}

void Simulation::finish_observation() {
    Observation o;
    const std::size_t n = particles_.size();
    o.contacts = tally_.contacts;
    o.coordination = n ? 2.0 * tally_.contacts / n : 0.0;
    // Thornton (2000): Zm = (2 C - N1) / (N - N0 - N1).
    std::size_t n0 = 0, n1 = 0;
    for (std::uint8_t c : contact_count_) {
        n0 += c == 0;
        n1 += c == 1;
    }
    const double mechanical_particles = double(n) - n0 - n1;
    o.mechanical_coordination =
        mechanical_particles > 0 ? (2.0 * tally_.contacts - n1) / mechanical_particles : 0.0;
    o.sliding_fraction = tally_.contacts ? double(tally_.sliding) / tally_.contacts : 0.0;
    o.mean_normal_force = tally_.contacts ? tally_.normal_force_sum / tally_.contacts : 0.0;
    double unbalanced = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        if (i < contact_count_.size() && contact_count_[i] >= 2)
            o.kinetic_energy_mechanical +=
                0.5 * (particles_.mass(i) * norm2(particles_.velocity[i]) +
                       particles_.inertia(i) * norm2(particles_.angular_velocity[i]));
        Vec3 f = particles_.force[i];  // contacts, walls, gravity and body damping
        if (dissipative_.local.enabled()) f -= dissipative_.local.force[i];
        if (dissipative_.viscous.enabled()) f -= dissipative_.viscous.force[i];
        unbalanced += norm(f);
    }
    o.unbalanced_force_ratio = o.mean_normal_force > 0.0
                                   ? unbalanced / double(n) / o.mean_normal_force
                                   : std::numeric_limits<double>::infinity();
    o.strain = strain_;
    const SampleGeometry g = geometry();
    if (!cell_loading_.deforms())
        for (int a = 0; a < 3; ++a)  // natural strain from the boundaries' extent
            if (g.extent[a] && initial_geometry_.extent[a])
                o.strain.normal[a] = std::log(*initial_geometry_.extent[a] / *g.extent[a]);
    o.planar = particles_.discs;
    if (const auto volume = g.volume()) {
        o.has_stress = true;
        o.volume = *volume;
        for (int k = 0; k < 9; ++k) o.stress[k] = tally_.stress_sum[k] / *volume;
        o.void_ratio = *volume / particles_.solid_volume() - 1.0;
    }
    observation_ = o;
}

void Simulation::check_health() const {
    const double kinetic = ledger_.kinetic();
    if (!std::isfinite(kinetic) || !std::isfinite(ledger_.E_strain_n))
        throw NumericalError(fmt::format(
            "non-finite energy at step {} (t = {:.6g} s): kinetic {} J, normal strain {} J; "
            "the time step {:.4g} s is probably too large",
            step_count_, time_, kinetic, ledger_.E_strain_n, settings_.time_step));
    if (tally_.worst_overlap_ratio > settings_.failure_overlap_ratio) {
        const auto& p = particles_;
        const std::string partner = tally_.worst_is_wall
                                        ? fmt::format("wall '{}'", wall_name(tally_.worst_second))
                                        : fmt::format("particle {}", p.id[tally_.worst_second]);
        throw NumericalError(fmt::format(
            "overlap of {:.3g} x the radius between particle {} and {} at step {} "
            "(t = {:.6g} s), above the failure threshold {:.3g}; the time step {:.4g} s is too "
            "large or the loading too fast",
            tally_.worst_overlap_ratio, p.id[tally_.worst_first], partner, step_count_, time_,
            settings_.failure_overlap_ratio, settings_.time_step));
    }
}

// Walls are numbered planes first, then cylinders, then meshes (the tally's wall numbers).
const std::string& Simulation::wall_name(std::uint32_t wall_number) const {
    std::size_t w = wall_number;
    if (w < planes_.size()) return planes_.walls[w].name;
    w -= planes_.size();
    if (w < cylinders_.size()) return cylinders_.walls[w].name;
    return meshes_.walls[w - cylinders_.size()].name;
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
