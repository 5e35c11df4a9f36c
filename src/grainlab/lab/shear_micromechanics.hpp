#pragma once
// The micromechanics a shearing stage (an axial protocol) writes without post-processing
// (docs/output.md, docs/theory/micromechanics.md):
//   OUTDIR/roses/<stage>_end.csv    rose diagrams at the stage's last step
//   OUTDIR/roses/<stage>_peak.csv   rose diagrams at the peak, the observed step of the largest
//                                   eta = q / p' (the first one, if repeated): the peak is
//                                   only known afterwards, so the roses at the running
//                                   maximum are kept in memory and written at the end
//   OUTDIR/<stage>_work.csv         work equations and plastic dilatancy (work_equation_series)
// and, in the stage's results, "layers" (the representative-volume check at the last step),
// "peak_roses" and "work_equations" (the constants used and where each came from).
#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>

#include "grainlab/analysis/rose_diagram.hpp"
#include "grainlab/engine/simulation.hpp"
#include "grainlab/io/scenario.hpp"
#include "grainlab/io/series_row.hpp"
#include "grainlab/lab/shear_peak.hpp"

namespace grainlab::lab {

// G and kappa measured by earlier stages of the run (shear_probe: G_Pa, isotropic_probe:
// kappa), for the work equations of later shear stages.
struct MeasuredConstants {
    std::optional<double> shear_modulus, swelling_index;
    std::string shear_modulus_stage, swelling_index_stage;

    // Takes what a finished stage's results measured (a later measurement replaces an earlier).
    void learn(const std::string& stage, const nlohmann::ordered_json& results);
};

class ShearMicromechanics {
  public:
    // Whether a stage of `protocol` shears (the axial protocols). In the plane (2D) it writes
    // the x-y rose diagrams only: the layers along z and Cam Clay's work equations are of 3D
    // (docs/theory/two-dimensions.md).
    static bool applies(io::Protocol protocol);
    // Removes the files a stage of this name writes (before it runs again).
    static void remove_outputs(const std::filesystem::path& outdir, const std::string& stage);

    ShearMicromechanics(std::filesystem::path outdir, const io::Stage& stage);

    // At every observed step of the stage (the present state of `sim`).
    void observe(const engine::Simulation& sim);

    // The running peak (none before the first observed step), and the one an interrupted
    // test had reached, to go on from when it resumes.
    const std::optional<ShearPeak>& peak() const { return peak_; }
    void resume_from(const std::optional<ShearPeak>& peak) { peak_ = peak; }

    // At the end of the stage: writes the files and returns what goes into its results.
    // `results` are the stage's results so far (M_cs when it ends at critical state).
    nlohmann::ordered_json finish(const engine::Simulation& sim,
                                  std::span<const io::SeriesRow> rows,
                                  const nlohmann::ordered_json& results,
                                  const MeasuredConstants& measured) const;

  private:
    std::filesystem::path outdir_;
    const io::Stage& stage_;
    std::optional<ShearPeak> peak_;
};

}  // namespace grainlab::lab
