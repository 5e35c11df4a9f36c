#include "grainlab/campaign/command_errors.hpp"
#include "grainlab/campaign/calibrate_command.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlopt.hpp>
#include <sstream>

#include "grainlab/campaign/calibration_file.hpp"
#include "grainlab/campaign/calibration_objective.hpp"
#include "grainlab/campaign/campaign_command.hpp"
#include "grainlab/campaign/design.hpp"
#include "grainlab/campaign/process_pool.hpp"
#include "grainlab/campaign/run_folder.hpp"
#include "grainlab/core/errors.hpp"
#include "grainlab/io/atomic_file.hpp"
#include "grainlab/io/folder_lock.hpp"
#include "grainlab/io/scenario_overrides.hpp"
#include "grainlab/lab/commands.hpp"
#include "grainlab/campaign/toml_input.hpp"

namespace grainlab::campaign {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

struct Point {
    std::vector<double> u;       // in the unit cube
    std::vector<double> values;  // the parameters, SI
    std::string phase;           // "initial" or the algorithm
    Evaluation result;
    std::string status;
};

// The --set overrides of the parameters' values (a ratio times the parameter it multiplies).
std::vector<io::ScenarioOverride> parameter_overrides(const CalibrationFile& cf,
                                                      const std::vector<double>& values) {
    std::vector<io::ScenarioOverride> out;
    for (std::size_t k = 0; k < values.size(); ++k) {
        const Parameter& p = cf.parameters[k];
        const double written =
            p.times >= 0 ? values[k] * values[static_cast<std::size_t>(p.times)] : values[k];
        out.push_back({p.key, value_text(written, p.unit)});
    }
    return out;
}

class Calibration {
  public:
    Calibration(CalibrationFile cf, const CalibrateOptions& options)
        : cf_(std::move(cf)), options_(options), binary_(grainlab_binary()),
          started_(std::chrono::steady_clock::now()) {
        const long cores = sysconf(_SC_NPROCESSORS_ONLN);
        jobs_ = options.jobs.value_or(std::max(1, static_cast<int>(cores) / cf_.threads));
    }

    // Runs the points (at most jobs_ at a time); their results in order.
    std::vector<Evaluation> evaluate(const std::vector<std::vector<double>>& us, const std::string& phase,
                                     std::ostream& log) {
        std::vector<std::size_t> index;
        std::vector<std::size_t> to_run;
        for (const auto& u : us) {
            Point p{u, parameter_values(u), phase, {}, "pending"};
            // A point asked again (NLopt starts where the initial design was best) is not rerun.
            if (const auto seen = std::find_if(points_.begin(), points_.end(),
                                               [&](const Point& q) { return q.values == p.values; });
                seen != points_.end()) {
                index.push_back(static_cast<std::size_t>(seen - points_.begin()));
                continue;
            }
            index.push_back(points_.size());
            const fs::path dir = run_dir(points_.size());
            if (options_.resume && summary_is_of(read_json(dir / "summary.json"), cf_.scenario, overrides(p.values)) &&
                read_json(dir / "summary.json").value("status", "") == "complete") {
                p.result = evaluate_run(dir, cf_.targets);
                p.status = "complete";
            } else {
                to_run.push_back(points_.size());
            }
            points_.push_back(p);
        }
        std::size_t next = 0;
        while (true) {
            while (!pool_.interrupted() && next < to_run.size() && pool_.running() < static_cast<std::size_t>(jobs_)) {
                const std::size_t k = to_run[next++];
                fs::create_directories(run_dir(k));
                pool_.start(std::to_string(k), run_arguments(binary_, cf_.scenario, run_dir(k), overrides(points_[k].values), cf_.threads),
                            run_dir(k) / "run.log");
            }
            const auto finished = pool_.wait_any();
            if (!finished) break;
            const std::size_t k = std::stoul(finished->id);
            points_[k].result = evaluate_run(run_dir(k), cf_.targets);
            points_[k].status = finished->exit_status == 0 ? "complete" : fmt::format("exit {}", finished->exit_status);
            report(k, log);
        }
        write_history();
        std::vector<Evaluation> out;
        for (std::size_t k : index) out.push_back(points_[k].result);
        return out;
    }

    const std::vector<Point>& points() const { return points_; }
    bool interrupted() const { return pool_.interrupted() != 0; }
    int signal() const { return pool_.interrupted(); }
    double elapsed() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    }
    std::vector<io::ScenarioOverride> overrides(const std::vector<double>& values) const {
        return parameter_overrides(cf_, values);
    }
    const CalibrationFile& file() const { return cf_; }

