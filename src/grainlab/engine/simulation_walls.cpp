// The Simulation's walls: the checks of their set-up, the servo update of a step, and the
// forces and names the outputs read (engine/wall_set.hpp holds the per-shape machinery).
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "grainlab/core/errors.hpp"
#include "grainlab/engine/particle_removal.hpp"
#include "grainlab/engine/servo_area.hpp"
#include "grainlab/engine/simulation.hpp"

namespace grainlab::engine {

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
            if (w.servo.active &&
                !(w.servo.max_speed > 0.0 && w.servo.relaxation > 0.0 && w.servo.relaxation <= 1.0))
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
    if (cylinders_.size() > 1) throw InputError("at most one cylinder wall is supported");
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

// An axis that a wall put in or taken away bounds from now on (the plate over the deposit)
// counts its natural strain from its present extent; one it bounded before keeps its reference.
void Simulation::reference_new_extents() {
    const SampleGeometry g = geometry();
    for (int a = 0; a < 3; ++a)
        if (g.extent[a] && !initial_geometry_.extent[a]) initial_geometry_.extent[a] = g.extent[a];
}

void Simulation::remove_mesh_wall(std::size_t k) {
    if (meshes_.walls.at(k).removed) return;
    share_contact_histories();  // the strain energy that leaves with it, from every contact
    share_dynamics();           // and every particle's position
    const auto leaves = [k](std::uint32_t, std::uint16_t w) { return w == k; };
    const double leaving = std::visit(
        [&](const auto& table) {
            return leaving_wall_strain_energy(table, particles_, meshes_, leaves);
        },
        model_);
    auto& contacts = meshes_.contacts;
    for (std::size_t c = 0; c < contacts.size(); ++c)
        if (contacts.wall[c] == k) contacts.history[c] = {};
    meshes_.walls[k].removed = true;
    meshes_.walls[k].velocity = {};
    meshes_.walls[k].servo.active = false;
    ledger_.E_removed += leaving;
    reference_new_extents();
    refresh_forces();
}

void Simulation::add_mesh_wall(std::size_t k) {
    if (!meshes_.walls.at(k).removed) return;
    meshes_.walls[k].removed = false;
    reference_new_extents();
    rebuild_lists();  // its candidates
    refresh_forces();
    if (meshes_.contact_count[k] > 0)
        throw InputError(fmt::format(
            "mesh wall '{}', put in at the start of the stage, cuts {} particle(s): place it "
            "clear of the sample (its strain energy would come from nowhere)",
            meshes_.walls[k].name, meshes_.contact_count[k]));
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
    // Over every rank's own particles: the others' positions may be those of an earlier
    // drift here. Every rank asks at the same step (the contact counts are every rank's).
    auto reach_of = [&](const auto& wall) {
        Vec3 lo = wall.reference_point(), hi = lo;
        for (std::size_t i = kick_pieces_.begin(); i < kick_pieces_.end(); ++i)
            for (int a = 0; a < 3; ++a) {
                lo[a] = std::min(lo[a], particles_.position[i][a] - particles_.radius[i]);
                hi[a] = std::max(hi[a], particles_.position[i][a] + particles_.radius[i]);
            }
        std::array<double, 6> bounds{-lo.x, -lo.y, -lo.z, hi.x, hi.y, hi.z};  // all maxima
        parallel::RankTeam::world().max_of(bounds);
        lo = {-bounds[0], -bounds[1], -bounds[2]};
        hi = {bounds[3], bounds[4], bounds[5]};
        return norm(hi - lo);
    };
    update_servos(
        planes_, dt, [&](std::size_t w) { return servo_area(planes_, w, g); }, reach_of);
    update_servos(
        cylinders_, dt, [&](std::size_t w) { return servo_area(cylinders_, w, g); }, reach_of);
    update_servos(
        meshes_, dt, [&](std::size_t w) { return servo_area(meshes_, w, g); }, reach_of);
}

std::vector<Vec3> Simulation::wall_forces() const {
    std::vector<Vec3> out;
    for (const auto& f : planes_.force) out.push_back(f.force);
    return out;
}

// Walls are numbered planes first, then cylinders, then meshes (the tally's wall numbers).
const std::string& Simulation::wall_name(std::uint32_t wall_number) const {
    std::size_t w = wall_number;
    if (w < planes_.size()) return planes_.walls[w].name;
    w -= planes_.size();
    if (w < cylinders_.size()) return cylinders_.walls[w].name;
    return meshes_.walls[w - cylinders_.size()].name;
}

}  // namespace grainlab::engine
