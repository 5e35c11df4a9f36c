#pragma once
// Reads the laboratory protocol of a stage: protocol = "drained_triaxial" (or
// "undrained_triaxial", "oedometer", "isotropic", "shear_probe", "isotropic_probe") with its
// [stages.loading] and [stages.stop] tables (examples/README.md lists the keys).
#include "grainlab/io/scenario.hpp"
#include "grainlab/io/toml_reader.hpp"

namespace grainlab::io {

// Fills stage.protocol, stage.loading and stage.stop from the stage table `t` when it has a
// `protocol` key; throws InputError naming the file and key path.
void read_protocol(TableReader& t, Stage& stage);

}  // namespace grainlab::io
