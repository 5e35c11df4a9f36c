#include "grainlab/engine/rank_exchange.hpp"

#include <algorithm>
#include <cstring>
#include <span>
#include <sstream>
#include <string>

#include "grainlab/engine/state_archive.hpp"

namespace grainlab::engine {

namespace {
// Rank r's first own chunk, particle (a body of that chunk) and pair (of its rows).
std::size_t first_chunk(const ChunkShare& share, int r) { return share.first_chunk[r]; }
std::size_t first_particle(const ChunkShare& share, const neighbor::PairContacts& pairs, int r) {
    return pairs.chunks.first_body[first_chunk(share, r)];
}
std::size_t first_pair(const ChunkShare& share, const neighbor::PairContacts& pairs, int r) {
    return pairs.row_start[first_particle(share, pairs, r)];
}

// Rank r's bytes begin at first(r) * unit, for r = 0 .. ranks (the last: where they end;
// `bounds` = ranks + 1).
template <class First>
const std::vector<std::size_t>& byte_ranges(std::vector<std::size_t>& out, std::size_t bounds,
                                            std::size_t unit, First first) {
    out.resize(bounds);
    for (std::size_t r = 0; r < out.size(); ++r) out[r] = first(static_cast<int>(r)) * unit;
    return out;
}

// Every rank's `values` (trivially copyable), concatenated in rank order into `values`;
// `all` and `offsets` the scratch of the gather.
template <class T>
void concatenate_ranks(const parallel::RankTeam& team, std::vector<T>& values,
                       std::vector<std::byte>& all, std::vector<std::size_t>& offsets) {
    team.gather_all(std::as_bytes(std::span(values)), all, offsets);
    values.resize(all.size() / sizeof(T));
    if (!all.empty()) std::memcpy(values.data(), all.data(), all.size());
}

template <class T>
void put(std::vector<std::byte>& out, const T* values, std::size_t n) {
    const auto* bytes = reinterpret_cast<const std::byte*>(values);
    out.insert(out.end(), bytes, bytes + n * sizeof(T));
}
}  // namespace

void RankExchange::share_sweep(const parallel::RankTeam& team, const ChunkShare& share,
                               const neighbor::PairContacts& pairs, ParticleStore& p,
                               const SweptSums& sums, ChunkSweep& sweep) {
    if (team.alone() || share.count == 0) return;
    const auto particles = [&](std::size_t unit) -> const std::vector<std::size_t>& {
        return byte_ranges(ranges_, share.first_chunk.size(), unit,
                           [&](int r) { return first_particle(share, pairs, r); });
    };
    if (sums.onsets) {  // an onset's solution reads both bodies' sums (contact_onset.hpp)
        team.share_ranges(p.force.data(), particles(sizeof(Vec3)));
        team.share_ranges(p.torque.data(), ranges_);
    }
    if (sums.growth_force) team.share_ranges(sums.growth_force->data(), particles(sizeof(double)));
    if (sums.contact_count) team.share_ranges(sums.contact_count->data(), particles(1));
    team.share_ranges(sweep.tallies.data(),
                      byte_ranges(ranges_, share.first_chunk.size(), sizeof(ContactTally),
                                  [&](int r) { return first_chunk(share, r); }));
    if (!sums.onsets) return;
    // Each own chunk's onsets: their number, then the records (a pair's hold no pointer).
    mine_.clear();
    for (std::size_t c = share.own_begin(); c < share.own_end(); ++c) {
        const std::uint64_t n = sweep.onsets[c].size();
        put(mine_, &n, 1);
        put(mine_, sweep.onsets[c].data(), n);
    }
    team.gather_all(mine_, all_, offsets_);
    for (int r = 0; r < team.size(); ++r) {
        if (r == team.rank()) continue;
        const std::byte* at = all_.data() + offsets_[r];
        for (std::size_t c = first_chunk(share, r); c < first_chunk(share, r + 1); ++c) {
            std::uint64_t n = 0;
            std::memcpy(&n, at, sizeof n);
            at += sizeof n;
            sweep.onsets[c].resize(n);
            std::memcpy(static_cast<void*>(sweep.onsets[c].data()), at, n * sizeof(ContactOnset));
            at += n * sizeof(ContactOnset);
        }
    }
}

namespace {
// Rank r's bytes of a per-particle array of `unit` bytes: its kicked particles'.
const std::vector<std::size_t>& particle_bytes(std::vector<std::size_t>& out,
                                               const KickPieces& pieces, std::size_t unit) {
    return byte_ranges(out, pieces.first_piece.size(), unit,
                       [&](int r) { return pieces.particle_bound(r); });
}
}  // namespace

void RankExchange::share_motion(const parallel::RankTeam& team, const KickPieces& pieces,
                                ParticleStore& p) {
    if (team.alone() || !pieces.split()) return;
    const auto& vectors = particle_bytes(ranges_, pieces, sizeof(Vec3));
    for (auto* v : {&p.position, &p.velocity, &p.angular_velocity})
        team.share_ranges(v->data(), vectors);
    if (p.ellipses())
        team.share_ranges(p.orientation.data(), particle_bytes(ranges_, pieces, sizeof(double)));
}

namespace {
// The motion of the particles [begin, end): positions, velocities, spins (and ellipses'
// orientations), array after array.
std::size_t motion_bytes(const ParticleStore& p, std::size_t begin, std::size_t end) {
    return (end - begin) * (3 * sizeof(Vec3) + (p.ellipses() ? sizeof(double) : 0));
}

void pack_motion(std::vector<std::byte>& out, const ParticleStore& p, std::size_t begin,
                 std::size_t end) {
    out.clear();
    for (const auto* v : {&p.position, &p.velocity, &p.angular_velocity})
        put(out, v->data() + begin, end - begin);
    if (p.ellipses()) put(out, p.orientation.data() + begin, end - begin);
}

template <class T>
const std::byte* take(const std::byte* in, T* values, std::size_t n) {
    std::memcpy(static_cast<void*>(values), in, n * sizeof(T));
    return in + n * sizeof(T);
}

void unpack_motion(const std::byte* in, ParticleStore& p, std::size_t begin, std::size_t end) {
    for (auto* v : {&p.position, &p.velocity, &p.angular_velocity})
        in = take(in, v->data() + begin, end - begin);
    if (p.ellipses()) take(in, p.orientation.data() + begin, end - begin);
}
}  // namespace

// Between the owners (ranks 0 .. owners - 1, cyclically): a rank's sweep reads the last chunk
// of the previous owner and the first of the next, so each sends those two alone.
void RankExchange::share_boundary_motion(const parallel::RankTeam& team, const ChunkShare& share,
                                         const neighbor::PairContacts& pairs, ParticleStore& p) {
    const int r = team.rank(), owners = share.owners;
    if (team.alone() || share.count == 0 || r >= owners) return;
    const int previous = (r + owners - 1) % owners, next = (r + 1) % owners;
    const auto& first_body = pairs.chunks.first_body;
    const auto bodies_of = [&](std::size_t c) {
        return std::pair<std::size_t, std::size_t>{first_body[c], first_body[c + 1]};
    };
    const auto [first_begin, first_end] = bodies_of(share.own_begin());
    const auto [last_begin, last_end] = bodies_of(share.own_end() - 1);
    const auto [before_begin, before_end] = bodies_of(share.first_chunk[previous + 1] - 1);
    const auto [after_begin, after_end] = bodies_of(share.first_chunk[next]);
    pack_motion(to_previous_, p, first_begin, first_end);
    pack_motion(to_next_, p, last_begin, last_end);
    from_previous_.resize(motion_bytes(p, before_begin, before_end));
    from_next_.resize(motion_bytes(p, after_begin, after_end));
    team.exchange_with_neighbours(previous, next, to_previous_, to_next_, from_previous_,
                                  from_next_);
    unpack_motion(from_previous_.data(), p, before_begin, before_end);
    unpack_motion(from_next_.data(), p, after_begin, after_end);
}

void RankExchange::share_dynamics(const parallel::RankTeam& team, const KickPieces& pieces,
                                  ParticleStore& p, DissipativeForces& dissipative,
                                  bool with_positions) {
    if (team.alone() || !pieces.split()) return;
    if (with_positions) {
        team.share_ranges(p.position.data(), particle_bytes(ranges_, pieces, sizeof(Vec3)));
        if (p.ellipses())
            team.share_ranges(p.orientation.data(), particle_bytes(ranges_, pieces, sizeof(double)));
    }
    const auto& vectors = particle_bytes(ranges_, pieces, sizeof(Vec3));
    for (auto* v : {&p.velocity, &p.angular_velocity, &p.force, &p.torque})
        team.share_ranges(v->data(), vectors);
    for (ForceTorque* part : {&dissipative.local, &dissipative.viscous}) {
        if (!part->enabled()) continue;
        team.share_ranges(part->force.data(), vectors);
        team.share_ranges(part->torque.data(), vectors);
    }
    if (dissipative.dashpot.enabled()) {
        const auto& floats = particle_bytes(ranges_, pieces, sizeof(Vec3f));
        team.share_ranges(dissipative.dashpot.force.data(), floats);
        team.share_ranges(dissipative.dashpot.torque.data(), floats);
    }
}

void RankExchange::share_wall_sweep(const parallel::RankTeam& team, const ChunkShare& share,
                                    std::vector<ContactTally>& tallies,
                                    std::initializer_list<ChunkSumsOf> chunk_sums,
                                    std::vector<std::uint64_t>* touched) {
    if (team.alone() || share.count == 0) return;
    const auto chunks = [&](std::size_t unit) -> const std::vector<std::size_t>& {
        return byte_ranges(ranges_, share.first_chunk.size(), unit,
                           [&](int r) { return first_chunk(share, r); });
    };
    team.share_ranges(tallies.data(), chunks(sizeof(ContactTally)));
    for (const ChunkSumsOf& set : chunk_sums)
        if (set.walls > 0)
            team.share_ranges(set.sums->data(), chunks(set.walls * sizeof(WallSums)));
    if (!touched) return;
    concatenate_ranks(team, *touched, all_, offsets_);
    ascending_unique(*touched);
}

void RankExchange::join_found_pairs(const parallel::RankTeam& team,
                                    std::vector<std::uint32_t>& found) {
    if (!team.alone()) concatenate_ranks(team, found, all_, offsets_);
}

void RankExchange::share_histories(const parallel::RankTeam& team, const ChunkShare& share,
                                   neighbor::PairContacts& pairs) {
    if (team.alone() || share.count == 0) return;
    const auto own_pairs = [&](std::size_t unit) -> const std::vector<std::size_t>& {
        return byte_ranges(ranges_, share.first_chunk.size(), unit,
                           [&](int r) { return first_pair(share, pairs, r); });
    };
    team.share_ranges(pairs.history_slot.data(), own_pairs(sizeof(neighbor::HistoryPool::Slot)));
    if (pairs.tracking_friction)
        team.share_ranges(pairs.friction_total.data(), own_pairs(sizeof(double)));
    // The pools of the own chunks' blocks, exactly (slots and free lists: a saved state
    // holds them as they are).
    std::ostringstream packed;
    StateWriter writer(packed);
    const auto& first_block = pairs.chunks.first_block;
    for (std::size_t b = first_block[share.own_begin()]; b < first_block[share.own_end()]; ++b)
        pairs.history_pools[b].transfer_state(writer);
    const std::string text = std::move(packed).str();
    team.gather_all(std::as_bytes(std::span(text.data(), text.size())), all_, offsets_);
    for (int r = 0; r < team.size(); ++r) {
        if (r == team.rank()) continue;
        const std::size_t length = offsets_[r + 1] - offsets_[r];
        std::istringstream in(
            std::string(reinterpret_cast<const char*>(all_.data() + offsets_[r]), length));
        StateReader reader(in, "the contact histories of rank " + std::to_string(r), length);
        for (std::size_t b = first_block[first_chunk(share, r)];
             b < first_block[first_chunk(share, r + 1)]; ++b)
            pairs.history_pools[b].transfer_state(reader);
    }
}


void RankExchange::share_wall_histories(const parallel::RankTeam& team, const ChunkShare& share,
                                        const neighbor::PairContacts& pairs,
                                        neighbor::WallContacts& contacts) {
    if (team.alone() || share.count == 0 || contacts.size() == 0) return;
    // Rank r's particles begin at particle_first_[r]; particle i's owner is the last rank whose
    // particles begin at or before it (a rank without chunks begins where the next does).
    particle_first_.resize(share.first_chunk.size());
    for (int r = 0; r <= team.size(); ++r) particle_first_[r] = first_particle(share, pairs, r);
    const auto owner = [&](std::uint32_t i) {
        return std::upper_bound(particle_first_.begin(), particle_first_.end() - 1, i) -
               particle_first_.begin() - 1;
    };
    // Each rank's in list order.
    mine_.clear();
    for (std::size_t k = 0; k < contacts.size(); ++k)
        if (owner(contacts.particle[k]) == team.rank()) put(mine_, &contacts.history[k], 1);
    team.gather_all(mine_, all_, offsets_);
    for (std::size_t k = 0; k < contacts.size(); ++k) {
        std::size_t& at = offsets_[static_cast<std::size_t>(owner(contacts.particle[k]))];
        std::memcpy(static_cast<void*>(&contacts.history[k]), all_.data() + at,
                    sizeof(contact::ContactHistory));
        at += sizeof(contact::ContactHistory);
    }
}

}  // namespace grainlab::engine
