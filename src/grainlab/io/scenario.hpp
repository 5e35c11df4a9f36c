#pragma once
// A scenario: everything a run needs, typed, in SI units and validated. Produced by
// read_scenario() from a TOML file (see docs in examples/demo.toml and read_scenario()).
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "grainlab/analysis/steady_state.hpp"
#include "grainlab/boundary/cell_loading.hpp"
#include "grainlab/boundary/cylinder_wall.hpp"
#include "grainlab/boundary/mesh_wall.hpp"
#include "grainlab/prep/pluviation_apparatus.hpp"
#include "grainlab/boundary/periodic_box.hpp"
#include "grainlab/boundary/plane_wall.hpp"
#include "grainlab/contact/contact_model.hpp"
#include "grainlab/contact/material.hpp"
#include "grainlab/core/vec3.hpp"
#include "grainlab/engine/damping.hpp"
#include "grainlab/io/key_locations.hpp"
#include "grainlab/io/scenario_override.hpp"
#include "grainlab/prep/grading.hpp"

namespace grainlab::io {

struct SimulationSection {
    contact::LawKind law = contact::LawKind::hertz_mindlin;
    contact::TangentialForm tangential = contact::TangentialForm::incremental;
    std::optional<double> time_step;  // s; empty = "auto"
    double time_step_safety = 0.2;    // applied to the stability estimate when "auto"
    bool force_time_step = false;     // allow an explicit step above the estimate
    double skin = 0.0;                // m; 0 = engine default (0.1 x mean diameter)
    Vec3 gravity;
    std::uint64_t seed = 1;
    double failure_overlap_ratio = 0.5;
    engine::DampingSettings damping;
    // 3, or 2: discs of unit thickness in the x-y plane (core/particles.hpp); a 2D run has
    // the linear law, CSV samples with z = 0, gravity and walls in the plane, and generic
    // stages (the 2D protocols, gas and outputs are issue 21's next steps).
    int dimension = 3;
    bool balanced_onsets = false;  // contact_onset = "balanced" (engine::SimulationSettings)
};

// [box]: a region, periodic along the flagged axes. A face across a non-periodic axis is not
// a wall and holds nothing back: the box is then the region a gas is placed in, and walls
// bound the sample (docs/theory/boundaries.md).
struct BoxSection {
    Vec3 min, max;
    std::array<bool, 3> periodic{true, true, true};

