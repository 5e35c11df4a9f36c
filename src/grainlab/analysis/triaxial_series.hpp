#pragma once
// The columns of a triaxial (or oedometer) stage time series that the macro-parameter
// extractions read, as views over the stage's arrays. Compression positive: strains grow in
// compression, eps_v > 0 is contraction; stresses in Pa. The shear starts at sample 0.
//
// An extraction reads only the columns it needs; each column it reads must be present and
// as long as axial_strain (std::invalid_argument otherwise). Columns it does not read may be
// left empty.
#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>

namespace grainlab::analysis {

struct TriaxialSeries {
    std::span<const double> axial_strain;       // eps_a (eps_1)
    std::span<const double> volumetric_strain;  // eps_v = eps_1 + eps_2 + eps_3
    std::span<const double> sigma1;             // major (axial) principal stress
    std::span<const double> sigma3;             // minor (radial) principal stress
    std::span<const double> q;                  // deviator stress (paper 002, eq 10)
    std::span<const double> p;                  // mean effective stress p' (eq 11)
    // A biaxial test in the plane (docs/theory/two-dimensions.md): eps_v = eps_1 + eps_3,
    // p' = (sigma1 + sigma3) / 2, q = sigma1 - sigma3.
    bool planar = false;

    std::size_t size() const { return axial_strain.size(); }

    // Throws unless `column` has one value per axial-strain sample (and there are some).
    void require(std::span<const double> column, const char* name) const {
        if (axial_strain.empty()) throw std::invalid_argument("time series has no samples");
        if (column.size() != axial_strain.size())
            throw std::invalid_argument(std::string("time series column ") + name + " has " +
                                        std::to_string(column.size()) + " values, expected " +
                                        std::to_string(axial_strain.size()));
    }
};

// Radial strain of an axisymmetric sample: eps_v = eps_a + 2 eps_r; in the plane the
// lateral strain, eps_v = eps_a + eps_r.
inline double radial_strain(double axial_strain, double volumetric_strain, bool planar = false) {
    return (volumetric_strain - axial_strain) / (planar ? 1.0 : 2.0);
}

// Linear interpolation of `column` at fractional position i + t between samples i and i + 1.
inline double interpolate(std::span<const double> column, std::size_t i, double t) {
    return column[i] + t * (column[i + 1] - column[i]);
}

}  // namespace grainlab::analysis
