// Triangle-mesh walls in the engine (issue 3): a sphere on a shared edge or vertex of a flat
// mesh feels what it feels on one plane (test 4), a mesh read from STL behaves exactly like
// the same mesh built in (test 6), a sphere in a corner of a box of mesh faces is pushed by
// each face it touches, a sphere sliding across an edge keeps continuous forces, and a cube
// of six mesh faces with three servo faces reaches its target stress with a closed ledger.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

#include "grainlab/engine/simulation.hpp"
#include "grainlab/engine/time_step.hpp"
#include "grainlab/io/stl_reader.hpp"
#include "support/lattice_packing.hpp"
#include "support/test_materials.hpp"

namespace grainlab {
namespace {

using boundary::MeshWall;
using boundary::PlaneWall;
using boundary::Triangle;
using boundary::TriangleMesh;

constexpr double radius = 1e-3, g = 9.81;

std::vector<contact::Material> materials(double wall_friction) {
    contact::Material grain, wall;
    grain.friction = 0.3;
    wall.name = "wall";
    wall.friction = wall_friction;
    return {grain, wall};
}

ParticleStore one_sphere(Vec3 x) {
    ParticleStore p;
    p.add_sphere(x, radius, 2650, 0);
    return p;
}

engine::SimulationSettings settings(const ParticleStore& p, double local_damping) {
    engine::SimulationSettings s;
    s.gravity = {0, 0, -g};
    s.time_step =
        0.2 * engine::estimate_time_step(contact::LawKind::hertz_mindlin, materials(0.5), p).stable;
    s.damping.local_coefficient = local_damping;
    return s;
}

engine::Simulation on_plane(const ParticleStore& p, const engine::SimulationSettings& s) {
    return engine::Simulation(p, materials(0.5), contact::LawKind::hertz_mindlin, s, std::nullopt,
                              {{"floor", {0, 0, 0}, {0, 0, 1}, {}, 1, {}}});
}

engine::Simulation on_mesh(const ParticleStore& p, const engine::SimulationSettings& s,
                           std::vector<Triangle> facets, double wall_friction = 0.5) {
    return engine::Simulation(p, materials(wall_friction), contact::LawKind::hertz_mindlin, s,
                              std::nullopt, {}, {},
                              {MeshWall("floor", TriangleMesh(std::move(facets)), 1)});
}

// A square of two triangles in z = 0 whose shared edge is the diagonal x = y.
std::vector<Triangle> square() {
    return TriangleMesh::rectangle({-8 * radius, -8 * radius, 0}, {16 * radius, 0, 0},
                                   {0, 16 * radius, 0});
}

// Six triangles around the origin (a shared vertex), facing +z.
std::vector<Triangle> fan() {
    std::vector<Triangle> out;
    auto at = [](int k) {
        const double angle = k * std::numbers::pi / 3.0;
        return Vec3{8 * radius * std::cos(angle), 8 * radius * std::sin(angle), 0.0};
    };
    for (int k = 0; k < 6; ++k) out.push_back({{0, 0, 0}, at(k), at(k + 1)});
    return out;
}

// Issue 3 test 4: dropped from contact under gravity, the sphere on the shared edge (or
// vertex) has one contact whose force follows the plane's to 1e-12 at every step and settles
// at m g.
void expect_same_as_plane(std::vector<Triangle> facets, Vec3 start) {
    const ParticleStore p = one_sphere(start);
    const auto s = settings(p, 0.7);
    engine::Simulation plane = on_plane(p, s), mesh = on_mesh(p, s, std::move(facets));
    const double weight = plane.particles().mass(0) * g;
    double worst = 0.0;
    for (int k = 0; k < 4000; ++k) {
        plane.step();
        mesh.step();
        const Vec3 f_plane = plane.plane_walls().force[0].force;
        const Vec3 f_mesh = mesh.mesh_walls().force[0].force;
        worst = std::max(worst, norm(f_mesh - f_plane) / weight);
        ASSERT_EQ(mesh.mesh_walls().contact_count[0], plane.plane_walls().contact_count[0])
            << "step " << k;
    }
    EXPECT_LT(worst, 1e-12);
    EXPECT_EQ(mesh.mesh_walls().contact_count[0], 1u);
    EXPECT_NEAR(mesh.mesh_walls().force[0].force.z / weight, 1.0, 1e-6);
    EXPECT_NEAR(plane.plane_walls().force[0].force.z / weight, 1.0, 1e-6);
}

TEST(MeshWall, SphereOnASharedEdgeFeelsThePlaneForce) {
    expect_same_as_plane(square(), {0.25 * radius, 0.25 * radius, radius});
}

TEST(MeshWall, SphereOnASharedVertexFeelsThePlaneForce) {
    expect_same_as_plane(fan(), {0.0, 0.0, radius});
}

// A sphere in the inside corner of a box of mesh faces: one contact per face it touches,
// each the force a plane wall in that face would give, and the touched facets' area.
TEST(MeshWall, SphereInACornerIsPushedByEachFaceItTouches) {
    const double side = 10 * radius, overlap_x = 2e-6, overlap_z = 3e-6, overlap_y = 1e-6;
    const Vec3 lo{0, 0, 0}, hi{side, side, side};
    struct Case {
        Vec3 centre;
        std::size_t faces;
    };
    for (const Case& c : {Case{{radius - overlap_x, 0.5 * side, radius - overlap_z}, 2},
                          Case{{radius - overlap_x, radius - overlap_y, radius - overlap_z}, 3}}) {
        const ParticleStore p = one_sphere(c.centre);
        auto s = settings(p, 0.0);
        s.gravity = {};
        std::vector<PlaneWall> planes;
        for (int a = 0; a < 3; ++a) {
            Vec3 n{};
            n[a] = 1.0;
            planes.push_back({"low", lo, n, {}, 1, {}});
        }
        const engine::Simulation reference(p, materials(0.5), contact::LawKind::hertz_mindlin, s,
                                           std::nullopt, planes);
        const engine::Simulation box(
            p, materials(0.5), contact::LawKind::hertz_mindlin, s, std::nullopt, {}, {},
            {MeshWall("box", TriangleMesh(TriangleMesh::box_faces(lo, hi)), 1)});
        const Vec3 expected = reference.particles().force[0];
        EXPECT_EQ(box.mesh_walls().contact_count[0], c.faces);
        EXPECT_LT(norm(box.particles().force[0] - expected), 1e-12 * norm(expected));
        for (std::size_t a = 0; a < c.faces; ++a)  // each face pushes along its normal
            EXPECT_GT(box.particles().force[0][a], 0.0);
        // One triangle of each touched face carries the contact (each half a face).
        EXPECT_NEAR(box.mesh_walls().contact_area[0] / (0.5 * side * side * c.faces), 1.0, 1e-12);
    }
}

// Issue 3 test 6: a box read back from STL gives the same trajectory as the built-in box,
// bit for bit: ASCII written with %.17g, and binary for corners that float32 holds exactly.
std::string write_stl(const std::filesystem::path& path, const std::vector<Triangle>& facets,
                      bool binary) {
    if (!binary) {
        std::FILE* f = std::fopen(path.c_str(), "w");
        std::fprintf(f, "solid box\n");
        for (const Triangle& t : facets) {
            std::fprintf(f, " facet normal 0 0 0\n  outer loop\n");
            for (const Vec3& v : {t.a, t.b, t.c})
                std::fprintf(f, "   vertex %.17g %.17g %.17g\n", v.x, v.y, v.z);
            std::fprintf(f, "  endloop\n endfacet\n");
        }
        std::fprintf(f, "endsolid box\n");
        std::fclose(f);
        return path.string();
    }
    std::ofstream out(path, std::ios::binary);
    const std::string header(80, ' ');
    out.write(header.data(), 80);
    auto put_u32 = [&](std::uint32_t v) {
        for (int i = 0; i < 4; ++i) out.put(static_cast<char>((v >> (8 * i)) & 0xff));
    };
    auto put_float = [&](double v) {
        const auto f = static_cast<float>(v);
        EXPECT_EQ(static_cast<double>(f), v) << "a corner float32 cannot hold";
        put_u32(std::bit_cast<std::uint32_t>(f));
    };
    put_u32(static_cast<std::uint32_t>(facets.size()));
    for (const Triangle& t : facets) {
        for (int i = 0; i < 3; ++i) put_float(0.0);  // the normal, ignored by readers
        for (const Vec3& v : {t.a, t.b, t.c})
            for (int i = 0; i < 3; ++i) put_float(v[i]);
        out.put(0);
        out.put(0);
    }
    return path.string();
}

TEST(MeshWall, MeshReadFromStlEqualsTheBuiltInMesh) {
    // Corners at multiples of 2^-7 m (exact in float32): a 7.8 mm box.
    const double side = 0x1p-7;
    const auto facets = TriangleMesh::box_faces({0, 0, 0}, {side, side, side});
    // Three spheres thrown into the corners and edges, frictional walls, dashpots off.
    ParticleStore p;
    p.add_sphere({1.5e-3, 1.5e-3, 2.0e-3}, radius, 2650, 0, {-0.8, -0.5, 0.3});
    p.add_sphere({6.0e-3, 4.0e-3, 1.2e-3}, radius, 2650, 0, {0.6, 0.4, -0.5}, {0, 300, 0});
    p.add_sphere({4.0e-3, 6.2e-3, 5.5e-3}, 0.8 * radius, 2650, 0, {-0.3, 0.7, 0.6});
    const auto s = settings(p, 0.0);
    auto run = [&](std::vector<Triangle> mesh) {
        engine::Simulation sim(p, materials(0.4), contact::LawKind::hertz_mindlin, s, std::nullopt,
                               {}, {}, {MeshWall("box", TriangleMesh(std::move(mesh)), 1)});
        for (int k = 0; k < 30000; ++k) sim.step();
        return sim;
    };
    const auto dir = std::filesystem::temp_directory_path() /
                     ("grainlab-mesh-wall-" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(dir);
    const engine::Simulation built = run(facets);
    EXPECT_GT(built.ledger().E_friction, 0.0);  // the spheres did slide on the walls
    for (bool binary : {false, true}) {
        const auto path = write_stl(dir / (binary ? "box.stl" : "box-ascii.stl"), facets, binary);
        const auto read = io::read_stl(path);
        ASSERT_EQ(read.size(), facets.size());
        const engine::Simulation imported = run(read);
        for (std::size_t i = 0; i < p.size(); ++i) {
            EXPECT_EQ(imported.particles().position[i], built.particles().position[i]);
            EXPECT_EQ(imported.particles().angular_velocity[i],
                      built.particles().angular_velocity[i]);
        }
        EXPECT_EQ(imported.ledger().W_boundary, built.ledger().W_boundary);
        EXPECT_EQ(imported.ledger().E_friction, built.ledger().E_friction);
    }
    std::filesystem::remove_all(dir);
}

// A settled sphere launched along x slides across the diagonal of the square, from one
// triangle onto the other: one contact throughout, the normal force continuous to 1e-9
// between steps, and the friction force too (the contact keeps its spring when its owner
// facet changes); both follow a sliding sphere on a plane to 1e-12.
TEST(MeshWall, SphereSlidingAcrossAnEdgeKeepsContinuousForces) {
    const double wall_friction = 0.3;
    ParticleStore p = one_sphere({-5e-5, 0.0, radius});
    {
        // Settled to rest (a residual bounce would show as a varying normal force).
        engine::Simulation settle = on_mesh(p, settings(p, 0.7), square(), wall_friction);
        for (int k = 0; k < 20000; ++k) settle.step();
        p.position[0] = settle.particles().position[0];
    }
    const double v0 = 0.05;
    p.velocity[0] = {v0, 0, 0};
    const auto s = settings(p, 0.0);
    engine::Simulation sim = on_mesh(p, s, square(), wall_friction);
    engine::Simulation plane(p, materials(wall_friction), contact::LawKind::hertz_mindlin, s,
                             std::nullopt, {{"floor", {0, 0, 0}, {0, 0, 1}, {}, 1, {}}});
    const double weight = sim.particles().mass(0) * g, friction = wall_friction * weight;
    Vec3 previous = sim.mesh_walls().force[0].force;
    double worst_normal = 0.0, worst_tangential = 0.0, worst_vs_plane = 0.0;
    bool crossed = false;
    // Sliding lasts 2 v0 / (7 mu g), about 4.9 ms; the sphere crosses the edge (x = y = 0)
    // after about 1 ms. The spring reaches the Coulomb limit in the first step.
    const int steps = static_cast<int>(2.4e-3 / s.time_step);
    for (int k = 0; k < steps; ++k) {
        sim.step();
        plane.step();
        const Vec3 f = sim.mesh_walls().force[0].force;
        ASSERT_EQ(sim.mesh_walls().contact_count[0], 1u) << "step " << k;
        if (k > 0) {
            worst_normal = std::max(worst_normal, std::abs(f.z - previous.z) / weight);
            worst_tangential = std::max(worst_tangential, std::abs(f.x - previous.x) / friction);
        }
        worst_vs_plane =
            std::max(worst_vs_plane, norm(f - plane.plane_walls().force[0].force) / weight);
        previous = f;
        crossed = crossed || sim.particles().position[0].x > 1e-5;
    }
    EXPECT_TRUE(crossed);
    EXPECT_NEAR(-previous.x / friction, 1.0, 1e-9);  // still sliding
    EXPECT_LT(worst_normal, 1e-9);
    EXPECT_LT(worst_tangential, 1e-9);
    EXPECT_LT(worst_vs_plane, 1e-12);
    EXPECT_LT(std::abs(sim.ledger().error()) / sim.ledger().largest_term(), 1e-6);
}

// Rolling without slip down a slope (gravity tilted by atan 0.1, well below the slip limit
// 7 mu / 2) across the same edge, starting at rest: the friction force is held by the tangential spring, which
// the contact keeps when its owner facet changes, so the mesh's force follows the plane's
// to 1e-12 of the weight through the crossing (a spring restarted from zero would be off by
// the whole friction force, 2/7 m g sin(theta)).
TEST(MeshWall, SphereRollingAcrossAnEdgeKeepsItsSpring) {
    const double wall_friction = 0.3, tilt = std::atan(0.1);
    // From 0.12 mm before the edge: the sphere also moves more than half the skin (0.1 mm),
    // so the lists are rebuilt on the way and the spring is carried over by (id, wall, facet).
    const ParticleStore p = one_sphere({-1.2e-4, 0.0, radius});
    auto s = settings(p, 0.0);
    s.gravity = Vec3{std::sin(tilt), 0.0, -std::cos(tilt)} * g;
    engine::Simulation sim = on_mesh(p, s, square(), wall_friction);
    engine::Simulation plane(p, materials(wall_friction), contact::LawKind::hertz_mindlin, s,
                             std::nullopt, {{"floor", {0, 0, 0}, {0, 0, 1}, {}, 1, {}}});
    const double weight = sim.particles().mass(0) * g;
    double worst_vs_plane = 0.0, mean_friction = 0.0;
    int steps = 0;
    for (; sim.particles().position[0].x < 2e-5 && steps < 200000; ++steps) {
        sim.step();
        plane.step();
        const Vec3 f = sim.mesh_walls().force[0].force;
        worst_vs_plane =
            std::max(worst_vs_plane, norm(f - plane.plane_walls().force[0].force) / weight);
        mean_friction -= f.x;
    }
    ASSERT_GT(sim.particles().position[0].x, 2e-5) << "the sphere did not cross the edge";
    EXPECT_GE(sim.neighbor_builds(), 2u);
    // Rolling: the spring holds 2/7 m g sin(theta) on average (it oscillates about it, undamped).
    mean_friction /= steps;
    EXPECT_NEAR(mean_friction / (2.0 / 7.0 * weight * std::sin(tilt)), 1.0, 0.05);
    EXPECT_LT(worst_vs_plane, 1e-12);
    EXPECT_LT(std::abs(sim.ledger().error()) / sim.ledger().largest_term(), 1e-6);
}

// A cube of six built-in box faces (two triangles each): fixed at the low sides, servos at
// the high sides (paper 000), around the jittered lattice gas of servo_walls_test.cpp.
contact::Material soft_grain() { return testing::grain({.shear_modulus = 1e9}); }
std::vector<contact::Material> soft_materials() {
    return testing::grain_and_frictionless_wall({.shear_modulus = 1e9});  // paper 000 walls
}

struct MeshCube {
    engine::Simulation sim;
    std::vector<PlaneWall> planes;  // the same box as plane walls
};

MeshCube mesh_cube(double target) {
    testing::LatticeSpec spec;
    spec.cells_per_side = 8;
    spec.spacing_ratio = 2.3;
    spec.jitter_ratio = 0.1;
    const auto sample = testing::lattice_sample(spec);
    const double side = sample.box.length.x, gap = 1e-4;
    const Vec3 lo{-gap, -gap, -gap}, hi{side + gap, side + gap, side + gap};
    boundary::WallServo servo;
    servo.active = true;
    servo.target_stress = target;
    servo.max_speed = 0.2;
    std::vector<MeshWall> faces;
    std::vector<PlaneWall> planes;
    for (int a = 0; a < 3; ++a) {
        const std::string axis(1, "xyz"[a]);
        Vec3 n{};
        n[a] = 1.0;
        faces.emplace_back("min" + axis,
                           TriangleMesh(TriangleMesh::box_face(lo, hi, a, TriangleMesh::Side::low)),
                           1);
        faces.emplace_back(
            "max" + axis, TriangleMesh(TriangleMesh::box_face(lo, hi, a, TriangleMesh::Side::high)),
            1, Vec3{}, servo);
        planes.push_back({"min" + axis, lo, n, {}, 1, {}});
        planes.push_back({"max" + axis, hi, -n, {}, 1, servo});
    }
    engine::SimulationSettings s;
    s.time_step = 0.2 * engine::estimate_time_step(contact::LawKind::hertz_mindlin, {soft_grain()},
                                                   sample.particles)
                            .stable;
    s.damping.local_coefficient = 0.3;
    return {engine::Simulation(sample.particles, soft_materials(), contact::LawKind::hertz_mindlin,
                               s, std::nullopt, {}, {}, faces),
            planes};
}

// The stress a servo face measures: its compression force over the area its servo loads.
double servo_stress(const engine::Simulation& sim, std::size_t w) {
    const auto& set = sim.mesh_walls();
    return set.walls[w].compression_force(set.force[w]) / set.contact_area[w];
}

TEST(MeshWall, BoxOfMeshFacesEnclosesThePlaneWallsVolume) {
    MeshCube cube = mesh_cube(1e5);
    const engine::Simulation planes(cube.sim.particles(), soft_materials(),
                                    contact::LawKind::hertz_mindlin, cube.sim.settings(),
                                    std::nullopt, cube.planes);
    const auto a = cube.sim.geometry(), b = planes.geometry();
    ASSERT_TRUE(a.volume().has_value());
    EXPECT_NEAR(*a.volume() / *b.volume(), 1.0, 1e-12);
    for (int axis = 0; axis < 3; ++axis)
        EXPECT_NEAR(*a.face_area(axis) / *b.face_area(axis), 1.0, 1e-12);
    for (const MeshWall& m : cube.sim.meshes())  // the box faces' servo axes point inwards
        EXPECT_LT(norm(m.servo_axis - m.mesh().facet_normal(0)), 1e-15);
}

TEST(MeshWall, CubeOfServoMeshFacesReaches100kPaWithAClosedLedger) {
    const double target = 1e5;
    MeshCube cube = mesh_cube(target);
    engine::Simulation& sim = cube.sim;
    const std::size_t servos[] = {1, 3, 5}, top = 5;
    auto settle = [&] {
        for (int k = 0; k < 80000; ++k) {
            sim.step();
            if (k % 100) continue;
            // At rest: translational energy only (rattlers touching frictionless walls alone
            // keep the spin they had, which loads nothing).
            bool reached = sim.ledger().E_kin_t < 1e-4 * sim.ledger().stored();
            for (std::size_t w : servos)
                reached = reached && std::abs(servo_stress(sim, w) / target - 1.0) < 0.005;
            if (reached) return true;
        }
        return false;
    };
    // Packed dense with a preparation friction of 0.1, then settled with the grains' 0.3, as
    // in servo_walls_test.cpp, so that the shear does not collapse a loose structure.
    auto preparation = soft_materials();
    preparation[0].friction = 0.1;
    sim.set_materials(preparation);
    ASSERT_TRUE(settle());
    sim.set_materials(soft_materials());
    ASSERT_TRUE(settle());
    for (std::size_t w : servos) {
        EXPECT_NEAR(servo_stress(sim, w) / target, 1.0, 0.01);
        // Both triangles of every face carry contacts: the area in contact is the face.
        EXPECT_NEAR(sim.mesh_walls().contact_area[w] / sim.meshes()[w].total_area(), 1.0, 1e-12);
    }
    // Love-Weber sees the faces' forces spread over the sample's cross-section, which is
    // smaller than the faces (they overhang the box once the servo faces have moved in).
    sim.step(true);
    for (int a = 0; a < 3; ++a) {
        const double expected =
            target * sim.mesh_walls().contact_area[servos[a]] / *sim.geometry().face_area(a);
        EXPECT_NEAR(sim.observation().stress[4 * a] / expected, 1.0, 0.02) << "axis " << a;
    }
    // Strain-controlled compression: the top face at constant velocity, the lateral servos
    // holding (stiffer, as in servo_walls_test.cpp), until 1% axial strain.
    for (auto& m : sim.meshes()) m.servo.relaxation = 0.8;
    sim.meshes()[top].servo.active = false;
    sim.meshes()[top].velocity = {0, 0, -0.005};
    sim.reset_ledger();
    const double height = *sim.geometry().extent[2];
    double worst_error = 0.0, worst_hold = 0.0, block[2] = {0, 0};
    int in_block = 0;
    while (*sim.geometry().extent[2] > 0.99 * height) {
        sim.step();
        worst_error = std::max(worst_error, std::abs(sim.ledger().error()));
        for (int k = 0; k < 2; ++k) block[k] += servo_stress(sim, servos[k]);
        if (++in_block == 100) {  // 100-step means, as the output rows report them
            for (double& sum : block) {
                worst_hold = std::max(worst_hold, std::abs(sum / 100 / target - 1.0));
                sum = 0.0;
            }
            in_block = 0;
        }
    }
    EXPECT_GT(servo_stress(sim, top), 1.1 * target);  // a deviator builds up
    EXPECT_LT(worst_hold, 0.01);
    EXPECT_GT(sim.ledger().W_boundary, 0.0);
    EXPECT_LT(worst_error / sim.ledger().W_boundary, 1e-6);
}

}  // namespace
}  // namespace grainlab
