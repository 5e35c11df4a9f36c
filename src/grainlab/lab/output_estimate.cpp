#include "grainlab/lab/output_estimate.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "grainlab/io/stage_series_csv.hpp"
#include "grainlab/lab/stage_runner.hpp"

namespace grainlab::lab {
namespace {

// Measured on grainlab's own files, rounded up: a number in a CSV with its comma (the
// shortest form that reads back, up to 24 characters); a particle in sample-<stage>.csv
// (about 175 bytes), in a saved state with its contacts (about 160 bytes and 60 per
// contact, some 6 per particle in a dense packing) and in a VTK snapshot with its contacts.
constexpr std::uintmax_t bytes_per_number = 24;
constexpr std::uintmax_t bytes_per_particle_csv = 200;
constexpr std::uintmax_t bytes_per_particle_state = 560;
constexpr std::uintmax_t bytes_per_particle_vtk = 600;

}  // namespace

std::uintmax_t estimate_output_bytes(const io::Scenario& scenario, const engine::Simulation& sim) {
    const std::uintmax_t particles = sim.particles().size();
    // checkpoint-start.state, and the two checkpoint slots a test may hold.
    std::uintmax_t bytes = 3 * particles * bytes_per_particle_state;
    for (const io::Stage& stage : scenario.stages) {
        const auto steps = static_cast<std::uintmax_t>(stage_steps(stage, sim.settings().time_step));
        const auto columns = io::StageSeriesCsv::columns(io::SeriesLayout::of(sim, stage.protocol)).size();
        bytes += (steps / static_cast<std::uintmax_t>(stage.output_interval) + 2) * columns *
                 bytes_per_number;
        bytes += particles * (bytes_per_particle_csv + bytes_per_particle_state);
        if (stage.vtk_interval > 0)
            bytes += (steps / static_cast<std::uintmax_t>(stage.vtk_interval) + 2) * particles *
                     bytes_per_particle_vtk;
    }
    return bytes;
}

void warn_if_short_of_space(const std::filesystem::path& outdir, std::uintmax_t needed,
                            std::ostream& log) {
    std::error_code ec;
    const std::filesystem::space_info space = std::filesystem::space(outdir, ec);
    if (ec || space.available == static_cast<std::uintmax_t>(-1) || space.available >= needed)
        return;
    fmt::print(log,
               "grainlab: warning: {}: {:.3g} MB free, and the run may write up to {:.3g} MB; "
               "it stops with exit status 74 if the disk fills\n",
               outdir.string(), static_cast<double>(space.available) / 1e6,
               static_cast<double>(needed) / 1e6);
}

}  // namespace grainlab::lab
