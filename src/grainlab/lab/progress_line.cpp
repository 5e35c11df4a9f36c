#include "grainlab/lab/progress_line.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <unistd.h>

#include <iostream>

#include "grainlab/lab/stage_runner.hpp"

namespace grainlab::lab {

ProgressLine::ProgressLine(std::ostream& out, std::string label, long long max_steps)
    : out_(out),
      label_(std::move(label)),
      max_steps_(max_steps),
      stride_(std::max(1LL, max_steps / 10)),
      terminal_(&out == &std::cerr && isatty(STDERR_FILENO) == 1),
      started_(clock::now()),
      last_drawn_(started_) {}

void ProgressLine::update(long long k, const engine::Simulation& sim, bool done) {
    const auto now = clock::now();
    if (terminal_ ? !done && now - last_drawn_ < std::chrono::milliseconds(250)
                  : !done && k % stride_ != 0)
        return;
    last_drawn_ = now;
    const double elapsed = std::chrono::duration<double>(now - started_).count();
    const double fraction = double(k) / max_steps_;
    const double eta = done ? 0.0 : elapsed / k * (max_steps_ - k);
    const std::string figures =
        fmt::format("step {}/{} ({:.0f}%)  t = {:.6g} s  energy_error_rel (cumulative) = {:+.2e}  elapsed "
                    "{:.1f} s  ETA {:.1f} s{}",
                    k, max_steps_, 100.0 * fraction, sim.time(),
                    energy::cumulative_relative_error(sim.ledger()), elapsed, eta,
                    done && k < max_steps_ ? "  (done)" : "");
    if (terminal_) {
        constexpr int width = 24;
        const int filled = static_cast<int>(fraction * width);
        fmt::print(out_, "\r  [{}] [{}{}] {}\033[K{}", label_, std::string(filled, '#'),
                   std::string(width - filled, '.'), figures, done ? "\n" : "");
    } else {
        fmt::print(out_, "  [{}] {}\n", label_, figures);
    }
    out_.flush();
}

}  // namespace grainlab::lab
