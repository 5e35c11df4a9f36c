#include "grainlab/io/vtk_contacts_writer.hpp"

#include <cstdint>
#include <numeric>
#include <vector>

#include "grainlab/io/vtk_xml.hpp"

namespace grainlab::io {

void write_vtk_contacts(std::ostream& out, const ParticleStore& p,
                        std::span<const engine::ContactRecord> contacts) {
    const std::size_t n = contacts.size();
    std::vector<Vec3> points, normals, forces;
    std::vector<ParticleId> ids;
    std::vector<double> normal_force, tangential_force, overlap;
    std::vector<std::uint8_t> sliding, wall_contact;
    std::vector<std::int32_t> wall_number;
    points.reserve(2 * n);
    ids.reserve(2 * n);
    for (const engine::ContactRecord& c : contacts) {
        points.push_back(p.position[c.first]);
        points.push_back(p.position[c.first] + c.branch);
        ids.push_back(p.id[c.first]);
        // A wall contact's second point lies on the wall: it carries the particle's id.
        ids.push_back(c.wall < 0 ? p.id[c.second] : p.id[c.first]);
        wall_contact.push_back(c.wall < 0 ? 0 : 1);
        wall_number.push_back(c.wall);
        normals.push_back(c.normal);
        forces.push_back(c.force_on_i);
        normal_force.push_back(c.normal_force);
        tangential_force.push_back(c.tangential_force);
        overlap.push_back(c.overlap);
        sliding.push_back(c.sliding ? 1 : 0);
    }
    fmt::memory_buffer text;
    vtk::begin_file(text, "PolyData");
    fmt::format_to(std::back_inserter(text),
                   "<Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"{}\" "
                   "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
                   "<CellData Scalars=\"normal_force\" Normals=\"normal\">\n",
                   2 * n, n);
    vtk::data_array<ParticleId>(text, "particle_ids", ids, 2);
    vtk::data_array<double>(text, "normal_force", normal_force);
    vtk::data_array<double>(text, "tangential_force", tangential_force);
    vtk::data_array(text, "normal", normals);
    vtk::data_array(text, "force", forces);
    vtk::data_array<double>(text, "overlap", overlap);
    vtk::data_array<std::uint8_t>(text, "sliding", sliding);
    vtk::data_array<std::uint8_t>(text, "wall_contact", wall_contact);
    vtk::data_array<std::int32_t>(text, "wall", wall_number);
    fmt::format_to(std::back_inserter(text), "</CellData>\n<Points>\n");
    vtk::data_array(text, "position", points);
    fmt::format_to(std::back_inserter(text), "</Points>\n<Lines>\n");
    std::vector<std::int64_t> connectivity(2 * n), offsets(n);
    std::iota(connectivity.begin(), connectivity.end(), std::int64_t{0});
    for (std::size_t k = 0; k < n; ++k) offsets[k] = static_cast<std::int64_t>(2 * k + 2);
    vtk::data_array<std::int64_t>(text, "connectivity", connectivity);
    vtk::data_array<std::int64_t>(text, "offsets", offsets);
    fmt::format_to(std::back_inserter(text), "</Lines>\n</Piece>\n");
    vtk::end_file(text, "PolyData");
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

}  // namespace grainlab::io
