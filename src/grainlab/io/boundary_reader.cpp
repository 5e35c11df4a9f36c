#include "grainlab/io/boundary_reader.hpp"

#include <fmt/format.h>

namespace grainlab::io {

namespace dim = dimension;

boundary::WallServo read_servo(TableReader t) {
    t.accept_only({"stress", "relaxation", "max_speed", "area", "active"});
    boundary::WallServo s;
    s.active = t.boolean_or("active", true);
    s.target_stress = t.quantity("stress", dim::pressure, Bounds::positive());
    s.relaxation = t.quantity_or("relaxation", dim::none, s.relaxation, Bounds::open_closed(0, 1));
    s.max_speed = t.quantity_or("max_speed", dim::speed, s.max_speed, Bounds::positive());
    const std::string area = t.optional_string("area").value_or("contact");
    if (area != "contact" && area != "wall")
        t.fail("area", "\"contact\" (the area in contact) or \"wall\" (the whole face)",
               fmt::format("\"{}\"", area));
    s.whole_wall_area = area == "wall";
    return s;
}

boundary::CellLoading read_cell_loading(TableReader t) {
    t.accept_only({"x", "y", "z", "relaxation", "max_strain_rate"});
    boundary::CellLoading c;
    const char* axes[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
        auto axis = t.optional_table(axes[a]);
        if (!axis) continue;
        axis->accept_only({"stress", "strain_rate"});
        const auto stress = axis->optional_quantity("stress", dim::pressure, Bounds::positive());
        const auto rate = axis->optional_quantity("strain_rate", dim::rate);
        if (stress && rate) axis->fail("strain_rate", "either stress or strain_rate", "both");
        if (!stress && !rate)
            axis->fail_missing("stress", "stress = \"100 kPa\" or strain_rate = \"1 /s\"");
        if (stress) c.axes[a] = {boundary::AxisControl::stress, 0.0, *stress};
        if (rate) c.axes[a] = {boundary::AxisControl::strain_rate, *rate, 0.0};
    }
    c.servo_relaxation =
        t.quantity_or("relaxation", dim::none, c.servo_relaxation, Bounds::open_closed(0, 1));
    c.max_strain_rate =
        t.quantity_or("max_strain_rate", dim::rate, c.max_strain_rate, Bounds::positive());
    return c;
}

boundary::CylinderWall read_cylinder(TableReader t, contact::MaterialIndex material) {
    boundary::CylinderWall c;
    c.name = t.string("name");
    c.axis_point = t.vector("axis_point", dim::length);
    c.radius = t.quantity("radius", dim::length, Bounds::positive());
    c.radial_velocity = t.quantity_or("radial_velocity", dim::speed, 0.0);
    c.material = material;
    if (auto servo = t.optional_table("servo")) c.servo = read_servo(*servo);
    return c;
}

}  // namespace grainlab::io
