#include "grainlab/lab/representative_layers.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace grainlab::lab {
namespace {

// Volume of a sphere of radius r centred at zc between the planes z = a and z = b (a < b):
// the integral of pi (r^2 - t^2) dt over the overlap of [a - zc, b - zc] with [-r, r].
double slice_volume(double zc, double r, double a, double b) {
    const double lo = std::max(a - zc, -r), hi = std::min(b - zc, r);
    if (hi <= lo) return 0.0;
    const auto primitive = [r](double t) { return r * r * t - t * t * t / 3.0; };
    return std::numbers::pi * (primitive(hi) - primitive(lo));
}

// (max - min) / mean; 0 for an empty or all-zero set.
double spread(const std::vector<double>& v) {
    if (v.empty()) return 0.0;
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    double sum = 0.0;
    for (double x : v) sum += x;
    const double mean = sum / static_cast<double>(v.size());
    if (mean == 0.0) return *hi == *lo ? 0.0 : std::numeric_limits<double>::infinity();
    return (*hi - *lo) / std::abs(mean);
}

}  // namespace

LayerCheck layer_check(const engine::Simulation& sim, const io::ContactColumns& contacts,
                       std::size_t layer_count) {
    const ParticleStore& particles = sim.particles();
    const engine::Observation& o = sim.observation();
    const auto& box = sim.box();
    const bool periodic_z = box && box->periodic[2];
    double z0 = 0.0, height = 0.0;
    if (periodic_z) {
        z0 = box->origin.z;
        height = box->length.z;
    } else {
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (std::size_t i = 0; i < particles.size(); ++i) {
            lo = std::min(lo, particles.position[i].z - particles.radius[i]);
            hi = std::max(hi, particles.position[i].z + particles.radius[i]);
        }
        z0 = lo;
        height = hi - lo;
    }
    LayerCheck check;
    if (!o.has_stress || !(o.volume > 0.0) || !(height > 0.0) || layer_count == 0) return check;
    const double thickness = height / static_cast<double>(layer_count);
    const double layer_volume = o.volume / static_cast<double>(layer_count);
    // Position in [0, height) along z, wrapped where z is periodic.
    const auto along = [&](double z) {
        double t = z - z0;
        if (periodic_z) t -= height * std::floor(t / height);
        return t;
    };
    const auto layer_of = [&](double z) {
        const double t = along(z);
        const auto k = static_cast<long long>(std::floor(t / thickness));
        return static_cast<std::size_t>(std::clamp(k, 0LL, static_cast<long long>(layer_count) - 1));
    };

    std::vector<double> solid(layer_count, 0.0);
    std::vector<analysis::StressTensor> moment(layer_count, analysis::StressTensor{});
    for (std::size_t i = 0; i < particles.size(); ++i) {
        const double r = particles.radius[i];
        const double zc = z0 + along(particles.position[i].z);
        for (std::size_t k = 0; k < layer_count; ++k) {
            const double a = z0 + thickness * static_cast<double>(k), b = a + thickness;
            solid[k] += slice_volume(zc, r, a, b);
            // A sphere across a periodic face has its other part at the far end.
            if (periodic_z)
                solid[k] += slice_volume(zc - height, r, a, b) + slice_volume(zc + height, r, a, b);
        }
    }
    for (const engine::ContactRecord& c : contacts.records) {
        const double arm = particles.radius[c.first] - 0.5 * c.overlap;
        const double z_contact = particles.position[c.first].z + arm * c.normal.z;
        analysis::StressTensor& m = moment[layer_of(z_contact)];
        const Vec3 force_on_j = c.force_on_i * -1.0;
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) m[3 * a + b] += force_on_j[a] * c.branch[b];
    }

    std::vector<double> p, q, e;
    for (std::size_t k = 0; k < layer_count; ++k) {
        SampleLayer layer;
        layer.z_lo = z0 + thickness * static_cast<double>(k);
        layer.z_hi = layer.z_lo + thickness;
        for (int a = 0; a < 9; ++a) layer.stress[a] = moment[k][a] / layer_volume;
        layer.p = analysis::mean_stress(layer.stress);
        layer.q = analysis::deviator_stress(layer.stress);
        layer.void_ratio = solid[k] > 0.0 ? (layer_volume - solid[k]) / solid[k]
                                          : std::numeric_limits<double>::infinity();
        p.push_back(layer.p);
        q.push_back(layer.q);
        e.push_back(layer.void_ratio);
        check.layers.push_back(layer);
    }
    check.p_spread = spread(p);
    check.q_spread = spread(q);
    check.void_ratio_spread = spread(e);
    check.representative = analysis::representative_volume(p, e);
    return check;
}

nlohmann::ordered_json LayerCheck::to_json() const {
    nlohmann::ordered_json p = nlohmann::ordered_json::array(), q = p, e = p, z = p;
    for (const SampleLayer& l : layers) {
        p.push_back(l.p);
        q.push_back(l.q);
        e.push_back(l.void_ratio);
        z.push_back({l.z_lo, l.z_hi});
    }
    return {{"axis", "z"},
            {"count", layers.size()},
            {"z_range_m", z},
            {"p_Pa", p},
            {"q_Pa", q},
            {"void_ratio", e},
            {"spread", {{"p", p_spread}, {"q", q_spread}, {"void_ratio", void_ratio_spread}}},
            {"coefficient_of_variation",
             {{"p", representative.stress.coefficient_of_variation},
              {"void_ratio", representative.void_ratio.coefficient_of_variation}}},
            {"max_relative_deviation",
             {{"p", representative.stress.max_relative_deviation},
              {"void_ratio", representative.void_ratio.max_relative_deviation}}}};
}

}  // namespace grainlab::lab
