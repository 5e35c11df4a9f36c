// Simulation::wall_readings: what each wall does to the sample, as its servo sees it.
#include "grainlab/engine/simulation.hpp"

#include "grainlab/engine/servo_area.hpp"

namespace grainlab::engine {

std::vector<WallReading> Simulation::wall_readings() const {
    std::vector<WallReading> out;
    wall_readings(out);
    return out;
}

void Simulation::wall_readings(std::vector<WallReading>& out) const {
    const SampleGeometry g = geometry();
    std::size_t n = 0;
    auto read = [&](const auto& set, auto&& position_of) {
        for (std::size_t w = 0; w < set.walls.size(); ++w) {
            if (n == out.size()) out.emplace_back();
            WallReading& r = out[n++];
            r.name = set.walls[w].name;  // assigned into the element's storage
            r.force = {};
            r.normal_force = 0.0;
            if (w < set.force.size()) {
                r.force = set.force[w].force;
                r.normal_force = set.walls[w].compression_force(set.force[w]);
            }
            r.area = servo_area(set, w, g);
            r.stress = r.area > 0.0 ? r.normal_force / r.area : 0.0;
            r.position = position_of(set.walls[w]);
            r.contacts = w < set.contact_count.size() ? set.contact_count[w] : 0;
        }
    };
    read(planes_, [](const boundary::PlaneWall& p) { return dot(p.normal, p.point); });
    read(cylinders_, [](const boundary::CylinderWall& c) { return c.radius; });
    read(meshes_, [](const boundary::MeshWall& m) {
        if (const auto face = m.aligned_face()) return face->position;
        return dot(m.reference_point(), m.servo_axis);
    });
    out.resize(n);
}

}  // namespace grainlab::engine
