#include "grainlab/io/boundary_reader.hpp"

#include <fmt/format.h>

#include "grainlab/boundary/velocity_gradient.hpp"
#include "grainlab/core/errors.hpp"
#include "grainlab/io/input_file.hpp"
#include "grainlab/io/stl_reader.hpp"

namespace grainlab::io {

namespace dim = dimension;

namespace {

// A speed or rate cap given as "auto" (lab/automatic_speeds.hpp). Other text without a digit
// is neither "auto" nor a quantity, and the error offers both (`what`: "a speed (m/s) > 0");
// anything else is read as a quantity, whose reader names what is wrong with it.
bool is_auto(TableReader& t, const char* key, const char* what) {
    const toml::node* n = t.node(key);
    if (!n) return false;
    const auto text = n->value<std::string>();
    if (text == "auto") return true;
    if (text && text->find_first_of("0123456789") == std::string::npos)
        t.fail(key, fmt::format("\"auto\" or {}", what), describe_node(*n));
    return false;
}

}  // namespace

boundary::WallServo read_servo(TableReader t) {
    t.accept_only({"stress", "relaxation", "max_speed", "area", "active"});
    boundary::WallServo s;
    s.active = t.boolean_or("active", true);
    s.target_stress = t.quantity("stress", dim::pressure, Bounds::positive());
    s.relaxation = t.quantity_or("relaxation", dim::none, s.relaxation, Bounds::open_closed(0, 1));
    s.automatic_speed = is_auto(t, "max_speed", "a speed (m/s) > 0");
    if (!s.automatic_speed)
        s.max_speed = t.quantity_or("max_speed", dim::speed, s.max_speed, Bounds::positive());
    const std::string area = t.optional_string("area").value_or("contact");
    if (area != "contact" && area != "wall" && area != "sample")
        t.fail("area",
               "\"contact\" (the area in contact), \"wall\" (the whole wall) or \"sample\" "
               "(the face of the sample box the wall closes)",
               fmt::format("\"{}\"", area));
    s.whole_wall_area = area == "wall";
    s.sample_face_area = area == "sample";
    return s;
}

boundary::CellLoading read_cell_loading(TableReader t) {
    t.accept_only(
        {"x", "y", "z", "xy", "xz", "yz", "yx", "zx", "zy", "relaxation", "max_strain_rate"});
    boundary::CellLoading c;
    // The cell stays upper triangular (boundary/periodic_box.hpp): a lower entry would
    // rotate it. Simple shear in a plane is the same deformation, bar a rigid rotation, as
    // the upper entry of that plane.
    for (const boundary::ShearPlane& plane : boundary::shear_planes)
        if (t.has(plane.lower_name))
            t.fail(plane.lower_name,
                   fmt::format("an upper shear component: write {0} = {{ strain_rate = ... }} "
                               "(v_x = rate y for xy: the cell's lower entries are zero)",
                               plane.name),
                   plane.lower_name);
    for (int k = 0; k < 3; ++k) {
        auto shear = t.optional_table(boundary::shear_planes[k].name);
        if (!shear) continue;
        shear->accept_only({"stress", "strain_rate"});
        if (shear->has("stress"))
            shear->fail("stress", "strain_rate: shear components are strain-rate controlled only",
                        "stress");
        c.shear_rate[k] = shear->quantity("strain_rate", dim::rate);
    }
    const char* axes[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
        auto axis = t.optional_table(axes[a]);
        if (!axis) continue;
        axis->accept_only({"stress", "strain_rate"});
        const auto stress = axis->optional_quantity("stress", dim::pressure, Bounds::positive());
        const auto rate = axis->optional_quantity("strain_rate", dim::rate);
        if (stress && rate) axis->fail("strain_rate", "either stress or strain_rate", "both");
        if (!stress && !rate)
            axis->fail_missing("stress", "stress = \"100 kPa\" or strain_rate = \"1 /s\"");
        if (stress) c.axes[a] = {boundary::AxisControl::stress, 0.0, *stress};
        if (rate) c.axes[a] = {boundary::AxisControl::strain_rate, *rate, 0.0};
    }
    c.servo_relaxation =
        t.quantity_or("relaxation", dim::none, c.servo_relaxation, Bounds::open_closed(0, 1));
    c.automatic_max_strain_rate = is_auto(t, "max_strain_rate", "a strain rate (1/s) > 0");
    if (!c.automatic_max_strain_rate)
        c.max_strain_rate =
            t.quantity_or("max_strain_rate", dim::rate, c.max_strain_rate, Bounds::positive());
    return c;
}

boundary::CylinderWall read_cylinder(TableReader t, contact::MaterialIndex material) {
    boundary::CylinderWall c;
    c.name = t.string("name");
    c.axis_point = t.vector("axis_point", dim::length);
    c.radius = t.quantity("radius", dim::length, Bounds::positive());
    c.radial_velocity = t.quantity_or("radial_velocity", dim::speed, 0.0);
    c.material = material;
    if (auto servo = t.optional_table("servo")) c.servo = read_servo(*servo);
    return c;
}

namespace {

// polylines = [[[x, y], [x, y], ...], ...]: each polyline two or more points in the plane.
std::vector<std::vector<Vec3>> read_polylines(TableReader& t) {
    std::vector<std::vector<Vec3>> polylines;
    const std::string path = t.path_of("polylines");
    const toml::array& lines =
        t.array_at(*t.node("polylines"), path, "an array of polylines [[x, y], [x, y], ...]");
    for (std::size_t l = 0; l < lines.size(); ++l) {
        const std::string line_path = fmt::format("{}[{}]", path, l);
        const toml::array& points =
            t.array_at(*lines.get(l), line_path, "a polyline: an array of points [x, y]");
        if (points.size() < 2)
            t.fail_node(lines.get(l), line_path, "a polyline of two or more points [x, y]",
                        describe_node(*lines.get(l)));
        auto& polyline = polylines.emplace_back();
        for (std::size_t k = 0; k < points.size(); ++k) {
            const auto xy = t.quantities_at(*points.get(k), fmt::format("{}[{}]", line_path, k),
                                            dimension::length, 2);
            polyline.push_back({xy[0], xy[1], 0.0});
        }
    }
    return polylines;
}

// discs = [[x, y, radius], ...]: fixed discs (sieve wires).
std::vector<boundary::OutlineDisc> read_discs(TableReader& t) {
    std::vector<boundary::OutlineDisc> discs;
    const std::string path = t.path_of("discs");
    const toml::array& list =
        t.array_at(*t.node("discs"), path, "an array of discs [x, y, radius]");
    for (std::size_t d = 0; d < list.size(); ++d) {
        const std::string disc_path = fmt::format("{}[{}]", path, d);
        const auto v = t.quantities_at(*list.get(d), disc_path, dimension::length, 3);
        if (!(v[2] > 0.0))
            t.fail_node(list.get(d), disc_path, "a disc [x, y, radius] of radius above zero",
                        fmt::format("radius {} m", v[2]));
        discs.push_back({{v[0], v[1], 0.0}, v[2]});
    }
    return discs;
}

// The 2D shape of a mesh wall: polylines and discs (boundary/planar_outline.hpp).
boundary::PlanarOutline read_outline(TableReader& t) {
    if (t.has("stl") || t.has("box_face"))
        t.fail(t.has("stl") ? "stl" : "box_face",
               "in 2D a mesh wall of polylines = [[[x, y], ...]] and discs = [[x, y, r], ...] (an "
               "STL file or a box face is a 3D shape)",
               t.has("stl") ? "stl" : "box_face");
    if (!t.has("polylines") && !t.has("discs"))
        t.fail_missing("polylines",
                       "in 2D, polylines = [[[x, y], [x, y], ...]] and/or discs = "
                       "[[x, y, radius], ...]");
    std::vector<std::vector<Vec3>> polylines;
    std::vector<boundary::OutlineDisc> discs;
    if (t.has("polylines")) polylines = read_polylines(t);
    if (t.has("discs")) discs = read_discs(t);
    try {
        return boundary::PlanarOutline(std::move(polylines), std::move(discs));
    } catch (const InputError& e) {
        t.fail(t.has("polylines") ? "polylines" : "discs",
               "segments of non-zero length and discs of positive radius", e.what());
    }
}

std::vector<boundary::Triangle> read_triangles(TableReader& t,
                                               const std::filesystem::path& scenario_dir) {
    for (const char* key : {"polylines", "discs"})
        if (t.has(key))
            t.fail(key,
                   "in 3D a mesh of stl = \"file.stl\" or box_face = { ... } (polylines and "
                   "discs are 2D shapes: [simulation] dimension = 2)",
                   key);
    std::vector<boundary::Triangle> triangles;
    if (t.has("stl") == t.has("box_face"))
        t.fail("stl", "exactly one of stl = \"file.stl\" and box_face = { ... }",
               t.has("stl") ? "both" : "neither");
    if (t.has("stl")) {
        const double scale = t.quantity_or("scale", dimension::none, 1.0, Bounds::positive());
        const std::filesystem::path stl = scenario_dir / t.string("stl");
        if (const auto why = why_not_a_file(stl))
            t.fail("stl", "an existing STL file (relative to the scenario)",
                   fmt::format("\"{}\" ({})", t.string("stl"), *why));
        triangles = read_stl(stl.string(), scale);
    } else {
        TableReader face = *t.optional_table("box_face");
        face.accept_only({"min", "max", "axis", "side"});
        const Vec3 lo = face.vector("min", dimension::length),
                   hi = face.vector("max", dimension::length);
        const std::string axis = face.string("axis"), side = face.string("side");
        const auto a = axis.size() == 1 ? std::string("xyz").find(axis[0]) : std::string::npos;
        if (a == std::string::npos)
            face.fail("axis", "\"x\", \"y\" or \"z\"", fmt::format("\"{}\"", axis));
        if (side != "low" && side != "high")
            face.fail("side", "\"low\" or \"high\"", fmt::format("\"{}\"", side));
        for (int k = 0; k < 3; ++k)
            if (!(hi[k] > lo[k]))
                face.fail("max", fmt::format("max[{0}] above min[{0}]", k),
                          fmt::format("{} m", hi[k]));
        triangles = boundary::TriangleMesh::box_face(
            lo, hi, static_cast<int>(a),
            side == "low" ? boundary::TriangleMesh::Side::low : boundary::TriangleMesh::Side::high);
    }
    return triangles;
}

}  // namespace

boundary::MeshWall read_mesh_wall(TableReader t, const std::filesystem::path& scenario_dir,
                                  contact::MaterialIndex material, int space_dimension) {
    const std::string name = t.string("name");
    const Vec3 velocity = t.optional_vector("velocity", dimension::speed).value_or(Vec3{});
    boundary::WallServo servo;
    if (auto s = t.optional_table("servo")) servo = read_servo(*s);
    Vec3 axis = t.optional_vector("servo_axis", dimension::none).value_or(Vec3{});
    if (norm(axis) > 0.0) axis *= 1.0 / norm(axis);
    if (space_dimension == 2) {
        for (const auto& [vector, key] : {std::pair{velocity, "velocity"}, {axis, "servo_axis"}})
            if (vector.z != 0.0)
                t.fail(key, "a vector in the x-y plane in 2D (its z component 0)",
                       fmt::format("{} along z", vector.z));
        boundary::MeshWall wall(name, read_outline(t), material, velocity, servo, axis);
        wall.removed = !t.boolean_or("present", true);  // put in by a stage's add_walls
        return wall;
    }
    if (t.has("present"))
        t.fail("present", "no such key in 3D (a wall of the plane put in by a stage)", "present");
    std::vector<boundary::Triangle> triangles = read_triangles(t, scenario_dir);
    // The mesh's own checks (finite, non-degenerate facets: a box face far longer than it is
    // wide has a zero area in double precision) say what is wrong; the key says where.
    try {
        return boundary::MeshWall(name, boundary::TriangleMesh(std::move(triangles)), material,
                                  velocity, servo, axis);
    } catch (const InputError& e) {
        t.fail(t.has("stl") ? "stl" : "box_face", "a mesh of finite, non-degenerate facets",
               e.what());
    }
}

}  // namespace grainlab::io
