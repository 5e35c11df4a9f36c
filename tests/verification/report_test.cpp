// `grainlab report` end to end: the figures of a tiny periodic-cell consolidation and shear
// (each a valid, non-blank PNG embedded in report.html), the report `run` makes at its end,
// an interrupted run, a failed rerun that leaves no stale report, two runs overlaid, the
// critical-state line fitted to synthetic steady end points (M, Gamma, lambda exact), and bad
// folders (exit 2 naming the path).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// 60 Hertz spheres consolidated by the periodic cell's servo to P, then sheared at constant
// axial strain rate with the lateral stresses held (examples/periodic_triaxial.toml, tiny).
std::string tiny_triaxial(const std::string& pressure) {
    const std::string cell =
        "x = { stress = \"" + pressure + "\" }\ny = { stress = \"" + pressure + "\" }\n";
    return R"([simulation]
law = "hertz_mindlin"
seed = 3
[damping]
local = 0.3
[[materials]]
name = "sand"
density = "2670 kg/m3"
shear_modulus = "1 GPa"
poisson_ratio = 0.2
friction = 0.3
[box]
min = [0, 0, 0]
max = ["5.6 mm", "5.6 mm", "5.6 mm"]
[sample.gas]
count = 60
radius_min = "0.5 mm"
radius_max = "0.7 mm"
[[stages]]
name = "consolidate"
steps = 6000
output_interval = 200
[stages.cell]
)" + cell + "z = { stress = \"" +
           pressure + R"(" }
max_strain_rate = "100 /s"
[[stages]]
name = "shear"
steps = 4000
output_interval = 200
[stages.cell]
)" + cell + "z = { strain_rate = \"10 /s\" }\n";
}

// The figures every stage with stresses gets (docs/report.md).
const std::vector<std::string> figure_kinds{"stress", "volumetric", "energy", "energy-error",
                                            "coordination"};

std::string base64(const std::string& bytes) {
    static const char* alphabet =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
        unsigned value = 0;
        for (std::size_t k = 0; k < 3; ++k)
            value = (value << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
        for (std::size_t k = 0; k < 4; ++k)
            out += k <= n ? alphabet[(value >> (18 - 6 * k)) & 63] : '=';
    }
    return out;
}

