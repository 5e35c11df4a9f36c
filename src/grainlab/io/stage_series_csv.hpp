#pragma once
// The time series of one stage, OUTDIR/<stage>.csv, with the DESIGN.md column names that
// apply: step,time; then, where the boundaries define the sample's volume, the strains from
// the stage's first row, sxx,syy,szz,sxy,sxz,syz,p,q,eta,void_ratio; then Z,Zm,
// sliding_fraction and the energy ledger; then, in this order where they apply
// (examples/README.md):
//   W_distortional,W_volumetric  a fully periodic box (booked by the deforming cell, paper
//                                002 eqs 6-7 and 13-14; zero while the cell does not deform)
//   inertia_number               where there is a volume
//   fabric_dev,fabric_dev_sliding
//   K0                           oedometer stages, where there is a volume
//   fabric_1,fabric_2,fabric_3   eigenvalues of the fabric tensor (paper 002, eq 38, over N_c),
//   fabric_sliding_1,..._3       largest first, of all and of the sliding contacts
//   rose_cv,rose_cv_dissipation  c_v of the 36 x-z and y-z rose bins: contacts, dissipation
//   gamma_xy,gamma_xz,gamma_yz   the cell's shear strains from the stage's first row
//   axial_strain_cumulative,     axial and volumetric strain since the first stage, where
//   eps_v_cumulative             there is a volume
//   wall_<name>_fx,_fy,_fz,      per wall: the force it exerts on the particles (N), the
//   _stress,_area,_position,     compressive stress its servo sees (Pa) over the area it
//   _contacts                    uses (m2), its position (m) and its particle contacts
// Numbers are written in the shortest form that reads back to the same double.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "grainlab/engine/simulation.hpp"
#include "grainlab/io/atomic_file.hpp"
#include "grainlab/io/scenario.hpp"
#include "grainlab/io/series_row.hpp"

namespace grainlab::io {

// Which optional columns a stage's series has, and the grain scale of its inertia number.
struct SeriesLayout {
    bool stress = false;            // strains, stresses, void ratio, inertia_number
    bool work_split = false;        // W_distortional, W_volumetric
    bool earth_pressure = false;    // K0
    double d50 = 0.0;               // m, median diameter of the grading by mass
    double particle_density = 0.0;  // kg/m3, mass-weighted mean
    std::vector<std::string> walls;  // names of the walls, whose columns close the row

    // For a stage of `protocol` run on `sim` (its particles as they are when it starts).
    static SeriesLayout of(const engine::Simulation& sim, Protocol protocol);
};

class StageSeriesCsv {
  public:
    StageSeriesCsv(const std::filesystem::path& path, const SeriesLayout& layout);

    static std::vector<std::string> columns(const SeriesLayout& layout);

    // Writes `row` and keeps it (the stage's results are extracted from its rows).
    void write_row(const SeriesRow& row);
    std::size_t rows() const { return written_.size(); }
    const std::vector<SeriesRow>& written() const { return written_; }
    // Largest inertia number written so far (0 without a volume).
    double peak_inertia_number() const { return peak_inertia_number_; }
    void commit() { file_.commit(); }

  private:
    AtomicFile file_;
    SeriesLayout layout_;
    std::vector<SeriesRow> written_;
    double peak_inertia_number_ = 0.0;
};

}  // namespace grainlab::io
