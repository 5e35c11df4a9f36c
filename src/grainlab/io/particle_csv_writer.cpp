#include "grainlab/io/particle_csv_writer.hpp"

#include <fmt/format.h>

#include <iterator>

namespace grainlab::io {

void write_particle_csv(std::ostream& out, const ParticleStore& p,
                        const std::vector<contact::Material>& materials) {
    fmt::memory_buffer text;
    // 2D ellipses add their other semi-axis and their orientation (particle_csv.hpp), so
    // that the file reads back as the sample.
    const bool ellipses = p.ellipses();
    fmt::format_to(std::back_inserter(text), "x,y,z,r,vx,vy,vz,wx,wy,wz,material{}\n",
                   ellipses ? ",b,angle" : "");
    // Storage order changes with spatial sorting; id order does not.
    for (std::size_t i : p.id_order()) {
        const Vec3 &x = p.position[i], &v = p.velocity[i], &w = p.angular_velocity[i];
        fmt::format_to(std::back_inserter(text), "{},{},{},{},{},{},{},{},{},{},{}", x.x, x.y,
                       x.z, p.radius[i], v.x, v.y, v.z, w.x, w.y, w.z,
                       materials[p.material[i]].name);
        if (ellipses)
            fmt::format_to(std::back_inserter(text), ",{},{}", p.semi_minor[i], p.orientation[i]);
        text.push_back('\n');
    }
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

}  // namespace grainlab::io
