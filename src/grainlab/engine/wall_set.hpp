#pragma once
// All walls of one shape with their contact list and the per-wall sums the ledger and the
// servos need, and the force loop over their contacts. Shapes (plane_wall.hpp,
// cylinder_wall.hpp) provide gap(), contact(), motion(), move() and the servo hooks; shapes
// made of features (mesh_wall.hpp) provide the MultiContactWall interface instead of gap()
// and contact() (boundary/wall_motion.hpp).
#include <algorithm>
#include <cmath>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "grainlab/boundary/mesh_wall.hpp"
#include "grainlab/boundary/plane_wall.hpp"
#include "grainlab/boundary/wall_motion.hpp"
#include "grainlab/core/errors.hpp"
#include "grainlab/contact/contact_model.hpp"
#include "grainlab/contact/start_frame.hpp"
#include "grainlab/core/particles.hpp"
#include "grainlab/energy/energy_ledger.hpp"
#include "grainlab/engine/contact_onset.hpp"
#include "grainlab/engine/contact_record.hpp"
#include "grainlab/engine/contact_tally.hpp"
#include "grainlab/engine/dissipative_forces.hpp"
#include "grainlab/engine/ellipse_wall_onset.hpp"
#include "grainlab/engine/growth_force.hpp"
#include "grainlab/engine/pair_kinematics.hpp"
#include "grainlab/neighbor/contact_lists.hpp"

namespace grainlab::engine {

// A contact that has opened hands its residual tangential strain energy to friction
// (paper 002, after eq 36) and forgets its history. `last_drift_work` is the energy the
// contact received from its bodies in the drift in which it opened, -F_old . d / 2 with d
// the tangential displacement of that drift: the trapezoidal share of the last spring force
// (F_new = 0) that the kicks applied over it, which no later step books.
inline void release_contact(contact::ContactHistory& h, ContactTally& tally,
                            double last_drift_work = 0.0) {
    tally.friction_step += h.tangential_strain_energy + last_drift_work;
    h = {};
}

// That -F_old . d / 2, from the contact points' relative velocity `slip` over the drift.
inline double release_work(const contact::ContactHistory& h, const Vec3& slip, double time_step) {
    return -0.5 * time_step * dot(h.tangential_force, slip);
}

// What the contacts of one chunk's bodies with one wall add up: the per-wall sums of WallSet
// are kept per chunk of the pair list (neighbor/pair_chunks.hpp) and added in chunk order,
// so they come out the same whichever rank swept a chunk (engine/rank_exchange.hpp).
struct WallSums {
    boundary::GeneralizedForce force, dashpot;
    double stiffness = 0.0, damping = 0.0;
    std::uint64_t contacts = 0;
};

// The chunks a wall sweep covers: chunk c books the contacts of its bodies
// [first_body[c], first_body[c + 1]) into tallies[c] and into its row of each set's
// chunk_sums; the sweep evaluates the chunks [begin, end) and leaves the others' rows zero.
struct WallChunks {
    std::span<const std::uint32_t> first_body;
    std::size_t begin = 0, end = 0;
    std::span<ContactTally> tallies;

    std::size_t count() const { return first_body.size() - 1; }
};

// Sorts `features` (wall << 32 | feature) and keeps each once.
inline void ascending_unique(std::vector<std::uint64_t>& features) {
    std::sort(features.begin(), features.end());
    features.erase(std::unique(features.begin(), features.end()), features.end());
}

template <class Wall>
struct WallSet {
    std::vector<Wall> walls;
    neighbor::WallContacts contacts;
    std::vector<boundary::GeneralizedForce> force, previous_force;      // on the particles
    std::vector<boundary::GeneralizedForce> dashpot, previous_dashpot;  // its dashpot part
    std::vector<double> stiffness;       // sum of contact normal stiffnesses (servo gain)
    std::vector<double> damping;         // sum of their acting dashpots' c_n (servo gain)
    std::vector<std::size_t> contact_count;
    std::vector<double> contact_area;    // walls of features: area of the touched ones
    std::vector<boundary::WallMotion> displacement;  // of the last step
    std::vector<Vec3> reference;         // reference_point() at the last list build
    // Servos: distance moved since the wall last touched a particle, and how far it may go
    // so (the extent of the particles and the wall when it lost contact).
    std::vector<double> idle_travel, idle_reach;
    // The last sweep's sums per chunk and wall, [c * size() + w], and (walls of features)
    // the features its contacts touched, (wall << 32 | feature), ascending and unique.
    std::vector<WallSums> chunk_sums;
    std::vector<std::uint64_t> touched;

