#include "grainlab/boundary/triangle_mesh.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <unordered_map>

#include "grainlab/core/errors.hpp"

namespace grainlab::boundary {
namespace {

using Feature = ClosestPoint::Feature;

bool finite(const Vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

Vec3 component_min(const Vec3& p, const Vec3& q) {
    return {std::min(p.x, q.x), std::min(p.y, q.y), std::min(p.z, q.z)};
}
Vec3 component_max(const Vec3& p, const Vec3& q) {
    return {std::max(p.x, q.x), std::max(p.y, q.y), std::max(p.z, q.z)};
}

const Vec3& corner(const Triangle& t, int i) { return i == 0 ? t.a : (i == 1 ? t.b : t.c); }

Vec3 unit_axis(int axis) {
    Vec3 e;
    e[axis] = 1.0;
    return e;
}

// Quantised position, the key of the vertex-welding hash.
struct CellKey {
    std::int64_t i, j, k;
    bool operator==(const CellKey&) const = default;
};
struct CellKeyHash {
    std::size_t operator()(const CellKey& key) const {
        // Large odd multipliers spread neighbouring cells over the table (as in Teschner et
        // al. 2003, "Optimized spatial hashing for collision detection of deformable objects");
        // unsigned, so that wrapping around is defined.
        const auto u = [](std::int64_t v) { return static_cast<std::uint64_t>(v); };
        return static_cast<std::size_t>(u(key.i) * 73856093u ^ u(key.j) * 19349663u ^
                                        u(key.k) * 83492791u);
    }
};

// Face before edge before vertex: of two closest points that agree to the coincidence
// tolerance,
// the one on the larger feature is the more accurate foot of the centre.
int feature_rank(Feature f) { return f == Feature::face ? 0 : (f == Feature::edge ? 1 : 2); }

bool finer(const ClosestPoint& p, double p_distance2, std::uint32_t p_facet, const ClosestPoint& q,
           double q_distance2, std::uint32_t q_facet) {
    if (p.feature != q.feature) return feature_rank(p.feature) < feature_rank(q.feature);
    if (p_distance2 != q_distance2) return p_distance2 < q_distance2;
    return p_facet < q_facet;
}

}  // namespace

double triangle_area(const Triangle& t) { return 0.5 * norm(cross(t.b - t.a, t.c - t.a)); }

bool is_degenerate(const Triangle& t) {
    const double longest2 = std::max({norm2(t.b - t.a), norm2(t.c - t.b), norm2(t.a - t.c)});
    // Written so that NaN counts as degenerate.
    return !(norm(cross(t.b - t.a, t.c - t.a)) > 1e-12 * longest2);
}

ClosestPoint closest_point_on_triangle(const Vec3& p, const Triangle& t) {
    // Ericson (2005), section 5.1.5, ClosestPtPointTriangle: test the Voronoi regions of the
    // vertices, then of the edges, else the point projects into the face. The barycentric
    // parameters come from the same dot products, so no region is missed or overlapped.
    const Vec3 ab = t.b - t.a, ac = t.c - t.a, ap = p - t.a;
    const double d1 = dot(ab, ap), d2 = dot(ac, ap);
    if (d1 <= 0.0 && d2 <= 0.0) return {t.a, Feature::vertex, 0};

    const Vec3 bp = p - t.b;
    const double d3 = dot(ab, bp), d4 = dot(ac, bp);
    if (d3 >= 0.0 && d4 <= d3) return {t.b, Feature::vertex, 1};

    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
        const double v = d1 / (d1 - d3);  // d1 - d3 = |ab|^2 > 0
        return {t.a + v * ab, Feature::edge, 0};
    }

    const Vec3 cp = p - t.c;
    const double d5 = dot(ab, cp), d6 = dot(ac, cp);
    if (d6 >= 0.0 && d5 <= d6) return {t.c, Feature::vertex, 2};

    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
        const double w = d2 / (d2 - d6);  // d2 - d6 = |ac|^2 > 0
        return {t.a + w * ac, Feature::edge, 2};
    }

    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
        const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return {t.b + w * (t.c - t.b), Feature::edge, 1};
    }

    const double denom = 1.0 / (va + vb + vc);
    return {t.a + ab * (vb * denom) + ac * (vc * denom), Feature::face, 0};
}

