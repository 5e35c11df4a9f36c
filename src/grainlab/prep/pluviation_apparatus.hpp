#pragma once
// Paper 003's multiple sieve pluviation apparatus (section 4.1, figure 4.1) as mesh walls of the
// plane: a hopper of two vertical side walls and a funnel turned inwards from their bottoms, a
// plug across its opening, optional diffuser sieves of fixed discs (wires) in staggered layers,
// and a mold of two side walls on a floor. The mold's floor is y = 0 from x = 0 to the mold's
// width; the hopper is centred over it, its opening drop_height above the floor.
//
// Walls: "mold_floor", "mold_left", "mold_right" (flat, so that a 1-D compression or a biaxial
// test can follow in the mold, its side walls the lateral boundaries), "hopper", "plug" (removed
// at the start of a stage to let the grains rain) and, with sieves, "sieves". Each outline's face
// normals point to where the grains are.
#include <optional>
#include <vector>

#include "grainlab/boundary/mesh_wall.hpp"
#include "grainlab/contact/contact_model.hpp"
#include "grainlab/core/vec3.hpp"

namespace grainlab::prep {

struct DiffuserSieves {
    double wire_diameter = 0.0;  // m
    double spacing = 0.0;        // m, centre to centre within a layer
    // Heights of the layers' wire centres above the mold's floor (m); each layer is shifted by
    // half a spacing from the one before (the thesis's 45 degree turn of consecutive sieves).
    std::vector<double> heights;
    double width = 0.0;  // m, the span of a layer, centred on the mold (its wires within it)
};

struct PluviationApparatus {
    double hopper_width = 0.0;   // m, between the side walls
    double opening = 0.0;        // m, the funnel's opening
    double funnel_angle = 0.0;   // rad, of the funnel's sides from the horizontal
    double hopper_height = 0.0;  // m, of the side walls above the funnel
    double drop_height = 0.0;    // m, from the opening to the mold's floor
    double mold_width = 0.0;     // m
    double mold_height = 0.0;    // m, of the mold's side walls
    std::optional<DiffuserSieves> sieves;
    contact::MaterialIndex material = 0;
    // The deposit's density is averaged up to the centres of this many particles above its
    // centre (paper 003, section 4.3: 200).
    std::size_t density_heights = 200;

    double axis() const { return 0.5 * mold_width; }  // x of the hopper's centre line
    // Height of the funnel's top (the side walls' bottom) above the mold's floor.
    double funnel_top() const;
    // The hopper's inside above the funnel, where the grains are placed before they settle
    // against the plug (z from -1 to 1 m: ignored in 2D).
    std::pair<Vec3, Vec3> fill_region() const;
};

// The apparatus as mesh walls: the mold's three, hopper, plug, and sieves if any.
std::vector<boundary::MeshWall> pluviation_walls(const PluviationApparatus& a);

// The centres of each layer's wires, layer by layer.
std::vector<Vec3> sieve_wire_centres(const PluviationApparatus& a);

}  // namespace grainlab::prep