    std::size_t size() const { return walls.size(); }

    // The per-wall sums from the chunks' in chunk order, and each wall of features' area
    // in contact from the touched features, each counted once (paper 000 eq 5).
    void add_chunk_sums() {
        const std::size_t n = walls.size();
        // In place: an onset of the sweep points at its wall's force (wall_forces).
        force.resize(n);
        std::fill(force.begin(), force.end(), boundary::GeneralizedForce{});
        dashpot.assign(n, {});
        stiffness.assign(n, 0.0);
        damping.assign(n, 0.0);
        contact_count.assign(n, 0);
        for (std::size_t k = 0; k < chunk_sums.size(); ++k) {
            const std::size_t w = k % n;
            const WallSums& s = chunk_sums[k];
            force[w] += s.force;
            dashpot[w] += s.dashpot;
            stiffness[w] += s.stiffness;
            damping[w] += s.damping;
            contact_count[w] += s.contacts;
        }
        if constexpr (boundary::MultiContactWall<Wall>) {
            contact_area.assign(n, 0.0);
            for (const std::uint64_t t : touched) {
                const auto w = static_cast<std::size_t>(t >> 32);
                contact_area[w] += walls[w].feature_area(static_cast<std::uint32_t>(t));
            }
        }
    }

    // Moves every wall by its velocity over one step; returns the largest surface move
    // since the last list build.
    double advance(double time_step) {
        displacement.resize(walls.size());
        double largest = 0.0;
        for (std::size_t w = 0; w < walls.size(); ++w) {
            const boundary::WallMotion v = walls[w].motion();
            displacement[w] = {v.velocity * time_step, v.radial_velocity * time_step};
            walls[w].move(displacement[w]);
            if (w < reference.size())
                largest = std::max(largest, norm(walls[w].reference_point() - reference[w]));
        }
        return largest;
    }

    void mark_built() {
        reference.clear();
        for (const auto& w : walls) reference.push_back(w.reference_point());
    }

    // Books the work of the step (midpoint rule) and the wall side of the dashpots, then
    // keeps this step's sums for the next one.
    void book_work(energy::EnergyLedger& ledger) {
        for (std::size_t w = 0; w < walls.size(); ++w) {
            const auto& d = displacement[w];
            ledger.W_boundary += boundary::GeneralizedForce::work(previous_force[w], force[w],
                                                                  d.velocity, d.radial_velocity);
            // The kicks book -F_d . dx_particle; the wall adds F_d . dx_wall, so a wall
            // dashpot dissipates -F_d . (relative displacement) in all.
            ledger.E_damp_contact += boundary::GeneralizedForce::work(
                previous_dashpot[w], dashpot[w], d.velocity, d.radial_velocity);
        }
        previous_force = force;
        previous_dashpot = dashpot;
    }