TriangleMesh::TriangleMesh(std::vector<Triangle> facets, double weld_tolerance_relative)
    : local_(std::move(facets)) {
    if (local_.empty()) throw InputError("triangle mesh: expected at least one facet, found none");
    if (local_.size() >= std::numeric_limits<std::uint32_t>::max())
        throw InputError(
            fmt::format("triangle mesh: {} facets exceed the 32-bit index range", local_.size()));
    if (!(weld_tolerance_relative >= 0.0 && weld_tolerance_relative < 1e-3))
        throw InputError(fmt::format(
            "triangle mesh: weld tolerance must be in [0, 1e-3) of the mesh size, found {}",
            weld_tolerance_relative));

    bounds_lo_ = Vec3(1, 1, 1) * std::numeric_limits<double>::infinity();
    bounds_hi_ = -bounds_lo_;
    normal_.reserve(local_.size());
    area_.reserve(local_.size());
    for (std::size_t k = 0; k < local_.size(); ++k) {
        const Triangle& t = local_[k];
        if (!finite(t.a) || !finite(t.b) || !finite(t.c))
            throw InputError(fmt::format("triangle mesh: facet {} has a non-finite coordinate", k));
        if (is_degenerate(t))
            throw InputError(fmt::format(
                "triangle mesh: facet {} is degenerate (zero area: its corners are collinear)", k));
        const Vec3 n = cross(t.b - t.a, t.c - t.a);
        const double twice_area = norm(n);
        normal_.push_back(n * (1.0 / twice_area));
        area_.push_back(0.5 * twice_area);
        total_area_ += 0.5 * twice_area;
        for (int i = 0; i < 3; ++i) {
            bounds_lo_ = component_min(bounds_lo_, corner(t, i));
            bounds_hi_ = component_max(bounds_hi_, corner(t, i));
        }
    }
    const double diagonal = norm(bounds_hi_ - bounds_lo_);
    weld_tolerance_ = weld_tolerance_relative * diagonal;
    // Closest points of one edge computed from two facets differ by round-off, relative to
    // the coordinates' magnitude; 1e-12 of it is far above that and far below any feature.
    const double magnitude =
        std::max({std::abs(bounds_lo_.x), std::abs(bounds_lo_.y), std::abs(bounds_lo_.z),
                  std::abs(bounds_hi_.x), std::abs(bounds_hi_.y), std::abs(bounds_hi_.z)});
    coincidence_tolerance_ = std::max(weld_tolerance_, 1e-12 * (diagonal + magnitude));
    weld_vertices(weld_tolerance_);
    build_grid();
}

void TriangleMesh::weld_vertices(double tolerance) {
    // Vertices are numbered in order of first appearance; a corner within tolerance of an
    // earlier vertex takes that vertex's number (the lowest, if several), so the result does
    // not depend on hash-table order. With cells no smaller than the tolerance, a match lies
    // in the 27 cells around the corner's cell (the floor keeps the cell index in range).
    const double cell = std::max(tolerance, 1e-12 * norm(bounds_hi_ - bounds_lo_));
    auto key_of = [&](const Vec3& p) {
        return CellKey{static_cast<std::int64_t>(std::floor((p.x - bounds_lo_.x) / cell)),
                       static_cast<std::int64_t>(std::floor((p.y - bounds_lo_.y) / cell)),
                       static_cast<std::int64_t>(std::floor((p.z - bounds_lo_.z) / cell))};
    };
    constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
    std::unordered_map<CellKey, std::vector<std::uint32_t>, CellKeyHash> cells;
    std::vector<Vec3> positions;
    corner_vertex_.assign(local_.size(), {0, 0, 0});
    for (std::size_t k = 0; k < local_.size(); ++k) {
        for (int i = 0; i < 3; ++i) {
            const Vec3& p = corner(local_[k], i);
            const CellKey home = key_of(p);
            std::uint32_t found = none;
            for (int di = -1; di <= 1; ++di)
                for (int dj = -1; dj <= 1; ++dj)
                    for (int dk = -1; dk <= 1; ++dk) {
                        auto it = cells.find({home.i + di, home.j + dj, home.k + dk});
                        if (it == cells.end()) continue;
                        for (std::uint32_t v : it->second)
                            if (v < found && norm(positions[v] - p) <= tolerance) found = v;
                    }
            if (found == none) {
                found = static_cast<std::uint32_t>(positions.size());
                positions.push_back(p);
                cells[home].push_back(found);
            }
            corner_vertex_[k][i] = found;
        }
    }
    // Vertex -> facets in compressed rows, facets ascending. A facet whose corners welded
    // together (an edge shorter than the tolerance) is listed once per distinct vertex.
    auto distinct = [](const std::array<std::uint32_t, 3>& vs, int i) {
        return i == 0 || (vs[i] != vs[0] && (i == 1 || vs[2] != vs[1]));
    };
    vertex_start_.assign(positions.size() + 1, 0);
    for (const auto& vs : corner_vertex_)
        for (int i = 0; i < 3; ++i)
            if (distinct(vs, i)) ++vertex_start_[vs[i] + 1];
    for (std::size_t v = 0; v < positions.size(); ++v) vertex_start_[v + 1] += vertex_start_[v];
    vertex_facets_.resize(vertex_start_.back());
    std::vector<std::uint32_t> fill(vertex_start_.begin(), vertex_start_.end() - 1);
    for (std::size_t k = 0; k < corner_vertex_.size(); ++k)
        for (int i = 0; i < 3; ++i)
            if (distinct(corner_vertex_[k], i))
                vertex_facets_[fill[corner_vertex_[k][i]]++] = static_cast<std::uint32_t>(k);
}

