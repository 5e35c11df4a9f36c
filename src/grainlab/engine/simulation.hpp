#pragma once
// A DEM simulation: particles, contacts, boundaries, integrator and energy ledger, advanced
// in a fixed step order:
//   1. half kick with the forces of the previous step (gravity and damping work booked)
//   2. drift of particles and walls; radius growth when set (engine/radius_growth.hpp)
//   3. neighbour-list rebuild when the skin criterion says so
//   4. forces: gravity, particle pairs, walls (contact energy and wall work booked), then
//      body damping from those forces and the drift velocities
//   5. half kick with the new forces; kinetic energy
//   6. health check (finite values, overlap below the failure threshold)
#include <array>
#include <cstdint>
#include <istream>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "grainlab/boundary/cell_loading.hpp"
#include "grainlab/boundary/periodic_box.hpp"
#include "grainlab/boundary/strain_measures.hpp"
#include "grainlab/boundary/velocity_gradient.hpp"
#include "grainlab/boundary/cylinder_wall.hpp"
#include "grainlab/boundary/mesh_wall.hpp"
#include "grainlab/boundary/plane_wall.hpp"
#include "grainlab/contact/contact_model.hpp"
#include "grainlab/core/particles.hpp"
#include "grainlab/energy/energy_ledger.hpp"
#include "grainlab/energy/work_split.hpp"
#include "grainlab/engine/chunk_share.hpp"
#include "grainlab/engine/chunk_sweep.hpp"
#include "grainlab/engine/contact_tally.hpp"
#include "grainlab/engine/damping.hpp"
#include "grainlab/engine/dissipative_forces.hpp"
#include "grainlab/engine/kick_pieces.hpp"
#include "grainlab/engine/radius_growth.hpp"
#include "grainlab/engine/rank_exchange.hpp"
#include "grainlab/engine/sample_geometry.hpp"
#include "grainlab/engine/wall_reading.hpp"
#include "grainlab/engine/wall_set.hpp"
#include "grainlab/neighbor/neighbor_search.hpp"

namespace grainlab::engine {

class StateReader;  // state_archive.hpp

struct SimulationSettings {
    double time_step = 0.0;  // s; must be set
    double skin = 0.0;       // m; 0 picks 0.1 x the mean diameter
    Vec3 gravity;
    DampingSettings damping;
    // The tangential spring's form (contact/tangential_spring.hpp): incremental or total.
    contact::TangentialForm tangential_form = contact::TangentialForm::incremental;
    double failure_overlap_ratio = 0.5;  // overlap / smaller radius that counts as a blow-up
    // Listed pairs per history block (neighbor/pair_chunks.hpp): any value gives the same
    // results; the default, the most a 16-bit slot indexes, the fewest pools. Tests lower it
    // to run many blocks on a small sample.
    std::uint32_t history_block_pairs = neighbor::PairChunks::max_block_pairs;
    // 3, or 2: discs of unit thickness moving in the x-y plane (core/particles.hpp), which
    // the engine keeps there exactly (forces, torques and motion stay in the plane).
    int dimension = 3;
    // [simulation] contact_onset = "balanced": the normal force of a contact in the step
    // where it starts or ends is set so that its work equals the strain energy it stores or
    // gives back (contact_onset.hpp); "law" (false) applies the law's force as it is.
    bool onset_forces = false;
};

// Micro and macro quantities of an observed step.
struct Observation {
    std::size_t contacts = 0;           // particle-particle contacts
    double coordination = 0.0;          // Z = 2 Nc / Np
    double mechanical_coordination = 0.0;  // Zm (Thornton 2000)
    double sliding_fraction = 0.0;
    // Static equilibrium: the mean resultant of the non-damping forces on a particle over
    // the mean normal contact force (infinite without contacts).
    double mean_normal_force = 0.0;   // N, particle pairs
    double unbalanced_force_ratio = 0.0;
    // Kinetic energy of the particles with two or more particle contacts (the mechanically
    // active ones, as for Zm): rattlers caged in the pores, which no local damping slows,
    // do not keep a sample from equilibrium.
    double kinetic_energy_mechanical = 0.0;  // J
    bool has_stress = false;            // the boundaries define a volume
    bool planar = false;                // 2D: the stress invariants are the plane's
    double volume = 0.0;                // m3
    std::array<double, 9> stress{};     // Love-Weber, compression positive, Pa
    double void_ratio = 0.0;
    boundary::StrainMeasures strain;    // from the boundary motion since the start
};

class Simulation {
public:
    Simulation(ParticleStore particles, std::vector<contact::Material> materials,
               contact::LawKind law, SimulationSettings settings,
               std::optional<boundary::PeriodicBox> box = std::nullopt,
               std::vector<boundary::PlaneWall> walls = {},
               std::vector<boundary::CylinderWall> cylinders = {},
               std::vector<boundary::MeshWall> meshes = {});