    void keep_as_previous() {
        previous_force = force;
        previous_dashpot = dashpot;
        displacement.assign(walls.size(), {});
    }
};

// The contact of particle i with a wall. A 2D ellipse touches a plane at its support point
// along the plane's normal, its deepest point (contact/ellipse_geometry.hpp), by its
// support distance less its centre's distance; the contact point lies half the overlap back.
template <class Wall>
std::optional<boundary::WallContactPoint> particle_wall_contact(const Wall& wall,
                                                                const ParticleStore& p,
                                                                std::uint32_t i) {
    if constexpr (std::is_same_v<Wall, boundary::PlaneWall>) {
        if (p.ellipses()) {
            const Vec3 towards_wall = wall.normal * -1.0;
            const contact::Ellipse e = ellipse_of(p, i, p.position[i]);
            const double overlap =
                contact::support_distance(e, towards_wall) - wall.distance(p.position[i]);
            if (!(overlap > 0.0)) return std::nullopt;
            boundary::WallContactPoint c{towards_wall, overlap, wall.velocity, {}, 0.0, {}};
            c.offset = true;
            c.lever = contact::support_point(e, towards_wall) - towards_wall * (0.5 * overlap) -
                      p.position[i];
            return c;
        }
    }
    return wall.contact(p.position[i], p.radius[i]);
}

// The contacts of particle i with the candidate features of a wall made of features: an
// ellipse's by its shape (a 2D outline), a sphere's or a disc's by its radius.
template <class Wall>
void particle_feature_contacts(const Wall& wall, const ParticleStore& p, std::uint32_t i,
                               std::span<const std::uint32_t> features,
                               std::vector<boundary::FeatureContact>& out) {
    if constexpr (std::is_same_v<Wall, boundary::MeshWall>) {
        if (p.ellipses()) {
            wall.ellipse_contacts(ellipse_of(p, i, p.position[i]), features, out);
            return;
        }
    }
    wall.contacts(p.position[i], p.radius[i], features, out);
}

// Evaluates one particle-wall contact with the law and books it: forces and torques on
// the particle, the wall's generalised force, dashpot and stiffness sums, the tally.
template <class Table, class Wall>
struct WallContactEvaluation {
    const Table& table;
    ParticleStore& p;
    WallSet<Wall>& set;
    WallSums* sums;  // the chunk's row of set.chunk_sums
    double time_step;
    ContactTally& tally;
    DashpotSums* dashpots;
    bool stress;
    std::uint32_t wall_number_offset;
    std::vector<double>* growth_force;  // dE_sn/dr per particle while radii grow, else null
    std::vector<ContactRecord>* record = nullptr;  // each contact, when given (snapshots)
    // Where given (a step that moves the bodies), the contacts that may start or end now
    // (contact_onset.hpp), with the coming drift's motion.
    std::vector<ContactOnset>* onsets = nullptr;
    const OnsetMotion* motion = nullptr;

    // An ellipse's start-frame term (ellipse_frames.hpp), against a plane or an outline's
    // feature.
    Vec3 ellipse_frame_change(const Wall& wall, std::uint32_t i, std::uint32_t feature,
                              const boundary::WallContactPoint& point, const Vec3& v_rel) const {
        if (!(time_step > 0.0)) return {};
        if constexpr (std::is_same_v<Wall, boundary::PlaneWall>) {
            return ellipse_wall_frame_change(p, i, wall, point.lever, time_step);
        } else if constexpr (std::is_same_v<Wall, boundary::MeshWall>) {
            return ellipse_outline_frame_change(p, i, wall, feature, point.normal, v_rel,
                                                time_step);
        }
        return {};
    }

