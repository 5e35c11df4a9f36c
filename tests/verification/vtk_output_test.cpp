// VTK snapshots end to end: `grainlab run` with [output] vtk_interval on a slightly
// overlapping lattice in a fully periodic box, read back by VTK's own XML readers
// (read_vtk.py, python3-vtk9) and compared with the run's other outputs: the collection lists
// the snapshot steps at their simulated times; the last particle file holds the final
// particles of sample-<stage>.csv; each contact file has the Z N / 2 contacts of its row,
// lines of the true contact length (across periodic faces too), unit normals along the
// lines, positive normal forces, the row's sliding count, and contact forces whose
// Love-Weber sum is the row's stress.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <numbers>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "grainlab/io/particle_csv.hpp"
#include "support/scenario_text.hpp"
#include "support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr int lattice = 5;             // 5 x 5 x 5 spheres
constexpr double spacing = 1e-3;       // m, lattice spacing = box length / lattice
constexpr double box_volume = 125e-9;  // m3

// Spheres on a cubic lattice, each a little wider than the spacing (so every neighbour
// touches, across the periodic faces too), with scattered velocities and spins fast enough
// that some contacts slide and a few open.
std::string lattice_csv() {
    constexpr double speed = 3.0, spin = 3000.0;  // m/s, rad/s
    std::ostringstream csv;
    csv.precision(17);
    csv << "x,y,z,r,vx,vy,vz,wx,wy,wz\n";
    auto scatter = [](std::uint32_t k, std::uint32_t salt) {  // in [-0.5, 0.5)
        return double((k * 2654435761u + salt * 40503u) % 1000u) / 1000.0 - 0.5;
    };
    std::uint32_t k = 0;
    for (int i = 0; i < lattice; ++i)
        for (int j = 0; j < lattice; ++j)
            for (int l = 0; l < lattice; ++l, ++k) {
                const double r = 0.5e-3 * (1.0005 + 0.002 * double(k % 5) / 5.0);
                csv << (i + 0.5) * spacing << ',' << (j + 0.5) * spacing << ','
                    << (l + 0.5) * spacing << ',' << r << ',' << speed * scatter(k, 1) << ','
                    << speed * scatter(k, 2) << ',' << speed * scatter(k, 3) << ','
                    << spin * scatter(k, 4) << ',' << spin * scatter(k, 5) << ','
                    << spin * scatter(k, 6) << '\n';
            }
    return csv.str();
}

// Linear law without dashpots, so re-evaluated contact forces equal those of the step.
const char* lattice_scenario = R"(
[simulation]
law = "linear"
contact_onset = "balanced"   # the snapshots report the onset forces as applied
[[materials]]
name = "sand"
density = "2650 kg/m3"
friction = 0.1
normal_stiffness = "1e6 N/m"
shear_stiffness = "1e6 N/m"
[box]
min = [0, 0, 0]
max = ["5 mm", "5 mm", "5 mm"]
[sample]
csv = "lattice.csv"
allow_overlap = true
[[stages]]
name = "shake"
steps = 300
output_interval = 50
[[stages]]
name = "settle"
steps = 150
output_interval = 50
[output]
vtk_interval = 100
)";

// A stage's time series by step, each row by column name.
using Series = std::map<long long, std::map<std::string, double>>;

class VtkOutput : public grainlab::testing::ScratchDirTest {
  protected:
    int system_status(const std::string& command) {
        const int raw = std::system(command.c_str());
        return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    }

    int run(const std::string& scenario, const std::string& out) {
        return system_status("cd \"" + dir_.string() + "\" && \"" GRAINLAB_BINARY "\" run " +
                             scenario + " -o " + out + " 2>" + out + ".log");
    }

    // The collection and its files as VTK reads them; fails the test if they do not read.
    json read_collection(const fs::path& pvd) {
        const fs::path out = dir_ / "read_vtk.json", err = dir_ / "read_vtk.log";
        const std::string command =
            "/usr/bin/python3 \"" GRAINLAB_SOURCE_DIR "/tests/verification/read_vtk.py\" \"" +
            pvd.string() + "\" >\"" + out.string() + "\" 2>\"" + err.string() + "\"";
        const int status = system_status(command);
        EXPECT_EQ(status, 0) << "read_vtk.py failed (install python3-vtk9, see tools/setup.sh): "
                             << slurp(err);
        return status == 0 ? json::parse(slurp(out)) : json{};
    }

