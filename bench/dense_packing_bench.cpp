// Dense periodic packing benchmark, set up exactly like the peer runs in
// ../shared/bench/peers (LAMMPS, LIGGGHTS, YADE): the same packing, Hertz-Mindlin with
// tangential history, G = 29 GPa, nu = 0.2, rho = 2650, mu = 0.25, e = 0.5, dt = 2e-7 s,
// skin 0.2 mm, no gravity; untimed steps, then a timed stage. Figure of merit:
// particle-steps per second of the timed stage only. Prints one machine-readable RESULT
// line per run. A benchmark, not a test: nothing here judges the timings. With --prepare,
// the packing of N spheres is made here, the same kind as the peers' (graded_assembly.hpp,
// peer_like_packing), for sizes the peers' folder does not hold (e.g. 1,000).
//
// usage: grainlab_bench [N | PREFIX] [--packings DIR] [--untimed S] [--timed S]
//                       [--prepare [--seed S]] [--replicate K | KXxKYxKZ] [--repeat R]
//                       [--threads T] [--grading-ratio Q [--particles M]]
//                       [--observed-rows K]
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "dense_packing.hpp"
#include "graded_assembly.hpp"
#include "observed_row_cost.hpp"
#include "grainlab/core/errors.hpp"
#include "grainlab/energy/stage_balance.hpp"
#include "grainlab/engine/simulation.hpp"
#include "grainlab/engine/threads.hpp"
#include "grainlab/parallel/rank_team.hpp"
#include "grainlab/engine/time_step.hpp"

namespace fs = std::filesystem;
using namespace grainlab;

namespace {

constexpr std::string_view usage =
    "usage: grainlab_bench [N | PREFIX] [options]\n"
    "  N | PREFIX        packing size (reads PACKINGS/dense_N.csv and .json; default 10000)\n"
    "                    or a path prefix such that PREFIX.csv and PREFIX.json exist\n"
    "  --packings DIR    folder of dense_N.* (default: ../shared/bench/peers/packings\n"
    "                    relative to the repository root)\n"
    "  --untimed S       untimed steps before the timed stage (default: from the json)\n"
    "  --timed S         timed steps (default: from the json)\n"
    "  --prepare         prepare a dense periodic packing of N spheres like the peers'\n"
    "                    (radii 0.9-1.1 mm, frictionless compression to 1 MPa) with the\n"
    "                    material, time step, skin and step counts of PACKINGS/dense_10000\n"
    "  --seed S          seed of the prepared packing (default 1)\n"
    "  --replicate K     tile the periodic packing K x K x K times; KXxKYxKZ for a\n"
    "                    non-cubic tiling (e.g. 2x2x1 of the 50k packing = 200,000)\n"
    "  --repeat R        independent runs, each from the packing file state (default 1)\n"
    "  --threads T       OpenMP threads (only when the engine is built with OpenMP)\n"
    "  --grading-ratio Q instead of the packing: random assemblies (graded_assembly.hpp) of\n"
    "                    size ratio Q and of a narrow grading, same material, skin 0.1 d_min;\n"
    "                    prints the cost per contact of each and their ratio (GRADING lines)\n"
    "  --particles M     particles of those assemblies (default 20000)\n"
    "  --observed-rows K instead of the timed stage: K steps each without observing,\n"
    "                    observed, observed with a time-series row, and with a row and a\n"
    "                    VTK snapshot (OBSERVED_ROW line: the cost of each)\n";

struct Options {
    std::string packing = "10000";
    std::optional<fs::path> packings_dir;
    std::optional<long> untimed, timed;
    std::array<int, 3> copies{1, 1, 1};
    int repeat = 1;
    std::optional<int> threads;
    std::optional<double> grading_ratio;
    std::size_t graded_particles = 20000;
    std::optional<long> observed_rows;
    bool prepare = false;
    std::uint64_t seed = 1;
};

long parse_integer(std::string_view text, std::string_view flag, long minimum) {
    long value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || value < minimum)
        throw InputError(
            fmt::format("{}: expected an integer >= {}, found '{}'", flag, minimum, text));
    return value;
}

bool is_count(std::string_view text) {
    return !text.empty() &&
           std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); });
}

std::array<int, 3> parse_copies(const std::string_view text) {
    std::array<int, 3> copies{};
    if (text.find('x') == std::string_view::npos) {
        copies.fill(static_cast<int>(parse_integer(text, "--replicate", 1)));
        return copies;
    }
    std::string_view rest = text;
    for (int a = 0; a < 3; ++a) {
        const auto cut = rest.find('x');
        if ((a < 2) == (cut == std::string_view::npos))
            throw InputError(fmt::format("--replicate: expected K or KXxKYxKZ, found '{}'", text));
        copies[a] = static_cast<int>(parse_integer(rest.substr(0, cut), "--replicate", 1));
        rest = cut == std::string_view::npos ? std::string_view{} : rest.substr(cut + 1);
    }
    return copies;
}