    void operator()(std::uint32_t i, std::uint16_t w, const boundary::WallContactPoint& point,
                    contact::ContactHistory& history, std::uint32_t feature = 0) const {
        using Law = typename Table::Law_t;
        const Wall& wall = set.walls[w];
        const double ri = p.radius[i];
        const Vec3 n_pw = point.normal;  // from the particle towards the wall
        const double arm = ri - 0.5 * point.overlap;
        // The moment about the centre of a force at the contact point.
        const auto moment = [&](const Vec3& f) {
            return point.offset ? cross(point.lever, f) : cross(n_pw, f) * arm;
        };
        const Vec3 v_point = p.velocity[i] + (point.offset
                                                  ? cross(p.angular_velocity[i], point.lever)
                                                  : cross(p.angular_velocity[i] * arm, n_pw));
        const Vec3 v_rel = v_point - point.surface_velocity;
        const contact::ContactKinematics kin{
            n_pw, point.overlap, ri, p.mass(i), v_rel, time_step,
            point.offset ? ellipse_frame_change(wall, i, feature, point, v_rel)
                         : contact::wall_start_frame_velocity_change(
                               n_pw, point.curvature, point.curvature_axis,
                               p.velocity[i] - point.surface_velocity, p.angular_velocity[i],
                               arm, v_rel, time_step),
            ri, ri};
        const contact::ContactResponse r =
            Law::evaluate(table(p.material[i], wall.material), kin, history);
        p.force[i] += r.force_on_i;
        p.torque[i] += moment(r.force_on_i);
        WallSums& sum = sums[w];
        sum.force += {r.force_on_i, dot(r.force_on_i, point.radial)};
        sum.stiffness += r.normal_stiffness;
        sum.damping += r.normal_damping;
        ++sum.contacts;
        if (dashpots) {
            dashpots->force[i] += r.dashpot_on_i;
            dashpots->torque[i] += moment(r.dashpot_on_i);
            // The power on the particle alone: book_work books the wall's side.
            tally.dashpot_power += dot(r.dashpot_on_i, v_point);
            sum.dashpot += {r.dashpot_on_i, dot(r.dashpot_on_i, point.radial)};
        }
        tally.strain_normal += r.normal_strain_energy;
        tally.strain_tangential += history.tangential_strain_energy;
        tally.friction_step += r.friction_step;
        tally.stiffness_work += r.stiffness_work;
        tally.note_overlap(point.overlap, p.minor_axis(i), i, wall_number_offset + w, true);
        if (growth_force)
            (*growth_force)[i] +=
                strain_radius_derivative<Law>(r.normal_strain_energy, point.overlap, ri, ri);
        if (stress) {
            // Love's formula with the branch from the particle centre to the contact point.
            const Vec3 f_on_wall = -r.force_on_i, branch = point.offset ? point.lever : n_pw * arm;
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b) tally.stress_sum[3 * a + b] += f_on_wall[a] * branch[b];
            tally.growth_stiffness_sum += r.normal_stiffness * ri * arm;
        }
        if (onsets &&
            (point.offset ? ellipse_wall_onset_candidate(point, v_rel, motion->time_step)
                          : wall_onset_candidate(point, p.velocity[i], i, *motion))) {
            ContactOnset& c = onsets->emplace_back();
            c.i = i;
            c.j = ContactOnset::wall;
            c.normal = n_pw;
            c.other_velocity = point.surface_velocity;
            c.overlap = point.overlap;
            c.elastic_force = Law::strain_overlap_exponent * r.normal_strain_energy / point.overlap;
            c.starts = false;
            c.wall_number = static_cast<std::int32_t>(wall_number_offset + w);
            c.wall_force = &set.force[w];
            c.radial = point.radial;
            c.curvature = point.curvature;
            c.curvature_axis = point.curvature_axis;
            if (point.offset) c.ellipse = ellipse_wall_onset(wall, feature, point);
        }
        if (record) {
            const std::uint32_t number = wall_number_offset + w;
            record->push_back(contact_record(i, number, static_cast<std::int32_t>(number),
                                             point.offset  // to the wall's surface
                                                 ? point.lever - n_pw * (0.5 * point.overlap)
                                                 : n_pw * (ri - point.overlap),
                                             n_pw, point.overlap, r, history,
                                             table(p.material[i], wall.material).friction));
        }
    }
};

inline bool holds_spring(const contact::ContactHistory& h) {
    return h.tangential_force != Vec3{} || h.tangential_strain_energy != 0.0;
}

// A candidate without a contact this step: an open contact releases its history
// (`last_drift_work` as for release_contact).
inline void open_wall_candidate(contact::ContactHistory& history, ContactTally& tally,
                                double last_drift_work = 0.0) {
    if (holds_spring(history)) release_contact(history, tally, last_drift_work);
}

