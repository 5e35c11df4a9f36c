#include "grainlab/io/growth_reader.hpp"

#include <fmt/format.h>

#include "grainlab/io/equilibrium_reader.hpp"

namespace grainlab::io {

Growth read_growth(TableReader t) {
    namespace dim = dimension;
    t.accept_only({"factor", "pressure", "porosity", "void_ratio", "rate", "relaxation",
                   "porosity_tolerance", "friction", "stress_tolerance", "isotropy_tolerance",
                   "unbalanced_force_ratio", "kinetic_ratio"});
    Growth g;
    int given = 0;
    for (const char* key : {"factor", "pressure", "porosity", "void_ratio"}) given += t.has(key);
    if (given != 1)
        t.fail(given ? "factor" : "rate",
               "exactly one of factor, pressure, porosity and void_ratio",
               given ? fmt::format("{} of them", given) : std::string("none"));
    g.rate = t.quantity("rate", dim::rate, Bounds::positive());
    if (t.has("factor")) {
        g.factor = t.quantity("factor", dim::none, Bounds::closed_open(1.0, 10.0));
        // The other keys belong to a target; a fixed factor has neither servo nor end state.
        for (const char* key : {"relaxation", "porosity_tolerance", "friction", "stress_tolerance",
                                "isotropy_tolerance", "unbalanced_force_ratio", "kinetic_ratio"})
            if (t.has(key))
                t.fail(key, "no such key with a fixed factor (it belongs to a pressure or porosity "
                            "target)",
                       describe_node(*t.node(key)));
        return g;
    }
    if (t.has("pressure")) {
        g.target = Growth::Target::pressure;
        g.pressure = t.quantity("pressure", dim::pressure, Bounds::positive());
        g.relaxation = t.quantity_or("relaxation", dim::none, g.relaxation, Bounds::open_closed(0.0, 1.0));
    } else {
        g.target = Growth::Target::porosity;
        if (t.has("relaxation"))
            t.fail("relaxation", "no such key with a porosity target (the growth is set to land "
                                 "on the porosity)",
                   describe_node(*t.node("relaxation")));
        g.porosity = t.has("porosity") ? t.quantity("porosity", dim::none, Bounds::open(0.0, 1.0))
                                       : [&] {
                                             const double e = t.quantity("void_ratio", dim::none,
                                                                         Bounds::positive());
                                             return e / (1.0 + e);
                                         }();
    }
    if (t.has("porosity_tolerance") && g.target != Growth::Target::porosity)
        t.fail("porosity_tolerance", "porosity_tolerance only with a porosity or void_ratio target",
               describe_node(*t.node("porosity_tolerance")));
    g.porosity_tolerance = t.quantity_or("porosity_tolerance", dim::none, g.porosity_tolerance,
                                         Bounds::positive());
    g.friction = t.optional_quantity("friction", dim::none, Bounds::non_negative());
    read_equilibrium_criteria(t, g.criteria);
    return g;
}

}  // namespace grainlab::io
