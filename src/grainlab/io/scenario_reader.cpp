// read_scenario(): TOML -> Scenario. Each section has one reader function; each declares its
// keys first (accept_only) so a misspelt key is reported as such, with a suggestion.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "grainlab/boundary/velocity_gradient.hpp"
#include "grainlab/core/errors.hpp"
#include "grainlab/engine/time_step.hpp"
#include "grainlab/io/boundary_reader.hpp"
#include "grainlab/io/consolidation_reader.hpp"
#include "grainlab/io/did_you_mean.hpp"
#include "grainlab/io/grading_reader.hpp"
#include "grainlab/io/growth_reader.hpp"
#include "grainlab/io/input_file.hpp"
#include "grainlab/io/pluviation_reader.hpp"
#include "grainlab/io/name_lookup.hpp"
#include "grainlab/io/protocol_reader.hpp"
#include "grainlab/io/sample_reader.hpp"
#include "grainlab/io/scenario.hpp"
#include "grainlab/io/scenario_overrides.hpp"
#include "grainlab/io/toml_json.hpp"
#include "grainlab/io/toml_reader.hpp"

namespace grainlab::io {

const char* law_name(contact::LawKind law) {
    return law == contact::LawKind::linear ? "linear" : "hertz_mindlin";
}

namespace {

namespace dim = dimension;

constexpr long long default_output_interval = 100;

SimulationSection read_simulation(TableReader t) {
    t.accept_only({"law", "time_step", "time_step_safety", "force_time_step", "skin", "gravity",
                   "seed", "failure_overlap_ratio", "tangential", "dimension", "contact_onset"});
    SimulationSection s;
    const std::string law = t.string("law");
    if (law == "hertz_mindlin")
        s.law = contact::LawKind::hertz_mindlin;
    else if (law == "linear")
        s.law = contact::LawKind::linear;
    else
        fail_name(t, "law", law, {"hertz_mindlin", "linear"}, "a contact law");
    if (t.node("tangential")) {
        const std::string form = t.string("tangential");
        if (form == "incremental")
            s.tangential = contact::TangentialForm::incremental;
        else if (form == "total")
            s.tangential = contact::TangentialForm::total;
        else
            fail_name(t, "tangential", form, {"incremental", "total"}, "a tangential spring form");
    }
    if (t.node("contact_onset")) {
        const std::string onset = t.string("contact_onset");
        if (onset == "balanced")
            s.balanced_onsets = true;
        else if (onset != "law")
            fail_name(t, "contact_onset", onset, {"law", "balanced"},
                      "how a contact's force is applied in the step where it starts or ends");
    }

    if (const toml::node* n = t.node("time_step")) {
        const auto* text = n->as_string();
        if (text && text->get().find_first_of("0123456789") == std::string::npos &&
            text->get() != "auto")
            t.fail("time_step", "\"auto\" or a time (s) > 0", describe_node(*n));
        if (!(text && text->get() == "auto"))
            s.time_step = t.to_quantity(*n, t.path_of("time_step"), dim::time, Bounds::positive());
    }
    s.time_step_safety = t.quantity_or("time_step_safety", dim::none,
                                       engine::default_time_step_safety, Bounds::open_closed(0, 1));
    s.force_time_step = t.boolean_or("force_time_step", false);
    s.skin = t.quantity_or("skin", dim::length, 0.0, Bounds::positive());
    s.gravity = t.optional_vector("gravity", dim::acceleration).value_or(Vec3{});
    s.seed = static_cast<std::uint64_t>(t.optional_integer("seed", 0).value_or(1));
    s.failure_overlap_ratio =
        t.quantity_or("failure_overlap_ratio", dim::none, 0.5, Bounds::open_closed(0, 1));
    s.dimension = static_cast<int>(t.optional_integer("dimension", 2, 3).value_or(3));
    if (s.dimension == 2) {
        // Hertz's law of the plane is the discs' line contact (contact/plane_hertz_law.hpp):
        // not a power of the overlap, so without the onset forces and the growth (whose
        // forms assume one), and with the incremental spring.
        if (s.law == contact::LawKind::hertz_mindlin && s.balanced_onsets)
            t.fail("contact_onset",
                   "\"law\" with law = \"hertz_mindlin\" in 2D (the balanced onset is written "
                   "for laws that are powers of the overlap; the discs' line contact is not)",
                   "\"balanced\"");
        if (s.law == contact::LawKind::hertz_mindlin &&
            s.tangential == contact::TangentialForm::total)
            t.fail("tangential",
                   "\"incremental\" with law = \"hertz_mindlin\" in 2D (the discs' line "
                   "contact has the incremental spring)",
                   "\"total\"");
        if (s.gravity.z != 0.0)
            t.fail("gravity", "a gravity in the x-y plane in 2D (its z component 0)",
                   fmt::format("{} m/s2 along z", s.gravity.z));
    }
    return s;
}

engine::DampingSettings read_damping(TableReader t) {
    t.accept_only({"local", "viscous"});
    engine::DampingSettings d;
    d.local_coefficient = t.quantity_or("local", dim::none, 0.0, Bounds::closed_open(0, 1));
    d.viscous_rate = t.quantity_or("viscous", dim::rate, 0.0, Bounds::non_negative());
    return d;
}

contact::Material read_material(TableReader t, contact::LawKind law) {
    t.accept_only({"name", "density", "shear_modulus", "poisson_ratio", "friction", "restitution",
                   "normal_stiffness", "shear_stiffness"});
    contact::Material m;
    m.name = t.string("name");
    // Names appear in particle CSV files, so no commas, quotes or spaces at the ends.
    if (m.name.empty() || m.name.find_first_of(",\"\n\r") != std::string::npos ||
        m.name.front() == ' ' || m.name.back() == ' ')
        t.fail("name", "a non-empty name without commas, quotes or surrounding spaces",
               fmt::format("\"{}\"", m.name));
    m.density = t.quantity("density", dim::density, Bounds::positive());
    m.friction = t.quantity("friction", dim::none, Bounds::non_negative());
    m.restitution = t.quantity_or("restitution", dim::none, 1.0, Bounds::open_closed(0, 1));
    // Each law requires its own elastic constants; the other law's are checked if present,
    // so one materials table serves both laws.
    const bool hertz = law == contact::LawKind::hertz_mindlin;
    const Bounds poisson = Bounds::open(-1, 0.5);
    if (hertz) {
        m.shear_modulus = t.quantity("shear_modulus", dim::pressure, Bounds::positive());
        m.poisson_ratio = t.quantity("poisson_ratio", dim::none, poisson);
        m.normal_stiffness = t.quantity_or("normal_stiffness", dim::stiffness, m.normal_stiffness,
                                           Bounds::positive());
        m.shear_stiffness =
            t.quantity_or("shear_stiffness", dim::stiffness, m.shear_stiffness, Bounds::positive());
    } else {
        m.normal_stiffness = t.quantity("normal_stiffness", dim::stiffness, Bounds::positive());
        m.shear_stiffness = t.quantity("shear_stiffness", dim::stiffness, Bounds::positive());
        m.shear_modulus =
            t.quantity_or("shear_modulus", dim::pressure, m.shear_modulus, Bounds::positive());
        m.poisson_ratio = t.quantity_or("poisson_ratio", dim::none, m.poisson_ratio, poisson);
    }
    return m;
}

BoxSection read_box(TableReader t) {
    t.accept_only({"min", "max", "periodic"});
    BoxSection b;
    b.min = t.vector("min", dim::length);
    b.max = t.vector("max", dim::length);
    for (int a = 0; a < 3; ++a)
        if (!(b.max[a] > b.min[a]))
            t.fail("max", fmt::format("max[{0}] above min[{0}] = {1} m", a, b.min[a]),
                   fmt::format("{} m", b.max[a]));
    b.periodic = t.optional_flags("periodic").value_or(b.periodic);
    return b;
}

// Walls without a material use "<first>_wall": the scenario's material of that name if it
// has one, otherwise a frictionless copy of the first material, appended on demand.
contact::MaterialIndex default_wall_material(std::vector<contact::Material>& materials) {
    const std::string name = materials.front().name + "_wall";
    for (std::size_t k = 0; k < materials.size(); ++k)
        if (materials[k].name == name) return static_cast<contact::MaterialIndex>(k);
    contact::Material wall = materials.front();
    wall.name = name;
    wall.friction = 0.0;
    materials.push_back(wall);
    return static_cast<contact::MaterialIndex>(materials.size() - 1);
}

bool portable_name(const std::string& name) {
    if (name.empty() || name.front() == '.' || name.size() > 100) return false;
    for (char c : name)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
            return false;
    return true;
}

// Wall names head the walls' columns in the stage CSV (wall_<name>_fx, ...) and must be
// unique among plane, cylinder and mesh walls.
void check_wall_name(const TableReader& t, const std::string& name, std::set<std::string>& names) {
    if (!portable_name(name))
        t.fail("name", "a name of letters, digits, '_', '-' or '.' (it heads CSV columns)",
               fmt::format("\"{}\"", name));
    if (!names.insert(name).second)
        t.fail("name", "a name no other wall has", fmt::format("\"{}\" again", name));
}

boundary::PlaneWall read_wall(TableReader t, std::size_t index,
                              std::vector<contact::Material>& materials,
                              std::set<std::string>& names) {
    t.accept_only({"name", "point", "normal", "velocity", "material", "servo"});
    boundary::PlaneWall w;
    w.name = t.optional_string("name").value_or(fmt::format("wall{}", index));
    check_wall_name(t, w.name, names);
    w.point = t.vector("point", dim::length);
    const Vec3 normal = t.vector("normal", dim::none);
    if (!(norm(normal) > 0.0)) t.fail("normal", "a non-zero vector", "[0, 0, 0]");
    w.normal = normal * (1.0 / norm(normal));
    w.velocity = t.optional_vector("velocity", dim::speed).value_or(Vec3{});
    w.material = t.has("material") ? material_index(t, "material", materials)
                                   : default_wall_material(materials);
    if (auto servo = t.optional_table("servo")) w.servo = read_servo(*servo);
    return w;
}

// remove_walls = ["plug"], add_walls = ["plate"]: mesh walls, by name, each once.
std::vector<std::size_t> read_mesh_wall_names(TableReader& t, const char* key,
                                              const Scenario& scenario) {
    std::vector<std::string> mesh_names;
    for (const auto& m : scenario.meshes) mesh_names.push_back(m.name);
    const std::string path = t.path_of(key);
    const toml::array& list = t.array_at(*t.node(key), path, "an array of mesh wall names");
    std::vector<std::size_t> removed;
    for (std::size_t k = 0; k < list.size(); ++k) {
        const std::string key_path = fmt::format("{}[{}]", path, k);
        const auto* name = list.get(k)->as_string();
        if (!name)
            t.fail_node(list.get(k), key_path, "a mesh wall's name", describe_node(*list.get(k)));
        const auto found = std::find(mesh_names.begin(), mesh_names.end(), name->get());
        if (found == mesh_names.end()) {
            const auto close = closest_match(name->get(), mesh_names);
            t.fail_node(list.get(k), key_path,
                        mesh_names.empty()
                            ? std::string("a mesh wall's name (of [[meshes]] or [pluviation]; "
                                          "plane and cylinder walls stay): there is none")
                            : fmt::format("one of the mesh walls (of [[meshes]] or [pluviation]; "
                                          "plane and cylinder walls stay) [{}]{}",
                                          fmt::join(mesh_names, ", "),
                                          close ? fmt::format(" (did you mean "
                                                              "\"{}\"?)",
                                                              *close)
                                                : ""),
                        fmt::format("\"{}\"", name->get()));
        }
        const auto index = static_cast<std::size_t>(found - mesh_names.begin());
        if (std::find(removed.begin(), removed.end(), index) != removed.end())
            t.fail_node(list.get(k), key_path, "each wall once",
                        fmt::format("\"{}\" again", name->get()));
        removed.push_back(index);
    }
    return removed;
}

Stage read_stage(TableReader t, long long default_interval, std::set<std::string>& names,
                 const Scenario& scenario) {
    const auto& walls = scenario.walls;
    t.accept_only({"name", "steps", "time", "output_interval", "wall_velocity", "wall_servo",
                   "cell", "consolidate", "protocol", "loading", "stop", "grow", "remove",
                   "remove_walls", "add_walls", "work_equations", "damping", "gravity"});
    Stage s;
    s.name = t.string("name");
    // The name becomes a file name (<name>.csv), so keep it portable.
    if (!portable_name(s.name))
        t.fail("name", "a file-name-safe name (letters, digits, '_', '-', '.')",
               fmt::format("\"{}\"", s.name));
    // "sample-<stage>.csv" holds a stage's final particles, so no stage may be named so.
    if (s.name.rfind("sample-", 0) == 0)
        t.fail("name", "a name that does not start with \"sample-\" (the prefix of particle files)",
               fmt::format("\"{}\"", s.name));
    if (!names.insert(s.name).second)
        t.fail("name", "a name no other stage has", fmt::format("\"{}\" again", s.name));
    s.steps = t.optional_integer("steps", 1);
    s.duration = t.optional_quantity("time", dim::time, Bounds::positive());
    if (s.steps && s.duration) t.fail("time", "either steps or time, not both", "both");
    if (!s.steps && !s.duration) t.fail_missing("steps", "an integer >= 1 (or time = \"1 ms\")");
    s.output_interval = t.optional_integer("output_interval", 1).value_or(default_interval);
    if (auto velocities = t.optional_table("wall_velocity")) {
        // wall_velocity = { top = [0, 0, "-1 mm/s"] }: keys are wall names.
        for (std::size_t k = 0; k < walls.size(); ++k)
            if (auto v = velocities->optional_vector(walls[k].name, dim::speed))
                s.wall_velocities.emplace_back(k, *v);
        for (std::size_t k = 0; k < scenario.meshes.size(); ++k)
            if (auto v = velocities->optional_vector(scenario.meshes[k].name, dim::speed))
                s.mesh_velocities.emplace_back(k, *v);
        velocities->finish();  // a key that names no wall, with the closest wall name
    }
    if (auto servos = t.optional_table("wall_servo")) {
        // wall_servo = { top = { stress = "100 kPa" } }: keys are wall names.
        for (std::size_t k = 0; k < walls.size(); ++k)
            if (auto servo = servos->optional_table(walls[k].name))
                s.wall_servos.emplace_back(k, read_servo(*servo));
        for (std::size_t k = 0; k < scenario.cylinders.size(); ++k)
            if (auto servo = servos->optional_table(scenario.cylinders[k].name))
                s.cylinder_servos.emplace_back(k, read_servo(*servo));
        for (std::size_t k = 0; k < scenario.meshes.size(); ++k)
            if (auto servo = servos->optional_table(scenario.meshes[k].name)) {
                boundary::WallServo stage_servo = read_servo(*servo);
                // Without its own `area` the stage's servo loads the area the wall's does (a
                // pluviation mold's walls: the sample's face).
                if (!servo->has("area")) {
                    stage_servo.whole_wall_area = scenario.meshes[k].servo.whole_wall_area;
                    stage_servo.sample_face_area = scenario.meshes[k].servo.sample_face_area;
                }
                s.mesh_servos.emplace_back(k, stage_servo);
            }
        servos->finish();
    }
    if (t.has("remove_walls")) s.removed_meshes = read_mesh_wall_names(t, "remove_walls", scenario);
    if (t.has("add_walls")) s.added_meshes = read_mesh_wall_names(t, "add_walls", scenario);
    // A wall is absent from the start ([[meshes]] present = false) until a stage adds it, and
    // from the stage that removes it on: no stage moves or servoes an absent wall.
    std::vector<bool> absent(scenario.meshes.size());
    for (std::size_t k = 0; k < absent.size(); ++k) absent[k] = scenario.meshes[k].removed;
    for (const Stage& earlier : scenario.stages) {
        for (const std::size_t k : earlier.added_meshes) absent[k] = false;
        for (const std::size_t k : earlier.removed_meshes) absent[k] = true;
    }
    for (const std::size_t k : s.added_meshes)
        if (!absent[k])
            t.fail("add_walls",
                   "walls that are absent here ([[meshes]] present = false, or removed by an "
                   "earlier stage)",
                   fmt::format("'{}', present", scenario.meshes[k].name));
    for (const std::size_t k : s.added_meshes) absent[k] = false;
    for (const std::size_t k : s.removed_meshes) absent[k] = true;
    std::vector<std::size_t> removed;
    for (std::size_t k = 0; k < absent.size(); ++k)
        if (absent[k]) removed.push_back(k);
    const auto refuse_removed = [&](const char* key, std::size_t mesh) {
        if (std::find(removed.begin(), removed.end(), mesh) == removed.end()) return;
        t.fail(key,
               fmt::format("no setting for wall '{}', absent in this stage (removed, or not "
                           "yet added)",
                           scenario.meshes[mesh].name),
               fmt::format("{}.{}", key, scenario.meshes[mesh].name));
    };
    for (const auto& [mesh, v] : s.mesh_velocities) refuse_removed("wall_velocity", mesh);
    for (const auto& [mesh, servo] : s.mesh_servos) refuse_removed("wall_servo", mesh);
    if (auto cell = t.optional_table("cell")) {
        s.cell = read_cell_loading(*cell);
        // A tilt joins two periodic axes (boundary/periodic_box.hpp).
        for (int k = 0; k < 3; ++k) {
            const boundary::ShearPlane& plane = boundary::shear_planes[k];
            if (s.cell->shear_rate[k] != 0.0 &&
                !(scenario.box && scenario.box->periodic[plane.first_axis] &&
                  scenario.box->periodic[plane.second_axis]))
                cell->fail(
                    plane.name,
                    fmt::format("a box periodic along {} and {} (the cell's tilt {} "
                                "joins two periodic axes)",
                                "xyz"[plane.first_axis], "xyz"[plane.second_axis], plane.name),
                    "a box not periodic along both");
        }
    }
    // The work equations are Cam Clay's, of the axisymmetric triaxial path (paper 002).
    if (scenario.simulation.dimension == 2 && t.has("work_equations"))
        t.fail("work_equations",
               "no [stages.work_equations] in 2D (the Cam Clay work equations are those of the "
               "axisymmetric triaxial path)",
               "a work_equations table");
    if (auto c = t.optional_table("consolidate")) {
        s.consolidate = read_consolidation(*c, scenario, s);
        s.protocol = Protocol::consolidation;
        if (s.cell)
            for (const auto& axis : s.cell->axes)
                if (axis.mode != boundary::AxisControl::fixed || s.cell->shear_rate != Vec3{})
                    t.fail("cell",
                           "only relaxation and max_strain_rate with [stages.consolidate] "
                           "(it loads the cell to its pressure on every axis)",
                           "an axis control");
    }
    if (auto g = t.optional_table("grow")) {
        if (scenario.simulation.dimension == 2 &&
            scenario.simulation.law == contact::LawKind::hertz_mindlin)
            t.fail("grow",
                   "no growth with law = \"hertz_mindlin\" in 2D (the growth's force is written "
                   "for laws that are powers of the overlap; the discs' line contact is not)",
                   "a grow table");
        s.grow = read_growth(*g);
    }
    if (auto r = t.optional_table("remove")) {
        r->accept_only({"fraction", "count", "smallest", "outside"});
        const int ways = int(r->has("fraction")) + int(r->has("count")) + int(r->has("outside"));
        if (ways != 1)
            r->fail("fraction",
                    "exactly one of fraction, count and outside = { min = [...], max = [...] }",
                    ways == 0 ? "none" : "more than one");
        Removal removal;
        removal.seed = scenario.simulation.seed + scenario.stages.size() + 1;
        if (auto box = r->optional_table("outside")) {
            box->accept_only({"min", "max"});
            const Vec3 lo = box->vector("min", dim::length), hi = box->vector("max", dim::length);
            for (int a = 0; a < (scenario.simulation.dimension == 2 ? 2 : 3); ++a)
                if (!(hi[a] > lo[a]))
                    box->fail("max", fmt::format("max[{0}] above min[{0}] = {1} m", a, lo[a]),
                              fmt::format("{} m", hi[a]));
            removal.outside = std::pair{lo, hi};
        } else {
            if (r->has("count"))
                removal.count = static_cast<std::size_t>(
                    *r->optional_integer("count", 0, 100'000'000));
            else
                removal.fraction = r->quantity("fraction", dim::none, Bounds::open(0.0, 1.0));
            removal.smallest = r->boolean_or("smallest", false);
        }
        s.remove = removal;
    }
    auto damping = t.optional_table("damping");
    s.damping = damping ? read_damping(*damping) : scenario.simulation.damping;
    s.gravity =
        t.optional_vector("gravity", dim::acceleration).value_or(scenario.simulation.gravity);
    read_protocol(t, s);
    // A growth to a target ends the stage in its own equilibrium.
    if (s.grow && s.grow->target != Growth::Target::factor && (s.consolidate || s.loading))
        t.fail("grow",
               "a fixed growth factor in a stage that consolidates or runs a protocol (a "
               "pressure or porosity target is a stage of its own)",
               s.consolidate ? "[stages.consolidate] too" : "a protocol too");
    if (scenario.simulation.dimension == 2) {
        if (s.gravity.z != 0.0)
            t.fail("gravity", "a gravity in the x-y plane in 2D (its z component 0)",
                   fmt::format("{} m/s2 along z", s.gravity.z));
    }
    // An automatic cap follows a stress target (lab/automatic_speeds.hpp): a stage that only
    // drives the cell has none to follow.
    if (s.cell && s.cell->automatic_max_strain_rate && s.protocol == Protocol::generic) {
        bool stress = false;
        for (const auto& axis : s.cell->axes)
            stress = stress || axis.mode == boundary::AxisControl::stress;
        if (!stress)
            t.fail("cell",
                   "an axis under stress control with max_strain_rate = \"auto\" (the "
                   "cap follows the target stress), or a given max_strain_rate",
                   "no stress target");
    }
    return s;
}

toml::table parse_toml(const std::filesystem::path& file) {
    if (const auto why = why_not_a_file(file))
        throw InputError(fmt::format("{}: cannot read the scenario file: {}", file.string(), *why));
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(fmt::format("{}: cannot open the scenario file", file.string()));
    std::ostringstream text;
    text << in.rdbuf();
    try {
        return toml::parse(text.str(), file.string());
    } catch (const toml::parse_error& e) {
        throw InputError(fmt::format("{}:{}:{}: malformed TOML: {}", file.string(),
                                     e.source().begin.line, e.source().begin.column,
                                     e.description()));
    }
}

// An integer is a number of steps (0: none but the one a signal asks for), a time is
// wall-clock seconds.
CheckpointInterval read_checkpoint_interval(TableReader& out) {
    CheckpointInterval c;
    const toml::node* n = out.node("checkpoint_interval");
    if (n && n->is_integer()) {
        c.steps = *out.optional_integer("checkpoint_interval", 0);
        if (c.steps == 0) c.wall_seconds = 0.0;
    } else if (n && n->is_string()) {
        c.wall_seconds =
            *out.optional_quantity("checkpoint_interval", dim::time, Bounds::positive());
    } else if (n) {
        out.fail("checkpoint_interval",
                 "a number of steps (an integer) or a wall-clock time with its unit (\"300 s\")",
                 describe_node(*n));
    }
    return c;
}

}  // namespace

Scenario read_scenario(const std::filesystem::path& file,
                       const std::vector<ScenarioOverride>& overrides) {
    toml::table document = parse_toml(file);
    apply_overrides(document, overrides, file.string());
    TableReader root(document, file.string(), "");
    root.accept_only({"simulation", "damping", "materials", "box", "walls", "cylinders", "meshes",
                      "pluviation", "sample", "stages", "output"});
    Scenario s;
    s.file = file;
    s.echo = to_json(document);
    s.locations = KeyLocations(document, file.string());
    s.overrides = overrides;
    s.simulation = read_simulation(root.table("simulation"));
    if (auto d = root.optional_table("damping")) s.simulation.damping = read_damping(*d);

    std::set<std::string> names;
    for (auto& t : root.array_of_tables("materials")) {
        s.materials.push_back(read_material(t, s.simulation.law));
        if (!names.insert(s.materials.back().name).second)
            t.fail("name", "a name no other material has",
                   fmt::format("\"{}\" again", s.materials.back().name));
    }
    if (s.materials.empty()) root.fail_missing("materials", "at least one [[materials]] table");
    if (s.materials.size() > 1000) root.fail("materials", "at most 1000 materials", "more");

    if (auto b = root.optional_table("box")) s.box = read_box(*b);
    std::set<std::string> wall_names;
    for (auto& t : root.array_of_tables("walls"))
        s.walls.push_back(read_wall(t, s.walls.size(), s.materials, wall_names));
    for (auto& t : root.array_of_tables("cylinders")) {
        t.accept_only({"name", "axis_point", "radius", "radial_velocity", "material", "servo"});
        const auto material = t.has("material") ? material_index(t, "material", s.materials)
                                                : default_wall_material(s.materials);
        s.cylinders.push_back(read_cylinder(t, material));
        check_wall_name(t, s.cylinders.back().name, wall_names);
    }

    for (auto& t : root.array_of_tables("meshes")) {
        t.accept_only({"name", "stl", "scale", "box_face", "polylines", "discs", "present",
                       "velocity", "material", "servo", "servo_axis"});
        const auto material = t.has("material") ? material_index(t, "material", s.materials)
                                                : default_wall_material(s.materials);
        s.meshes.push_back(read_mesh_wall(t, file.parent_path(), material, s.simulation.dimension));
        check_wall_name(t, s.meshes.back().name, wall_names);
    }

    if (auto t = root.optional_table("pluviation")) {
        if (s.simulation.dimension != 2)
            root.fail("pluviation",
                      "[simulation] dimension = 2 (paper 003's apparatus is of the "
                      "plane)",
                      fmt::format("dimension = {}", s.simulation.dimension));
        const auto material = t->has("material") ? material_index(*t, "material", s.materials)
                                                 : default_wall_material(s.materials);
        s.pluviation = read_pluviation(*t, material);
        for (auto& wall : prep::pluviation_walls(*s.pluviation)) {
            if (wall_names.count(wall.name))
                root.fail("pluviation",
                          fmt::format("no other wall named \"{}\" (the apparatus's walls are "
                                      "mold_floor, mold_left, mold_right, hopper, plug and sieves)",
                                      wall.name),
                          fmt::format("a wall \"{}\"", wall.name));
            wall_names.insert(wall.name);
            s.meshes.push_back(std::move(wall));
        }
    }

    // A gas's region defaults to the periodic box, or to the pluviation hopper's inside.
    std::optional<std::pair<Vec3, Vec3>> default_region;
    if (s.box)
        default_region = std::pair{s.box->min, s.box->max};
    else if (s.pluviation)
        default_region = s.pluviation->fill_region();
    s.sample = read_sample(root.table("sample"), file, default_region, s.materials);
    // 2D: a gas of radii in [radius_min, radius_max] in the plane; gradings and void ratios
    // are counted by volume and random close packing in 3D, not yet for discs.
    if (const auto* gas = std::get_if<GasSample>(&s.sample); gas && s.simulation.dimension == 2) {
        const char* key = gas->grading ? "grading" : gas->void_ratio ? "void_ratio" : nullptr;
        if (key)
            throw InputError(fmt::format(
                "{}: sample.gas.{}: expected a 2D gas of count and radius_min, radius_max (a "
                "grading and a void ratio are counted in 3D so far), found {}",
                s.locations.where(fmt::format("sample.gas.{}", key)), key, key));
    }
    if (const auto* gas = std::get_if<GasSample>(&s.sample);
        gas && (gas->semi_minor || gas->rows) && s.simulation.dimension != 2) {
        const char* key = gas->semi_minor ? "semi_axes" : "layout";
        throw InputError(fmt::format(
            "{}: sample.gas.{}: ellipses and rows are bodies and layouts of the plane: expected "
            "[simulation] dimension = 2, found dimension = {}",
            s.locations.where(fmt::format("sample.gas.{}", key)), key, s.simulation.dimension));
    }

    long long interval = default_output_interval;
    std::optional<TableReader> out = root.optional_table("output");
    std::optional<long long> vtk_interval;
    long long boundary_smoothing = 0;
    if (out) {
        out->accept_only({"interval", "vtk_interval", "checkpoint_interval", "boundary_smoothing"});
        interval = out->optional_integer("interval", 1).value_or(interval);
        vtk_interval = out->optional_integer("vtk_interval", 1);
        boundary_smoothing = out->optional_integer("boundary_smoothing", 1).value_or(0);
        s.checkpoint = read_checkpoint_interval(*out);
    }
    std::set<std::string> stage_names;
    for (auto& t : root.array_of_tables("stages"))
        s.stages.push_back(read_stage(t, interval, stage_names, s));
    // Snapshots are taken on observed steps, so that each one has its row in the time series.
    for (std::size_t k = 0; k < s.stages.size() && vtk_interval; ++k) {
        Stage& stage = s.stages[k];
        if (!stage.consolidate && *vtk_interval % stage.output_interval != 0)
            out->fail("vtk_interval",
                      fmt::format("a multiple of stages[{}].output_interval ({})", k,
                                  stage.output_interval),
                      std::to_string(*vtk_interval));
        stage.vtk_interval = *vtk_interval;
    }
    for (Stage& stage : s.stages) stage.boundary_smoothing = boundary_smoothing;
    if (s.stages.empty())
        root.fail_missing("stages", "at least one [[stages]] table (name and steps or time)");
    return s;
}

}  // namespace grainlab::io