// The energy a wall contact that opened in the last drift received from its particle over
// it, -F_old . d / 2 (release_contact), with the normal of the surface point nearest the
// particle and the arm at full radius.
template <class Wall>
double wall_release_work(const Wall& wall, const ParticleStore& p, std::uint32_t i,
                         const contact::ContactHistory& history, double time_step) {
    if (time_step == 0.0 || !holds_spring(history)) return 0.0;
    const double r = p.radius[i];
    const auto nearest = wall.contact(p.position[i], r + wall.gap(p.position[i], r) + 1e-9 * r);
    if (!nearest) return 0.0;
    // An ellipse's contact point is its support point towards the wall.
    const Vec3 turning =
        p.ellipses() ? cross(p.angular_velocity[i],
                             contact::support_point(ellipse_of(p, i, p.position[i]),
                                                    nearest->normal) -
                                 p.position[i])
                     : cross(p.angular_velocity[i] * r, nearest->normal);
    const Vec3 slip = p.velocity[i] + turning - nearest->surface_velocity;
    return release_work(history, slip, time_step);
}

// Buffers of the feature runs, reused across particles.
struct FeatureRunScratch {
    static constexpr std::size_t none = ~std::size_t{0};
    std::vector<boundary::FeatureContact> resolved;
    std::vector<std::size_t> owner;      // candidate of each resolved contact, or none
    std::vector<char> owns;              // per candidate of the run: it owns a contact
    std::vector<std::uint64_t> touched;  // (wall << 32 | feature) of the step's contacts
    std::vector<boundary::FeatureContact> released;  // the nearest point of an opened one
};

// wall_release_work for a wall of features: the opened contact's feature, resolved for a
// sphere grown by twice the particle's travel over a step relative to the wall (it touched
// the feature at the last step), gives the normal.
template <class Wall>
double feature_release_work(const Wall& wall, const ParticleStore& p, std::uint32_t i,
                            std::uint32_t feature, const contact::ContactHistory& history,
                            double time_step, std::vector<boundary::FeatureContact>& nearest) {
    if (time_step == 0.0 || !holds_spring(history)) return 0.0;
    const double r = p.radius[i];
    const Vec3 relative = p.velocity[i] - wall.motion().velocity;
    const double reach = r + 2.0 * time_step * norm(relative) + 1e-9 * r;
    wall.contacts(p.position[i], reach, std::span<const std::uint32_t>(&feature, 1), nearest);
    for (const boundary::FeatureContact& c : nearest) {
        if (c.feature != feature) continue;
        // An ellipse's contact point is its support point towards the feature (its bounding
        // circle's normal serves: any first-order estimate of the lever does).
        const Vec3 lever =
            p.ellipses() ? contact::support_point(ellipse_of(p, i, p.position[i]),
                                                  c.point.normal) -
                               p.position[i]
                         : c.point.normal * r;
        const Vec3 slip =
            p.velocity[i] + cross(p.angular_velocity[i], lever) - c.point.surface_velocity;
        return release_work(history, slip, time_step);
    }
    return 0.0;
}

