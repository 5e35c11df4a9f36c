#include "grainlab/lab/shear_micromechanics.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "grainlab/analysis/stress_invariants.hpp"
#include "grainlab/io/contact_columns.hpp"
#include "grainlab/io/rose_csv.hpp"
#include "grainlab/io/atomic_file.hpp"
#include "grainlab/lab/representative_layers.hpp"
#include "grainlab/lab/work_equation_series.hpp"

namespace grainlab::lab {

using json = nlohmann::ordered_json;

namespace {

std::string work_file(const std::string& stage) { return stage + "_work.csv"; }
std::string rose_file(const std::string& stage, const char* when) {
    return "roses/" + stage + "_" + when + ".csv";
}

void write_table(const std::filesystem::path& path, const WorkEquationTable& t) {
    io::AtomicFile file(path);
    fmt::memory_buffer text;
    auto out = std::back_inserter(text);
    fmt::format_to(out, "{}\n", fmt::join(t.names, ","));
    const std::size_t rows = t.columns.empty() ? 0 : t.columns.front().size();
    for (std::size_t r = 0; r < rows; ++r) {
        for (std::size_t c = 0; c < t.columns.size(); ++c)
            fmt::format_to(out, "{}{}", c ? "," : "", t.columns[c][r]);  // shortest round trip
        text.push_back('\n');
    }
    file.stream().write(text.data(), static_cast<std::streamsize>(text.size()));
    file.commit();
}

}  // namespace

void MeasuredConstants::learn(const std::string& stage, const json& results) {
    if (results.contains("G_Pa") && results["G_Pa"].is_number()) {
        shear_modulus = results["G_Pa"].get<double>();
        shear_modulus_stage = stage;
    }
    if (results.contains("kappa") && results["kappa"].is_number()) {
        swelling_index = results["kappa"].get<double>();
        swelling_index_stage = stage;
    }
}

bool ShearMicromechanics::applies(io::Protocol p) {
    return p == io::Protocol::drained_triaxial || p == io::Protocol::undrained_triaxial ||
           p == io::Protocol::oedometer || p == io::Protocol::shear_probe;
}

void ShearMicromechanics::remove_outputs(const std::filesystem::path& outdir,
                                         const std::string& stage) {
    for (const std::string& name :
         {work_file(stage), rose_file(stage, "end"), rose_file(stage, "peak")}) {
        std::filesystem::remove(outdir / name);
        std::filesystem::remove(outdir / (name + ".partial"));
    }
}

ShearMicromechanics::ShearMicromechanics(std::filesystem::path outdir, const io::Stage& stage)
    : outdir_(std::move(outdir)), stage_(stage) {}

void ShearMicromechanics::observe(const engine::Simulation& sim) {
    const double eta = analysis::stress_ratio(sim.observation().stress);
    if (peak_ && !(eta > peak_->stress_ratio)) return;
    // A new running maximum of q / p': these are the peak's roses until a higher one comes.
    peak_ = ShearPeak{eta, sim.step_count(),
                      analysis::rose_diagrams(io::ContactColumns::of(sim).set())};
}

json ShearMicromechanics::finish(const engine::Simulation& sim,
                                 std::span<const io::SeriesRow> rows, const json& results,
                                 const MeasuredConstants& measured) const {
    json out = json::object();
    const io::ContactColumns contacts = io::ContactColumns::of(sim);
    // In 2D the contacts lie in the x-y plane: its rose alone.
    const bool planar = sim.dimension() == 2;
    const auto planes = [planar](const std::array<analysis::RoseDiagram, 3>& roses) {
        return std::span<const analysis::RoseDiagram>(roses).first(planar ? 1 : 3);
    };
    io::write_rose_csv(outdir_ / rose_file(stage_.name, "end"),
                       planes(analysis::rose_diagrams(contacts.set())));
    if (peak_) {
        io::write_rose_csv(outdir_ / rose_file(stage_.name, "peak"), planes(peak_->roses));
        out["peak_roses"] = {{"step", peak_->step}, {"eta", peak_->stress_ratio}};
    }
    // The layers along z and Cam Clay's work equations (of the axisymmetric path) are of 3D.
    if (planar) return out;
    if (sim.observation().has_stress) out["layers"] = layer_check(sim, contacts).to_json();

    // M: given, or the stage's own critical state, or (an estimate) eta at its last row.
    const io::WorkEquationSettings& given = stage_.work_equations;
    WorkEquationConstants constants;
    json info = json::object();
    if (given.critical_state_ratio) {
        constants.critical_ratio = *given.critical_state_ratio;
        info["M_source"] = "scenario";
    } else if (results.contains("M_cs")) {
        constants.critical_ratio = results["M_cs"].get<double>();
        info["M_source"] = "critical state at the end of the stage (M_cs)";
    } else {
        constants.critical_ratio = analysis::stress_ratio(rows.back().observation.stress);
        info["M_source"] = "stress ratio at the last row (the stage did not reach a steady state)";
    }
    info["M"] = constants.critical_ratio;
    if (given.shear_modulus) {
        constants.shear_modulus = given.shear_modulus;
        info["G_source"] = "scenario";
    } else if (measured.shear_modulus) {
        constants.shear_modulus = measured.shear_modulus;
        info["G_source"] = fmt::format("stage '{}'", measured.shear_modulus_stage);
    } else {
        info["G_source"] = "none: elastic shear strain neglected";
    }
    if (constants.shear_modulus) info["G_Pa"] = *constants.shear_modulus;
    if (given.swelling_index) {
        constants.swelling_index = *given.swelling_index;
        info["kappa_source"] = "scenario";
    } else if (measured.swelling_index) {
        constants.swelling_index = *measured.swelling_index;
        info["kappa_source"] = fmt::format("stage '{}'", measured.swelling_index_stage);
    } else {
        info["kappa_source"] = "none: elastic volumetric strain neglected";
    }
    info["kappa"] = constants.swelling_index;
    constants.smoothing_half_width = static_cast<std::size_t>(given.smoothing_half_width);
    info["smoothing_half_width"] = constants.smoothing_half_width;
    try {
        if (rows.size() < 2) throw std::invalid_argument("fewer than two rows");
        write_table(outdir_ / work_file(stage_.name), work_equation_series(rows, constants));
        info["file"] = work_file(stage_.name);
    } catch (const std::invalid_argument& e) {
        info["skipped"] = e.what();  // e.g. p' not positive: the path cannot be split
    }
    out["work_equations"] = info;
    return out;
}

}  // namespace grainlab::lab
