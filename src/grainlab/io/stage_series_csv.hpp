#pragma once
// The time series of one stage, OUTDIR/<stage>.csv, with the DESIGN.md column names that
// apply: step,time; then, when the box is fully periodic (so the volume is known),
// sxx,syy,szz,sxy,sxz,syz,p,q,eta,void_ratio; then Z,Zm,sliding_fraction and the energy
// ledger. Numbers are written in the shortest form that reads back to the same double.
#include <filesystem>
#include <string>
#include <vector>

#include "grainlab/energy/energy_ledger.hpp"
#include "grainlab/engine/simulation.hpp"
#include "grainlab/io/atomic_file.hpp"

namespace grainlab::io {

class StageSeriesCsv {
  public:
    StageSeriesCsv(const std::filesystem::path& path, bool with_stress);

    static std::vector<std::string> columns(bool with_stress);

    void write_row(long long step, double time, const engine::Observation& observation,
                   const energy::EnergyLedger& ledger);
    std::size_t rows() const { return rows_; }
    void commit() { file_.commit(); }

  private:
    AtomicFile file_;
    bool with_stress_;
    std::size_t rows_ = 0;
};

}  // namespace grainlab::io