    Series series(const fs::path& csv) {
        std::istringstream in(slurp(dir_ / csv));
        std::vector<std::string> columns;
        Series rows;
        for (std::string line; std::getline(in, line);) {
            std::stringstream cells(line);
            std::vector<std::string> row;
            for (std::string cell; std::getline(cells, cell, ',');) row.push_back(cell);
            if (columns.empty()) {
                columns = row;
                continue;
            }
            auto& named = rows[std::stoll(row[0])];
            for (std::size_t c = 0; c < row.size(); ++c) named[columns[c]] = std::stod(row[c]);
        }
        return rows;
    }
};

double distance(const json& a, const json& b) {
    double d2 = 0.0;
    for (int c = 0; c < 3; ++c) d2 += std::pow(b[c].get<double>() - a[c].get<double>(), 2);
    return std::sqrt(d2);
}

// Checks one contact snapshot against the row of its step and the particles' radii (by id);
// adds its sliding contacts to `sliding_total`.
void check_contacts(const json& vtp, const std::map<std::string, double>& row,
                    const std::vector<double>& radius_of_id, std::size_t particles,
                    std::size_t& sliding_total) {
    EXPECT_EQ(vtp.at("class"), "vtkPolyData");
    const json& cells = vtp.at("cells");
    const json& data = vtp.at("cell_data");
    const std::size_t n = cells.size();
    const double contacts = row.at("Z") * double(particles) / 2.0;
    EXPECT_EQ(double(n), std::round(contacts));
    EXPECT_NEAR(double(n), contacts, 1e-9 * contacts);
    ASSERT_EQ(vtp.at("points").size(), 2 * n);
    for (const char* name : {"particle_ids", "normal_force", "tangential_force", "normal", "force",
                             "overlap", "sliding", "wall_contact", "wall"})
        ASSERT_EQ(data.at(name).size(), n) << name;
    for (std::size_t k = 0; k < n; ++k) {  // a periodic box: particle pairs only
        EXPECT_EQ(data["wall_contact"][k], 0);
        EXPECT_EQ(data["wall"][k], -1);
    }

    std::array<double, 9> love_weber{};  // sum of f_a l_b, force on j, branch i -> j
    std::size_t sliding = 0, across_faces = 0;
    for (std::size_t k = 0; k < n; ++k) {
        SCOPED_TRACE("contact " + std::to_string(k));
        ASSERT_EQ(vtp.at("cell_types")[k], 3);  // VTK_LINE
        const json& from = vtp.at("points")[cells[k][0].get<std::size_t>()];
        const json& to = vtp.at("points")[cells[k][1].get<std::size_t>()];
        const double ri = radius_of_id.at(data["particle_ids"][k][0].get<std::size_t>());
        const double rj = radius_of_id.at(data["particle_ids"][k][1].get<std::size_t>());
        const double length = distance(from, to);
        const double overlap = data["overlap"][k].get<double>();
        EXPECT_GT(overlap, 0.0);
        EXPECT_NEAR(length, ri + rj - overlap, 1e-12 * (ri + rj));  // j's image, not j
        const double fn = data["normal_force"][k].get<double>();
        EXPECT_GT(fn, 0.0);
        EXPECT_GE(data["tangential_force"][k].get<double>(), 0.0);
        // mu Fn, with the law's Fn (kn 1e6 N/m per body, in series): a contact that starts or
        // ends within the step has its normal force set for the step (engine/contact_onset.hpp).
        const double fn_law = 0.5e6 * overlap;
        EXPECT_LE(data["tangential_force"][k].get<double>(),
                  0.1 * std::max(fn, fn_law) * (1 + 1e-9));
        const json& normal = data["normal"][k];
        double fn_from_force = 0.0;
        for (int c = 0; c < 3; ++c) {
            const double l = to[c].get<double>() - from[c].get<double>();
            EXPECT_NEAR(normal[c].get<double>(), l / length, 1e-12);
            fn_from_force -= data["force"][k][c].get<double>() * normal[c].get<double>();
            for (int b = 0; b < 3; ++b) {
                const double lb = to[b].get<double>() - from[b].get<double>();
                love_weber[3 * c + b] -= data["force"][k][c].get<double>() * lb;
            }
        }
        EXPECT_NEAR(fn_from_force, fn, 1e-9 * fn);
        const int flag = data["sliding"][k].get<int>();
        EXPECT_TRUE(flag == 0 || flag == 1);
        sliding += flag;
        for (int c = 0; c < 3; ++c)
            across_faces += to[c].get<double>() > 5e-3 || to[c].get<double>() < 0.0;
    }
    EXPECT_GT(across_faces, 0u);  // the lattice touches its images across every face
    EXPECT_EQ(double(sliding), std::round(row.at("sliding_fraction") * double(n)));

    // The Love-Weber stress of the snapshot's forces is the row's (compression positive).
    const double scale = std::abs(row.at("p"));
    ASSERT_GT(scale, 0.0);
    const char* names[3][3] = {{"sxx", "sxy", "sxz"}, {"sxy", "syy", "syz"}, {"sxz", "syz", "szz"}};
    for (int a = 0; a < 3; ++a)
        for (int b = a; b < 3; ++b) {
            const double symmetric = 0.5 * (love_weber[3 * a + b] + love_weber[3 * b + a]);
            EXPECT_NEAR(symmetric / box_volume, row.at(names[a][b]), 1e-9 * scale) << names[a][b];
        }
    sliding_total += sliding;
}

