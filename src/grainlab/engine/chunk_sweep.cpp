#include "grainlab/engine/chunk_sweep.hpp"

#include <functional>
#include <queue>
#include <thread>

namespace grainlab::engine {

void ChunkSweep::prepare(std::size_t count, std::size_t colours) {
    if (count == order_.size() && colours == colours_) return;
    colours_ = colours;
    // Chunk c's predecessors: the conflicting chunks (up to two apart, cyclically) of lower
    // colour. With one chunk there are none; otherwise count >= 3 colours >= 9 chunks, so
    // the four neighbours are distinct and each has another colour than c.
    first_predecessor_.assign(count + 1, 0);
    predecessors_.clear();
    std::vector<std::vector<std::uint32_t>> successors(count);
    std::vector<std::uint32_t> waiting(count, 0);
    for (std::size_t c = 0; c < count; ++c) {
        if (count > 1)
            for (const std::size_t d : {count - 2, count - 1, std::size_t{1}, std::size_t{2}}) {
                const std::size_t q = (c + d) % count;
                if (q % colours < c % colours) {
                    predecessors_.push_back(static_cast<std::uint32_t>(q));
                    successors[q].push_back(static_cast<std::uint32_t>(c));
                    ++waiting[c];
                }
            }
        first_predecessor_[c + 1] = static_cast<std::uint32_t>(predecessors_.size());
    }
    // Of the chunks whose predecessors are done, the lowest index first.
    order_.clear();
    std::priority_queue<std::uint32_t, std::vector<std::uint32_t>, std::greater<>> ready;
    for (std::size_t c = 0; c < count; ++c)
        if (waiting[c] == 0) ready.push(static_cast<std::uint32_t>(c));
    while (!ready.empty()) {
        const std::uint32_t c = ready.top();
        ready.pop();
        order_.push_back(c);
        for (const std::uint32_t s : successors[c])
            if (--waiting[s] == 0) ready.push(s);
    }
    if (count > done_capacity_) {
        done_ = std::make_unique<std::atomic<std::uint32_t>[]>(count);
        done_capacity_ = count;
    }
    for (std::size_t c = 0; c < done_capacity_; ++c) done_[c].store(0);
    sweep_ = 0;
}

void ChunkSweep::owned_run(int thread, int threads, const ChunkShare& share, std::size_t& first,
                           std::size_t& last) const {
    if (!share.whole()) {
        const std::size_t swept = share.swept();
        first = swept * static_cast<std::size_t>(thread) / static_cast<std::size_t>(threads);
        last = swept * static_cast<std::size_t>(thread + 1) / static_cast<std::size_t>(threads);
        return;
    }
    const std::size_t groups = order_.size() / colours_;
    const auto bound = [&](int t) {
        return groups * static_cast<std::size_t>(t) / static_cast<std::size_t>(threads) * colours_;
    };
    first = bound(thread);
    last = thread + 1 == threads ? order_.size() : bound(thread + 1);
}

void ChunkSweep::start_sweep() {
    if (++sweep_ == 0) {  // after 2^32 sweeps: clear the marks and count again from 1
        for (std::size_t c = 0; c < done_capacity_; ++c) done_[c].store(0);
        sweep_ = 1;
    }
}

void ChunkSweep::wait_for(std::size_t c) const {
    for (int spins = 0; done_[c].load(std::memory_order_acquire) != sweep_; ++spins) {
        if (spins < 4096) {
#if defined(__x86_64__) || defined(__i386__)
            __builtin_ia32_pause();
#endif
        } else {
            std::this_thread::yield();  // the owner may have lost its core
        }
    }
}

std::size_t ChunkSweep::bytes() const {
    return tallies.capacity() * sizeof(ContactTally) +
           (order_.capacity() + first_predecessor_.capacity() + predecessors_.capacity()) *
               sizeof(std::uint32_t) +
           done_capacity_ * sizeof(std::atomic<std::uint32_t>);
}

}  // namespace grainlab::engine
