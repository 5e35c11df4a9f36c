// Saving and restoring a Simulation's dynamic state (see Simulation::save_state). The file
// is a header (format, build, the sizes of the stored records, the particle count, the law
// and the walls and materials by name) then every field, in the order transfer_state() lists
// them, as a checked record (core/checked_record.hpp: length and CRC-32C in a trailer).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "grainlab/core/checked_record.hpp"
#include "grainlab/engine/observation_fields.hpp"
#include "grainlab/engine/simulation.hpp"
#include "grainlab/engine/state_archive.hpp"
#include "grainlab/neighbor/contact_list_checks.hpp"

namespace grainlab::engine {
namespace {

// 4: the cell's tilt and shear rates; 5: the pair list in rows of packed partners, the
// contact history in per-chunk pools, the reference positions as float offsets, no stored
// moments of inertia; 6: 16-bit history slots into per-block pools, the reference positions
// as 21-bit fixed-point offsets, the dashpot sums in single precision with their power, no
// stored masses, byte contact numbers; 7: the materials by name; 8: the dimension; 9: the
// ellipses' second semi-axes and orientations; 10: removed mesh walls; 11: the walls' dashpot
// gains (the servo's next update reads them).
constexpr char format_tag[] = "grainlab-state-11";

// What must agree between the writing and the reading build for raw records to be read.
std::string layout_signature() {
    return fmt::format("{} Vec3:{} history:{} ledger:{} tally:{} observation:{} loading:{}",
                       GRAINLAB_VERSION, sizeof(Vec3), sizeof(contact::ContactHistory),
                       sizeof(energy::EnergyLedger), sizeof(ContactTally), sizeof(Observation),
                       sizeof(boundary::CellLoading));
}

template <class Io>
void transfer_particles(Io& io, ParticleStore& p) {
    io(p.id);
    io(p.material);
    io(p.radius);
    io(p.material_density);
    io(p.position);
    io(p.velocity);
    io(p.angular_velocity);
    io(p.force);
    io(p.torque);
    io(p.semi_minor);  // 2D ellipses: empty otherwise
    io(p.orientation);
}

template <class Io>
void transfer_names(Io& io, std::vector<std::string>& names) {
    std::uint64_t count = names.size();
    io(count);
    if constexpr (Io::reading) {
        if (count > (1u << 16)) io.fail("a list of implausible length");
        names.resize(count);
    }
    for (auto& name : names) io(name);
}

// The header: the format, the layout, and what the restoring simulation must match.
template <class Io>
void transfer_header(Io& io, std::uint64_t& particles, std::uint32_t& law,
                     std::uint32_t& dimension, std::vector<std::string>& wall_names,
                     std::vector<std::string>& material_names) {
    std::string tag = format_tag, layout = layout_signature();
    io(tag);
    if (tag != format_tag) {
        if constexpr (Io::reading) io.fail(fmt::format("it starts with '{}'", tag.substr(0, 40)));
    }
    io(layout);
    if constexpr (Io::reading)
        if (layout != layout_signature())
            io.fail(
                fmt::format("it was written by '{}', this is '{}'", layout, layout_signature()));
    io(particles);
    io(law);
    io(dimension);
    transfer_names(io, wall_names);
    transfer_names(io, material_names);
}

// The state's material numbers in the scenario's, matched by name (a state of "quartz"
// stays quartz whatever order the scenario lists its materials in); each particle keeps the
// density it was saved with, so that the continuation is the saved motion.
void match_materials(const StateReader& io, ParticleStore& p, const std::vector<std::string>& saved,
                     const std::vector<std::string>& scenario) {
    std::vector<std::uint16_t> to(saved.size());
    for (std::size_t k = 0; k < saved.size(); ++k) {
        const auto found = std::find(scenario.begin(), scenario.end(), saved[k]);
        if (found == scenario.end())
            io.fail(fmt::format("its material '{}' is not among the scenario's [{}]", saved[k],
                                fmt::join(scenario, ", ")));
        to[k] = static_cast<std::uint16_t>(found - scenario.begin());
    }
    for (std::uint16_t m : p.material)
        if (m >= saved.size())
            io.fail(fmt::format("a particle has material {}, the state names {}", m, saved.size()));
    bool same = true;
    for (std::size_t k = 0; k < to.size(); ++k) same = same && to[k] == k;
    if (same) return;  // the scenario lists them as the state did
    // As ParticleStore::add_sphere keeps them: by material number, NaN where none is used.
    std::vector<double> density;
    for (std::size_t k = 0; k < saved.size() && k < p.material_density.size(); ++k) {
        if (to[k] >= density.size())
            density.resize(to[k] + 1, std::numeric_limits<double>::quiet_NaN());
        density[to[k]] = p.material_density[k];
    }
    for (std::uint16_t& m : p.material) m = to[m];
    p.material_density = std::move(density);
}

std::vector<std::string> names_of(const std::vector<contact::Material>& materials) {
    std::vector<std::string> names;
    for (const auto& m : materials) names.push_back(m.name);
    return names;
}

// Records with padding between their members are written member by member, so that a file
// holds no indeterminate bytes and the same state always gives the same file.
template <class Io>
void transfer(Io& io, boundary::WallServo& s) {
    io(s.active);
    io(s.target_stress);
    io(s.relaxation);
    io(s.max_speed);
    io(s.whole_wall_area);
    io(s.sample_face_area);
}

template <class Io>
void transfer(Io& io, std::optional<double>& value) {
    bool has = value.has_value();
    double v = value.value_or(0.0);
    io(has);
    io(v);
    if constexpr (Io::reading) value = has ? std::optional<double>(v) : std::nullopt;
}

template <class Io>
void transfer(Io& io, SampleGeometry& g) {
    for (auto& e : g.extent) transfer(io, e);
    transfer(io, g.cylinder_radius);
}

template <class Io>
void transfer(Io& io, boundary::CellLoading& c) {
    for (auto& a : c.axes) {
        io(a.mode);
        io(a.strain_rate);
        io(a.target_stress);
    }
    io(c.shear_rate);
    io(c.shear_servo);
    io(c.target_shear_stress);
    io(c.servo_relaxation);
    io(c.max_strain_rate);
}

template <class Io>
void transfer(Io& io, ContactTally& t) {
    io(t.strain_normal);
    io(t.strain_tangential);
    io(t.friction_step);
    io(t.stiffness_work);
    io(t.dashpot_power);
    io(t.worst_overlap_ratio);
    io(t.worst_first);
    io(t.worst_second);
    io(t.worst_is_wall);
    io(t.stress_sum);
    io(t.axis_stiffness_sum);
    io(t.growth_stiffness_sum);
    io(t.contacts);
    io(t.sliding);
    io(t.normal_force_sum);
}

template <class Io>
void transfer(Io& io, Observation& o) {
    visit_observation_fields(io, o);
}

template <class Io>
void transfer_wall(Io& io, boundary::PlaneWall& w) {
    io(w.point);
    io(w.normal);
    io(w.velocity);
    transfer(io, w.servo);
}

template <class Io>
void transfer_wall(Io& io, boundary::CylinderWall& w) {
    io(w.axis_point);
    io(w.radius);
    io(w.radial_velocity);
    transfer(io, w.servo);
}

template <class Io>
void transfer_wall(Io& io, boundary::MeshWall& w) {
    Vec3 offset = w.reference_point();
    io(offset);
    if constexpr (Io::reading) w.place_at(offset);
    io(w.velocity);
    transfer(io, w.servo);
    io(w.servo_axis);
    io(w.removed);
}

template <class Io, class Wall>
void transfer_walls(Io& io, WallSet<Wall>& set) {
    for (auto& w : set.walls) transfer_wall(io, w);
    io(set.contacts.particle);
    io(set.contacts.wall);
    io(set.contacts.feature);
    io(set.contacts.history);
    io(set.force);
    io(set.previous_force);
    io(set.dashpot);
    io(set.previous_dashpot);
    io(set.stiffness);
    io(set.damping);
    io(set.contact_count);
    io(set.contact_area);
    io(set.displacement);
    io(set.reference);
    io(set.idle_travel);
    io(set.idle_reach);
}

// What a restored wall set must hold for the step to index it: per-wall sums of one length
// (none before the first evaluation), candidates of existing particles, walls and features.
template <class Wall, class FeaturesOf>
std::optional<std::string> wall_set_inconsistency(const WallSet<Wall>& set,
                                                  std::size_t particles, FeaturesOf&& features_of) {
    const std::size_t n = set.size();
    const auto fits = [n](std::size_t size) { return size == 0 || size == n; };
    if (!fits(set.force.size()) || !fits(set.dashpot.size()) || !fits(set.stiffness.size()) ||
        !fits(set.damping.size()) || !fits(set.contact_count.size()) || !fits(set.contact_area.size()) ||
        !fits(set.displacement.size()) || !fits(set.reference.size()) ||
        !fits(set.idle_travel.size()) || set.idle_reach.size() != set.idle_travel.size() ||
        set.previous_force.size() != set.force.size() ||
        set.previous_dashpot.size() != set.dashpot.size())
        return fmt::format("per-wall sums that do not match its {} walls", n);
    return neighbor::wall_list_inconsistency(set.contacts, particles, n, features_of);
}

bool finite(const Vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

template <class Io>
void transfer_forces(Io& io, ForceTorque& f) {
    io(f.force);
    io(f.torque);
}

}  // namespace

template <class Io>
void Simulation::transfer_state(Io& io) {
    std::uint64_t particles = particles_.size();
    auto law = static_cast<std::uint32_t>(law_);
    std::vector<std::string> names;
    for (const auto& w : planes_.walls) names.push_back("plane " + w.name);
    for (const auto& w : cylinders_.walls) names.push_back("cylinder " + w.name);
    for (const auto& w : meshes_.walls) names.push_back("mesh " + w.name);
    const std::vector<std::string> own_names = names;
    std::vector<std::string> materials = names_of(materials_);
    auto dimension = static_cast<std::uint32_t>(this->dimension());
    transfer_header(io, particles, law, dimension, names, materials);
    if constexpr (Io::reading) {
        if (law != static_cast<std::uint32_t>(law_))
            io.fail("it was saved with another contact law");
        if (dimension != static_cast<std::uint32_t>(this->dimension()))
            io.fail(fmt::format("it is of a {}D sample, the scenario's is {}D", dimension,
                                this->dimension()));
        if (names != own_names)
            io.fail(fmt::format("its walls are [{}], the scenario's [{}]", fmt::join(names, ", "),
                                fmt::join(own_names, ", ")));
    }
    transfer_particles(io, particles_);
    if constexpr (Io::reading) {
        if (particles_.size() != particles) io.fail("its particle arrays disagree with its header");
        match_materials(io, particles_, materials, names_of(materials_));
    }
    io(settings_.time_step);
    // The body forces the saved forces were evaluated with (a stage may set its own).
    io(settings_.damping.local_coefficient);
    io(settings_.damping.viscous_rate);
    io(settings_.gravity);
    bool has_box = box_.has_value();
    io(has_box);
    if constexpr (Io::reading)
        if (has_box != box_.has_value())
            io.fail(has_box ? "it has a periodic box, the scenario none"
                            : "it has no periodic box, the scenario has one");
    if (box_) {
        io(box_->origin);
        io(box_->length);
        io(box_->periodic);
        io(box_->tilt);
    }
    transfer_walls(io, planes_);
    transfer_walls(io, cylinders_);
    transfer_walls(io, meshes_);
    transfer(io, initial_geometry_);
    search_.transfer_state(io);
    settings_.skin = search_.skin();
    io(pairs_.row_start);
    io(pairs_.partner);
    io(pairs_.history_slot);
    std::uint64_t pools = pairs_.history_pools.size();
    io(pools);
    if constexpr (Io::reading) {
        // A pool is at least its slot count and its free-list head.
        io.check_count(pools, sizeof(std::uint64_t) + sizeof(neighbor::HistoryPool::Slot),
                       "a list of history pools");
        pairs_.history_pools.assign(pools, {});
    }
    for (neighbor::HistoryPool& pool : pairs_.history_pools) pool.transfer_state(io);
    io(pairs_.tracking_friction);
    io(pairs_.friction_total);
    io(pairs_.chunks.colours);  // the chunks fix the order of the force sums
    io(pairs_.chunks.first_body);
    io(pairs_.chunks.block_pairs);  // the blocks, which pool holds each slot
    io(pairs_.chunks.first_block);
    if constexpr (Io::reading)
        if (pairs_.chunks.blocks() != pairs_.history_pools.size() ||
            pairs_.chunks.block_pairs < 1 ||
            pairs_.chunks.block_pairs > neighbor::PairChunks::max_block_pairs)
            io.fail("its history blocks do not match its pools");
    io(ledger_);
    transfer(io, tally_);
    transfer(io, observation_);
    io(contact_count_);
    transfer_forces(io, dissipative_.local);
    transfer_forces(io, dissipative_.viscous);
    io(dissipative_.dashpot.force);
    io(dissipative_.dashpot.torque);
    io(dissipative_.dashpot.power);
    io(dissipative_.dashpot.kicks_since_forces);
    transfer(io, cell_loading_);
    io(velocity_gradient_);
    io(previous_stress_sum_);
    io(tally_has_stress_);
    io(stress_every_step_);
    io(strain_);
    io(work_split_);
    growth_.transfer_state(io);
    io(growth_force_);
    io(step_count_);
    io(time_);
}

void Simulation::save_state(std::ostream& out) const {
    share_contact_histories();  // a state holds every chunk's histories
    share_dynamics();        // and every particle's forces and velocities
    std::ostringstream content;
    StateWriter writer(content);
    // The writer only reads the fields; transfer_state is shared with the reader.
    const_cast<Simulation*>(this)->transfer_state(writer);
    write_checked_record(out, content.str());
}

void Simulation::restore_state(std::istream& in, const std::string& source) {
    CheckedRecordInput content(in, source, "state");
    StateReader reader(content.stream(), source, content.size());
    transfer_state(reader);
    histories_shared_ = dynamics_shared_ = motion_shared_ = true;  // every rank read all
    wall_histories_split_ = false;
    split_pair_loop();                            // the restored list's chunks
    check_restored_state(reader);
    set_materials(materials_);  // the law tables and dashpot flag, from this scenario
}

// A checksum proves the file is the one written, not that a grainlab wrote it: the values
// the step indexes with, divides by or sizes its grid from are checked here, so that a
// forged state is refused (InputError) instead of read out of bounds. A state that passes may
// still be nonsense physically; the step's own checks diagnose that (NumericalError).
void Simulation::check_restored_state(const StateReader& io) const {
    const ParticleStore& p = particles_;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (!(p.radius[i] > 0.0 && std::isfinite(p.radius[i])) || !finite(p.position[i]))
            io.fail(fmt::format("particle {} has radius {} m at ({}, {}, {}) m", p.id[i],
                                p.radius[i], p.position[i].x, p.position[i].y, p.position[i].z));
    if (p.ellipses() && (p.semi_minor.size() != p.size() || p.orientation.size() != p.size()))
        io.fail("its ellipses' axes do not cover its particles");
    for (std::size_t i = 0; i < p.semi_minor.size(); ++i)
        if (!(p.semi_minor[i] > 0.0 && p.semi_minor[i] <= p.radius[i] &&
              std::isfinite(p.orientation[i])))
            io.fail(fmt::format("particle {} has semi-axes {} and {} m at {} rad", p.id[i],
                                p.radius[i], p.semi_minor[i], p.orientation[i]));
    std::vector<ParticleId> ids = p.id;
    std::sort(ids.begin(), ids.end());
    if (std::adjacent_find(ids.begin(), ids.end()) != ids.end() ||
        (!ids.empty() && ids.back() >= neighbor::max_listed_particles))
        io.fail("its particle ids repeat or exceed the largest sample");
    if (!growth_.covers(p)) io.fail("its radius growth does not cover its particles");
    if (!(settings_.time_step > 0.0 && std::isfinite(settings_.time_step)))
        io.fail(fmt::format("its time step is {} s", settings_.time_step));
    if (!(settings_.skin >= 0.0 && std::isfinite(settings_.skin)))
        io.fail(fmt::format("its neighbour skin is {} m", settings_.skin));
    if (box_ && (!finite(box_->origin) || !finite(box_->tilt) || !(box_->length.x > 0.0) ||
                 !(box_->length.y > 0.0) || !(box_->length.z > 0.0) || !finite(box_->length)))
        io.fail("its periodic box has a side that is not a positive length");
    // The cell keeps its tilts within half an edge (PeriodicBox::reduce_tilt), and every
    // particle within the skin of the cell along a periodic axis (wrapped at each list
    // build): anything further is not a state grainlab wrote, and its images would not be
    // the neighbouring ones the lists code.
    if (box_) {
        const Vec3 t = box_->tilt, l = box_->length;
        const double half = 0.5 * (1.0 + 1e-12);
        if (std::abs(t.x) > half * l.x || std::abs(t.y) > half * l.x || std::abs(t.z) > half * l.y)
            io.fail(fmt::format("its periodic cell's tilt ({}, {}, {}) m exceeds half an edge",
                                t.x, t.y, t.z));
        for (std::size_t i = 0; i < p.size(); ++i) {
            const Vec3 f = box_->fractional(p.position[i] - box_->origin);
            for (int a = 0; a < 3; ++a)
                if (box_->periodic[a] && !(f[a] >= -1.0 && f[a] <= 2.0))
                    io.fail(fmt::format("particle {} lies {} cell lengths along {} from its "
                                        "periodic cell", p.id[i], f[a], "xyz"[a]));
        }
    }
    // The body forces the first kicks book (damping, dashpot sums): none, or one per particle.
    auto per_particle = [&](std::size_t forces, std::size_t torques) {
        return forces == torques && (forces == 0 || forces == p.size());
    };
    if (!per_particle(dissipative_.local.force.size(), dissipative_.local.torque.size()) ||
        !per_particle(dissipative_.viscous.force.size(), dissipative_.viscous.torque.size()) ||
        !per_particle(dissipative_.dashpot.force.size(), dissipative_.dashpot.torque.size()))
        io.fail(fmt::format("its damping and dashpot forces do not match its {} particles",
                            p.size()));
    const auto one_feature = [](std::size_t) { return std::size_t{1}; };
    std::optional<std::string> wrong = neighbor::pair_list_inconsistency(pairs_, p.size(), box_.has_value());
    if (!wrong) wrong = wall_set_inconsistency(planes_, p.size(), one_feature);
    if (!wrong) wrong = wall_set_inconsistency(cylinders_, p.size(), one_feature);
    if (!wrong)
        wrong = wall_set_inconsistency(meshes_, p.size(), [this](std::size_t w) {
            return meshes_.walls[w].feature_count();
        });
    if (wrong) io.fail(fmt::format("its contact lists are inconsistent: {}", *wrong));
}

ParticleStore Simulation::particles_of_state(std::istream& in, const std::string& source,
                                             const std::vector<contact::Material>& materials) {
    CheckedRecordInput content(in, source, "state");
    StateReader reader(content.stream(), source, content.size());
    std::uint64_t particles = 0;
    std::uint32_t law = 0, dimension = 3;
    std::vector<std::string> walls, saved;
    transfer_header(reader, particles, law, dimension, walls, saved);
    ParticleStore p;
    transfer_particles(reader, p);
    match_materials(reader, p, saved, names_of(materials));
    return p;
}

}  // namespace grainlab::engine
