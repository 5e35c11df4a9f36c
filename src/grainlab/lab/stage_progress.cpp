#include "grainlab/lab/stage_progress.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <istream>
#include <ostream>
#include <sstream>

#include "grainlab/core/checked_record.hpp"
#include "grainlab/core/errors.hpp"
#include "grainlab/engine/observation_fields.hpp"
#include "grainlab/lab/isotropic_loading.hpp"

namespace grainlab::lab {
namespace {

// 5: a checked record; 6: the stage's name and the CRC of its state; 7: the 2D flag of
// an observation
constexpr char magic[8] = {'g', 'l', 'p', 'r', 'o', 'g', '0', '7'};

// A new field of a row must be listed in visit_row below, or a resumed test would lose it:
// this size stops the build until it is (the Observation is checked where its fields are
// listed, engine/observation_fields.hpp).
static_assert(sizeof(io::SeriesRow) == 16 + sizeof(engine::Observation) +
                                           sizeof(energy::EnergyLedger) +
                                           sizeof(energy::WorkSplit) + 16 + 6 * 8 + 16 +
                                           sizeof(std::vector<engine::WallReading>),
              "list the new SeriesRow field in visit_row");

struct Writer {
    std::ostream& out;
    template <class T>
    void operator()(const T& value) {
        out.write(reinterpret_cast<const char*>(&value), sizeof(T));
    }
};

struct Reader {
    std::istream& in;
    template <class T>
    void operator()(T& value) {
        in.read(reinterpret_cast<char*>(&value), sizeof(T));
    }
};

// Every field of a row, member by member (the Observation has padding after has_stress,
// engine/observation_fields.hpp; the ledger and the work split are all doubles).
template <class Io, class Row>
void visit_row(Io& io, Row& r) {
    io(r.step);
    io(r.time);
    engine::visit_observation_fields(io, r.observation);
    io(r.ledger);
    io(r.work_split);
    io(r.fabric_dev);
    io(r.fabric_dev_sliding);
    io(r.fabric);
    io(r.fabric_sliding);
    io(r.rose_cv);
    io(r.rose_cv_dissipation);
    // Only a test in a periodic cell without walls is resumed mid-stage
    // (resumable_mid_stage), so its rows hold no wall; the count says so.
    std::uint64_t walls = r.walls.size();
    io(walls);
    if (walls != 0) throw InputError("a progress record with walls cannot be resumed");
}

// A rose diagram's bins field by field (the plane is known from its place).
static_assert(sizeof(analysis::RoseBin) == 2 * 8 + 5 * 8, "list the new RoseBin field below");
template <class Io, class Peak>
void visit_peak(Io& io, Peak& peak) {
    io(peak.stress_ratio);
    io(peak.step);
    for (auto& diagram : peak.roses) {
        io(diagram.contacts);
        for (auto& b : diagram.bins) {
            io(b.contacts);
            io(b.sliding);
            io(b.mean_normal_force);
            io(b.mean_tangential_force);
            io(b.mean_force_ratio);
            io(b.sliding_fraction);
            io(b.friction_dissipation);
        }
    }
}

}  // namespace

bool resumable_mid_stage(const io::Stage& stage, const engine::Simulation& sim) {
    const bool axial = stage.protocol == io::Protocol::drained_triaxial ||
                       stage.protocol == io::Protocol::undrained_triaxial ||
                       stage.protocol == io::Protocol::oedometer ||
                       stage.protocol == io::Protocol::shear_probe;
    return axial && fully_periodic_without_walls(sim) && !stage.remove && !stage.grow &&
           stage.vtk_interval == 0;
}

void write_stage_progress(std::ostream& file, const StageProgress& progress) {
    std::ostringstream out;
    Writer w{out};
    out.write(magic, sizeof magic);
    const auto name_length = static_cast<std::uint64_t>(progress.stage.size());
    w(name_length);
    out.write(progress.stage.data(), static_cast<std::streamsize>(progress.stage.size()));
    w(progress.state_crc);
    w(progress.steps_done);
    const auto rows = static_cast<unsigned long long>(progress.rows.size());
    w(rows);
    for (const io::SeriesRow& row : progress.rows) visit_row(w, row);
    const bool has_peak = progress.peak.has_value();
    w(has_peak);
    if (has_peak) visit_peak(w, *progress.peak);
    write_checked_record(file, out.str());
}

StageProgress read_stage_progress(std::istream& record, const std::string& file) {
    CheckedRecordInput content(record, file, "progress record");
    std::istream& in = content.stream();
    char head[sizeof magic] = {};
    in.read(head, sizeof head);
    if (!in || !std::equal(head, head + sizeof head, magic))
        throw InputError(fmt::format("{}: not the progress record of a stage checkpoint", file));
    Reader r{in};
    StageProgress progress;
    unsigned long long rows = 0;
    std::uint64_t name_length = 0;
    r(name_length);
    if (!in || name_length > content.size())
        throw InputError(fmt::format("{}: progress record naming a stage of {} bytes in {} bytes",
                                     file, name_length, content.size()));
    progress.stage.resize(name_length);
    in.read(progress.stage.data(), static_cast<std::streamsize>(name_length));
    r(progress.state_crc);
    r(progress.steps_done);
    r(rows);
    if (!in || rows > content.size() / sizeof(io::SeriesRow::step))
        throw InputError(fmt::format("{}: progress record of {} rows in {} bytes", file, rows,
                                     content.size()));
    progress.rows.resize(rows);
    for (io::SeriesRow& row : progress.rows) visit_row(r, row);
    bool has_peak = false;
    r(has_peak);
    if (has_peak) {
        progress.peak.emplace();
        progress.peak->roses = {analysis::RoseDiagram{analysis::RosePlane::xy},
                                analysis::RoseDiagram{analysis::RosePlane::xz},
                                analysis::RoseDiagram{analysis::RosePlane::yz}};
        visit_peak(r, *progress.peak);
    }
    if (!in) throw InputError(fmt::format("{}: truncated progress record", file));
    return progress;
}

}  // namespace grainlab::lab