TEST_F(VtkOutput, SnapshotsReadBackByVtkMatchTheRunsOtherOutputs) {
    write("lattice.csv", lattice_csv());
    write("lattice.toml", lattice_scenario);
    ASSERT_EQ(run("lattice.toml", "out"), 0) << slurp(dir_ / "out.log");
    const std::size_t n = lattice * lattice * lattice;
    std::size_t sliding = 0;

    const std::map<std::string, std::vector<long long>> snapshot_steps{
        {"shake", {0, 100, 200, 300}}, {"settle", {300, 400, 450}}};
    for (const auto& [stage, steps] : snapshot_steps) {
        SCOPED_TRACE(stage);
        const Series rows = series("out/" + stage + ".csv");
        const auto final_particles =
            grainlab::io::read_particle_csv((dir_ / "out" / ("sample-" + stage + ".csv")).string());
        ASSERT_EQ(final_particles.size(), n);
        std::vector<double> radius_of_id;
        for (const auto& p : final_particles) radius_of_id.push_back(p.radius);

        const json collection = read_collection(dir_ / "out/vtk" / (stage + ".pvd"));
        const json& datasets = collection.at("datasets");
        ASSERT_EQ(datasets.size(), 2 * steps.size());
        for (std::size_t s = 0; s < steps.size(); ++s) {
            const std::string step = std::to_string(steps[s]);
            SCOPED_TRACE("step " + step);
            const json& vtu = datasets[2 * s];
            const json& vtp = datasets[2 * s + 1];
            EXPECT_EQ(vtu.at("file"), stage + "_particles_" + step + ".vtu");
            EXPECT_EQ(vtp.at("file"), stage + "_contacts_" + step + ".vtp");
            EXPECT_EQ(vtu.at("part"), 0);
            EXPECT_EQ(vtp.at("part"), 1);
            const auto& row = rows.at(steps[s]);
            EXPECT_EQ(vtu.at("time").get<double>(), row.at("time"));
            EXPECT_EQ(vtp.at("time").get<double>(), row.at("time"));

            EXPECT_EQ(vtu.at("class"), "vtkUnstructuredGrid");
            ASSERT_EQ(vtu.at("points").size(), n);
            ASSERT_EQ(vtu.at("cells").size(), n);
            for (std::size_t i = 0; i < n; ++i) {
                EXPECT_EQ(vtu.at("cell_types")[i], 1);  // VTK_VERTEX
                EXPECT_EQ(vtu.at("cells")[i], json::array({i}));
                EXPECT_EQ(vtu.at("point_data").at("id")[i], i);
            }
            for (const char* name : {"radius", "velocity", "angular_velocity", "force", "material"})
                EXPECT_EQ(vtu.at("point_data").at(name).size(), n) << name;
            check_contacts(vtp, row, radius_of_id, n, sliding);
        }

        // The last snapshot holds the stage's final particles, number for number.
        const json& last = datasets[datasets.size() - 2];
        for (std::size_t i = 0; i < n; ++i) {
            const auto& p = final_particles[i];
            const json& x = last.at("points")[i];
            const double r = last.at("point_data").at("radius")[i].get<double>();
            EXPECT_NEAR(r, p.radius, 1e-12 * p.radius);
            EXPECT_NEAR(x[0].get<double>(), p.position.x, 1e-12 * spacing * lattice);
            EXPECT_NEAR(x[1].get<double>(), p.position.y, 1e-12 * spacing * lattice);
            EXPECT_NEAR(x[2].get<double>(), p.position.z, 1e-12 * spacing * lattice);
            const json& v = last.at("point_data").at("velocity")[i];
            EXPECT_EQ(v[0].get<double>(), p.velocity.x);
            EXPECT_EQ(v[2].get<double>(), p.velocity.z);
            EXPECT_EQ(last.at("point_data").at("material")[i], 0);
        }
    }
    EXPECT_GT(sliding, 0u);  // the sliding flag was exercised
}