    // Advances one step; when `observe` is set the step also gathers an Observation.
    void step(bool observe = false);

    // With the other ranks' velocities, forces and damping forces brought in first.
    const ParticleStore& particles() const {
        share_dynamics();
        return particles_;
    }
    ParticleStore& particles() {
        share_dynamics();
        return particles_;
    }
    // The particles' solid volume, from the radii every rank holds (nothing brought in).
    double solid_volume() const { return particles_.solid_volume(); }
    const energy::EnergyLedger& ledger() const { return ledger_; }
    const Observation& observation() const { return observation_; }
    const std::vector<boundary::PlaneWall>& walls() const { return planes_.walls; }
    std::vector<boundary::PlaneWall>& walls() { return planes_.walls; }
    const std::vector<boundary::CylinderWall>& cylinders() const { return cylinders_.walls; }
    std::vector<boundary::CylinderWall>& cylinders() { return cylinders_.walls; }
    const std::vector<boundary::MeshWall>& meshes() const { return meshes_.walls; }
    std::vector<boundary::MeshWall>& meshes() { return meshes_.walls; }
    // Force each plane wall exerts on the particles in the last step.
    std::vector<Vec3> wall_forces() const;
    // Every wall (planes, cylinders, meshes, in that order) as its servo sees it after the
    // last step: force, compressive stress over the servo's area, position, contacts.
    std::vector<WallReading> wall_readings() const;
    // The same into `out`, whose elements (and their names' storage) are reused: for a
    // reading every step without allocating (lab/boundary_smoothing.hpp).
    void wall_readings(std::vector<WallReading>& out) const;
    // Each with every contact's history, those of other ranks' particles included.
    const WallSet<boundary::PlaneWall>& plane_walls() const {
        share_contact_histories();
        return planes_;
    }
    const WallSet<boundary::CylinderWall>& cylinder_walls() const {
        share_contact_histories();
        return cylinders_;
    }
    // Mesh walls; contact_area holds each mesh's area in contact in the last step.
    const WallSet<boundary::MeshWall>& mesh_walls() const {
        share_contact_histories();
        return meshes_;
    }
    // In 2D the sample is a unit thickness (1 m) along z: its volume is its area times 1 m.
    SampleGeometry geometry() const {
        SampleGeometry g = sample_geometry(box_, planes_.walls, cylinders_.walls, meshes_.walls);
        if (particles_.discs) g.extent[2] = 1.0;
        return g;
    }
    int dimension() const { return particles_.discs ? 2 : 3; }
    // The periodic cell's volume, the stresses its servo holds are averaged over: in 2D its
    // area times the unit thickness, whatever the box's extent along z.
    double cell_volume() const {
        return particles_.discs ? box_->volume() / box_->length.z : box_->volume();
    }
    const std::optional<boundary::PeriodicBox>& box() const { return box_; }
    // Every pair's history, those of chunks other ranks sweep included (rank_exchange.hpp).
    const neighbor::PairContacts& pair_contacts() const {
        share_contact_histories();
        return pairs_;
    }
    // The contacts whose normal force the last step set at their onset (contact_onset.hpp):
    // the pairs' chunk by chunk, then the walls' (`change` zero where the law's force stayed);
    // none after a re-evaluation in place.
    const std::vector<std::vector<ContactOnset>>& pair_onsets() const {
        return chunk_sweep_.onsets;
    }
    const std::vector<ContactOnset>& wall_onsets() const { return wall_onsets_.items; }
    // Keeps (or stops keeping) each pair's frictional dissipation since its bodies touched,
    // `pair_contacts().friction_total`, from now on, starting at zero for every pair.
    void track_pair_friction(bool on);
    const neighbor::WallContacts& wall_contacts() const { return plane_walls().contacts; }
    const SimulationSettings& settings() const { return settings_; }
    const std::vector<contact::Material>& materials() const { return materials_; }
    contact::LawKind law() const { return law_; }
    // The law's per-material-pair tables, built when the materials are set (never per step:
    // the Hertz dashpot calibration alone is an integration per material pair).
    const contact::ContactModel& contact_model() const { return model_; }
    long long step_count() const { return step_count_; }
    double time() const { return time_; }
    std::size_t neighbor_builds() const { return search_.builds(); }
    std::size_t bytes() const;

