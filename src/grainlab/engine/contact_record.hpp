#pragma once
// One contact of the present state with its forces, for output (VTK snapshots, fabric):
// a particle pair, or a particle and a wall.
#include <cstdint>

#include "grainlab/contact/contact_state.hpp"
#include "grainlab/core/vec3.hpp"

namespace grainlab::engine {

struct ContactRecord {
    std::uint32_t first = 0, second = 0;  // storage indices of i and j (ids: particles().id);
                                          // for a wall contact, second is the wall number
    std::int32_t wall = -1;               // wall number (planes, cylinders, meshes), or -1
    Vec3 branch;                          // from i's centre to the centre of j's image, or
                                          // to the contact point on the wall
    Vec3 normal;                          // unit, from i towards j (or the wall)
    double overlap = 0.0;
    Vec3 force_on_i;                // total contact force on i (j gets the opposite)
    double normal_force = 0.0;      // |Fn| >= 0
    double tangential_force = 0.0;  // |Ft|
    // At the Coulomb limit: the law slips, or the spring holds mu |Fn| to within
    // `coulomb_limit_tolerance` (relative), as it does after a slip in the last step.
    bool sliding = false;
};

inline constexpr double coulomb_limit_tolerance = 1e-9;

// The record of a contact the law has just evaluated (`r`, leaving `history`) between i and
// j (or wall `wall`, second = its number) with `friction` the pair's coefficient.
inline ContactRecord contact_record(std::uint32_t first, std::uint32_t second, std::int32_t wall,
                                    const Vec3& branch, const Vec3& normal, double overlap,
                                    const contact::ContactResponse& r,
                                    const contact::ContactHistory& history, double friction) {
    ContactRecord c;
    c.first = first;
    c.second = second;
    c.wall = wall;
    c.branch = branch;
    c.normal = normal;
    c.overlap = overlap;
    c.force_on_i = r.force_on_i;
    c.normal_force = r.normal_force;
    c.tangential_force = norm(r.force_on_i + normal * r.normal_force);
    const double limit = friction * r.normal_force;
    c.sliding = r.sliding || (limit > 0.0 && norm(history.tangential_force) >=
                                                 limit * (1.0 - coulomb_limit_tolerance));
    return c;
}

}  // namespace grainlab::engine
