#include "grainlab/io/consolidation_reader.hpp"

#include <optional>

#include "grainlab/io/equilibrium_reader.hpp"

namespace grainlab::io {

namespace dim = dimension;

Consolidation read_consolidation(TableReader t, const Scenario& scenario, const Stage& stage) {
    t.accept_only({"pressure", "friction", "stress_tolerance", "isotropy_tolerance",
                   "unbalanced_force_ratio", "kinetic_ratio", "target_void_ratio",
                   "void_ratio_tolerance", "friction_range", "max_trials", "inertia_number"});
    Consolidation c;
    c.pressure = t.quantity("pressure", dim::pressure, Bounds::positive());
    c.friction = t.optional_quantity("friction", dim::none, Bounds::non_negative());
    read_equilibrium_criteria(t, c.criteria);
    c.target_void_ratio = t.optional_quantity("target_void_ratio", dim::none, Bounds::positive());
    c.void_ratio_tolerance = t.quantity_or("void_ratio_tolerance", dim::none,
                                           c.void_ratio_tolerance, Bounds::positive());
    if (t.has("friction_range")) {
        if (!c.target_void_ratio)
            t.fail("friction_range", "friction_range only with target_void_ratio",
                   describe_node(*t.node("friction_range")));
        const auto* range = t.node("friction_range")->as_array();
        const auto number = [&](std::size_t k) -> std::optional<double> {
            if (!range || range->size() != 2) return std::nullopt;
            if (const auto v = (*range)[k].value<double>()) return *v;
            return std::nullopt;
        };
        const auto lo = number(0), hi = number(1);
        if (!lo || !hi || !(*lo >= 0.0) || !(*hi > *lo))
            t.fail("friction_range", "[low, high] with 0 <= low < high",
                   describe_node(*t.node("friction_range")));
        c.friction_range = {*lo, *hi};
    }
    if (c.target_void_ratio && c.friction)
        t.fail("friction", "either friction (a given mu_prep) or target_void_ratio (mu_prep "
                           "searched for), not both", "both");
    c.inertia_number = t.quantity_or("inertia_number", dim::none, c.inertia_number,
                                     Bounds::open_closed(0.0, 0.1));
    c.max_trials = static_cast<int>(t.optional_integer("max_trials", 3, 50).value_or(c.max_trials));
    // The sample must be loadable: a periodic box on every axis (the cell is servo-controlled)
    // or servo walls (their targets become p0).
    // (In 2D a box periodic along x and y: z is the unit thickness.)
    const bool periodic = scenario.box && scenario.box->periodic[0] && scenario.box->periodic[1] &&
                          (scenario.box->periodic[2] || scenario.simulation.dimension == 2);
    bool servo = false;
    for (const auto& w : scenario.walls) servo = servo || w.servo.active;
    for (const auto& w : scenario.cylinders) servo = servo || w.servo.active;
    for (const auto& w : scenario.meshes) servo = servo || w.servo.active;
    for (const auto& [k, s] : stage.wall_servos) servo = servo || s.active;
    for (const auto& [k, s] : stage.cylinder_servos) servo = servo || s.active;
    for (const auto& [k, s] : stage.mesh_servos) servo = servo || s.active;
    if (!periodic && !servo)
        t.fail("pressure",
               "a sample it can load: a box periodic on every axis, or walls with a servo "
               "(servo = { stress = ... } on the walls; consolidation sets their target)",
               "neither");
    if (periodic && servo)
        t.fail("pressure", "either a fully periodic box or servo walls, not both", "both");
    return c;
}

}  // namespace grainlab::io
