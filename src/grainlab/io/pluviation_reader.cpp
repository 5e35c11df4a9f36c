#include "grainlab/io/pluviation_reader.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

namespace grainlab::io {

namespace dim = dimension;

namespace {

prep::DiffuserSieves read_sieves(TableReader t, const prep::PluviationApparatus& a) {
    t.accept_only({"wire_diameter", "spacing", "heights", "width"});
    prep::DiffuserSieves s;
    s.wire_diameter = t.quantity("wire_diameter", dim::length, Bounds::positive());
    s.spacing = t.quantity("spacing", dim::length, Bounds::positive());
    if (!(s.spacing > s.wire_diameter))
        t.fail("spacing", fmt::format("a spacing above the wire diameter ({} m)", s.wire_diameter),
               fmt::format("{} m", s.spacing));
    s.width = t.quantity_or("width", dim::length, a.mold_width, Bounds::positive());
    if (!(s.width >= s.wire_diameter))
        t.fail("width", fmt::format("a span of at least a wire ({} m)", s.wire_diameter),
               fmt::format("{} m", s.width));
    if (!t.has("heights"))
        t.fail_missing("heights", "the layers' heights, e.g. [\"160 mm\", \"180 mm\"]");
    const std::string path = t.path_of("heights");
    const toml::array& heights = t.array_at(*t.node("heights"), path, "an array of heights");
    for (std::size_t k = 0; k < heights.size(); ++k) {
        const std::string key_path = fmt::format("{}[{}]", path, k);
        const double y = t.to_quantity(*heights.get(k), key_path, dim::length, Bounds::positive());
        // Between the mold's walls and the hopper's opening, clear of both.
        const double r = 0.5 * s.wire_diameter;
        if (!(y - r > a.mold_height && y + r < a.drop_height))
            t.fail_node(heights.get(k), key_path,
                        fmt::format("a height between the mold's walls ({} m) and the hopper's "
                                    "opening ({} m), less the wire's radius",
                                    a.mold_height, a.drop_height),
                        fmt::format("{} m", y));
        s.heights.push_back(y);
        // Its wires clear of the earlier layers' (the same height twice, or layers closer
        // than their wires).
        prep::PluviationApparatus layers = a;
        layers.sieves = s;
        const std::vector<Vec3> wires = prep::sieve_wire_centres(layers);
        for (std::size_t i = 0; i < wires.size(); ++i)
            for (std::size_t j = i + 1; j < wires.size(); ++j)
                if (!(norm(wires[i] - wires[j]) > s.wire_diameter))
                    t.fail_node(heights.get(k), key_path,
                                fmt::format("a layer whose wires clear the other layers' (the "
                                            "wires are {} m across)",
                                            s.wire_diameter),
                                fmt::format("{} m, its wires within {:.3g} m of others", y,
                                            norm(wires[i] - wires[j])));
    }
    return s;
}

}  // namespace

prep::PluviationApparatus read_pluviation(TableReader t, contact::MaterialIndex material) {
    t.accept_only({"hopper_width", "opening", "funnel_angle_deg", "hopper_height", "drop_height",
                   "mold_width", "mold_height", "material", "density_heights", "sieves"});
    prep::PluviationApparatus a;
    a.material = material;
    a.hopper_width = t.quantity("hopper_width", dim::length, Bounds::positive());
    a.opening = t.quantity("opening", dim::length, Bounds::positive());
    if (!(a.opening < a.hopper_width))
        t.fail("opening", fmt::format("an opening narrower than the hopper ({} m)", a.hopper_width),
               fmt::format("{} m", a.opening));
    const double angle =
        t.quantity_or("funnel_angle_deg", dim::none, 45.0, Bounds::open(0.0, 90.0));
    a.funnel_angle = angle * std::numbers::pi / 180.0;
    a.hopper_height = t.quantity_or("hopper_height", dim::length, 0.2, Bounds::positive());
    a.mold_width = t.quantity("mold_width", dim::length, Bounds::positive());
    a.mold_height = t.quantity("mold_height", dim::length, Bounds::positive());
    a.drop_height = t.quantity("drop_height", dim::length, Bounds::positive());
    if (!(a.drop_height > a.mold_height))
        t.fail("drop_height",
               fmt::format("a drop above the mold's walls ({} m): the hopper hangs over the mold",
                           a.mold_height),
               fmt::format("{} m", a.drop_height));
    if (auto n = t.optional_integer("density_heights", 1))
        a.density_heights = static_cast<std::size_t>(*n);
    // heights = [] is the apparatus without its sieves (a campaign's level).
    if (auto s = t.optional_table("sieves")) a.sieves = read_sieves(*s, a);
    if (a.sieves && a.sieves->heights.empty()) a.sieves.reset();
    return a;
}

}  // namespace grainlab::io