std::span<const std::uint32_t> TriangleMesh::facets_at_vertex(std::uint32_t v) const {
    return {vertex_facets_.data() + vertex_start_[v], vertex_start_[v + 1] - vertex_start_[v]};
}

std::vector<std::uint32_t> TriangleMesh::facets_on_edge(std::size_t k, int edge) const {
    const auto first = facets_at_vertex(corner_vertex_[k][edge]);
    const auto second = facets_at_vertex(corner_vertex_[k][(edge + 1) % 3]);
    std::vector<std::uint32_t> shared;
    std::set_intersection(first.begin(), first.end(), second.begin(), second.end(),
                          std::back_inserter(shared));
    return shared;
}

Triangle TriangleMesh::facet(std::size_t k) const {
    const Triangle& t = local_[k];
    return {t.a + offset_, t.b + offset_, t.c + offset_};
}

void TriangleMesh::build_grid() {
    // Cell side: the mean facet extent, grown until the grid has at most ~4 cells per facet,
    // so a facet overlaps few cells and a cell holds few facets on a fairly uniform mesh.
    double mean_extent = 0.0;
    for (const Triangle& t : local_) {
        const Vec3 extent = component_max(component_max(t.a, t.b), t.c) -
                            component_min(component_min(t.a, t.b), t.c);
        mean_extent += std::max({extent.x, extent.y, extent.z});
    }
    mean_extent /= static_cast<double>(local_.size());
    const Vec3 size = bounds_hi_ - bounds_lo_;
    const double max_cells = 4.0 * static_cast<double>(local_.size()) + 64.0;
    cell_size_ = std::max(mean_extent, 1e-9 * std::max({size.x, size.y, size.z}));
    for (;;) {
        double total = 1.0;
        for (int a = 0; a < 3; ++a) total *= std::max(1.0, std::ceil(size[a] / cell_size_));
        if (total <= max_cells) break;
        cell_size_ *= 1.25;
    }
    for (int a = 0; a < 3; ++a)
        cells_[a] = static_cast<int>(std::max(1.0, std::ceil(size[a] / cell_size_)));
    grid_origin_ = bounds_lo_;

    const std::size_t cell_count = static_cast<std::size_t>(cells_[0]) *
                                   static_cast<std::size_t>(cells_[1]) *
                                   static_cast<std::size_t>(cells_[2]);
    auto for_each_cell = [&](const Triangle& t, auto&& visit) {
        const auto lo = cell_of(component_min(component_min(t.a, t.b), t.c));
        const auto hi = cell_of(component_max(component_max(t.a, t.b), t.c));
        for (int k = lo[2]; k <= hi[2]; ++k)
            for (int j = lo[1]; j <= hi[1]; ++j)
                for (int i = lo[0]; i <= hi[0]; ++i)
                    visit((static_cast<std::size_t>(k) * cells_[1] + j) * cells_[0] + i);
    };
    cell_start_.assign(cell_count + 1, 0);
    for (const Triangle& t : local_) for_each_cell(t, [&](std::size_t c) { ++cell_start_[c + 1]; });
    for (std::size_t c = 0; c < cell_count; ++c) cell_start_[c + 1] += cell_start_[c];
    cell_facets_.resize(cell_start_.back());
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t k = 0; k < local_.size(); ++k)
        for_each_cell(local_[k], [&](std::size_t c) {
            cell_facets_[fill[c]++] = static_cast<std::uint32_t>(k);
        });
}

