#include "grainlab/lab/boundary_smoothing.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

namespace grainlab::lab {

SmoothedWallSeries::SmoothedWallSeries(const std::filesystem::path& path,
                                       const engine::Simulation& sim, long long half_width)
    : file_(path), half_width_(half_width) {
    std::string header = "step,time,steps_averaged";
    const auto readings = sim.wall_readings();
    walls_ = readings.size();
    for (const auto& w : readings)
        for (const char* part : {"fx", "fy", "fz", "stress"})
            header += fmt::format(",wall_{}_{}", w.name, part);
    file_.stream() << header << '\n';
}

void SmoothedWallSeries::record(const engine::Simulation& sim) {
    if (!window_.empty() && window_.back().step == sim.step_count()) return;  // once per step
    Sample s{sim.step_count(), {}};
    for (const auto& w : sim.wall_readings())
        s.values.insert(s.values.end(), {w.force.x, w.force.y, w.force.z, w.stress});
    window_.push_back(std::move(s));
    while (static_cast<long long>(window_.size()) > 2 * half_width_ + 1) window_.pop_front();
    write_ready(false);
}

void SmoothedWallSeries::mark_rows(const std::vector<io::SeriesRow>& rows) {
    for (; marked_ < rows.size(); ++marked_)
        pending_.push_back({rows[marked_].step, rows[marked_].time});
    write_ready(false);
}

void SmoothedWallSeries::finish(const engine::Simulation& sim,
                                const std::vector<io::SeriesRow>& rows) {
    record(sim);
    mark_rows(rows);
    write_ready(true);
    file_.commit();
}

void SmoothedWallSeries::write_ready(bool all) {
    while (!pending_.empty() && !window_.empty()) {
        const Row row = pending_.front();
        // The window after the row is complete, or the stage has ended.
        if (!all && window_.back().step < row.step + half_width_) return;
        std::vector<double> sum(4 * walls_, 0.0);
        long long count = 0;
        for (const Sample& s : window_) {
            if (s.step < row.step - half_width_ || s.step > row.step + half_width_) continue;
            for (std::size_t k = 0; k < sum.size(); ++k) sum[k] += s.values[k];
            ++count;
        }
        pending_.pop_front();
        if (count == 0) continue;
        auto out = fmt::memory_buffer();
        fmt::format_to(std::back_inserter(out), "{},{},{}", row.step, row.time, count);
        for (const double v : sum) fmt::format_to(std::back_inserter(out), ",{}", v / count);
        file_.stream() << fmt::to_string(out) << '\n';
        file_.check();
    }
}

}  // namespace grainlab::lab