Options parse_options(int argc, char** argv) {
    Options o;
    bool have_packing = false;
    for (int k = 1; k < argc; ++k) {
        const std::string_view arg = argv[k];
        auto value = [&]() -> std::string_view {
            if (k + 1 >= argc) throw InputError(fmt::format("{}: missing value", arg));
            return argv[++k];
        };
        if (arg == "-h" || arg == "--help") {
            fmt::print("{}", usage);
            std::exit(0);
        } else if (arg == "--packings") {
            o.packings_dir = fs::path(value());
        } else if (arg == "--untimed") {
            o.untimed = parse_integer(value(), arg, 0);
        } else if (arg == "--timed") {
            o.timed = parse_integer(value(), arg, 1);
        } else if (arg == "--prepare") {
            o.prepare = true;
        } else if (arg == "--seed") {
            o.seed = static_cast<std::uint64_t>(parse_integer(value(), arg, 0));
        } else if (arg == "--replicate") {
            o.copies = parse_copies(value());
        } else if (arg == "--repeat") {
            o.repeat = static_cast<int>(parse_integer(value(), arg, 1));
        } else if (arg == "--threads") {
            o.threads = static_cast<int>(parse_integer(value(), arg, 1));
        } else if (arg == "--grading-ratio") {
            o.grading_ratio = static_cast<double>(parse_integer(value(), arg, 1));
        } else if (arg == "--observed-rows") {
            o.observed_rows = parse_integer(value(), arg, 1);
        } else if (arg == "--particles") {
            o.graded_particles = static_cast<std::size_t>(parse_integer(value(), arg, 100));
        } else if (!arg.starts_with("-") && !have_packing) {
            o.packing = std::string(arg);
            have_packing = true;
        } else {
            throw InputError(fmt::format("unknown argument '{}'\n{}", arg, usage));
        }
    }
    if (o.prepare && !is_count(o.packing))
        throw InputError(
            fmt::format("--prepare: expected a number of spheres, found '{}'", o.packing));
    return o;
}

// The repository root is the nearest ancestor holding src/grainlab, searched from the
// working directory and from the executable (which normally sits in ROOT/build), so the
// default packing folder is found whichever folder the benchmark is started from.
std::optional<fs::path> repository_root() {
    std::vector<fs::path> starts{fs::current_path()};
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) starts.push_back(exe.parent_path());
    for (fs::path dir : starts) {
        for (; !dir.empty(); dir = dir.parent_path()) {
            if (fs::is_directory(dir / "src" / "grainlab") && fs::exists(dir / "CMakeLists.txt"))
                return dir;
            if (dir == dir.root_path()) break;
        }
    }
    return std::nullopt;
}

// `packing` is a size N (dense_N in the packing folder) or a path prefix.
fs::path packing_prefix(const Options& o, const std::string& packing) {
    if (!is_count(packing)) {
        fs::path prefix = packing;
        if (prefix.extension() == ".csv" || prefix.extension() == ".json")
            prefix.replace_extension();
        return prefix;
    }
    fs::path dir;
    if (o.packings_dir) {
        dir = *o.packings_dir;
    } else {
        const auto root = repository_root();
        if (!root)
            throw InputError(
                "cannot find the repository root for the default packing folder; pass "
                "--packings DIR");
        dir = *root / ".." / "shared" / "bench" / "peers" / "packings";
    }
    return fs::weakly_canonical(dir) / ("dense_" + packing);
}

std::string copies_text(const std::array<int, 3>& c) {
    return fmt::format("{}x{}x{}", c[0], c[1], c[2]);
}

int active_threads(const Options& o) {
    if (!engine::built_with_openmp() && o.threads && *o.threads != 1)
        std::fprintf(stderr,
                     "grainlab_bench: built without OpenMP, the engine runs on one thread; "
                     "--threads %d ignored\n",
                     *o.threads);
    return engine::set_thread_count(engine::choose_thread_count(o.threads));
}

double relative_balance_error(const energy::EnergyLedger& l) {
    return std::abs(energy::cumulative_relative_error(l));
}

struct RunFigures {
    double wall = 0.0;  // s, timed stage
    std::size_t timed_builds = 0, builds = 0;
    double worst_error = 0.0, final_error = 0.0;
    engine::Observation observation;
    double pressure = 0.0;
    double solid_fraction = 0.0;
    std::size_t bytes = 0, pair_bytes = 0, pairs = 0;
    double rebuild = 0.0;  // s, one neighbour-list build with its force evaluation (best of 3)
};