std::array<int, 3> TriangleMesh::cell_of(const Vec3& p) const {
    std::array<int, 3> cell{};
    for (int a = 0; a < 3; ++a) {
        // Clamp in floating point first, so a far-away point cannot overflow the int cast.
        const double s = std::floor((p[a] - grid_origin_[a]) / cell_size_);
        cell[a] = static_cast<int>(std::clamp(s, 0.0, static_cast<double>(cells_[a] - 1)));
    }
    return cell;
}

void TriangleMesh::candidate_facets(Vec3 center, double reach,
                                    std::vector<std::uint32_t>& out) const {
    out.clear();
    const Vec3 c = center - offset_;
    const Vec3 r(reach, reach, reach);
    const Vec3 lo = c - r, hi = c + r;
    for (int a = 0; a < 3; ++a)
        if (!(lo[a] <= bounds_hi_[a] && hi[a] >= bounds_lo_[a])) return;  // also rejects NaN
    const auto cell_lo = cell_of(lo), cell_hi = cell_of(hi);
    for (int k = cell_lo[2]; k <= cell_hi[2]; ++k)
        for (int j = cell_lo[1]; j <= cell_hi[1]; ++j)
            for (int i = cell_lo[0]; i <= cell_hi[0]; ++i) {
                const std::size_t cell =
                    (static_cast<std::size_t>(k) * cells_[1] + j) * cells_[0] + i;
                out.insert(out.end(), cell_facets_.begin() + cell_start_[cell],
                           cell_facets_.begin() + cell_start_[cell + 1]);
            }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    const double reach2 = reach * reach;
    std::erase_if(out,
                  [&](std::uint32_t k) { return norm2(closest_local(c, k).point - c) > reach2; });
}