    // Replaces the materials (e.g. the test friction after a preparation friction); the
    // contact history is kept and the new law parameters apply from the next step.
    void set_materials(std::vector<contact::Material> materials);

    // Checks the walls after their servos or materials were changed: unknown materials,
    // servo targets, and that every active servo has an area to load (InputError).
    void validate_walls() const;

    // Changes body damping from the next step on (e.g. none during shearing). The present
    // forces, which the next step's first half kick applies, are damped anew with the new
    // settings, so that a stage without damping books none.
    void set_damping(const DampingSettings& damping);
    // Changes gravity from the next step on; the present forces get the new weight (their
    // body damping evaluated anew), so that the kicks book the work of the gravity that acts.
    void set_gravity(const Vec3& gravity);

    // Loads the periodic cell (strain-rate or stress control per axis, strain-rate control of
    // the shear components xy, xz, yz) from the next step.
    void set_cell_loading(const boundary::CellLoading& loading);
    const boundary::CellLoading& cell_loading() const { return cell_loading_; }
    // Changes the strain rate of a strain-rate-controlled axis of the cell's loading from the
    // next step (an automatic loading rate); the rest of the loading stays as it is.
    void set_cell_axis_strain_rate(int axis, double rate);
    const boundary::VelocityGradient& velocity_gradient() const { return velocity_gradient_; }
    // The gradient whose product with a branch at the end of the step is the branch's affine
    // velocity over the step (VelocityGradient::at_step_end): the one the contacts see.
    boundary::VelocityGradient contact_velocity_gradient() const {
        return velocity_gradient_.at_step_end(settings_.time_step);
    }
    const boundary::StrainMeasures& strain() const { return strain_; }
    const energy::WorkSplit& work_split() const { return work_split_; }

    // Re-evaluates forces without advancing (e.g. after an external change) and restarts
    // the ledger from the present state.
    void reset_ledger();