RunFigures measure(const bench::DensePacking& packing, long untimed, long timed) {
    const std::vector<contact::Material> materials{packing.material};
    engine::SimulationSettings settings;
    settings.time_step = packing.time_step;
    settings.skin = packing.skin;
    settings.gravity = packing.gravity;
    engine::Simulation sim(bench::make_particles(packing), materials,
                           contact::LawKind::hertz_mindlin, settings, packing.box);

    // The worst balance error over the whole run, not only at its end; reading the ledger
    // is a handful of flops per step, invisible next to the force loop.
    RunFigures f;
    f.worst_error = relative_balance_error(sim.ledger());
    for (long s = 0; s < untimed; ++s) {
        sim.step();
        f.worst_error = std::max(f.worst_error, relative_balance_error(sim.ledger()));
    }
    const std::size_t builds_before = sim.neighbor_builds();

    const auto start = std::chrono::steady_clock::now();
    for (long s = 0; s < timed; ++s) {
        sim.step();
        f.worst_error = std::max(f.worst_error, relative_balance_error(sim.ledger()));
    }
    const auto stop = std::chrono::steady_clock::now();
    f.wall = std::chrono::duration<double>(stop - start).count();
    f.timed_builds = sim.neighbor_builds() - builds_before;

    // One extra, untimed, observed step for the contact statistics: observing gathers
    // per-particle counts and the stress, which is not part of the figure of merit.
    sim.step(true);
    f.worst_error = std::max(f.worst_error, relative_balance_error(sim.ledger()));
    f.final_error = relative_balance_error(sim.ledger());
    f.observation = sim.observation();
    const engine::Observation& obs = f.observation;
    f.pressure =
        obs.has_stress ? (obs.stress[0] + obs.stress[4] + obs.stress[8]) / 3.0 : std::nan("");
    f.solid_fraction = 1.0 / (1.0 + obs.void_ratio);
    f.builds = sim.neighbor_builds();
    f.bytes = sim.bytes();
    f.pair_bytes = sim.pair_contacts().bytes();
    f.pairs = sim.pair_contacts().size();
    f.rebuild = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
        const auto before = std::chrono::steady_clock::now();
        sim.reset_ledger();  // rebuilds the lists; last, since it restarts the ledger
        f.rebuild = std::min(
            f.rebuild,
            std::chrono::duration<double>(std::chrono::steady_clock::now() - before).count());
    }
    return f;
}

void run_once(const bench::DensePacking& packing, const std::string& source, const Options& o,
              long untimed, long timed, int threads) {
    const RunFigures f = measure(packing, untimed, timed);
    const double n = static_cast<double>(packing.size());
    fmt::print(
        "RESULT N={} source={} replicate={} ranks={} threads={} untimed_steps={} steps={} "
        "wall_s={:.4f} "
        "particle_steps_per_s={:.4e} bytes_per_particle={:.1f} "
        "pair_list_bytes_per_particle={:.1f} Z={:.4f} pairs_per_particle={:.3f} "
        "pressure_Pa={:.4e} neighbor_builds={} timed_builds={} energy_error_rel={:.3e} "
        "energy_error_rel_max={:.3e} solid_fraction={:.4f}\n",
        packing.size(), source, copies_text(o.copies), parallel::RankTeam::world().size(),
        threads, untimed, timed, f.wall,
        n * static_cast<double>(timed) / f.wall, static_cast<double>(f.bytes) / n,
        static_cast<double>(f.pair_bytes) / n, f.observation.coordination,
        static_cast<double>(f.pairs) / n, f.pressure, f.builds, f.timed_builds, f.final_error,
        f.worst_error, f.solid_fraction);
    std::fflush(stdout);
}