  private:
    std::vector<double> parameter_values(const std::vector<double>& u) const {
        std::vector<double> v;
        for (std::size_t k = 0; k < u.size(); ++k) v.push_back(cf_.parameters[k].value_at(u[k]));
        return v;
    }
    fs::path run_dir(std::size_t k) const {
        return options_.outdir / "evaluations" / fmt::format("{:03}", k + 1);
    }
    void report(std::size_t k, std::ostream& log) const {
        std::vector<std::string> values;
        for (std::size_t i = 0; i < cf_.parameters.size(); ++i)
            values.push_back(fmt::format("{} = {:.4g}", cf_.parameters[i].name, points_[k].values[i]));
        fmt::print(log, "calibrate: {:03} ({}) {}: objective {:.6g} ({})\n", k + 1, points_[k].phase,
                   fmt::join(values, ", "), points_[k].result.objective, points_[k].status);
    }
    void write_history() const {
        std::string out = "evaluation,phase";
        for (const Parameter& p : cf_.parameters) out += "," + p.name;
        out += ",status,objective";
        for (const Target& t : cf_.targets) out += "," + t.name + (t.is_curve() ? "_rms" : "");
        out += "\n";
        for (std::size_t k = 0; k < points_.size(); ++k) {
            const Point& p = points_[k];
            out += fmt::format("{:03},{}", k + 1, p.phase);
            for (double v : p.values) out += fmt::format(",{}", v);
            out += fmt::format(",{},{}", p.status, p.result.objective);
            for (std::size_t t = 0; t < cf_.targets.size(); ++t)
                out += t < p.result.target_values.size() ? fmt::format(",{}", p.result.target_values[t]) : ",";
            out += "\n";
        }
        io::write_file_atomically(options_.outdir / "history.csv", out);
    }

    CalibrationFile cf_;
    CalibrateOptions options_;
    std::string binary_;
    int jobs_ = 1;
    ProcessPool pool_;
    std::vector<Point> points_;
    std::chrono::steady_clock::time_point started_;
};

nlopt::algorithm nlopt_algorithm(const std::string& name) {
    if (name == "cobyla") return nlopt::LN_COBYLA;
    if (name == "neldermead") return nlopt::LN_NELDERMEAD;
    return nlopt::LN_BOBYQA;
}

// The base scenario with the best parameters set, as TOML.
std::string best_scenario(const CalibrationFile& cf, const std::vector<io::ScenarioOverride>& best,
                          double objective) {
    toml::table document = read_toml_file(cf.scenario, "scenario file");
    io::apply_overrides(document, best, cf.scenario.string());
    std::ostringstream out;
    out << "# " << cf.scenario.string() << " with the parameters grainlab calibrate fitted to "
        << cf.file.string() << " (objective " << fmt::format("{:.6g}", objective) << "):\n";
    for (const auto& o : best) out << "#   " << o.text() << "\n";
    out << "\n" << document << "\n";
    return out.str();
}

// The base scenario checked at each point of the initial design.
int plan(const CalibrationFile& cf, std::ostream& log) {
    const auto points = latin_hypercube_points(cf.initial_design, cf.parameters.size(), cf.seed);
    std::size_t invalid = 0;
    for (std::size_t k = 0; k < points.size(); ++k) {
        std::vector<double> values;
        for (std::size_t i = 0; i < cf.parameters.size(); ++i)
            values.push_back(cf.parameters[i].value_at(points[k][i]));
        std::ostringstream quiet, errors;
        const int status =
            lab::check_command(cf.scenario, quiet, errors, parameter_overrides(cf, values));
        fmt::print(log, "  initial point {}: {}{}", k + 1, status == 0 ? "valid\n" : "invalid: ",
                   status == 0 ? "" : errors.str());
        invalid += status != 0;
    }
    fmt::print(log, "{} of {} initial points valid\n", points.size() - invalid, points.size());
    return invalid == 0 ? 0 : exit_some_variants_failed;
}

}  // namespace