    bool any_periodic() const { return periodic[0] || periodic[1] || periodic[2]; }
    // The first non-periodic axis along which `p` lies outside the box, or -1.
    int axis_outside(const Vec3& p) const {
        for (int a = 0; a < 3; ++a)
            if (!periodic[a] && (p[a] < min[a] || p[a] > max[a])) return a;
        return -1;
    }
    boundary::PeriodicBox periodic_box() const { return {min, max - min, periodic}; }
};

// [sample] csv = "...": particles read from a file.
struct CsvSample {
    std::filesystem::path path;  // resolved against the scenario's folder
    std::string path_as_written;
    bool allow_overlap = false;
    contact::MaterialIndex material = 0;  // for rows without a material column
};

// [sample.gas]: a random non-overlapping gas.
struct GasSample {
    std::size_t count = 0;
    // Or, for a grading: the void ratio of the full-size spheres in the gas region, from
    // which the count follows (lab/sample_builder.cpp, gas_count_for_void_ratio).
    std::optional<double> void_ratio;
    double radius_min = 0.0, radius_max = 0.0;  // uniform in [min, max]
    // Or diameters drawn from a grading by mass, placed in the box region, the cylinder
    // wall (when there is one) or the periodic cell.
    std::optional<prep::GradingSpec> grading;
    // Spheres are placed at this fraction of their size, to be grown later ([stages.grow]).
    double radius_factor = 1.0;
    Vec3 region_min, region_max;
    double speed = 0.0;  // every particle moves at this speed in a random direction
    contact::MaterialIndex material = 0;
    // 2D ellipses of these semi-axes (a >= b; radius_min = radius_max = a bounds them), at
    // orientations uniform in [0, pi) from the seed (prep/ellipse_rows.hpp).
    std::optional<double> semi_minor;
    // Placed in rows from the region's floor up (paper 003, section 4.1) rather than at random.
    bool rows = false;
};

// [stages.consolidate]: isotropic consolidation to a mean stress by the servo walls or the
// periodic cell, with a preparation friction, until static equilibrium; then the test
// friction and equilibrium again (paper 002). With target_void_ratio, the preparation
// friction is searched for (docs/theory/sample-preparation.md).
struct EquilibriumCriteria {
    double stress_tolerance = 0.01;    // |p - p0| / p0
    double isotropy_tolerance = 0.02;  // max |sigma_aa - p| / p over the axes
    double unbalanced_force_ratio = 0.01;
    double kinetic_ratio = 1e-3;  // E_kin of particles with >= 2 contacts / (E_strain_n + E_strain_t)
};

struct Consolidation {
    double pressure = 0.0;                   // p0, Pa
    std::optional<double> friction;          // mu_prep for the particles' materials
    EquilibriumCriteria criteria;
    std::optional<double> target_void_ratio;  // e0 at p0
    double void_ratio_tolerance = 0.005;
    std::array<double, 2> friction_range{0.0, 1.0};  // where mu_prep is searched
    int max_trials = 10;
    // The inertia number of the servo speeds given as "auto" (lab/automatic_speeds.hpp).
    double inertia_number = 1e-2;
};

// [sample] state = "...": the saved state of an earlier run's stage (sample-<stage>.state),
// continued bit for bit; the scenario must have the same boundaries and law.
struct StateSample {
    std::filesystem::path path;  // resolved against the scenario's folder
    std::string path_as_written;
};

// The laboratory test a stage runs (lab/protocols); `generic` runs the boundary controls
// the stage states (wall velocities and servos, cell loading) for its steps.
enum class Protocol {
    generic,
    consolidation,       // [stages.consolidate]
    isotropic,           // isotropic loading/unloading to given mean stresses
    drained_triaxial,    // lateral stress held, axial strain driven
    undrained_triaxial,  // constant volume, axial strain driven
    oedometer,           // no lateral strain, axial strain driven
    shear_probe,         // small deviatoric probe: G
    isotropic_probe,     // small isotropic load-unload: kappa
};

// [stages.loading] of a protocol stage (lab/axial_test.hpp, lab/isotropic_test.hpp). The
// axial direction is z; compression positive.
struct ProtocolLoading {
    double confining = 0.0;          // Pa, lateral stress held in a drained test
    double axial_strain_rate = 0.0;  // 1/s (> 0), natural strain rate along z
    // axial_strain_rate = "auto": the rate follows the mean stress so that the inertia number
    // I = rate d50 sqrt(rho / p') is this target (lab/axial_test_control.hpp), at most
    // max_strain_rate where given.
    std::optional<double> target_inertia_number;
    std::optional<double> max_strain_rate;
    bool extension = false;          // triaxial extension: stretched along z instead
    std::optional<double> max_platen_speed;  // m/s cap on the platen (paper 000: 1 mm/s)
    std::vector<double> pressures;   // isotropic: mean stresses reached in turn, Pa
    double probe_amplitude = 1e-4;   // shear_probe: axial strain; isotropic_probe: dp / p
    EquilibriumCriteria criteria;    // isotropic protocols: equilibrium at each pressure
};

// [stages.stop]: a protocol stage ends at the first criterion met, or after its steps.
struct StopCriteria {
    std::optional<double> axial_strain;  // |eps_a| reached since the stage start
    std::optional<double> peak_drop;     // q fallen by this fraction below its peak
    bool steady_state = false;           // stop once the end of the test is at steady state
    // The steady_* keys: the check behind that stop and behind the stage's phi_cs.
    analysis::SteadyStateCriteria steady_criteria;
};

// [stages.grow]: radii grow at a relative rate (papers 000 and 001: insertion at reduced
// size, then expansion), by a fixed `factor` of their size at the stage start, or, with a
// target, until the sample reaches a mean stress (a servo on the growth rate, paper 001's
// "radius expansion necessary to achieve the required mean stress") or a porosity, and is in
// static equilibrium there (lab/growth_stage.hpp).
struct Growth {
    enum class Target { factor, pressure, porosity };
    Target target = Target::factor;
    double factor = 1.0;    // >= 1, Target::factor
    double pressure = 0.0;  // Pa, Target::pressure
    double porosity = 0.0;  // Target::porosity (a void_ratio e is read as e / (1 + e))
    double rate = 0.0;      // 1/s: the rate, or with a target the largest |rate| of the servo
    // Target::pressure: the share of the stress error the servo's gain removes per step.
    double relaxation = 0.2;
    double porosity_tolerance = 0.005;
    // With a target: the particles' friction while they grow (paper 001's 0.05), the test
    // friction restored at the end of the stage.
    std::optional<double> friction;
    // With a target: the equilibrium the stage ends in. The stress tolerance applies to a
    // pressure target; the isotropy is checked only when given.
    EquilibriumCriteria criteria{.isotropy_tolerance = std::numeric_limits<double>::infinity()};
};

// [stages.remove]: a fraction of the particles removed at the stage start (paper 003's
// substitution of soluble grains), at random or the smallest first.
struct Removal {
    double fraction = 0.0;
    std::optional<std::size_t> count;  // instead of a fraction: this many particles
    bool smallest = false;
    std::uint64_t seed = 1;  // the scenario's seed plus the stage index
    // Instead of a fraction: the particles whose centres lie outside this box.
    std::optional<std::pair<Vec3, Vec3>> outside;
};

// [stages.work_equations] of an axial protocol: the constants of the work equations and the
// plastic dilatancy written to <stage>_work.csv (lab/work_equation_series.hpp). A constant
// not given is taken from the run: M from the stage's own critical state, G and kappa from
// earlier shear_probe and isotropic_probe stages.
struct WorkEquationSettings {
    std::optional<double> critical_state_ratio;  // M
    std::optional<double> shear_modulus;         // G, Pa
    std::optional<double> swelling_index;        // kappa
    long long smoothing_half_width = 5;          // rows each side of the moving average
};

struct Stage {
    std::string name;
    Protocol protocol = Protocol::generic;
    std::optional<long long> steps;  // exactly one of steps and duration is set
    std::optional<double> duration;  // s
    long long output_interval = 100;
    long long vtk_interval = 0;  // steps between VTK snapshots ([output]); 0 = none
    // [output] boundary_smoothing: steps each side of the means of <stage>_smoothed.csv
    // (lab/boundary_smoothing.hpp); 0 = none.
    long long boundary_smoothing = 0;
    // Wall velocities set at the start of the stage (index into Scenario::walls, m/s);
    // walls not named keep the velocity they had.
    std::vector<std::pair<std::size_t, Vec3>> wall_velocities;
    std::vector<std::pair<std::size_t, Vec3>> mesh_velocities;  // index into Scenario::meshes
    // Servos (re)set at the start of the stage (index into walls, cylinders, meshes).
    std::vector<std::pair<std::size_t, boundary::WallServo>> wall_servos;
    std::vector<std::pair<std::size_t, boundary::WallServo>> cylinder_servos;
    std::vector<std::pair<std::size_t, boundary::WallServo>> mesh_servos;
    // Mesh walls taken away at the start of the stage (index into Scenario::meshes): the
    // hopper's plug (paper 003).
    std::vector<std::size_t> removed_meshes;
    // Mesh walls put in at the start of the stage ([[meshes]] present = false until then).
    std::vector<std::size_t> added_meshes;
    // Loading of the periodic cell from this stage on, if given.
    std::optional<boundary::CellLoading> cell;
    // A consolidation stage: `steps` (or time) is then the most each equilibrium may take.
    std::optional<Consolidation> consolidate;
    // A protocol stage: `steps` (or time) is then the most it may take.
    std::optional<ProtocolLoading> loading;
    StopCriteria stop;
    WorkEquationSettings work_equations;
    // Applied at the stage start, before its loading: removal, then growth.
    std::optional<Removal> remove;
    std::optional<Growth> grow;
    // Body damping and gravity while the stage runs: the stage's `[stages.damping]` and
    // `gravity`, else the scenario's [damping] and [simulation] gravity.
    engine::DampingSettings damping;
    Vec3 gravity;
};

// [output] checkpoint_interval: how often a stage that can go on mid-stage saves its
// checkpoint (lab/stage_checkpoints.hpp), in steps of the stage (an integer) or in seconds of
// wall-clock time (a time); 0 steps: only when a signal stops the run.
struct CheckpointInterval {
    long long steps = 0;          // > 0: every that many steps
    double wall_seconds = 300.0;  // with steps == 0: every that much wall-clock time
};

struct Scenario {
    std::filesystem::path file;
    SimulationSection simulation;
    // Materials in scenario order, then the default wall material when a wall needs it.
    std::vector<contact::Material> materials;
    std::optional<BoxSection> box;
    std::vector<boundary::PlaneWall> walls;
    std::vector<boundary::CylinderWall> cylinders;
    std::vector<boundary::MeshWall> meshes;  // [pluviation]'s walls last
    std::optional<prep::PluviationApparatus> pluviation;
    std::variant<CsvSample, GasSample, StateSample> sample;
    std::vector<Stage> stages;
    CheckpointInterval checkpoint;
    nlohmann::json echo;  // the TOML document as JSON (overrides applied), for summary.json
    KeyLocations locations;  // FILE:LINE of each key, for errors found after reading
    std::vector<ScenarioOverride> overrides;  // --set KEY=VALUE, in the order given
};

const char* law_name(contact::LawKind law);
const char* protocol_name(Protocol protocol);

// Reads and validates a scenario. Throws InputError naming the file, the key path, what was
// expected and what was found; malformed TOML is reported with toml++'s line and column.
// `overrides` replace values of the file before it is read (io/scenario_overrides.hpp).
Scenario read_scenario(const std::filesystem::path& file,
                       const std::vector<ScenarioOverride>& overrides = {});

}  // namespace grainlab::io