    // Radius growth (engine/radius_growth.hpp, docs/theory/sample-preparation.md): from the
    // next step every particle grows at the relative rate `rate` (1/s),
    // r <- min(r_target, r (1 + rate dt)), until it reaches its target radius
    // target_by_id[id] (indexed by particle id, which add_sphere numbers in insertion order,
    // since the storage order changes at list builds; none below the present radius:
    // growing keeps the time step stable, shrinking would not); mass and inertia
    // follow at constant density. The energy growth puts in is booked in W_growth. Forces
    // are re-evaluated at the present state first (the growth work needs them; any slip
    // this causes is booked as friction). Throws InputError.
    void set_growth(std::span<const double> target_by_id, double rate);
    // Every particle grows to `factor` (>= 1) times its present radius (e.g. 2 after an
    // insertion at half size).
    void set_growth_factor(double factor, double rate);
    void stop_growth() { growth_.stop(); }
    // The relative growth rate (1/s, any sign) from the next step on, for a servo on the
    // growth: radii shrink at a negative rate, never below their size at set_growth.
    void set_growth_rate(double rate) { growth_.set_rate(rate); }
    // Some particle is still below its target radius.
    bool growing() const { return growth_.growing(); }
    const RadiusGrowth& growth() const { return growth_; }

    // Sums the Love-Weber stress in every step, not only in observed ones (a servo that
    // reads the stress each step: lab/growth_stage.hpp).
    void track_stress(bool on) { stress_every_step_ = on; }
    // The mean stress of the last step's contacts (Love-Weber, compression positive, Pa) and
    // its change per unit relative growth of every radius at fixed centres (Pa), when that
    // step summed the stress and the boundaries define a volume.
    struct GrowthResponse {
        double mean_stress = 0.0;
        double stiffness = 0.0;
    };
    std::optional<GrowthResponse> growth_response() const;

    // Removes the particles with these ids, with their pair and wall contacts and history
    // (engine/particle_removal.hpp). The kinetic energy of the removed particles and the
    // strain energy (normal and tangential) of their contacts are booked in E_removed, so
    // the balance stays closed across the removal; the lists are rebuilt and the forces
    // re-evaluated at the present state (any slip this causes is booked as friction).
    // Throws InputError for an unknown or repeated id. Choosing ids: prep/particle_selection.hpp.
    void remove_particles(std::span<const ParticleId> ids);
    // Takes mesh wall k away (the hopper's plug, paper 003): it touches nothing from now on,
    // and the strain energy of its contacts leaves with it (EnergyLedger::E_removed).
    void remove_mesh_wall(std::size_t k);
    // Puts in mesh wall k, absent until now ([[meshes]] present = false: the 1-D compression's
    // plate, after the rain). Throws InputError if it cuts a particle.
    void add_mesh_wall(std::size_t k);

    // The whole dynamic state (engine/simulation_state.cpp): particles with their last
    // forces, contact lists with their history in list order, walls' positions, velocities
    // and servos, the cell and its loading, ledger, strains and step count, so that a
    // restored simulation continues bit for bit as this one would.
    void save_state(std::ostream& out) const;
    // Restores a state into a simulation built from the same boundaries (names and kinds)
    // and law; the materials stay this simulation's (the state's matched to them by name),
    // the damping and gravity are the state's (those of the stage it was saved in:
    // set_damping and set_gravity change them). Throws InputError naming `source` when the
    // state does not fit.
    void restore_state(std::istream& in, const std::string& source);
    // The particles of a saved state (to build the simulation it is restored into), their
    // materials numbered as in `materials` by name (InputError for a name it lacks).
    static ParticleStore particles_of_state(std::istream& in, const std::string& source,
                                            const std::vector<contact::Material>& materials);

private:
    template <class Io>
    void transfer_state(Io& io);
    // Refuses a restored state that could not be stepped (simulation_state.cpp).
    void check_restored_state(const StateReader& io) const;
    // `forces_started`: the first half kick of this step has already set every particle's
    // force, torque and dashpot sums to their starting values (AfterKick::drift_and_restart_forces).
    void compute_forces(double kinematic_step, bool observe, bool forces_started = false);
    void refresh_forces();
    // Replaces the body damping in the present forces by that of settings_.damping.
    void redamp_present_forces();
    void finish_observation();
    void book_cell_work();
    void rebuild_lists();
    void reference_new_extents();
    void update_wall_servos();

