#include "grainlab/analysis/rose_diagram.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "grainlab/analysis/sample_statistics.hpp"

namespace grainlab::analysis {

namespace {
std::pair<int, int> plane_axes(RosePlane plane) {
    switch (plane) {
        case RosePlane::xy:
            return {0, 1};
        case RosePlane::xz:
            return {0, 2};
        case RosePlane::yz:
            return {1, 2};
    }
    throw std::invalid_argument("unknown rose-diagram plane");
}
}  // namespace

double rose_angle_degrees(const Vec3& direction, RosePlane plane) {
    const auto [a, b] = plane_axes(plane);
    const double u = direction[a], v = direction[b];
    if (u == 0.0 && v == 0.0) return -1.0;
    double angle = std::atan2(v, u) * 180.0 / std::numbers::pi;  // (-180, 180]
    if (angle < 0.0) angle += 180.0;
    if (angle >= 180.0) angle -= 180.0;
    return angle;
}

RoseDiagram rose_diagram(const ContactSet& contacts, RosePlane plane) {
    contacts.require(contacts.normal_force, "normal_force");
    contacts.require(contacts.tangential_force, "tangential_force");
    contacts.require(contacts.sliding, "sliding");
    contacts.require(contacts.friction_dissipation, "friction_dissipation");
    RoseDiagram rose;
    rose.plane = plane;
    std::array<std::size_t, RoseDiagram::bin_count> loaded{};  // contacts with |F_n| > 0
    for (std::size_t j = 0; j < contacts.size(); ++j) {
        const double angle = rose_angle_degrees(contacts.direction[j], plane);
        if (angle < 0.0) continue;
        const auto k = std::min(static_cast<std::size_t>(angle / RoseDiagram::bin_width_degrees),
                                RoseDiagram::bin_count - 1);
        RoseBin& bin = rose.bins[k];
        const double fn = contacts.normal_force[j], ft = contacts.tangential_force[j];
        ++bin.contacts;
        bin.sliding += contacts.sliding[j] ? 1 : 0;
        bin.mean_normal_force += fn;  // sums for now, means below
        bin.mean_tangential_force += ft;
        if (fn > 0.0) {
            bin.mean_force_ratio += ft / fn;
            ++loaded[k];
        }
        bin.friction_dissipation += contacts.friction_dissipation[j];
        ++rose.contacts;
    }
    for (std::size_t k = 0; k < RoseDiagram::bin_count; ++k) {
        RoseBin& bin = rose.bins[k];
        if (bin.contacts == 0) continue;
        const double n = static_cast<double>(bin.contacts);
        bin.mean_normal_force /= n;
        bin.mean_tangential_force /= n;
        bin.sliding_fraction = static_cast<double>(bin.sliding) / n;
        if (loaded[k] > 0) bin.mean_force_ratio /= static_cast<double>(loaded[k]);
    }
    return rose;
}

std::array<RoseDiagram, 3> rose_diagrams(const ContactSet& contacts) {
    return {rose_diagram(contacts, RosePlane::xy), rose_diagram(contacts, RosePlane::xz),
            rose_diagram(contacts, RosePlane::yz)};
}

std::vector<double> bin_values(std::span<const RoseDiagram> diagrams, double RoseBin::*quantity) {
    std::vector<double> values;
    values.reserve(diagrams.size() * RoseDiagram::bin_count);
    for (const RoseDiagram& rose : diagrams)
        for (const RoseBin& bin : rose.bins) values.push_back(bin.*quantity);
    return values;
}

std::vector<double> bin_values(std::span<const RoseDiagram> diagrams,
                               std::size_t RoseBin::*count) {
    std::vector<double> values;
    values.reserve(diagrams.size() * RoseDiagram::bin_count);
    for (const RoseDiagram& rose : diagrams)
        for (const RoseBin& bin : rose.bins) values.push_back(static_cast<double>(bin.*count));
    return values;
}

double contact_anisotropy(std::span<const RoseDiagram> planes) {
    return coefficient_of_variation(bin_values(planes, &RoseBin::contacts));
}

double dissipation_anisotropy(std::span<const RoseDiagram> planes) {
    return coefficient_of_variation(bin_values(planes, &RoseBin::friction_dissipation));
}

}  // namespace grainlab::analysis