// A sphere at rest on a floor: the contact file holds its wall contact, from its centre to
// the floor's surface, marked as a wall contact of wall 0, carrying the sphere's weight.
TEST_F(VtkOutput, WallContactsAreInTheContactNetwork) {
    write("ball.csv", "x,y,z,r\n0,0,0.001,0.001\n");
    write("ball.toml", grainlab::testing::steel_ball_over_floor(0.7) + R"(
[[stages]]
name = "settle"
steps = 20000
output_interval = 5000
[output]
vtk_interval = 20000
)");
    ASSERT_EQ(run("ball.toml", "out"), 0) << slurp(dir_ / "out.log");
    const json collection = read_collection(dir_ / "out/vtk/settle.pvd");
    const json& vtp = collection.at("datasets").back();
    ASSERT_EQ(vtp.at("cells").size(), 1u);
    const json& data = vtp.at("cell_data");
    EXPECT_EQ(data["wall_contact"][0], 1);
    EXPECT_EQ(data["wall"][0], 0);
    EXPECT_EQ(data["particle_ids"][0][0], data["particle_ids"][0][1]);
    const double weight = 7800.0 * 4.0 / 3.0 * std::numbers::pi * 1e-9 * 9.81;
    EXPECT_NEAR(data["normal_force"][0].get<double>(), weight, 1e-9 * weight);
    const json& points = vtp.at("points");
    const double overlap = data["overlap"][0].get<double>();
    EXPECT_GT(overlap, 0.0);
    EXPECT_NEAR(distance(points[0], points[1]), 0.001 - overlap, 1e-15);
    EXPECT_NEAR(points[1][2].get<double>(), 0.0, 1e-15);  // on the floor
}

TEST_F(VtkOutput, ARunWithoutSnapshotsRemovesThoseOfAnEarlierRun) {
    write("lattice.csv", lattice_csv());
    write("lattice.toml", lattice_scenario);
    ASSERT_EQ(run("lattice.toml", "out"), 0) << slurp(dir_ / "out.log");
    ASSERT_TRUE(fs::exists(dir_ / "out/vtk/shake.pvd"));
    ASSERT_TRUE(fs::exists(dir_ / "out/vtk/settle_contacts_450.vtp"));
    write("other.vtu", "kept");
    fs::copy_file(dir_ / "other.vtu", dir_ / "out/vtk/other.vtu");

    std::string without = lattice_scenario;
    without.erase(without.find("vtk_interval"));
    write("lattice.toml", without);
    ASSERT_EQ(run("lattice.toml", "out"), 0) << slurp(dir_ / "out.log");
    std::vector<std::string> left;
    for (const auto& e : fs::directory_iterator(dir_ / "out/vtk"))
        left.push_back(e.path().filename());
    EXPECT_EQ(left, std::vector<std::string>{"other.vtu"});  // not a snapshot of these stages
}

}  // namespace