// The candidates [begin, end) of one particle and one wall made of features: resolves the
// sphere's contacts with those features and evaluates each with the history of the candidate
// whose feature owns it; candidates left without a contact release theirs. A contact that
// changed owner since the last step (a sphere sliding across an edge onto a neighbouring
// facet: the only contact that lost its owner and the only new one, with the old spring
// within 30 degrees of the new contact plane) keeps its tangential spring, so the shear
// force stays continuous across the facets of a flat or gently curved surface; a sphere
// that leaves one face of a corner as it reaches another starts afresh.
template <class Table, class Wall>
void resolve_feature_run(const WallContactEvaluation<Table, Wall>& evaluate, std::size_t begin,
                         std::size_t end, FeatureRunScratch& s) {
    constexpr std::size_t none = FeatureRunScratch::none;
    auto& contacts = evaluate.set.contacts;
    const std::uint32_t i = contacts.particle[begin];
    const std::uint16_t w = contacts.wall[begin];
    const std::span<const std::uint32_t> features(contacts.feature.data() + begin, end - begin);
    particle_feature_contacts(evaluate.set.walls[w], evaluate.p, i, features, s.resolved);
    // Both lists ascend by feature: match each contact to its owner's candidate by a merge.
    s.owner.assign(s.resolved.size(), none);
    s.owns.assign(end - begin, 0);
    std::size_t fresh = 0, fresh_contact = none, orphans = 0, orphan = none;
    for (std::size_t j = 0, c = begin; j < s.resolved.size(); ++j) {
        while (c < end && contacts.feature[c] < s.resolved[j].feature) ++c;
        if (c == end || contacts.feature[c] != s.resolved[j].feature) continue;
        s.owner[j] = c;
        s.owns[c - begin] = 1;
        if (!holds_spring(contacts.history[c])) {
            ++fresh;
            fresh_contact = j;
        }
    }
    for (std::size_t c = begin; c < end; ++c)
        if (!s.owns[c - begin] && holds_spring(contacts.history[c])) {
            ++orphans;
            orphan = c;
        }
    if (fresh == 1 && orphans == 1) {
        const Vec3 spring = contacts.history[orphan].tangential_force;
        const Vec3 normal = s.resolved[fresh_contact].point.normal;
        constexpr double sin_30_degrees = 0.5;
        if (std::abs(dot(spring, normal)) <= sin_30_degrees * norm(spring))
            std::swap(contacts.history[s.owner[fresh_contact]], contacts.history[orphan]);
    }
    for (std::size_t c = begin; c < end; ++c)
        if (!s.owns[c - begin])
            open_wall_candidate(contacts.history[c], evaluate.tally,
                                feature_release_work(evaluate.set.walls[w], evaluate.p, i,
                                                     contacts.feature[c], contacts.history[c],
                                                     evaluate.time_step, s.released));
    for (std::size_t j = 0; j < s.resolved.size(); ++j) {
        s.touched.push_back((std::uint64_t{w} << 32) | s.resolved[j].feature);
        if (s.owner[j] != none) {
            evaluate(i, w, s.resolved[j].point, contacts.history[s.owner[j]],
                     s.resolved[j].feature);
            continue;
        }
        // An owner that is not a candidate (only possible at the reach limit, to the mesh's
        // coincidence tolerance): a contact that opens within the step, its spring energy
        // handed to friction at once.
        contact::ContactHistory once{};
        evaluate(i, w, s.resolved[j].point, once, s.resolved[j].feature);
        evaluate.tally.strain_tangential -= once.tangential_strain_energy;
        evaluate.tally.friction_step += once.tangential_strain_energy;
    }
}

