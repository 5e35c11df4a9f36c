#include "grainlab/engine/contact_onset.hpp"

#include <algorithm>
#include <cmath>

#include "grainlab/contact/ellipse_geometry.hpp"

namespace grainlab::engine {
namespace {

double increment(const std::vector<double>* dr, std::uint32_t i) {
    return dr && !dr->empty() ? (*dr)[i] : 0.0;
}

boundary::WallContactPoint wall_point(const ContactOnset& c) {
    boundary::WallContactPoint point;
    point.normal = c.normal;
    point.curvature = c.curvature;
    point.curvature_axis = c.curvature_axis;
    return point;
}

// An ellipse's pose moved at velocity v and spin w over dt (dt < 0: back).
contact::Ellipse ellipse_moved(const ParticleStore& p, std::uint32_t i, const Vec3& centre,
                               const Vec3& v, const Vec3& w, double dt) {
    return {centre + v * dt, p.radius[i], p.semi_minor[i], p.orientation[i] + w.z * dt};
}

// The signed overlap of an ellipse's contact with the ellipse at `ei` and, for a pair, the
// other at `ej`; a wall's feature held where it is (the ellipse moved relative to it).
double ellipse_overlap(const ContactOnset& c, const contact::Ellipse& ei,
                       const contact::Ellipse* ej) {
    const EllipseOnset& e = c.ellipse;
    switch (e.kind) {
        case EllipseOnset::Kind::pair:
            return contact::ellipse_overlap_near(ei, *ej, e.normal_angle);
        case EllipseOnset::Kind::face:  // h(n) - n . (P - c), P on the line
            return contact::support_distance(ei, c.normal) - dot(c.normal, e.feature - ei.center);
        case EllipseOnset::Kind::point:
            return contact::ellipse_point_overlap_near(ei, e.feature, e.normal_angle) +
                   e.feature_radius;
        case EllipseOnset::Kind::none: break;
    }
    return c.overlap;
}

// The overlap after the coming drift, when the contact's normal force is `f` instead of the
// law's: every other force on the bodies as summed in `p`, the body damping of the changed
// sums, the radii grown by their next increments. A pair's overlap follows from its branch,
// a wall contact's from the normal motion relative to the surface (exact for a plane).
class ComingOverlap {
public:
    ComingOverlap(const ContactOnset& c, const OnsetMotion& m, const ParticleStore& p)
        : c_(c), m_(m), p_(p) {
        growth_ = increment(m.next_increment, c.i) +
                  (c.j == ContactOnset::wall ? 0.0 : increment(m.next_increment, c.j));
    }

    double operator()(double f) const {
        const Vec3 change = c_.normal * (f - c_.elastic_force);  // on j; i gets the opposite
        const Vec3 vi = velocity_after(c_.i, p_.force[c_.i] - change);
        if (c_.ellipse.kind != EllipseOnset::Kind::none) {  // at the contact point: it turns them
            const double dt = m_.time_step;
            const Vec3 wi = spin_after(c_.i, p_.torque[c_.i] - cross(c_.ellipse.lever_i, change));
            const Vec3& xi = p_.position[c_.i];
            if (c_.j == ContactOnset::wall)
                return ellipse_overlap(
                    c_, ellipse_moved(p_, c_.i, xi, vi - c_.other_velocity, wi, dt), nullptr);
            const Vec3 vj = velocity_after(c_.j, p_.force[c_.j] + change);
            const Vec3 wj = spin_after(c_.j, p_.torque[c_.j] + cross(c_.ellipse.lever_j, change));
            const contact::Ellipse ej =
                ellipse_moved(p_, c_.j, xi + c_.branch, vj + c_.other_velocity, wj, dt);
            return ellipse_overlap(c_, ellipse_moved(p_, c_.i, xi, vi, wi, dt), &ej);
        }
        if (c_.j == ContactOnset::wall)
            return c_.overlap + wall_overlap_change(wall_point(c_), (vi - c_.other_velocity) *
                                                                       m_.time_step) +
                   growth_;
        const Vec3 vj = velocity_after(c_.j, p_.force[c_.j] + change);
        const Vec3 branch = c_.branch + (vj - vi + c_.other_velocity) * m_.time_step;
        return p_.radius[c_.i] + p_.radius[c_.j] + growth_ - norm(branch);
    }

private:
    Vec3 velocity_after(std::uint32_t i, const Vec3& force) const {
        Vec3 total = force;
        if (m_.damping.local_coefficient > 0.0)
            total += local_damping_force(force, p_.velocity[i], m_.damping.local_coefficient);
        const double mass = p_.mass(i);
        if (m_.damping.viscous_rate > 0.0)
            total += p_.velocity[i] * (-m_.damping.viscous_rate * mass);
        return p_.velocity[i] + total * (m_.time_step / mass);
    }