// Cost per contact of a wide grading against a narrow one, both random assemblies made the
// same way (graded_assembly.hpp), timed steps including the list rebuilds they need.
void run_grading(const bench::DensePacking& reference, const Options& o, long untimed, long timed,
                 int threads) {
    double narrow_cost = 0.0, narrow_rebuild = 0.0;
    for (const double ratio : {1.0, *o.grading_ratio}) {
        bench::GradedAssemblySpec spec;
        spec.particles = o.graded_particles;
        spec.size_ratio = ratio;
        const double skin = 0.2 * spec.smallest_radius;  // 0.1 d_min, as the peers' 0.1 d
        const bench::DensePacking packing = bench::graded_assembly(spec, reference.material, skin);
        const RunFigures f = measure(packing, untimed, timed);
        const double contacts = static_cast<double>(f.observation.contacts);
        const double cost = f.wall / (static_cast<double>(timed) * contacts) * 1e9;
        const double rebuild = f.rebuild / contacts * 1e9;
        if (ratio == 1.0) {
            narrow_cost = cost;
            narrow_rebuild = rebuild;
        }
        double r_min = packing.radius[0], r_max = packing.radius[0];
        for (double r : packing.radius) {
            r_min = std::min(r_min, r);
            r_max = std::max(r_max, r);
        }
        fmt::print(
            "GRADING size_ratio={:.1f} N={} threads={} dt={:.3e} steps={} wall_s={:.4f} "
            "contacts={} Z={:.3f} solid_fraction={:.3f} pressure_Pa={:.3e} "
            "pairs_per_contact={:.3f} timed_builds={} "
            "ns_per_contact_step={:.2f} cost_vs_narrow={:.3f} rebuild_ns_per_contact={:.1f} "
            "rebuild_vs_narrow={:.3f} bytes_per_particle={:.1f} energy_error_rel_max={:.3e}\n",
            r_max / r_min, packing.size(), threads, packing.time_step, timed, f.wall,
            f.observation.contacts, f.observation.coordination,
            1.0 / (1.0 + f.observation.void_ratio), f.pressure,
            static_cast<double>(f.pairs) / contacts, f.timed_builds, cost, cost / narrow_cost,
            rebuild, rebuild / narrow_rebuild,
            static_cast<double>(f.bytes) / static_cast<double>(packing.size()), f.worst_error);
        std::fflush(stdout);
    }
}

}  // namespace

int main(int argc, char** argv) {
    // Under mpirun the ranks split the pair loop (parallel/rank_team.hpp); the first prints.
    parallel::RankTeam::start(argc, argv);
    const parallel::RankTeam& team = parallel::RankTeam::world();
    if (!team.root() && !std::freopen("/dev/null", "w", stdout)) return 1;
    try {
        const Options o = parse_options(argc, argv);
        // The peers' reference packing: the one run, or the one whose kind --prepare makes.
        const fs::path prefix = packing_prefix(o, o.prepare ? "10000" : o.packing);
        bench::DensePacking packing = bench::read_dense_packing(prefix);
        std::string source = prefix.filename().string();
        std::string origin = prefix.string();
        if (o.prepare) {
            const auto start = std::chrono::steady_clock::now();
            packing = bench::peer_like_packing(
                static_cast<std::size_t>(parse_integer(o.packing, "--prepare", 2)), packing,
                o.seed);
            const double seconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            source = fmt::format("prepared_{}_seed{}", packing.size(), o.seed);
            origin = fmt::format("prepared in {:.2f} s like {}, seed {},", seconds, prefix.string(),
                                 o.seed);
        }
        if (o.copies != std::array<int, 3>{1, 1, 1}) packing = bench::replicate(packing, o.copies);
        const long untimed = o.untimed.value_or(packing.untimed_steps);
        const long timed = o.timed.value_or(packing.timed_steps);
        const int threads = active_threads(o);

        const std::vector<contact::Material> materials{packing.material};
        const auto particles = bench::make_particles(packing);
        const auto estimate =
            engine::estimate_time_step(contact::LawKind::hertz_mindlin, materials, particles);
        fmt::print(
            "# grainlab dense packing benchmark: {} particles ({} tiled {}), periodic box "
            "{:.6g} x {:.6g} x {:.6g} m, hertz_mindlin G={:.4g} Pa nu={} rho={} mu={} e={}, "
            "dt={:.4g} s ({:.3f} of the stability estimate: {}), skin={:.4g} m\n",
            packing.size(), origin, copies_text(o.copies), packing.box.length.x,
            packing.box.length.y, packing.box.length.z, packing.material.shear_modulus,
            packing.material.poisson_ratio, packing.material.density, packing.material.friction,
            packing.material.restitution, packing.time_step, packing.time_step / estimate.stable,
            estimate.basis, packing.skin);
        std::fflush(stdout);
        for (int r = 0; r < o.repeat; ++r) {
            if (o.observed_rows)
                bench::run_observed_rows(packing, untimed, *o.observed_rows, threads);
            else if (o.grading_ratio)
                run_grading(packing, o, o.untimed.value_or(100), o.timed.value_or(500), threads);
            else
                run_once(packing, source, o, untimed, timed, threads);
        }
    } catch (const InputError& e) {
        std::fprintf(stderr, "grainlab_bench: %s\n", e.what());
        return exit_input_error;
    } catch (const NumericalError& e) {
        std::fprintf(stderr, "grainlab_bench: %s\n", e.what());
        return exit_numerical_error;
    }
    parallel::RankTeam::finish();
    return 0;
}
