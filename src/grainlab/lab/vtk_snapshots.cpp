#include "grainlab/lab/vtk_snapshots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "grainlab/core/errors.hpp"
#include "grainlab/engine/contact_snapshot.hpp"
#include "grainlab/io/atomic_file.hpp"
#include "grainlab/io/vtk_contacts_writer.hpp"
#include "grainlab/io/vtk_particles_writer.hpp"

namespace grainlab::lab {
namespace {

// "<kind>_<digits><extension>", the rest of a snapshot file name after "<stage>_".
bool is_snapshot_name(std::string_view rest, std::string_view kind, std::string_view extension) {
    if (rest.size() <= kind.size() + 1 + extension.size()) return false;
    if (!rest.starts_with(kind) || rest[kind.size()] != '_' || !rest.ends_with(extension))
        return false;
    const std::string_view digits =
        rest.substr(kind.size() + 1, rest.size() - kind.size() - 1 - extension.size());
    return std::all_of(digits.begin(), digits.end(),
                       [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}

}  // namespace

VtkSnapshots::VtkSnapshots(std::filesystem::path folder, std::string stage, long long interval,
                           long long first_step)
    : folder_(std::move(folder)),
      stage_(std::move(stage)),
      interval_(interval),
      first_step_(first_step),
      collection_(folder_ / (stage_ + ".pvd")) {
    std::error_code ec;
    std::filesystem::create_directories(folder_, ec);
    if (ec || !std::filesystem::is_directory(folder_))
        throw OutputError(fmt::format("{}: cannot create the VTK folder: {}",
                                             folder_.string(), ec ? ec.message() : "not a folder"));
}

void VtkSnapshots::at_observed_step(const engine::Simulation& sim) {
    if ((sim.step_count() - first_step_) % interval_ == 0) take(sim);
}

void VtkSnapshots::take(const engine::Simulation& sim) {
    const long long step = sim.step_count();
    if (step == last_taken_) return;
    const std::string particles = fmt::format("{}_particles_{}.vtu", stage_, step);
    const std::string contacts = fmt::format("{}_contacts_{}.vtp", stage_, step);
    {
        io::AtomicFile file(folder_ / particles);
        io::write_vtk_particles(file.stream(), sim.particles());
        file.commit();
    }
    {
        io::AtomicFile file(folder_ / contacts);
        std::vector<engine::ContactRecord> contacts = engine::contact_snapshot(sim);
        const std::vector<engine::ContactRecord> walls = engine::wall_contact_snapshot(sim);
        contacts.insert(contacts.end(), walls.begin(), walls.end());
        io::write_vtk_contacts(file.stream(), sim.particles(), contacts);
        file.commit();
    }
    collection_.add(sim.time(), {particles, contacts});
    last_taken_ = step;
}

void remove_vtk_snapshots(const std::filesystem::path& folder, const std::string& stage) {
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec)) return;
    std::vector<std::filesystem::path> stale;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        const std::string file_name = entry.path().filename().string();
        std::string_view name = file_name;
        if (name.ends_with(".partial")) name.remove_suffix(std::string_view(".partial").size());
        if (!name.starts_with(stage)) continue;
        const std::string_view rest = name.substr(stage.size());
        if (rest == ".pvd" ||
            (rest.starts_with('_') && (is_snapshot_name(rest.substr(1), "particles", ".vtu") ||
                                       is_snapshot_name(rest.substr(1), "contacts", ".vtp"))))
            stale.push_back(entry.path());
    }
    for (const auto& path : stale) std::filesystem::remove(path);
}

}  // namespace grainlab::lab
