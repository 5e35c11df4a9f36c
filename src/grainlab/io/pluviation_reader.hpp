#pragma once
// Reader of a scenario's [pluviation] table (2D): paper 003's hopper, plug, sieves and mold
// (prep/pluviation_apparatus.hpp; docs/theory/two-dimensions.md, "Multiple sieve
// pluviation"; its keys in examples/README.md).
#include "grainlab/contact/contact_model.hpp"
#include "grainlab/io/toml_reader.hpp"
#include "grainlab/prep/pluviation_apparatus.hpp"

namespace grainlab::io {

// [pluviation] hopper_width, opening, funnel_angle_deg = 45, hopper_height = "200 mm",
// drop_height, mold_width, mold_height, density_heights = 200, material (index given by the
// caller), and an optional [pluviation.sieves] wire_diameter, spacing, heights = [...], width
// (default the mold's); heights = [] leaves the sieves out.
prep::PluviationApparatus read_pluviation(TableReader t, contact::MaterialIndex material);

}  // namespace grainlab::io