// Forces between particles and the walls of one shape, chunk by chunk over the chunks
// `chunks` covers; `growth_force` as for pair_forces. The per-wall sums are left in
// set.chunk_sums and set.touched for WallSet::add_chunk_sums, once every chunk's are in.
template <class Table, class Wall>
void wall_forces(const Table& table, ParticleStore& p, WallSet<Wall>& set, double time_step,
                 const WallChunks& chunks, DashpotSums* dashpots, bool stress,
                 std::uint32_t wall_number_offset, std::vector<double>* growth_force = nullptr,
                 std::vector<ContactRecord>* record = nullptr,
                 std::vector<ContactOnset>* onsets = nullptr,
                 const OnsetMotion* motion = nullptr) {
    const std::size_t n = set.walls.size();
    // Sized before the sweep: an onset keeps a pointer to its wall's force, which
    // add_chunk_sums fills in place.
    set.force.assign(n, {});
    set.chunk_sums.assign(chunks.count() * n, WallSums{});
    set.touched.clear();
    auto& contacts = set.contacts;
    if (chunks.begin == chunks.end || n == 0) return;
    const auto& first_body = chunks.first_body;
    const std::uint32_t lo = first_body[chunks.begin], hi = first_body[chunks.end];
    const auto evaluation = [&](std::size_t c) {
        return WallContactEvaluation<Table, Wall>{table,
                                                  p,
                                                  set,
                                                  set.chunk_sums.data() + c * n,
                                                  time_step,
                                                  chunks.tallies[c],
                                                  dashpots,
                                                  stress,
                                                  wall_number_offset,
                                                  growth_force,
                                                  record,
                                                  onsets,
                                                  motion};
    };
    // The list is ordered by wall, then particle: within a wall's run the chunk only grows.
    std::size_t c = chunks.begin;
    std::uint32_t run_wall = ~std::uint32_t{0};
    const auto chunk_of = [&](std::size_t k) {
        if (contacts.wall[k] != run_wall) {
            run_wall = contacts.wall[k];
            c = chunks.begin;
        }
        while (contacts.particle[k] >= first_body[c + 1]) ++c;
        return c;
    };
    const auto swept = [&](std::size_t k) {
        return contacts.particle[k] >= lo && contacts.particle[k] < hi;
    };
    if constexpr (boundary::MultiContactWall<Wall>) {
        FeatureRunScratch scratch;
        for (std::size_t begin = 0; begin < contacts.size();) {
            std::size_t end = begin + 1;
            while (end < contacts.size() && contacts.particle[end] == contacts.particle[begin] &&
                   contacts.wall[end] == contacts.wall[begin])
                ++end;
            if (swept(begin))
                resolve_feature_run(evaluation(chunk_of(begin)), begin, end, scratch);
            begin = end;
        }
        set.touched = std::move(scratch.touched);
        ascending_unique(set.touched);
    } else {
        for (std::size_t k = 0; k < contacts.size(); ++k) {
            if (!swept(k)) continue;
            const std::uint32_t i = contacts.particle[k];
            const std::uint16_t w = contacts.wall[k];
            const auto evaluate = evaluation(chunk_of(k));
            const auto point = particle_wall_contact(set.walls[w], p, i);
            if (point)
                evaluate(i, w, *point, contacts.history[k]);
            else
                open_wall_candidate(contacts.history[k], evaluate.tally,
                                    wall_release_work(set.walls[w], p, i, contacts.history[k],
                                                      time_step));
        }
    }
}

// Servo update of the walls of one shape: each active servo sets its wall's compression
// speed from the last step's force and stiffness; `area_of(w)` gives the loaded area.
// A servo that touches nothing closes in at max_speed; once it has moved farther than
// `reach_of(wall)` (the extent of the particles and the wall) without a contact, nothing can
// ever load it and the run stops with an InputError instead of driving the wall on.
template <class Wall, class AreaOf, class ReachOf>
void update_servos(WallSet<Wall>& set, double time_step, AreaOf&& area_of, ReachOf&& reach_of) {
    set.idle_travel.resize(set.walls.size(), 0.0);
    set.idle_reach.resize(set.walls.size(), 0.0);
    for (std::size_t w = 0; w < set.walls.size(); ++w) {
        Wall& wall = set.walls[w];
        if (!wall.servo.active) continue;
        const double target = wall.servo.target_stress * area_of(w);
        const double measured = wall.compression_force(set.force[w]);
        const double speed = wall.servo.speed(measured, target, set.stiffness[w], time_step,
                                              set.damping[w], wall.compression_speed());
        wall.set_compression_speed(speed);
        if (set.contact_count[w] > 0) {
            set.idle_travel[w] = 0.0;
            continue;
        }
        if (set.idle_travel[w] == 0.0) set.idle_reach[w] = reach_of(wall);
        set.idle_travel[w] += std::abs(speed) * time_step;
        if (set.idle_travel[w] > set.idle_reach[w])
            throw InputError(fmt::format(
                "servo wall '{}' has moved {:.4g} m without touching a particle, farther than "
                "the particles and the wall extend ({:.4g} m): nothing can load it to its target "
                "of {:.6g} Pa; place the wall against the sample or switch its servo off",
                wall.name, set.idle_travel[w], set.idle_reach[w], wall.servo.target_stress));
    }
}

}  // namespace grainlab::engine
