#include "grainlab/io/protocol_reader.hpp"

#include <fmt/format.h>

#include <array>
#include <string_view>
#include <utility>

#include "grainlab/analysis/inertia_number.hpp"
#include "grainlab/io/did_you_mean.hpp"
#include "grainlab/io/equilibrium_reader.hpp"

namespace grainlab::io {
namespace {

namespace dim = dimension;

constexpr std::array<std::pair<std::string_view, Protocol>, 6> protocols{{
    {"isotropic", Protocol::isotropic},
    {"drained_triaxial", Protocol::drained_triaxial},
    {"undrained_triaxial", Protocol::undrained_triaxial},
    {"oedometer", Protocol::oedometer},
    {"shear_probe", Protocol::shear_probe},
    {"isotropic_probe", Protocol::isotropic_probe},
}};

Protocol protocol_named(TableReader& t) {
    const std::string name = t.string("protocol");
    std::vector<std::string> names;
    for (const auto& [n, p] : protocols) {
        if (n == name) return p;
        names.emplace_back(n);
    }
    const auto guess = closest_match(name, names);
    t.fail("protocol", fmt::format("one of {}", fmt::join(names, ", ")),
           fmt::format("\"{}\"{}", name, guess ? fmt::format(" (did you mean \"{}\"?)", *guess) : ""));
}

bool axial(Protocol p) {
    return p == Protocol::drained_triaxial || p == Protocol::undrained_triaxial ||
           p == Protocol::oedometer || p == Protocol::shear_probe;
}

ProtocolLoading read_loading(TableReader t, Protocol p) {
    t.accept_only({"confining", "axial_strain_rate", "inertia_number", "max_strain_rate",
                   "extension", "max_platen_speed", "pressures",
                   "amplitude", "stress_tolerance", "isotropy_tolerance", "unbalanced_force_ratio",
                   "kinetic_ratio"});
    ProtocolLoading l;
    const bool drained = p == Protocol::drained_triaxial;
    if (drained) l.confining = t.quantity("confining", dim::pressure, Bounds::positive());
    else if (t.has("confining"))
        t.fail("confining", "confining only in a drained_triaxial stage (the others hold the "
                            "volume, the lateral strain, or the mean stress)",
               describe_node(*t.node("confining")));
    if (axial(p)) {
        const toml::node* rate = t.node("axial_strain_rate");
        if (rate && rate->value<std::string>() == "auto") {
            // Half the quasi-static limit: the rate follows p' from row to row, so the
            // inertia number of a row can exceed its target by a few per cent.
            l.target_inertia_number = t.quantity_or("inertia_number", dim::none,
                                                    0.5 * analysis::quasi_static_inertia_number,
                                                    Bounds::open_closed(0.0, 0.1));
            l.max_strain_rate = t.optional_quantity("max_strain_rate", dim::rate, Bounds::positive());
        } else {
            l.axial_strain_rate = t.quantity("axial_strain_rate", dim::rate, Bounds::positive());
            for (const char* key : {"inertia_number", "max_strain_rate"})
                if (t.has(key))
                    t.fail(key, "no such key with a given axial_strain_rate (it goes with "
                                "axial_strain_rate = \"auto\")",
                           describe_node(*t.node(key)));
        }
        l.extension = t.boolean_or("extension", false);
        l.max_platen_speed = t.optional_quantity("max_platen_speed", dim::speed, Bounds::positive());
    }
    if (p == Protocol::isotropic) {
        const toml::node* n = t.node("pressures");
        const toml::array* a = n ? n->as_array() : nullptr;
        if (!a || a->empty())
            t.fail("pressures", "a non-empty array of mean stresses, e.g. [\"200 kPa\", \"100 kPa\"]",
                   n ? describe_node(*n) : "nothing");
        for (std::size_t k = 0; k < a->size(); ++k)
            l.pressures.push_back(t.to_quantity(*a->get(k),
                                                fmt::format("{}[{}]", t.path_of("pressures"), k),
                                                dim::pressure, Bounds::positive()));
    }
    if (p == Protocol::shear_probe || p == Protocol::isotropic_probe)
        l.probe_amplitude = t.quantity_or("amplitude", dim::none, l.probe_amplitude,
                                          Bounds::open(0.0, 0.1));
    read_equilibrium_criteria(t, l.criteria);
    t.finish();  // keys another protocol would use
    return l;
}

StopCriteria read_stop(TableReader t) {
    t.accept_only({"axial_strain", "peak_drop", "steady_state", "steady_window",
                   "steady_stress_ratio_change", "steady_dilatancy_rate"});
    StopCriteria s;
    s.axial_strain = t.optional_quantity("axial_strain", dim::none, Bounds::open(0.0, 2.0));
    s.peak_drop = t.optional_quantity("peak_drop", dim::none, Bounds::open(0.0, 1.0));
    s.steady_state = t.boolean_or("steady_state", false);
    // Read with or without the stop: they also decide whether the stage reports phi_cs.
    analysis::SteadyStateCriteria& c = s.steady_criteria;
    c.window_axial_strain =
        t.quantity_or("steady_window", dim::none, c.window_axial_strain, Bounds::positive());
    c.max_stress_ratio_change = t.quantity_or("steady_stress_ratio_change", dim::none,
                                              c.max_stress_ratio_change, Bounds::positive());
    c.max_dilatancy_rate =
        t.quantity_or("steady_dilatancy_rate", dim::none, c.max_dilatancy_rate, Bounds::positive());
    t.finish();
    return s;
}

WorkEquationSettings read_work_equations(TableReader t) {
    t.accept_only({"critical_state_ratio", "shear_modulus", "swelling_index", "smoothing"});
    WorkEquationSettings w;
    w.critical_state_ratio =
        t.optional_quantity("critical_state_ratio", dim::none, Bounds::open(0.0, 3.0));
    w.shear_modulus = t.optional_quantity("shear_modulus", dim::pressure, Bounds::positive());
    w.swelling_index = t.optional_quantity("swelling_index", dim::none, Bounds::non_negative());
    w.smoothing_half_width = t.optional_integer("smoothing", 0).value_or(w.smoothing_half_width);
    t.finish();
    return w;
}

}  // namespace

const char* protocol_name(Protocol protocol) {
    if (protocol == Protocol::generic) return "generic";
    if (protocol == Protocol::consolidation) return "consolidation";
    for (const auto& [n, p] : protocols)
        if (p == protocol) return n.data();
    return "unknown";
}

void read_protocol(TableReader& t, Stage& stage) {
    if (!t.has("protocol")) {
        for (const char* key : {"loading", "stop", "work_equations"})
            if (t.has(key))
                t.fail(key, fmt::format("[stages.{}] only with protocol = \"...\"", key),
                       "no protocol");
        return;
    }
    if (stage.consolidate)
        t.fail("protocol", "either a protocol or [stages.consolidate], not both", "both");
    stage.protocol = protocol_named(t);
    if (!t.has("loading") && stage.protocol != Protocol::shear_probe &&
        stage.protocol != Protocol::isotropic_probe)
        t.fail_missing("loading", "a [stages.loading] table for the protocol");
    stage.loading = t.has("loading") ? read_loading(t.table("loading"), stage.protocol)
                                     : ProtocolLoading{};
    if (t.has("stop")) {
        if (!axial(stage.protocol))
            t.fail("stop", "[stages.stop] only in an axial protocol (the isotropic ones end at "
                           "equilibrium at their last pressure)",
                   "a stop table");
        stage.stop = read_stop(t.table("stop"));
    }
    if (t.has("work_equations")) {
        if (!axial(stage.protocol))
            t.fail("work_equations", "[stages.work_equations] only in an axial protocol (the "
                                     "work equations are those of a shear path)",
                   "a work_equations table");
        stage.work_equations = read_work_equations(t.table("work_equations"));
    }
    if (stage.protocol == Protocol::shear_probe && !stage.stop.axial_strain)
        stage.stop.axial_strain = stage.loading->probe_amplitude;
    if (stage.cell)
        for (const auto& axis : stage.cell->axes)
            if (axis.mode != boundary::AxisControl::fixed)
                t.fail("cell", "only relaxation and max_strain_rate in [stages.cell] of a protocol "
                               "stage (the protocol sets the axes)",
                       "an axis control");
}

}  // namespace grainlab::io
