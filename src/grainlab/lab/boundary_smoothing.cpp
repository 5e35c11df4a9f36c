#include "grainlab/lab/boundary_smoothing.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>

namespace grainlab::lab {

SmoothedWallSeries::SmoothedWallSeries(const std::filesystem::path& path,
                                       const engine::Simulation& sim, long long half_width)
    : file_(path), half_width_(half_width), capacity_(2 * half_width + 1) {
    std::string header = "step,time,steps_averaged";
    const auto readings = sim.wall_readings();
    walls_ = readings.size();
    for (const auto& w : readings)
        for (const char* part : {"fx", "fy", "fz", "stress"})
            header += fmt::format(",wall_{}_{}", w.name, part);
    file_.stream() << header << '\n';
    steps_.assign(capacity_, 0);
    values_.assign(capacity_ * 4 * walls_, 0.0);
}

void SmoothedWallSeries::record(const engine::Simulation& sim) {
    const std::size_t last = (recorded_ + capacity_ - 1) % capacity_;
    if (recorded_ > 0 && steps_[last] == sim.step_count()) return;  // once per step
    const std::size_t slot = recorded_ % capacity_;
    steps_[slot] = sim.step_count();
    double* v = &values_[slot * 4 * walls_];
    sim.wall_readings(readings_);
    for (const auto& w : readings_) {
        *v++ = w.force.x;
        *v++ = w.force.y;
        *v++ = w.force.z;
        *v++ = w.stress;
    }
    ++recorded_;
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
    const std::size_t filled = std::min(recorded_, capacity_);
    while (!pending_.empty() && filled > 0) {
        const Row row = pending_.front();
        // The window after the row is complete, or the stage has ended.
        const long long newest = steps_[(recorded_ - 1) % capacity_];
        if (!all && newest < row.step + half_width_) return;
        sum_.assign(4 * walls_, 0.0);
        long long count = 0;
        for (std::size_t n = recorded_ - filled; n < recorded_; ++n) {  // oldest first
            const std::size_t slot = n % capacity_;
            if (steps_[slot] < row.step - half_width_ || steps_[slot] > row.step + half_width_)
                continue;
            for (std::size_t k = 0; k < sum_.size(); ++k) sum_[k] += values_[slot * 4 * walls_ + k];
            ++count;
        }
        pending_.pop_front();
        if (count == 0) continue;
        auto out = fmt::memory_buffer();
        fmt::format_to(std::back_inserter(out), "{},{},{}", row.step, row.time, count);
        for (const double v : sum_) fmt::format_to(std::back_inserter(out), ",{}", v / count);
        file_.stream() << fmt::to_string(out) << '\n';
        file_.check();
    }
}

}  // namespace grainlab::lab
