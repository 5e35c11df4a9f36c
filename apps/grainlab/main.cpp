// The grainlab command line: parses arguments and hands over to grainlab::lab.
//   grainlab run SCENARIO.toml -o OUTDIR [--threads N]
//                                          run all stages (exit 0, 2 bad input, 3 numerical)
//   grainlab check SCENARIO.toml           validate only (exit 0 or 2)
//   grainlab --version
#include <CLI/CLI.hpp>
#include <iostream>
#include <optional>
#include <string>

#include "grainlab/core/errors.hpp"
#include "grainlab/engine/threads.hpp"
#include "grainlab/lab/commands.hpp"

int main(int argc, char** argv) {
    CLI::App app{"grainlab: a virtual soil laboratory (discrete element method)", "grainlab"};
    app.set_version_flag("--version", std::string("grainlab ") + GRAINLAB_VERSION);
    app.require_subcommand(1);

    std::string run_scenario, run_outdir, check_scenario;
    CLI::App* run = app.add_subcommand("run", "run every stage of a scenario");
    run->add_option("scenario", run_scenario, "scenario file (TOML)")->required();
    run->add_option("-o,--output", run_outdir, "output folder")->required();
    std::optional<int> run_threads;
    run->add_option("--threads", run_threads,
                    "threads (default: OMP_NUM_THREADS, else 1); results do not depend on it")
        ->check(CLI::PositiveNumber);
    CLI::App* check = app.add_subcommand("check", "validate a scenario without running it");
    check->add_option("scenario", check_scenario, "scenario file (TOML)")->required();

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int status = app.exit(e);  // prints help, version or the usage error
        return status == 0 ? 0 : grainlab::exit_input_error;
    }
    if (*run) {
        grainlab::engine::set_thread_count(grainlab::engine::choose_thread_count(run_threads));
        return grainlab::lab::run_command(run_scenario, run_outdir, std::cerr);
    }
    return grainlab::lab::check_command(check_scenario, std::cout, std::cerr);
}