void TriangleMesh::resolve_contacts(Vec3 center, double radius,
                                    std::span<const std::uint32_t> facets,
                                    std::vector<MeshContact>& out) const {
    out.clear();
    const Vec3 c = center - offset_;
    const double radius2 = radius * radius;
    for (const std::uint32_t k : facets) {
        const ClosestPoint own = closest_local(c, k);
        if (!(norm2(own.point - c) < radius2)) continue;
        // The contact is owned by the lowest facet sharing P. Its geometry comes from the
        // sharer whose closest point lies on the largest feature (face, then edge, then
        // vertex), then the nearest: the sharers agree only to the coincidence tolerance, and
        // a face point is the exact foot where an edge point beside it is off by up to that
        // tolerance, while their distances differ by its square, below round-off.
        std::uint32_t owner = k, nearest = k;
        ClosestPoint geometry = own;
        if (own.feature != Feature::face) {
            // Every facet containing P shares the feature's vertices, so the vertex fans of
            // the feature hold them all (for an edge, the fans of both ends, which also
            // catches a neighbour that classified a point next to the vertex as a vertex).
            const int ends = own.feature == Feature::edge ? 2 : 1;
            bool minimum = true;
            for (int e = 0; e < ends && minimum; ++e) {
                const std::uint32_t v = corner_vertex_[k][(own.index + e) % 3];
                for (const std::uint32_t j : facets_at_vertex(v)) {
                    if (j == k) continue;
                    if (norm(closest_local(own.point, j).point - own.point) >
                        coincidence_tolerance_)
                        continue;  // P is not on facet j
                    const ClosestPoint other = closest_local(c, j);
                    if (norm(other.point - own.point) > coincidence_tolerance_) {
                        minimum = false;  // facet j holds P and a closer point: no minimum
                        break;
                    }
                    owner = std::min(owner, j);
                    if (finer(other, norm2(other.point - c), j, geometry, norm2(geometry.point - c),
                              nearest)) {
                        nearest = j;
                        geometry = other;
                    }
                }
            }
            if (!minimum) continue;
        }
        MeshContact contact;
        contact.facet = owner;
        contact.point = geometry.point;  // mesh frame until the end
        contact.feature = geometry.feature;
        if (geometry.feature == ClosestPoint::Feature::edge) {
            const Triangle& t = local_[nearest];
            const Vec3 edge = geometry.index == 0   ? t.b - t.a
                              : geometry.index == 1 ? t.c - t.b
                                                    : t.a - t.c;
            contact.edge_direction = edge * (1.0 / norm(edge));
        }
        const double distance = norm(geometry.point - c);
        contact.overlap = radius - distance;
        // A centre exactly on the facet has no centre-to-point direction; the wall then
        // pushes along its normal (particles belong on the side the normal points to).
        contact.normal =
            distance > 0.0 ? (geometry.point - c) * (1.0 / distance) : -normal_[nearest];
        out.push_back(contact);
    }
    // One contact per owner and per point: order by facet, then the finest geometry first,
    // then by position, so the survivor below never depends on the order of `facets`.
    std::sort(out.begin(), out.end(), [](const MeshContact& p, const MeshContact& q) {
        if (p.facet != q.facet) return p.facet < q.facet;
        if (p.feature != q.feature) return feature_rank(p.feature) < feature_rank(q.feature);
        if (p.overlap != q.overlap) return p.overlap > q.overlap;
        if (p.point.x != q.point.x) return p.point.x < q.point.x;
        if (p.point.y != q.point.y) return p.point.y < q.point.y;
        return p.point.z < q.point.z;
    });
    // Contacts at the same point, to the coincidence tolerance (the same owner reached from
    // different sharers, duplicated facets, non-conforming meshes), are one contact: it
    // keeps the lowest facet and the finest geometry. A sphere has few contacts; O(n^2).
    std::size_t kept = 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
        std::size_t same = kept;
        for (std::size_t j = 0; j < kept && same == kept; ++j)
            if (out[i].facet == out[j].facet ||
                norm(out[i].point - out[j].point) <= coincidence_tolerance_)
                same = j;
        if (same == kept) {
            out[kept++] = out[i];
        } else if (feature_rank(out[i].feature) < feature_rank(out[same].feature) ||
                   (out[i].feature == out[same].feature && out[i].overlap > out[same].overlap)) {
            const std::uint32_t facet = out[same].facet;
            out[same] = out[i];
            out[same].facet = facet;
        }
    }
    out.resize(kept);
    for (MeshContact& contact : out) contact.point += offset_;
}

std::vector<Triangle> TriangleMesh::rectangle(Vec3 corner, Vec3 edge_u, Vec3 edge_v) {
    const Vec3 far = corner + edge_u + edge_v;
    return {{corner, corner + edge_u, far}, {corner, far, corner + edge_v}};
}

std::vector<Triangle> TriangleMesh::box_face(Vec3 lo, Vec3 hi, int axis, Side side) {
    if (axis < 0 || axis > 2)
        throw InputError(fmt::format("box face: axis must be 0, 1 or 2 (x, y, z), found {}", axis));
    const int u_axis = (axis + 1) % 3, v_axis = (axis + 2) % 3;
    if (!(lo[u_axis] < hi[u_axis] && lo[v_axis] < hi[v_axis] && lo[axis] <= hi[axis]))
        throw InputError(fmt::format(
            "box face: expected lo < hi in every axis, found lo = ({}, {}, {}), hi = ({}, {}, {})",
            lo.x, lo.y, lo.z, hi.x, hi.y, hi.z));
    const Vec3 u = unit_axis(u_axis) * (hi[u_axis] - lo[u_axis]);
    const Vec3 v = unit_axis(v_axis) * (hi[v_axis] - lo[v_axis]);
    // e_u x e_v = e_axis (cyclic order): the low face uses (u, v) and points +axis, the high
    // face uses (v, u) and points -axis; both into the box.
    if (side == Side::low) return rectangle(lo, u, v);
    Vec3 corner = lo;
    corner[axis] = hi[axis];
    return rectangle(corner, v, u);
}

std::vector<Triangle> TriangleMesh::box_faces(Vec3 lo, Vec3 hi) {
    std::vector<Triangle> all;
    for (int axis = 0; axis < 3; ++axis)
        for (Side side : {Side::low, Side::high}) {
            const auto face = box_face(lo, hi, axis, side);
            all.insert(all.end(), face.begin(), face.end());
        }
    return all;
}

}  // namespace grainlab::boundary
