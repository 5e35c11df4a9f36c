#include "dense_packing.hpp"

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "grainlab/core/errors.hpp"
#include "grainlab/io/particle_csv.hpp"

namespace grainlab::bench {
namespace {

using nlohmann::json;

// A value at a key of the side file, with the file and key named when it is absent or of
// the wrong type (the benchmark must not silently run with a default the peers did not use).
template <class T>
T required(const json& object, const std::string& key, const std::string& where) {
    if (!object.contains(key)) throw InputError(fmt::format("{}: missing key '{}'", where, key));
    try {
        return object.at(key).get<T>();
    } catch (const json::exception& e) {
        throw InputError(fmt::format("{}: key '{}': {}", where, key, e.what()));
    }
}

Vec3 required_vec3(const json& object, const std::string& key, const std::string& where) {
    const auto v = required<std::vector<double>>(object, key, where);
    if (v.size() != 3)
        throw InputError(
            fmt::format("{}: key '{}': expected 3 numbers, found {}", where, key, v.size()));
    return {v[0], v[1], v[2]};
}

}  // namespace

DensePacking read_dense_packing(const std::filesystem::path& prefix) {
    const std::string csv_path = prefix.string() + ".csv";
    const std::string json_path = prefix.string() + ".json";

    std::ifstream in(json_path);
    if (!in) throw InputError(fmt::format("{}: cannot open the packing description", json_path));
    json doc;
    try {
        doc = json::parse(in);
    } catch (const json::exception& e) {
        throw InputError(fmt::format("{}: {}", json_path, e.what()));
    }

    DensePacking p;
    p.box.origin = required_vec3(doc, "box_origin_m", json_path);
    p.box.length = required_vec3(doc, "periodic_box_m", json_path);
    p.box.periodic = {true, true, true};
    const json material = required<json>(doc, "material", json_path);
    const std::string material_where = json_path + " (material)";
    p.material.name = "peer_benchmark";
    p.material.shear_modulus = required<double>(material, "shear_modulus_Pa", material_where);
    p.material.poisson_ratio = required<double>(material, "poisson", material_where);
    p.material.density = required<double>(material, "density_kg_m3", material_where);
    p.material.friction = required<double>(material, "friction", material_where);
    p.material.restitution = required<double>(material, "restitution", material_where);
    p.time_step = required<double>(doc, "time_step_s", json_path);
    p.skin = required<double>(doc, "skin_m", json_path);
    p.gravity = required_vec3(doc, "gravity", json_path);
    p.untimed_steps = required<long>(doc, "untimed_steps", json_path);
    p.timed_steps = required<long>(doc, "timed_steps", json_path);

    for (const io::ParticleRecord& r : io::read_particle_csv(csv_path)) {
        p.position.push_back(r.position);
        p.radius.push_back(r.radius);
    }
    const auto expected = required<std::size_t>(doc, "particles", json_path);
    if (p.size() != expected)
        throw InputError(fmt::format("{}: {} particles, but {} announces {}", csv_path, p.size(),
                                     json_path, expected));
    return p;
}

DensePacking replicate(const DensePacking& packing, const std::array<int, 3>& copies) {
    DensePacking out = packing;
    out.position.clear();
    out.radius.clear();
    const std::size_t total = packing.size() * copies[0] * copies[1] * copies[2];
    out.position.reserve(total);
    out.radius.reserve(total);
    const Vec3 l = packing.box.length;
    for (int cz = 0; cz < copies[2]; ++cz)
        for (int cy = 0; cy < copies[1]; ++cy)
            for (int cx = 0; cx < copies[0]; ++cx) {
                const Vec3 shift{cx * l.x, cy * l.y, cz * l.z};
                for (std::size_t i = 0; i < packing.size(); ++i) {
                    // Wrap first so that every copy lies inside its own tile of the new box.
                    out.position.push_back(packing.box.wrap(packing.position[i]) + shift);
                    out.radius.push_back(packing.radius[i]);
                }
            }
    out.box.length = {l.x * copies[0], l.y * copies[1], l.z * copies[2]};
    return out;
}

ParticleStore make_particles(const DensePacking& packing) {
    ParticleStore particles;
    for (std::size_t i = 0; i < packing.size(); ++i)
        particles.add_sphere(packing.position[i], packing.radius[i], packing.material.density, 0);
    return particles;
}

}  // namespace grainlab::bench
