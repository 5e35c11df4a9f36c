#include "grainlab/lab/sample_builder.hpp"

#include <fmt/format.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

#include "grainlab/contact/ellipse_geometry.hpp"
#include "grainlab/core/errors.hpp"
#include "grainlab/engine/time_step.hpp"
#include "grainlab/io/did_you_mean.hpp"
#include "grainlab/io/particle_csv.hpp"
#include "grainlab/lab/growth_stage.hpp"
#include "grainlab/lab/stage_runner.hpp"
#include "grainlab/prep/overlap_check.hpp"
#include "grainlab/prep/random_close_packing.hpp"
#include "grainlab/prep/random_gas.hpp"
#include "grainlab/prep/ellipse_rows.hpp"
#include "grainlab/prep/grading_statistics.hpp"
#include "grainlab/prep/sphere_placement.hpp"

namespace grainlab::lab {
namespace {

std::optional<boundary::PeriodicBox> periodic_box(const io::Scenario& s) {
    if (s.box && s.box->any_periodic()) return s.box->periodic_box();
    return std::nullopt;
}

contact::MaterialIndex csv_material(const io::ParticleRecord& r, const std::string& csv,
                                    const io::CsvSample& sample,
                                    const std::vector<contact::Material>& materials) {
    if (r.material.empty()) return sample.material;
    std::vector<std::string> names;
    for (std::size_t k = 0; k < materials.size(); ++k) {
        if (materials[k].name == r.material) return static_cast<contact::MaterialIndex>(k);
        names.push_back(materials[k].name);
    }
    // A zero-based index is accepted too (packings exported by other codes carry numbers).
    if (r.material.find_first_not_of("0123456789") == std::string::npos && r.material.size() < 6 &&
        std::stoul(r.material) < materials.size())
        return static_cast<contact::MaterialIndex>(std::stoul(r.material));
    const auto guess = io::closest_match(r.material, names);
    throw InputError(fmt::format(
        "{}:{}: column 'material': expected a material name ({}) or an index below {}, found "
        "'{}'{}",
        csv, r.line, fmt::join(names, ", "), materials.size(), r.material,
        guess ? fmt::format("; did you mean '{}'?", *guess) : std::string()));
}

ParticleStore particles_from_csv(const io::Scenario& s, const io::CsvSample& sample) {
    const std::string csv = sample.path.string();
    const auto records = io::read_particle_csv(csv);
    std::vector<Vec3> positions;
    std::vector<double> radii;
    for (const auto& r : records) {
        positions.push_back(r.position);
        radii.push_back(r.radius);
    }
    if (s.simulation.dimension == 2)
        for (const auto& r : records)
            if (r.position.z != 0.0)
                throw InputError(fmt::format(
                    "{}:{}: a 2D sample lies in the x-y plane: expected z = 0, found z = {:.6g} m",
                    csv, r.line, r.position.z));
    // A non-periodic face of the box holds nothing back: a centre beyond it is a mistake.
    if (s.box)
        for (const auto& r : records)
            if (const int a = s.box->axis_outside(r.position); a >= 0)
                throw InputError(fmt::format(
                    "{}:{}: the particle lies outside [box] along {} ({} = {:.6g} m, the box spans "
                    "[{:.6g}, {:.6g}] m); a non-periodic face of the box is not a wall: enlarge "
                    "the box, or bound the sample with [[walls]]",
                    csv, r.line, "xyz"[a], "xyz"[a], r.position[a], s.box->min[a], s.box->max[a]));
    // Ellipses (the column b, 2D only): r the semi-major axis, b the other, at `angle`.
    const bool ellipses = std::any_of(records.begin(), records.end(),
                                      [](const io::ParticleRecord& r) { return r.semi_minor > 0.0; });
    if (ellipses && s.simulation.dimension != 2)
        throw InputError(fmt::format("{}:1: the column 'b' makes ellipses, bodies of the plane: "
                                     "expected [simulation] dimension = 2, found dimension = {}",
                                     csv, s.simulation.dimension));
    const auto body = [&](std::size_t k) {
        const io::ParticleRecord& r = records[k];
        return contact::Ellipse{r.position, r.radius, ellipses ? r.semi_minor : r.radius,
                                r.orientation};
    };
    prep::PairOverlap ellipse_overlap;
    if (ellipses)
        ellipse_overlap = [&](std::size_t i, std::size_t j, const Vec3& separation) {
            contact::Ellipse second = body(j);
            second.center = records[i].position + separation;
            const auto c = contact::ellipse_contact(body(i), second);
            return c ? c->overlap : 0.0;
        };
    const std::string hint =
        fmt::format("; set allow_overlap = true in [sample] of {} to accept it", s.file.string());
    if (!sample.allow_overlap) {
        if (auto o = prep::find_overlap(positions, radii, periodic_box(s), 1e-6, ellipse_overlap))
            throw InputError(fmt::format(
                "{}:{}: the particle overlaps the particle on line {} by {:.6g} m ({:.3g} of "
                "the smaller radius){}",
                csv, records[o->second].line, records[o->first].line, o->overlap,
                o->overlap / std::min(radii[o->first], radii[o->second]), hint));
        for (std::size_t k = 0; k < records.size(); ++k)
            for (const auto& w : s.walls) {
                const io::ParticleRecord& r = records[k];
                // The body's reach towards the wall: its support distance along -n.
                const double reach = contact::support_distance(body(k), w.normal * -1.0);
                if (w.distance(r.position) < reach * (1.0 - 1e-6))
                    throw InputError(fmt::format(
                        "{}:{}: the particle overlaps wall '{}' (its centre is {:.6g} m from the "
                        "plane, its reach towards it {:.6g} m){}",
                        csv, r.line, w.name, w.distance(r.position), reach, hint));
            }
        std::vector<std::uint32_t> near;
        std::vector<boundary::OutlineContact> touching;
        for (std::size_t k = 0; k < records.size(); ++k)
            for (const auto& m : s.meshes) {
                const boundary::PlanarOutline* outline = m.outline();
                if (!outline || m.removed) continue;  // an absent wall touches nothing
                const io::ParticleRecord& r = records[k];
                outline->candidate_features(r.position, r.radius, near);
                if (ellipses)
                    outline->resolve_ellipse(body(k), near, touching);
                else
                    outline->resolve_disc(r.position, r.radius, near, touching);
                for (const auto& c : touching)
                    if (c.overlap > 1e-6 * r.radius)
                        throw InputError(fmt::format(
                            "{}:{}: the particle overlaps mesh wall '{}' by {:.6g} m{}", csv,
                            r.line, m.name, c.overlap, hint));
            }
    }
    ParticleStore p;
    for (const auto& r : records) {
        const auto m = csv_material(r, csv, sample, s.materials);
        p.add_sphere(r.position, r.radius, s.materials[m].density, m, r.velocity,
                     r.angular_velocity);
        if (ellipses) {
            p.semi_minor.push_back(r.semi_minor > 0.0 ? r.semi_minor : r.radius);
            p.orientation.push_back(r.orientation);
        }
    }
    return p;
}

// Where a graded gas is placed: the periodic cell, the cylinder wall between region_min.z and
// region_max.z, or the region between the walls.
prep::PlacementRegion gas_region(const io::Scenario& s, const io::GasSample& g) {
    if (const auto box = periodic_box(s)) return prep::PeriodicRegion{*box};
    if (!s.cylinders.empty())
        return prep::CylinderRegion{s.cylinders.front().axis_point, s.cylinders.front().radius,
                                    g.region_min.z, g.region_max.z};
    return prep::BoxRegion{g.region_min, g.region_max};
}

// The grading's mean sphere volume and its random close packing, from 100,000 diameters of a
// stream of its own (so the count depends on the grading, the void ratio and the region,
// not on the seed).
struct GradingReference {
    double mean_volume = 0.0;
    double close_packing_fraction = 0.0;
};

GradingReference grading_reference(const prep::GradingSpec& grading) {
    prep::RandomStream reference(0);
    const std::vector<double> radii = prep::radii_of(prep::draw_diameters(grading, 100000, reference));
    double volume = 0.0;
    for (double r : radii) volume += 4.0 / 3.0 * M_PI * r * r * r;
    return {volume / static_cast<double>(radii.size()), prep::random_close_packing_fraction(radii)};
}

// Paper 000's initial void ratio as a scenario value: N = round(V / ((1 + e) <v>)) spheres of
// the grading's mean volume <v> in the region's volume V (the summary's sample gives the
// void ratio the drawn spheres really make). A void ratio below random close packing for the
// grading, e_RCP = 1 / phi_RCP - 1 (prep/random_close_packing.hpp), cannot be reached by a
// random packing and is refused.
std::size_t gas_count_for_void_ratio(const io::Scenario& s, const io::GasSample& g) {
    const GradingReference ref = grading_reference(*g.grading);
    const double e = *g.void_ratio, e_min = 1.0 / ref.close_packing_fraction - 1.0;
    if (e < e_min)
        throw InputError(fmt::format(
            "{}: sample.gas.void_ratio: expected a void ratio a random packing of this grading "
            "can reach, at least {:.3f} (random close packing at a solid fraction of {:.3f} for "
            "its size spread, Desmond & Weeks 2014; a container only loosens it), found {}",
            s.locations.where("sample.gas.void_ratio"), e_min, ref.close_packing_fraction, e));
    const double volume = prep::region_volume(gas_region(s, g));
    return std::max<std::size_t>(
        1, static_cast<std::size_t>(std::llround(volume / ((1.0 + e) * ref.mean_volume))));
}

// Diameters drawn from the grading, then placed (largest first) in the gas region; one
// stream (the seed) fixes both.
ParticleStore particles_from_graded_gas(const io::Scenario& s, const io::GasSample& g) {
    prep::RandomStream random(s.simulation.seed);
    prep::PlacementRequest q;
    q.radii = prep::radii_of(prep::draw_diameters(*g.grading, g.count, random));
    q.radius_factor = g.radius_factor;
    q.region = gas_region(s, g);
    prep::Placement placed;
    try {
        placed = prep::place_spheres(q, random);
    } catch (const InputError& e) {
        throw InputError(fmt::format("{}: sample.gas: {}", s.locations.where("sample.gas"), e.what()));
    }
    ParticleStore p;
    const double density = s.materials[g.material].density;
    for (const auto& sphere : placed.spheres)
        p.add_sphere(sphere.position, sphere.radius, density, g.material,
                     g.speed > 0.0 ? random.direction() * g.speed : Vec3{});
    return p;
}

// A gas is refused before it is built when its run would not fit in the machine's memory:
// about 650 bytes per particle measured for a gas, some 2 kB with the contacts and their
// history of a dense packing (neighbour lists, the tangential springs, the outputs' rows).
void refuse_if_beyond_memory(const io::Scenario& s, std::size_t count) {
    constexpr double bytes_per_particle = 2048.0;
    const double memory = static_cast<double>(sysconf(_SC_PHYS_PAGES)) *
                          static_cast<double>(sysconf(_SC_PAGE_SIZE));
    const double needed = bytes_per_particle * static_cast<double>(count);
    if (memory > 0.0 && needed > memory)
        throw InputError(fmt::format(
            "{}: sample.gas.count: expected a sample that fits in this machine's memory "
            "({:.3g} GB), found {} particles, about {:.3g} GB (2 kB per particle of a dense "
            "packing)",
            s.locations.where("sample.gas.count"), memory / 1e9, count, needed / 1e9));
}

// Ellipses (or discs) of one size in rows (prep/ellipse_rows.hpp) or, at random, by random
// sequential addition of their bounding circles; at orientations uniform in [0, pi).
ParticleStore particles_of_the_plane(const io::Scenario& s, const io::GasSample& g) {
    std::vector<prep::PlacedBody> bodies;
    try {
        if (g.speed > 0.0 || g.radius_factor != 1.0)
            throw InputError("ellipses and rows start at rest and at full size: expected no "
                             "speed or radius_factor with semi_axes or layout = \"rows\"");
        if (g.rows) {
            if (g.radius_min != g.radius_max)
                throw InputError("rows are of one size: expected radius or semi_axes, found "
                                 "radius_min and radius_max");
            prep::RowsRequest q;
            q.count = g.count;
            q.bounding_radius = g.radius_max;
            q.region_min = g.region_min;
            q.region_max = g.region_max;
            q.seed = s.simulation.seed;
            bodies = prep::place_in_rows(q);
        } else {
            prep::GasRequest q;
            q.count = g.count;
            q.radius_min = q.radius_max = g.radius_max;
            q.region_min = g.region_min;
            q.region_max = g.region_max;
            q.seed = s.simulation.seed;
            q.box = periodic_box(s);
            q.walls = s.walls;
            q.planar = true;
            prep::RandomStream turns(s.simulation.seed + 1);
            for (const auto& particle : prep::place_random_gas(q))
                bodies.push_back({particle.position, turns.uniform(0.0, std::numbers::pi)});
        }
    } catch (const InputError& e) {
        throw InputError(fmt::format("{}: sample.gas: {}", s.locations.where("sample.gas"), e.what()));
    }
    ParticleStore p;
    const double density = s.materials[g.material].density;
    for (const auto& body : bodies) {
        p.add_sphere(body.position, g.radius_max, density, g.material);
        if (g.semi_minor) {
            p.semi_minor.push_back(*g.semi_minor);
            p.orientation.push_back(body.orientation);
        }
    }
    return p;
}

ParticleStore particles_from_gas(const io::Scenario& s, const io::GasSample& given) {
    io::GasSample g = given;
    if (g.void_ratio) g.count = gas_count_for_void_ratio(s, g);
    refuse_if_beyond_memory(s, g.count);
    if (g.grading) return particles_from_graded_gas(s, g);
    if (g.rows || g.semi_minor) return particles_of_the_plane(s, g);
    prep::GasRequest q;
    q.count = g.count;
    q.radius_min = g.radius_min;
    q.radius_max = g.radius_max;
    q.region_min = g.region_min;
    q.region_max = g.region_max;
    q.speed = g.speed;
    q.seed = s.simulation.seed;
    q.box = periodic_box(s);
    q.walls = s.walls;
    q.planar = s.simulation.dimension == 2;
    std::vector<prep::GasParticle> gas;
    try {
        gas = prep::place_random_gas(q);
    } catch (const InputError& e) {
        throw InputError(fmt::format("{}: sample.gas: {}", s.locations.where("sample.gas"), e.what()));
    }
    ParticleStore p;
    const double density = s.materials[g.material].density;
    for (const auto& particle : gas)
        p.add_sphere(particle.position, particle.radius, density, g.material, particle.velocity);
    return p;
}

}  // namespace

ParticleStore build_particles(const io::Scenario& s) {
    if (const auto* csv = std::get_if<io::CsvSample>(&s.sample)) return particles_from_csv(s, *csv);
    if (const auto* state = std::get_if<io::StateSample>(&s.sample)) {
        std::ifstream in(state->path, std::ios::binary);
        return engine::Simulation::particles_of_state(in, state->path.string(), s.materials);
    }
    return particles_from_gas(s, std::get<io::GasSample>(s.sample));
}

TimeStepChoice choose_time_step(const io::Scenario& s, const ParticleStore& particles) {
    const auto estimate = engine::estimate_time_step(s.simulation.law, s.materials, particles);
    TimeStepChoice c;
    c.estimate = estimate.stable;
    c.basis = estimate.basis;
    c.safety = s.simulation.time_step_safety;
    // A subnormal stiffness or density gives an infinite or degenerate estimate: refused
    // here, not found as a blow-up (exit 3) once the run has started.
    if (!std::isnormal(c.estimate) || !std::isnormal(c.safety * c.estimate))
        throw InputError(fmt::format(
            "{}: materials: expected stiffnesses, moduli and densities that give a finite time "
            "step, found a stability estimate of {:.6g} s ({}); check the materials' values",
            s.locations.where("materials"), c.estimate, c.basis));
    if (!s.simulation.time_step) {
        c.value = c.safety * c.estimate;
        c.mode = "auto";
        return c;
    }
    c.value = *s.simulation.time_step;
    c.mode = "explicit";
    if (!std::isnormal(c.value))
        throw InputError(fmt::format("{}: simulation.time_step: expected a normal positive step, "
                                     "found {:.6g} s",
                                     s.locations.where("simulation.time_step"), c.value));
    if (c.value > c.estimate) {
        if (!s.simulation.force_time_step)
            throw InputError(fmt::format(
                "{}: simulation.time_step: expected at most the stability estimate {:.6g} s "
                "({}), found {:.6g} s; set force_time_step = true to run with it anyway",
                s.locations.where("simulation.time_step"), c.estimate, c.basis, c.value));
        c.mode = "forced";
    }
    return c;
}

nlohmann::ordered_json sample_report(const io::Scenario& s, const ParticleStore& particles) {
    auto sizes_json = [](const prep::CharacteristicDiameters& d) {
        return nlohmann::ordered_json{{"d10", d.d10}, {"d30", d.d30}, {"d50", d.d50},
                                      {"d60", d.d60}, {"Cu", d.coefficient_of_uniformity},
                                      {"Cc", d.coefficient_of_curvature}, {"d_min", d.d_min},
                                      {"d_max", d.d_max}, {"size_ratio", d.size_ratio}};
    };
    std::vector<double> diameters;
    for (double r : particles.radius) diameters.push_back(2.0 * r);
    nlohmann::ordered_json report = {{"particles", particles.size()},
                                     {"solid_volume", particles.solid_volume()}};
    if (diameters.empty()) return report;
    report["grading"] = sizes_json(prep::grading_statistics(diameters).sizes);
    if (const auto* gas = std::get_if<io::GasSample>(&s.sample); gas && gas->grading)
        report["grading_requested"] = sizes_json(prep::requested_diameters(*gas->grading));
    if (const auto* gas = std::get_if<io::GasSample>(&s.sample); gas && gas->void_ratio) {
        // The void ratio the drawn spheres make at full size in the region.
        double full_size = 0.0;
        for (double r : particles.radius) {
            const double R = r / gas->radius_factor;
            full_size += 4.0 / 3.0 * M_PI * R * R * R;
        }
        report["void_ratio_requested"] = *gas->void_ratio;
        report["void_ratio_of_count"] = prep::region_volume(gas_region(s, *gas)) / full_size - 1.0;
    }
    return report;
}

PreparedRun prepare_run(const io::Scenario& s) {
    ParticleStore particles = build_particles(s);
    particles.discs = s.simulation.dimension == 2;  // the masses the time step is chosen for
    PreparedRun run;
    run.sample = sample_report(s, particles);
    run.time_step = choose_time_step(s, particles);
    engine::SimulationSettings settings;
    settings.time_step = run.time_step.value;
    settings.skin = s.simulation.skin;
    settings.gravity = s.simulation.gravity;
    settings.damping = s.simulation.damping;
    settings.failure_overlap_ratio = s.simulation.failure_overlap_ratio;
    settings.tangential_form = s.simulation.tangential;
    settings.onset_forces = s.simulation.balanced_onsets;
    settings.dimension = s.simulation.dimension;
    try {
        run.simulation = std::make_unique<engine::Simulation>(std::move(particles), s.materials,
                                                              s.simulation.law, settings,
                                                              periodic_box(s), s.walls,
                                                              s.cylinders, s.meshes);
    } catch (const InputError& e) {
        // The engine checks what needs the assembled system (e.g. the periodic length
        // against the largest diameter plus the skin); say which file it is about.
        throw InputError(fmt::format("{}: {}", s.file.string(), e.what()));
    }
    if (const auto* state = std::get_if<io::StateSample>(&s.sample)) {
        // The saved state carries its time step: the run goes on with it, bit for bit.
        std::ifstream in(state->path, std::ios::binary);
        run.simulation->restore_state(in, state->path.string());
        // This scenario's damping and gravity from now on, not those the state was saved with
        // (the saved forces' body damping and weight are replaced, so none of the state's
        // damping is applied or booked).
        run.simulation->set_damping(s.simulation.damping);
        run.simulation->set_gravity(s.simulation.gravity);
        const double saved = run.simulation->settings().time_step;
        if (s.simulation.time_step && *s.simulation.time_step != saved)
            throw InputError(fmt::format(
                "{}: simulation.time_step: expected the step of the saved state {} ({:.9g} s) or "
                "\"auto\", found {:.9g} s",
                s.locations.where("simulation.time_step"), state->path_as_written, saved,
                *s.simulation.time_step));
        run.time_step.value = saved;
        run.time_step.mode = "from the saved state";
    }
    // Each stage's step count must be countable, refused before anything runs.
    for (std::size_t k = 0; k < s.stages.size(); ++k) {
        try {
            stage_steps(s.stages[k], run.time_step.value);
        } catch (const InputError& e) {
            throw InputError(
                fmt::format("{}: stages[{}].{}", s.locations.where(fmt::format("stages[{}].time", k)), k,
                            e.what()));
        }
    }
    try {
        check_growth_targets(s, *run.simulation);
    } catch (const InputError& e) {
        throw InputError(fmt::format("{}: {}", s.file.string(), e.what()));
    }
    return run;
}

}  // namespace grainlab::lab
