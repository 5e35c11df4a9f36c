#include "grainlab/io/sample_reader.hpp"

#include <fmt/format.h>

#include "grainlab/io/grading_reader.hpp"
#include "grainlab/io/input_file.hpp"
#include "grainlab/io/name_lookup.hpp"

namespace grainlab::io {

namespace {

namespace dim = dimension;

GasSample read_gas(TableReader t, const std::optional<std::pair<Vec3, Vec3>>& default_region,
                   const std::vector<contact::Material>& materials) {
    t.accept_only({"count", "void_ratio", "radius", "radius_min", "radius_max", "grading",
                   "radius_factor", "region_min", "region_max", "speed", "material", "semi_axes",
                   "layout"});
    GasSample g;
    const auto count = t.optional_integer("count", 1, 100'000'000);
    g.void_ratio = t.optional_quantity("void_ratio", dim::none, Bounds::positive());
    if (count && g.void_ratio) t.fail("void_ratio", "either count or void_ratio", "both");
    if (!count && !g.void_ratio)
        t.fail_missing("count", "an integer >= 1 (or void_ratio, with a grading)");
    if (g.void_ratio && !t.has("grading"))
        t.fail("void_ratio", "a grading to draw the spheres from (grading = {...})",
               "radius or radius_min and radius_max");
    g.count = count ? static_cast<std::size_t>(*count) : 0;
    auto radius = t.optional_quantity("radius", dim::length, Bounds::positive());
    const bool range = t.has("radius_min") || t.has("radius_max");
    if (radius && range) t.fail("radius", "either radius or radius_min and radius_max", "both");
    if (t.has("semi_axes")) {  // ellipses (2D, checked with the dimension)
        if (radius || range || t.has("grading"))
            t.fail("semi_axes", "either semi_axes or radius, radius_min and radius_max, grading",
                   "both");
        const toml::array* axes = t.node("semi_axes")->as_array();
        if (!axes || axes->size() != 2)
            t.fail("semi_axes", "two lengths, e.g. [\"2 mm\", \"1.5 mm\"]",
                   describe_node(*t.node("semi_axes")));
        double axis[2];
        for (std::size_t k = 0; k < 2; ++k)
            axis[k] = t.to_quantity(*axes->get(k), fmt::format("{}[{}]", t.path_of("semi_axes"), k),
                                    dim::length, Bounds::positive());
        radius = std::max(axis[0], axis[1]);
        g.semi_minor = std::min(axis[0], axis[1]);
    }
    if (t.has("layout")) {
        const std::string layout = t.string("layout");
        if (layout != "random" && layout != "rows")
            t.fail("layout", "\"random\" or \"rows\"", fmt::format("\"{}\"", layout));
        g.rows = layout == "rows";
    }
    if (t.has("grading") && (radius || range))
        t.fail("grading", "either a grading or radius (or radius_min and radius_max)", "both");
    if (t.has("grading")) {
        g.grading = read_grading(t.table("grading"));
    } else if (radius) {
        g.radius_min = g.radius_max = *radius;
    } else if (range) {
        g.radius_min = t.quantity("radius_min", dim::length, Bounds::positive());
        g.radius_max = t.quantity("radius_max", dim::length, Bounds::positive());
        if (g.radius_max < g.radius_min)
            t.fail("radius_max", fmt::format("a length >= radius_min = {} m", g.radius_min),
                   fmt::format("{} m", g.radius_max));
    } else {
        t.fail_missing("radius", "a length > 0 (or radius_min and radius_max, or a grading)");
    }
    const auto lo = t.optional_vector("region_min", dim::length);
    const auto hi = t.optional_vector("region_max", dim::length);
    const char* no_default = "a point [x, y, z] (there is no [box] or [pluviation])";
    if (!default_region && !lo) t.fail_missing("region_min", no_default);
    if (!default_region && !hi) t.fail_missing("region_max", no_default);
    g.region_min = lo ? *lo : default_region->first;
    g.region_max = hi ? *hi : default_region->second;
    for (int a = 0; a < 3; ++a)
        if (!(g.region_max[a] > g.region_min[a]))
            t.fail("region_max",
                   fmt::format("region_max[{0}] above region_min[{0}] = {1} m", a, g.region_min[a]),
                   fmt::format("{} m", g.region_max[a]));
    g.speed = t.quantity_or("speed", dim::speed, 0.0, Bounds::non_negative());
    g.radius_factor = t.quantity_or("radius_factor", dim::none, 1.0, Bounds::open_closed(0.0, 1.0));
    g.radius_min *= g.radius_factor;  // a uniform gas is drawn at the reduced size directly
    g.radius_max *= g.radius_factor;
    g.material = t.has("material") ? material_index(t, "material", materials) : 0;
    return g;
}

// A file named by key `key` of [sample], resolved against the scenario's folder.
std::filesystem::path sample_file(TableReader& t, std::string_view key,
                                  const std::filesystem::path& file, std::string& as_written) {
    as_written = t.string(key);
    const auto path = file.parent_path() / as_written;
    if (const auto why = why_not_a_file(path))
        t.fail(key,
               key == "csv" ? "an existing particle file (relative to the scenario)"
                            : "an existing state file (relative to the scenario)",
               fmt::format("\"{}\" ({})", as_written, *why));
    return path;
}

}  // namespace

std::variant<CsvSample, GasSample, StateSample> read_sample(
    TableReader t, const std::filesystem::path& file,
    const std::optional<std::pair<Vec3, Vec3>>& default_region,
    const std::vector<contact::Material>& materials) {
    t.accept_only({"csv", "allow_overlap", "material", "gas", "state"});
    const int kinds = int(t.has("csv")) + int(t.has("gas")) + int(t.has("state"));
    if (kinds > 1)
        t.fail(t.has("gas") ? "gas" : "state",
               "exactly one of sample.csv, [sample.gas] and sample.state", "more than one");
    if (kinds == 0)
        t.fail_missing("csv",
                       "exactly one of sample.csv = \"FILE\", [sample.gas] and "
                       "sample.state = \"FILE\"");
    if (!t.has("csv"))
        for (const char* key : {"allow_overlap", "material"})
            if (t.has(key))
                t.fail(key,
                       "no such key with [sample.gas] or sample.state (it applies to csv "
                       "samples)",
                       describe_node(*t.node(key)));
    if (t.has("gas")) return read_gas(t.table("gas"), default_region, materials);
    if (t.has("state")) {
        StateSample s;
        s.path = sample_file(t, "state", file, s.path_as_written);
        return s;
    }
    CsvSample c;
    c.path = sample_file(t, "csv", file, c.path_as_written);
    c.allow_overlap = t.boolean_or("allow_overlap", false);
    c.material = t.has("material") ? material_index(t, "material", materials) : 0;
    return c;
}

}  // namespace grainlab::io
