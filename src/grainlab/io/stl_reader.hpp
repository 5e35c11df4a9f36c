#pragma once
// Reads a triangle mesh from an STL file, ASCII or binary, into facets for
// boundary::TriangleMesh. The corner order of each facet is kept (STL's right-hand rule gives
// the outward normal, the convention TriangleMesh uses); the stored facet normals are
// ignored, since many writers leave them zero.
//
// Binary is recognised by its layout, an 80-byte header and a facet count whose 50-byte
// records fill the file exactly, not by the leading "solid", which binary headers often
// carry too; otherwise the file must be ASCII starting with "solid".
#include <string>
#include <vector>

#include "grainlab/boundary/triangle_mesh.hpp"

namespace grainlab::io {

// scale multiplies every coordinate (1e-3 for a file in millimetres). Throws InputError,
// naming the file, when it cannot be opened, a binary file is truncated, the ASCII text is
// malformed (with the line), it holds no facets, a coordinate is not finite, or a facet is
// degenerate (zero area, with its index).
std::vector<boundary::Triangle> read_stl(const std::string& path, double scale = 1.0);

}  // namespace grainlab::io
