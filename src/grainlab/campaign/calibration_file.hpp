#pragma once
// A calibration file: a base scenario, its free parameters and the targets they are fitted
// to (grainlab calibrate, campaign/calibrate_command.hpp).
//
//   [calibration]
//   scenario = "paper001_cylinder_linear.toml"
//   algorithm = "bobyqa"          # bobyqa | cobyla | neldermead (NLopt's local, derivative-free)
//   initial_design = 6            # latin-hypercube points run in parallel first (>= 2)
//   seed = 1
//   max_evaluations = 30          # in all, the initial design included
//   time_budget = "7200 s"        # optional: no new evaluation after it
//   tolerance = 1e-3              # relative change of the objective that ends the search
//   threads = 1
//
//   [[parameters]]
//   name = "kn"
//   key = "materials[0].normal_stiffness"
//   range = ["1e5 N/m", "1e7 N/m"]
//   scale = "log"                 # or "linear"
//   # times = "kn": the key receives this parameter times parameter kn (a ratio ks/kn)
//
//   [[targets]]                   # a result of the run's summary (a results.csv column) ...
//   result = "shear.results.E50_Pa"
//   value = "11 MPa"              # or a bare number, in SI
//   weight = 1.0
//   [[targets]]                   # ... or a laboratory curve
//   curve = "wheat_q.csv"         # columns x and y, e.g. axial_strain,q
//   stage = "shear"
//   x = "axial_strain"
//   y = "q"
//   range = [0.0, 0.15]           # of x
//   weight = 1.0
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace grainlab::campaign {

struct Parameter {
    std::string name, key;
    double low = 0.0, high = 0.0;  // SI
    std::string unit;              // SI unit of the range, empty for bare numbers
    bool log_scale = false;
    int times = -1;  // index of the parameter it multiplies, -1: none
    // The parameter at u in [0, 1] (the optimiser's coordinate).
    double value_at(double u) const;
};

struct Target {
    std::string name;  // the result column, or the curve's stage.y
    double weight = 1.0;
    // A result.
    std::string result;
    double value = 0.0;
    // A curve.
    std::string stage, x, y;
    double x_min = 0.0, x_max = 0.0;
    std::vector<double> curve_x, curve_y;  // the laboratory points within the range
    bool is_curve() const { return !curve_x.empty(); }
};

struct CalibrationFile {
    std::filesystem::path file, scenario;
    std::string algorithm = "bobyqa";
    std::size_t initial_design = 6;
    std::uint64_t seed = 1;
    std::size_t max_evaluations = 30;
    std::optional<double> time_budget;  // s
    double tolerance = 1e-3;
    int threads = 1;
    std::vector<Parameter> parameters;
    std::vector<Target> targets;
};

// Throws InputError naming the file, the key path, what was expected and what was found.
CalibrationFile read_calibration(const std::filesystem::path& file);

}  // namespace grainlab::campaign
