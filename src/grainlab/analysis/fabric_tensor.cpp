#include "grainlab/analysis/fabric_tensor.hpp"

namespace grainlab::analysis {

namespace {
// Accumulates n (x) n of the directions whose flag is set (all, when flags is empty).
Fabric accumulate(std::span<const Vec3> directions, std::span<const std::uint8_t> flags) {
    Fabric f;
    for (std::size_t j = 0; j < directions.size(); ++j) {
        if (!flags.empty() && !flags[j]) continue;
        const double length = norm(directions[j]);
        if (length == 0.0) continue;
        const Vec3 n = directions[j] * (1.0 / length);
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) f.tensor[3 * a + b] += n[a] * n[b];
        ++f.contacts;
    }
    if (f.contacts == 0) return f;
    for (double& v : f.tensor) v /= static_cast<double>(f.contacts);  // eq 38, per contact
    f.eigenvalues = principal_values(f.tensor);
    f.deviatoric = f.eigenvalues[0] - f.eigenvalues[2];
    return f;
}
}  // namespace

Fabric fabric(std::span<const Vec3> directions) { return accumulate(directions, {}); }

Fabric sliding_fabric(const ContactSet& contacts) {
    contacts.require(contacts.sliding, "sliding");
    return accumulate(contacts.direction, contacts.sliding);
}

}  // namespace grainlab::analysis
