#include "observed_row_cost.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <unistd.h>

#include "grainlab/engine/simulation.hpp"
#include "grainlab/io/series_row.hpp"
#include "grainlab/lab/vtk_snapshots.hpp"

namespace fs = std::filesystem;

namespace grainlab::bench {

namespace {

// Seconds per call of `once`, over `rows` calls.
double seconds_per(long rows, const std::function<void()>& once) {
    const auto start = std::chrono::steady_clock::now();
    for (long k = 0; k < rows; ++k) once();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() /
           static_cast<double>(rows);
}

}  // namespace

void run_observed_rows(const DensePacking& packing, long untimed, long rows, int threads) {
    engine::SimulationSettings settings;
    settings.time_step = packing.time_step;
    settings.skin = packing.skin;
    settings.gravity = packing.gravity;
    engine::Simulation sim(make_particles(packing), {packing.material},
                           contact::LawKind::hertz_mindlin, settings, packing.box);
    for (long s = 0; s < untimed; ++s) sim.step();

    const fs::path folder =
        fs::temp_directory_path() / fmt::format("grainlab-observed-rows-{}", ::getpid());
    double checksum = 0.0;  // keeps the rows' work from being optimised away
    const double plain = seconds_per(rows, [&] { sim.step(); });
    const double observed = seconds_per(rows, [&] { sim.step(true); });
    const double row = seconds_per(rows, [&] {
        sim.step(true);
        checksum += io::SeriesRow::of(sim).fabric_dev;
    });
    double with_vtk = 0.0;
    {
        lab::VtkSnapshots snapshots(folder, "bench", 1, sim.step_count());
        with_vtk = seconds_per(rows, [&] {
            sim.step(true);
            checksum += io::SeriesRow::of(sim).fabric_dev;
            snapshots.take(sim);
        });
    }
    fs::remove_all(folder);
    fmt::print(
        "OBSERVED_ROW N={} threads={} rows={} step_ms={:.3f} observed_step_ms={:.3f} "
        "row_ms={:.3f} row_with_vtk_ms={:.3f} row_cost_in_steps={:.2f} "
        "row_with_vtk_cost_in_steps={:.2f} checksum={:.3e}\n",
        packing.size(), threads, rows, plain * 1e3, observed * 1e3, row * 1e3, with_vtk * 1e3,
        (row - plain) / plain, (with_vtk - plain) / plain, checksum);
    std::fflush(stdout);
}

}  // namespace grainlab::bench