    void check_health() const;
    // Brings in the histories of the chunks other ranks own and of the wall contacts of their
    // particles, if a sweep changed them since.
    void share_contact_histories() const;
    // The wall contacts' alone, if the last wall sweep was split by ranks.
    void share_wall_histories() const;
    // Brings in the velocities, forces and damping forces of the particles other ranks kick,
    // if a step changed them since.
    void share_dynamics() const;
    void share_drifted_motion();
    bool walls_split(bool onsets) const;
    // The chunks this rank's wall sweep covers, its tallies made ready (wall_tallies_).
    WallChunks wall_chunks(bool split);
    bool lists_outdated(double wall_move) const;
    void split_pair_loop();
    const std::string& wall_name(std::uint32_t wall_number) const;

    // Mutable for the other ranks' particles' dynamics (share_dynamics), as pairs_ below.
    mutable ParticleStore particles_;
    std::vector<contact::Material> materials_;
    contact::LawKind law_;
    contact::ContactModel model_;
    SimulationSettings settings_;
    std::optional<boundary::PeriodicBox> box_;
    // Mutable for the histories of other ranks' particles' contacts, as pairs_ below.
    mutable WallSet<boundary::PlaneWall> planes_;
    mutable WallSet<boundary::CylinderWall> cylinders_;
    mutable WallSet<boundary::MeshWall> meshes_;
    SampleGeometry initial_geometry_;
    neighbor::NeighborSearch search_;
    // Mutable for the histories of chunks other ranks sweep, brought in when first read
    // (share_contact_histories): a cache of state every rank holds the same, not a change of it.
    mutable neighbor::PairContacts pairs_;
    energy::EnergyLedger ledger_;
    ContactTally tally_;
    ChunkSweep chunk_sweep_;  // order and scratch of the pair loop
    // The walls' tallies per chunk of the pair list (wall_set.hpp), summed after the pairs';
    // the one chunk of a list without pairs.
    std::vector<ContactTally> wall_tallies_;
    std::array<std::uint32_t, 2> whole_chunk_{};
    // The ranks' split of the pair loop (chunk_share.hpp; the whole loop on one rank), what
    // they exchange, and whether every rank has every chunk's histories since the last sweep.
    // Which particles each rank kicks (kick_pieces.hpp), and whether every rank has every
    // particle's velocities, forces and damping forces since the last kick or sweep.
    ChunkShare chunk_share_;
    KickPieces kick_pieces_;
    mutable RankExchange rank_exchange_;
    mutable bool histories_shared_ = true;
    // Whether each rank has only its own particles' wall contacts' histories current (a wall
    // sweep split by ranks since they were last shared; the same on every rank).
    mutable bool wall_histories_split_ = false;
    mutable bool dynamics_shared_ = true;
    // Whether every rank has every particle's position and velocity since the last drift (the
    // sweep alone reads the others': those beside its own chunks are shared then).
    mutable bool motion_shared_ = true;
    int reported_owners_ = 0;  // the ranks sharing the pair loop, as last said on stderr
    Observation observation_;
    std::vector<std::uint8_t> contact_count_;  // saturating at 255 (contact_forces.hpp)
    mutable DissipativeForces dissipative_;
    bool contact_dashpots_ = false;
    boundary::CellLoading cell_loading_;
    boundary::VelocityGradient velocity_gradient_;
    std::array<double, 9> previous_stress_sum_{};
    bool tally_has_stress_ = false;
    bool stress_every_step_ = false;
    boundary::StrainMeasures strain_;
    energy::WorkSplit work_split_;
    RadiusGrowth growth_;
    std::vector<double> growth_force_;  // dE_sn/dr per particle (storage order) while growing
    // Scratch of the onset forces (contact_onset.hpp): the radii's increments by storage index.
    std::vector<double> onset_last_increment_, onset_next_increment_;
    WallOnsets wall_onsets_;  // the wall contacts' (the pairs' are per chunk)
    long long step_count_ = 0;
    double time_ = 0.0;
};

}  // namespace grainlab::engine