int calibrate_command(const CalibrateOptions& options, std::ostream& log) {
    return exit_status_of(log, [&]() -> int {
        CalibrationFile cf = read_calibration(options.file);
        cf.scenario = fs::absolute(cf.scenario);
        if (options.plan) return plan(cf, log);
        std::error_code ec;
        fs::create_directories(options.outdir / "evaluations", ec);
        if (ec)
            throw InputError(fmt::format("{}: cannot create the calibration folder: {}",
                                         options.outdir.string(), ec.message()));
        io::FolderLock lock(options.outdir);
        Calibration calibration(cf, options);
        const std::size_t n = cf.parameters.size();
        fmt::print(log, "calibrate {}: {} parameters, {} targets; {} initial points, then {} up "
                        "to {} evaluations in all\n",
                   options.file.string(), n, cf.targets.size(), cf.initial_design, cf.algorithm,
                   cf.max_evaluations);
        const auto initial = latin_hypercube_points(cf.initial_design, n, cf.seed);
        const auto first = calibration.evaluate(initial, "initial", log);
        std::size_t best = 0;
        for (std::size_t k = 1; k < first.size(); ++k)
            if (first[k].objective < first[best].objective) best = k;
        const double initial_best = first[best].objective;
        std::vector<double> x = initial[best];
        double found = initial_best;
        std::string stop = "the initial design used the evaluation budget";
        const std::size_t remaining = cf.max_evaluations - cf.initial_design;
        if (remaining > 0 && !calibration.interrupted()) {
            nlopt::opt opt(nlopt_algorithm(cf.algorithm), static_cast<unsigned>(n));
            opt.set_lower_bounds(std::vector<double>(n, 0.0));
            opt.set_upper_bounds(std::vector<double>(n, 1.0));
            opt.set_maxeval(static_cast<int>(remaining));
            opt.set_ftol_rel(cf.tolerance);
            // A step of a stratum of the initial design: the search starts at that scale.
            opt.set_initial_step(std::vector<double>(n, 0.5 / static_cast<double>(cf.initial_design)));
            struct Context {
                Calibration* calibration;
                nlopt::opt* opt;
                std::ostream* log;
                std::string phase;
            } context{&calibration, &opt, &log, cf.algorithm};
            opt.set_min_objective(
                [](const std::vector<double>& u, std::vector<double>&, void* data) {
                    auto* c = static_cast<Context*>(data);
                    if (c->calibration->interrupted() ||
                        (c->calibration->file().time_budget &&
                         c->calibration->elapsed() > *c->calibration->file().time_budget)) {
                        c->opt->force_stop();
                        return failed_objective;
                    }
                    return c->calibration->evaluate({u}, c->phase, *c->log).front().objective;
                },
                &context);
            try {
                const nlopt::result r = opt.optimize(x, found);
                stop = r == nlopt::FTOL_REACHED      ? "the objective changed by less than the tolerance"
                       : r == nlopt::MAXEVAL_REACHED ? "the evaluation budget was spent"
                       : r == nlopt::FORCED_STOP     ? "stopped (time budget or signal)"
                                                     : fmt::format("NLopt result {}", static_cast<int>(r));
            } catch (const nlopt::forced_stop&) {
                stop = "stopped (time budget or signal)";
            } catch (const std::exception& e) {
                stop = fmt::format("the search stopped: {}", e.what());
            }
        }
        // The best evaluation of all (NLopt's x is the best it saw, the initial points too).
        const auto& points = calibration.points();
        std::size_t best_point = 0;
        for (std::size_t k = 1; k < points.size(); ++k)
            if (points[k].result.objective < points[best_point].result.objective) best_point = k;
        const Point& winner = points[best_point];
        json parameters = json::object();
        for (std::size_t k = 0; k < n; ++k) parameters[cf.parameters[k].name] = winner.values[k];
        const auto best_overrides = calibration.overrides(winner.values);
        json overrides = json::array();
        for (const auto& o : best_overrides) overrides.push_back(o.text());
        // What was fitted to what, for the report (share/grainlab/report_calibration.py):
        // the parameters' ranges and the targets, a curve's laboratory points included.
        json parameter_specs = json::array();
        for (const Parameter& p : cf.parameters)
            parameter_specs.push_back({{"name", p.name},
                                       {"key", p.key},
                                       {"low", p.low},
                                       {"high", p.high},
                                       {"unit", p.unit},
                                       {"scale", p.log_scale ? "log" : "linear"}});
        json target_specs = json::array();
        for (const Target& t : cf.targets) {
            json spec = {{"name", t.name}, {"weight", t.weight}};
            if (t.is_curve()) {
                json points = json::array();
                for (std::size_t k = 0; k < t.curve_x.size(); ++k)
                    points.push_back({t.curve_x[k], t.curve_y[k]});
                spec.update({{"stage", t.stage}, {"x", t.x}, {"y", t.y}, {"points", points}});
            } else {
                spec.update({{"result", t.result}, {"value", t.value}});
            }
            target_specs.push_back(spec);
        }
        json summary = {{"calibration_file", cf.file.string()},
                        {"scenario", cf.scenario.string()},
                        {"algorithm", cf.algorithm},
                        {"evaluations", points.size()},
                        {"initial_best_objective", initial_best},
                        {"best_objective", winner.result.objective},
                        {"best_evaluation", fmt::format("{:03}", best_point + 1)},
                        {"best_parameters", parameters},
                        {"best_overrides", overrides},
                        {"stopped_because", stop},
                        {"parameters", parameter_specs},
                        {"targets", target_specs}};
        io::write_file_atomically(options.outdir / "calibration.json", summary.dump(2) + "\n");
        if (!winner.result.complete) {
            fmt::print(log, "calibrate: no evaluation completed ({}); see {}\n", stop,
                       (options.outdir / "history.csv").string());
            return calibration.interrupted() ? 128 + calibration.signal() : exit_some_variants_failed;
        }
        io::write_file_atomically(options.outdir / "best.toml",
                                  best_scenario(cf, best_overrides, winner.result.objective));
        fmt::print(log, "calibrate: best objective {:.6g} at evaluation {:03} (initial design's "
                        "best {:.6g}) after {} evaluations: {}; {}\n",
                   winner.result.objective, best_point + 1, initial_best, points.size(), stop,
                   (options.outdir / "best.toml").string());
        return calibration.interrupted() ? 128 + calibration.signal() : 0;
    });
}

}  // namespace grainlab::campaign