unsigned big_endian(const std::string& bytes, std::size_t at) {
    unsigned v = 0;
    for (std::size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(bytes[at + k]);
    return v;
}

class Report : public grainlab::testing::ScratchDirTest {
  protected:
    void SetUp() override {
        ScratchDirTest::SetUp();
        static const bool matplotlib =
            std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") == 0;
        if (!matplotlib)
            GTEST_SKIP() << "/usr/bin/python3 has no matplotlib (Debian: python3-matplotlib)";
    }

    // Runs `grainlab ARGS` in the scratch folder, stderr to LOG; returns the exit status.
    int grainlab(const std::string& args, const std::string& log = "log") {
        const std::string command = "cd \"" + dir_.string() + "\" && \"" GRAINLAB_BINARY "\" " +
                                    args + " >/dev/null 2>" + log;
        const int raw = std::system(command.c_str());
        return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    }

    void run_tiny(const std::string& name, const std::string& pressure,
                  const std::string& flags = "--no-report") {
        write(name + ".toml", tiny_triaxial(pressure));
        ASSERT_EQ(grainlab("run " + name + ".toml -o " + name + " " + flags), 0)
            << slurp(dir_ / "log");
    }

    json manifest(const fs::path& outdir) {
        return json::parse(slurp(dir_ / outdir / "report/manifest.json"));
    }

    // Each figure of each stage is a PNG (signature, IHDR, sensible size), is not blank (the
    // manifest counts the distinct colours drawn; a blank canvas has one) and is embedded,
    // byte for byte, in report.html. Returns the manifest's curves per file.
    std::map<std::string, int> expect_figures(const fs::path& outdir,
                                              const std::vector<std::string>& stages) {
        const std::string html = slurp(dir_ / outdir / "report.html");
        const json m = manifest(outdir);
        std::map<std::string, int> curves;
        for (const json& f : m.at("figures")) curves[f.at("file")] = f.at("curves").get<int>();
        for (const auto& stage : stages)
            for (const auto& kind : figure_kinds) {
                const std::string name = stage + "-" + kind + ".png";
                SCOPED_TRACE(name);
                const std::string png = slurp(dir_ / outdir / "report" / name);
                if (png.size() < 33) {
                    ADD_FAILURE() << "missing or shorter than a PNG header: " << png.size();
                    continue;
                }
                EXPECT_EQ(png.substr(0, 8), "\x89PNG\r\n\x1a\n");
                EXPECT_EQ(png.substr(12, 4), "IHDR");
                EXPECT_GE(big_endian(png, 16), 300u);  // width, pixels
                EXPECT_GE(big_endian(png, 20), 200u);  // height
                EXPECT_GT(png.size(), 4000u);          // a blank figure compresses to ~2 kB
                EXPECT_NE(html.find("data:image/png;base64," + base64(png)), std::string::npos);
                bool listed = false;
                for (const json& f : m.at("figures"))
                    if (f.at("file") == name) {
                        listed = true;
                        EXPECT_GT(f.at("colours").get<int>(), 2);
                        EXPECT_GE(f.at("curves").get<int>(), 1);
                    }
                EXPECT_TRUE(listed);
            }
        return curves;
    }
};

TEST_F(Report, RunEndsWithAReportOfEveryStage) {
    run_tiny("dense", "500 kPa", "");
    const auto curves = expect_figures("dense", {"consolidate", "shear"});
    EXPECT_FALSE(manifest("dense").at("partial").get<bool>());
    const std::string html = slurp(dir_ / "dense/report.html");
    // The isotropic stage has its compression curve, e against log p', the shear none.
    EXPECT_EQ(curves.count("consolidate-compression.png"), 1u);
    EXPECT_EQ(curves.count("shear-compression.png"), 0u);
    // Energy in two panels: work and dissipation, stored and kinetic energy.
    EXPECT_GE(curves.at("shear-energy.png"), 4);
    // Tables with names and units, not JSON.
    EXPECT_EQ(html.find("&quot;"), std::string::npos);
    EXPECT_NE(html.find("<th>mean stress p′ (kPa)</th>"), std::string::npos);
    EXPECT_NE(html.find("<th>energy balance error of the stage, relative</th>"),
              std::string::npos);
    EXPECT_EQ(html.find("Partial results"), std::string::npos);
    // The run writes the fabric columns, so they are drawn; data it does not write yet are
    // named as absent.
    EXPECT_EQ(html.find("no deviatoric fabric columns"), std::string::npos);
    // The tiny test shears by cell controls, not a protocol: it writes no rose diagrams.
    EXPECT_NE(html.find("rose diagrams: no roses/shear_end.csv"), std::string::npos);
    // The report ran through (the run itself may warn, e.g. of a fast gas compaction).
    EXPECT_EQ(slurp(dir_ / "log").find("the report failed"), std::string::npos)
        << slurp(dir_ / "log");
    // A result that is not what its name says is marked beside its value, as in summary.json.
    const json summary = json::parse(slurp(dir_ / "dense/summary.json"));
    const json& validity = summary.at("stages").at(1).at("results").at("validity");
    const std::string verdict = validity.at("phi_peak_deg");
    std::printf("[ report ] phi_peak_deg: %s\n", verdict.c_str());
    if (verdict != "valid") {
        std::string escaped = verdict;  // as html.escape writes it
        for (std::size_t at = escaped.find('\''); at != std::string::npos; at = escaped.find('\'', at))
            escaped.replace(at, 1, "&#x27;");
        EXPECT_NE(html.find("<span class=invalid>" + escaped + "</span>"), std::string::npos)
            << verdict;
        EXPECT_NE(slurp(dir_ / "log").find("warning: stage 'shear': phi_peak_deg is not valid"),
                  std::string::npos);
    } else {
        EXPECT_EQ(html.find("class=invalid>"), std::string::npos);
    }
}

TEST_F(Report, AFailedRerunLeavesNoReportOfTheRunBefore) {
    run_tiny("again", "500 kPa", "");
    ASSERT_TRUE(fs::exists(dir_ / "again/report.html"));
    ASSERT_TRUE(fs::exists(dir_ / "again/report/manifest.json"));
    write("broken.toml", "[simulation]\nlaw = \"no such law\"\n");
    EXPECT_EQ(grainlab("run broken.toml -o again"), 2);
    EXPECT_EQ(json::parse(slurp(dir_ / "again/summary.json")).at("status"), "failed");
    EXPECT_FALSE(fs::exists(dir_ / "again/report.html"));
    EXPECT_FALSE(fs::exists(dir_ / "again/report"));
}

// Ctrl-C while the report draws (the signal to the whole process group, as a terminal sends
// it): exit 130 with a message, no traceback, no report.html, no file left half written
// under its name (each figure is written as .partial and renamed), no .partial left.
TEST_F(Report, ACtrlCDuringTheReportLeavesNoHalfWrittenFile) {
    run_tiny("drawn", "500 kPa");
    const int status = std::system(
        ("cd \"" + dir_.string() + "\" && (setsid \"" GRAINLAB_BINARY "\" report drawn 2>cut.log & "
         "pid=$!; while ! ls drawn/report/*.png >/dev/null 2>&1 && kill -0 $pid 2>/dev/null; do "
         "sleep 0.005; done; /bin/kill -INT -- -$pid; wait $pid; exit $?)")
            .c_str());
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (code == 0) GTEST_SKIP() << "the report finished before the signal";
    EXPECT_EQ(code, 130) << slurp(dir_ / "cut.log");
    const std::string log = slurp(dir_ / "cut.log");
    EXPECT_NE(log.find("grainlab report: interrupted"), std::string::npos) << log;
    EXPECT_EQ(log.find("Traceback"), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(dir_ / "drawn/report.html"));
    for (const auto& entry : fs::recursive_directory_iterator(dir_ / "drawn")) {
        EXPECT_NE(entry.path().extension(), ".partial") << entry.path();
        if (entry.path().extension() == ".png") {
            EXPECT_EQ(slurp(entry.path()).substr(0, 8), "\x89PNG\r\n\x1a\n") << entry.path();
        }
    }
}

TEST_F(Report, AnInterruptedRunIsReportedAsPartial) {
    run_tiny("cut", "500 kPa");
    // As a run killed during 'shear' leaves it: the summary not complete, shear.csv.partial
    // cut mid-row.
    json summary = json::parse(slurp(dir_ / "cut/summary.json"));
    summary["status"] = "failed";
    summary["failed_stage"] = "shear";
    summary["stages"].erase(1);
    std::ofstream(dir_ / "cut/summary.json") << summary.dump();
    const std::string series = slurp(dir_ / "cut/shear.csv");
    fs::remove(dir_ / "cut/shear.csv");
    std::ofstream(dir_ / "cut/shear.csv.partial") << series.substr(0, series.size() / 2);

    ASSERT_EQ(grainlab("report cut"), 0) << slurp(dir_ / "log");
    expect_figures("cut", {"consolidate", "shear"});
    EXPECT_TRUE(manifest("cut").at("partial").get<bool>());
    const std::string html = slurp(dir_ / "cut/report.html");
    EXPECT_NE(html.find("Partial results"), std::string::npos);
    EXPECT_NE(html.find("partial time series (shear.csv.partial"), std::string::npos);
}

TEST_F(Report, SeveralRunsOverlayTheirStages) {
    run_tiny("a", "500 kPa");
    run_tiny("b", "300 kPa");
    ASSERT_EQ(grainlab("report a -o single"), 0) << slurp(dir_ / "log");
    ASSERT_EQ(grainlab("report a b -o both"), 0) << slurp(dir_ / "log");
    const auto single = expect_figures("single", {"consolidate", "shear"});
    const auto both = expect_figures("both", {"consolidate", "shear"});
    for (const auto& kind : figure_kinds) {
        const std::string name = "shear-" + kind + ".png";
        EXPECT_EQ(both.at(name), 2 * single.at(name)) << name;
    }
    // Neither tiny shear reaches a steady state: no line, and the reason is given.
    const json csl = json::parse(slurp(dir_ / "both/critical_state.json"));
    EXPECT_FALSE(csl.at("fitted").get<bool>());
    EXPECT_EQ(csl.at("excluded").size(), 2u);
    EXPECT_NE(slurp(dir_ / "both/report.html").find("No critical-state line"), std::string::npos);
}

// Synthetic drained tests at critical state from the last 10% of axial strain: q = M p',
// e = Gamma - lambda ln(p' / 1 kPa), constant volume.
void write_steady_test(const fs::path& folder, double p, double e, double final_eta) {
    fs::create_directories(folder);
    std::ofstream(folder / "summary.json")
        << R"({"status": "complete", "stages": [{"name": "shear", "rows": 21}]})";
    std::ofstream csv(folder / "shear.csv");
    csv.precision(17);
    csv << "step,time,axial_strain,eps_v,p,q,eta,void_ratio\n";
    for (int k = 0; k <= 20; ++k) {
        const double ea = 0.01 * k, ramp = std::min(1.0, ea / 0.1);
        const double eta = final_eta * ramp;
        csv << k * 100 << ',' << k * 1e-3 << ',' << ea << ',' << 0.01 * ramp << ',' << p << ','
            << eta * p << ',' << eta << ',' << e << '\n';
    }
}

TEST_F(Report, FitsTheCriticalStateLineToSteadyEndPoints) {
    const double M = 1.2, Gamma = 0.9, lambda = 0.03;
    std::string folders;
    for (const auto& [name, p] : {std::pair{"p100", 100e3}, {"p300", 300e3}, {"p1000", 1000e3}}) {
        write_steady_test(dir_ / name, p, Gamma - lambda * std::log(p / 1e3), M);
        folders.append(name).append(" ");
    }
    // Still hardening at the end: left out of the fit.
    write_steady_test(dir_ / "rising", 200e3, 0.5, 0.0);
    {
        std::ofstream csv(dir_ / "rising/shear.csv", std::ios::app);
        csv << "2100,0.021,0.21,0.01,200000,400000,2,0.5\n";
    }
    ASSERT_EQ(grainlab("report " + folders + "rising -o csl"), 0) << slurp(dir_ / "log");
    const json csl = json::parse(slurp(dir_ / "csl/critical_state.json"));
    ASSERT_TRUE(csl.at("fitted").get<bool>()) << csl.dump(2);
    EXPECT_NEAR(csl.at("M").get<double>(), M, 1e-12);
    EXPECT_NEAR(csl.at("Gamma").get<double>(), Gamma, 1e-12);
    EXPECT_NEAR(csl.at("lambda").get<double>(), lambda, 1e-12);
    EXPECT_DOUBLE_EQ(csl.at("reference_pressure").get<double>(), 1000.0);
    EXPECT_EQ(csl.at("points").size(), 3u);
    ASSERT_EQ(csl.at("excluded").size(), 1u);
    EXPECT_EQ(fs::path(csl.at("excluded")[0].at("folder").get<std::string>()).filename(), "rising");
    // psi0 = e0 - e_cs(p0): 0 on the line; the rising test at e = 0.5, p' = 200 kPa lies
    // 0.5 - (0.9 - 0.03 ln 200) = -0.2410 below it (denser than critical).
    const json& psi = csl.at("state_parameters");
    ASSERT_EQ(psi.size(), 4u);
    for (const json& pt : psi) {
        const double expected = fs::path(pt.at("folder").get<std::string>()).filename() == "rising"
                                    ? 0.5 - (Gamma - lambda * std::log(200.0))
                                    : 0.0;
        EXPECT_NEAR(pt.at("psi0").get<double>(), expected, 1e-12) << pt.dump();
    }
    const std::string html = slurp(dir_ / "csl/report.html");
    EXPECT_NE(html.find("<th>M</th><td>1.2</td>"), std::string::npos);
    EXPECT_TRUE(fs::exists(dir_ / "csl/report/critical_state.png"));
}

TEST_F(Report, DrawsFabricWorkAndRoseDiagramsWhereTheRunHasThem) {
    fs::create_directories(dir_ / "micro");
    std::ofstream(dir_ / "micro/summary.json")
        << R"({"status": "complete", "stages": [{"name": "shear"}]})";
    std::ofstream csv(dir_ / "micro/shear.csv");
    csv << "step,time,axial_strain,fabric_dev,fabric_dev_sliding,W_boundary,W_volumetric,"
           "W_distortional,E_friction\n";
    for (int k = 0; k <= 10; ++k)
        csv << k << ',' << k << ',' << 0.01 * k << ',' << 0.02 * k << ',' << 0.05 * k << ','
            << 3.0 * k << ',' << 1.0 * k << ',' << 2.0 * k << ',' << 2.5 * k << '\n';
    csv.close();
    std::ofstream rose(dir_ / "micro/shear-rose.csv");
    rose << "plane,bin,contacts,friction_dissipation\n";
    for (const char* plane : {"xy", "xz", "yz"})
        for (int k = 0; k < 18; ++k) rose << plane << ',' << k << ',' << 10 + k << ",0.5\n";
    rose.close();

    // What a shearing protocol stage writes: rose diagrams at its end and peak, and the work
    // equations with the dilatancy (docs/output.md).
    fs::create_directories(dir_ / "micro/roses");
    for (const char* when : {"end", "peak"}) {
        std::ofstream r(dir_ / "micro/roses" / (std::string("shear_") + when + ".csv"));
        r << "plane,bin,angle_lo_deg,angle_hi_deg,contacts,mean_normal_force,"
             "mean_tangential_force,mean_force_ratio,sliding,sliding_fraction,"
             "friction_dissipation\n";
        for (const char* plane : {"xy", "xz", "yz"})
            for (int k = 0; k < 18; ++k)
                r << plane << ',' << k << ',' << 10 * k << ',' << 10 * k + 10 << ',' << 10 + k
                  << ",0.5,0.1," << 0.2 + 0.01 * k << ",3," << 3.0 / (10 + k) << ",0.25\n";
    }
    std::ofstream work(dir_ / "micro/shear_work.csv");
    work << "step,axial_strain,eps_v,eps_q,p,q,eta,W_input,W_plastic,W_cam_clay,"
            "W_cam_clay_total_shear,W_modified_cam_clay,W_free_energy,W_dissipation,"
            "W_thermodynamic,E_friction,dilatancy,M_minus_eta,dE_friction_d_eps_a,D_plus_eta\n";
    for (int k = 0; k <= 10; ++k) {
        const double e = 0.01 * k;
        work << k << ',' << e << ',' << -0.1 * e << ',' << 0.9 * e << ",1e5," << 8e4 + 1e3 * k
             << ',' << 0.8 + 0.01 * k;
        for (double f : {3.0, 2.9, 2.8, 2.85, 3.2, -0.2, 3.0, 2.8, 2.7}) work << ',' << f * k;
        if (k == 0) work << ",nan,nan,nan,nan\n";
        else work << ',' << -0.1 * k << ',' << 0.4 - 0.01 * k << ",270," << 0.8 << '\n';
    }
    work.close();

    ASSERT_EQ(grainlab("report micro"), 0) << slurp(dir_ / "log");
    std::map<std::string, json> figures;
    const json m = manifest("micro");
    for (const json& f : m.at("figures")) figures[f.at("file")] = f;
    ASSERT_EQ(figures.count("shear-fabric.png"), 1u);
    ASSERT_EQ(figures.count("shear-work.png"), 1u);
    ASSERT_EQ(figures.count("shear-rose.png"), 1u);
    EXPECT_EQ(figures["shear-fabric.png"].at("curves"), 2);  // all and sliding contacts
    // W_boundary, W_volumetric, W_distortional, their sum and E_friction.
    EXPECT_EQ(figures["shear-work.png"].at("curves"), 5);
    // Two quantities x three planes x 36 bars (18 bins and their opposites).
    EXPECT_EQ(figures["shear-rose.png"].at("curves"), 2 * 3 * 36);
    // The protocol's files: five quantities of the roses; six work equations and E_friction
    // above, six differences below; D^p and M - eta, dE_f/d eps_a, D^p + eta.
    for (const char* name : {"shear-rose-end.png", "shear-rose-peak.png",
                             "shear-work-equations.png", "shear-dilatancy.png"}) {
        ASSERT_EQ(figures.count(name), 1u) << name;
        const std::string png = slurp(dir_ / "micro/report" / name);
        EXPECT_EQ(png.substr(0, 8), "\x89PNG\r\n\x1a\n") << name;
        EXPECT_GT(png.size(), 4000u) << name;  // a blank figure compresses to ~2 kB
    }
    EXPECT_EQ(figures["shear-rose-end.png"].at("curves"), 5 * 3 * 36);
    EXPECT_EQ(figures["shear-rose-peak.png"].at("curves"), 5 * 3 * 36);
    // Six work equations and E_f above; below, the five that predict the dissipation less
    // E_f (dPsi2 is a free energy, not such a prediction).
    EXPECT_EQ(figures["shear-work-equations.png"].at("curves"), 7 + 5);
    EXPECT_EQ(figures["shear-dilatancy.png"].at("curves"), 4);
    for (const auto& [name, f] : figures) EXPECT_GT(f.at("colours").get<int>(), 2) << name;
    // No stresses in this series: said, not drawn.
    EXPECT_EQ(figures.count("shear-stress.png"), 0u);
    EXPECT_NE(slurp(dir_ / "micro/report.html").find("no stress columns"), std::string::npos);
}

TEST_F(Report, BadFoldersExitWithStatusTwoNamingThePath) {
    fs::create_directories(dir_ / "empty");
    EXPECT_EQ(grainlab("report missing"), 2);
    EXPECT_NE(slurp(dir_ / "log").find("missing: no such folder"), std::string::npos)
        << slurp(dir_ / "log");
    EXPECT_EQ(grainlab("report empty"), 2);
    EXPECT_NE(slurp(dir_ / "log").find("empty/summary.json: no summary.json"), std::string::npos)
        << slurp(dir_ / "log");
    EXPECT_EQ(grainlab("report empty missing"), 2);  // several folders need -o
    EXPECT_FALSE(fs::exists(dir_ / "empty/report.html"));
}

}  // namespace