    Vec3 spin_after(std::uint32_t i, const Vec3& torque) const {
        Vec3 total = torque;
        if (m_.damping.local_coefficient > 0.0)
            total += local_damping_force(torque, p_.angular_velocity[i],
                                         m_.damping.local_coefficient);
        const double inertia = p_.inertia(i);
        if (m_.damping.viscous_rate > 0.0)
            total += p_.angular_velocity[i] * (-m_.damping.viscous_rate * inertia);
        return p_.angular_velocity[i] + total * (m_.time_step / inertia);
    }

    const ContactOnset& c_;
    const OnsetMotion& m_;
    const ParticleStore& p_;
    double growth_ = 0.0;
};

// The overlap at the last step: the drift that just ended taken back.
double last_overlap(const ContactOnset& c, const OnsetMotion& m, const ParticleStore& p) {
    if (c.ellipse.kind != EllipseOnset::Kind::none) {
        const double back = -m.time_step;
        const Vec3& xi = p.position[c.i];
        const Vec3& wi = p.angular_velocity[c.i];
        if (c.j == ContactOnset::wall)
            return ellipse_overlap(
                c, ellipse_moved(p, c.i, xi, p.velocity[c.i] - c.other_velocity, wi, back),
                nullptr);
        const contact::Ellipse ej =
            ellipse_moved(p, c.j, xi + c.branch, p.velocity[c.j] + c.other_velocity,
                          p.angular_velocity[c.j], back);
        return ellipse_overlap(c, ellipse_moved(p, c.i, xi, p.velocity[c.i], wi, back), &ej);
    }
    if (c.j == ContactOnset::wall)
        return c.overlap +
               wall_overlap_change(wall_point(c), (c.other_velocity - p.velocity[c.i]) *
                                                      m.time_step) -
               increment(m.last_increment, c.i);
    const double reach = p.radius[c.i] + p.radius[c.j] - increment(m.last_increment, c.i) -
                         increment(m.last_increment, c.j);
    const Vec3 gap = p.velocity[c.i] - p.velocity[c.j] - c.other_velocity;
    return reach - norm(c.branch + gap * m.time_step);
}

// Root of g by the secant method from f0 and f1; NaN where it does not converge.
template <class G>
double secant_root(G&& g, double f0, double f1, double scale) {
    double g0 = g(f0), g1 = g(f1);
    for (int k = 0; k < 40; ++k) {
        if (g1 == g0) return g1 == 0.0 ? f1 : NAN;
        const double f2 = f1 - g1 * (f1 - f0) / (g1 - g0);
        if (!std::isfinite(f2)) return NAN;
        if (std::abs(f2 - f1) <= 1e-14 * scale) return f2;
        f0 = f1;
        g0 = g1;
        f1 = f2;
        g1 = g(f1);
    }
    return NAN;
}

}  // namespace

double wall_overlap_change(const boundary::WallContactPoint& point, const Vec3& dx) {
    const Vec3& n = point.normal;
    const Vec3& axis = point.curvature_axis;
    const Vec3 across = dx - n * dot(n, dx) - axis * dot(axis, dx);
    return dot(n, dx) - 0.5 * point.curvature * norm2(across);
}

bool wall_onset_candidate(const boundary::WallContactPoint& point, const Vec3& velocity,
                          std::uint32_t i, const OnsetMotion& m) {
    const Vec3 dx = (velocity - point.surface_velocity) * m.time_step;
    const double before =
        point.overlap + wall_overlap_change(point, -dx) - increment(m.last_increment, i);
    const double change = wall_overlap_change(point, dx) + increment(m.next_increment, i);
    return before <= 0.0 || point.overlap + 2.0 * change < 0.0;
}

void solve_onset_forces(std::vector<ContactOnset>& onsets, double overlap_exponent,
                        const OnsetMotion& motion, const ParticleStore& p) {
    const double q = overlap_exponent;
    for (ContactOnset& c : onsets) {
        c.change = 0.0;
        if (!(c.elastic_force > 0.0) || !(c.overlap > 0.0)) continue;
        // The law through this contact's present point: F = coefficient a^q, E = F a / (q + 1).
        const double coefficient = c.elastic_force / std::pow(c.overlap, q);
        // Open (a <= 0) the law has no force: a secant iterate may try an opening overlap.
        const auto law_force = [&](double a) {
            return coefficient * std::pow(std::max(a, 0.0), q);
        };
        const auto energy = [&](double a) { return law_force(a) * a / (q + 1.0); };
        const ComingOverlap coming(c, motion, p);
        const double before = last_overlap(c, motion, p);
        double f = NAN;
        if (c.starts || before <= 0.0) {
            if (before > 0.0) continue;  // touching already: a history lost, not a start
            const auto g = [&](double force) {
                const double after = coming(force);
                return 0.5 * force * (after - before) - energy(after) +
                       0.5 * law_force(after) * (after - c.overlap);
            };
            f = secant_root(g, c.elastic_force, 0.75 * c.elastic_force, c.elastic_force);
            if (!(f >= 0.0) || !(coming(f) > 0.0)) continue;
        } else {
            if (!(before > 0.0) || !(coming(c.elastic_force) < 0.0)) continue;
            const double stored = energy(before) + 0.5 * law_force(before) * (c.overlap - before);
            const auto g = [&](double force) {
                return 0.5 * force * (coming(force) - before) + stored;
            };
            f = secant_root(g, c.elastic_force, 0.5 * c.elastic_force, c.elastic_force);
            if (!(f >= 0.0) || !(coming(f) < 0.0)) continue;
        }
        c.change = f - c.elastic_force;
    }
}

void apply_onset_forces(const std::vector<ContactOnset>& onsets, ParticleStore& p,
                        std::vector<double>* growth_force, ContactTally& tally, bool stress) {
    for (const ContactOnset& c : onsets) {
        if (c.change == 0.0) continue;
        const Vec3 on_j = c.normal * c.change;
        p.force[c.i] -= on_j;
        const bool wall = c.j == ContactOnset::wall;
        const bool ellipse = c.ellipse.kind != EllipseOnset::Kind::none;
        if (ellipse) {  // at the contact point
            p.torque[c.i] -= cross(c.ellipse.lever_i, on_j);
            if (!wall) p.torque[c.j] += cross(c.ellipse.lever_j, on_j);
        }
        if (wall) {
            *c.wall_force += {-on_j, -dot(on_j, c.radial)};
        } else {
            p.force[c.j] += on_j;
            tally.normal_force_sum += c.change;  // observed steps' mean pair normal force
        }
        if (growth_force && !growth_force->empty()) {
            (*growth_force)[c.i] += c.change;
            if (!wall) (*growth_force)[c.j] += c.change;
        }
        // Love's sum: a wall contact's branch runs from the centre to the contact point.
        const Vec3 branch = !wall     ? c.branch
                            : ellipse ? c.ellipse.lever_i
                                      : c.normal * (p.radius[c.i] - 0.5 * c.overlap);
        if (stress)
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b) tally.stress_sum[3 * a + b] += on_j[a] * branch[b];
    }
}

}  // namespace grainlab::engine
