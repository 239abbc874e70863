#include "decimate/volume_removal.hpp"

#include "decimate/volume_flips.hpp"
#include "mesh/tet_quality.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace decimo {

bool VolumeRemover::face_exists(const TetMesh& m, int a, int b, int c) {
    return any_tet_around(m, a, marks_, stamp_, around_, [b, c](const std::array<int, 4>& t) {
        bool hb = false, hc = false;
        for (int x : t)
            hb |= x == b, hc |= x == c;
        return hb && hc;
    });
}

Reason VolumeRemover::check(const TetMesh& m) {
    auto P = [&](int i) -> const Vec3d& { return m.points[star_.link[i]]; };
    double old_volume = 0, new_volume = 0;
    for (int t : star_.tets) {
        const auto& v = m.tets[t];
        old_volume += tet_volume(m.points[v[0]], m.points[v[1]], m.points[v[2]], m.points[v[3]]);
    }
    for (const auto& t : chosen_) {
        if (orient3d(P(t[0]), P(t[1]), P(t[2]), P(t[3])) <= 0) return Reason::Flipped;
        new_volume += tet_volume(P(t[0]), P(t[1]), P(t[2]), P(t[3]));
    }
    // Every loop face covered once, every inner face matched and every tet positive: the
    // new tets tile the star exactly. The floating-point volume is a sanity check of that.
    if (std::fabs(new_volume - old_volume) > 1e-9 * std::fabs(old_volume))
        return Reason::MeasureChanged;
    // Edges as bit rows over the link's local ids: the new tets' edges, and the link edges
    // (edges of link faces). Every test below is then a bit test; sorted keys and binary
    // searches were a third of a removal.
    const size_t n = star_.link.size(), words = (n + 63) / 64;
    new_edges_.assign(n * words, 0);
    link_edge_bits_.assign(n * words, 0);
    auto set = [&](std::vector<uint64_t>& rows, int a, int b) {
        rows[a * words + b / 64] |= uint64_t(1) << (b % 64);
        rows[b * words + a / 64] |= uint64_t(1) << (a % 64);
    };
    auto is_link_edge = [&](int a, int b) {
        return (link_edge_bits_[a * words + b / 64] >> (b % 64)) & 1;
    };
    for (const auto& t : chosen_)
        for (int i = 0; i < 4; ++i)
            for (int j = i + 1; j < 4; ++j)
                set(new_edges_, t[i], t[j]);
    for (const auto& f : star_.link_faces)
        for (int e = 0; e < 3; ++e)
            set(link_edge_bits_, f[e], f[(e + 1) % 3]);
    // Euler-Schlaefli: a tetrahedralized ball has V - E + F - T = 1 [6, Topology Consistency].
    // With every loop face used once and every inner face twice, F = (4T + L) / 2; V and E
    // are counted.
    {
        long long V = 0, E2 = 0;
        for (size_t a = 0; a < n; ++a) {
            long long degree = 0;
            for (size_t w = 0; w < words; ++w)
                degree += std::popcount(new_edges_[a * words + w]);
            V += degree > 0;
            E2 += degree;
        }
        const long long T = static_cast<long long>(chosen_.size());
        const long long F = (4 * T + static_cast<long long>(star_.link_faces.size())) / 2;
        if (V - E2 / 2 + F - T != 1) return Reason::CountMismatch;
    }
    // A new edge ab (one not on the link) must not exist outside the star. Each is tested
    // from its smaller end a, whose mesh neighbours are gathered once, by one walk round a.
    if (neighbour_marks_.size() < m.points.size()) neighbour_marks_.resize(m.points.size(), 0);
    auto above = [&](size_t a, size_t w) { // row a's new edges to b > a in word w
        const uint64_t keep = w * 64 > a         ? ~uint64_t(0)
                              : w * 64 + 63 <= a ? 0
                                                 : ~((uint64_t(2) << (a % 64)) - 1);
        return new_edges_[a * words + w] & ~link_edge_bits_[a * words + w] & keep;
    };
    for (size_t a = 0; a < n; ++a) {
        bool any = false;
        for (size_t w = 0; w < words; ++w)
            any |= above(a, w) != 0;
        if (!any) continue;
        ++neighbour_stamp_;
        any_tet_around(m, star_.link[a], marks_, stamp_, around_, [&](const std::array<int, 4>& t) {
            for (int x : t)
                neighbour_marks_[x] = neighbour_stamp_;
            return false;
        });
        for (size_t w = 0; w < words; ++w)
            for (uint64_t bits = above(a, w); bits; bits &= bits - 1) {
                const size_t b = w * 64 + std::countr_zero(bits);
                if (neighbour_marks_[star_.link[b]] == neighbour_stamp_) return Reason::EdgeExists;
            }
    }
    // A new face whose three edges are all link edges, and which is not a link face, must
    // not exist outside the star either (a 3-cycle of the link that bounds no link face).
    bool sorted = false;
    for (const auto& t : chosen_) {
        for (int f = 0; f < 4; ++f) {
            int fv[3], k = 0;
            for (int i = 0; i < 4; ++i)
                if (i != f) fv[k++] = t[i];
            if (!is_link_edge(fv[0], fv[1]) || !is_link_edge(fv[1], fv[2]) ||
                !is_link_edge(fv[0], fv[2]))
                continue;
            if (!sorted) {
                sorted_loop_keys_ = loop_keys_;
                std::sort(sorted_loop_keys_.begin(), sorted_loop_keys_.end());
                sorted = true;
            }
            if (std::binary_search(sorted_loop_keys_.begin(), sorted_loop_keys_.end(),
                                   face_key(fv, 3)))
                continue;
            if (face_exists(m, star_.link[fv[0]], star_.link[fv[1]], star_.link[fv[2]]))
                return Reason::EdgeExists;
        }
    }
    return Reason::None;
}

// Each face of the new tets, oriented outward, must meet either the opposite face of
// another new tet or a link face (which faces away from v, outward too) once. Then the
// fill's boundary is the link, and with every tet positive it tiles the star exactly (the
// number of tets over a point is the link's winding number round it).
bool VolumeRemover::faces_pair_up() {
    auto& chain = face_chain_;
    chain.clear();
    // An oriented triangle as its key and the parity of the permutation that sorts it.
    auto add = [&](int a, int b, int c, bool flip) {
        bool odd = flip;
        if (a > b) std::swap(a, b), odd = !odd;
        if (b > c) std::swap(b, c), odd = !odd;
        if (a > b) std::swap(a, b), odd = !odd;
        const int v[3] = {a, b, c};
        chain.push_back(face_key(v, 3) << 1 | static_cast<uint64_t>(odd));
    };
    for (const auto& t : chosen_)
        for (const auto& f : kTetFace)
            add(t[f[0]], t[f[1]], t[f[2]], false);
    for (const auto& f : star_.link_faces)
        add(f[0], f[1], f[2], true); // taken reversed: it pairs with the same face
    std::sort(chain.begin(), chain.end());
    if (chain.size() % 2) return false;
    for (size_t i = 0; i < chain.size(); i += 2)
        if (chain[i] + 1 != chain[i + 1] || (chain[i] & 1) ||
            (i + 2 < chain.size() && chain[i + 2] >> 1 == chain[i] >> 1))
            return false;
    return true;
}

Reason VolumeRemover::criteria(const TetMesh& m) {
    const VolumeRemovalOptions& opt = opt_;
    auto P = [&](int i) -> const Vec3d& { return m.points[star_.link[i]]; };
    if (opt.quality) {
        if (star_min_dihedral_ < 0) {
            star_min_dihedral_ = 180, star_min_radius_ratio_ = 1;
            for (int t : star_.tets) {
                const auto& q = m.tets[t];
                const Vec3d &a = m.points[q[0]], &b = m.points[q[1]], &c = m.points[q[2]],
                            &d = m.points[q[3]];
                star_min_dihedral_ =
                    std::min(star_min_dihedral_, dihedral_range(a, b, c, d).min_deg);
                star_min_radius_ratio_ = std::min(star_min_radius_ratio_, radius_ratio(a, b, c, d));
            }
        }
        const double dihedral = std::isnan(opt.min_dihedral)
                                    ? star_min_dihedral_
                                    : std::min(opt.min_dihedral, star_min_dihedral_);
        const double ratio = std::min(opt.min_radius_ratio, star_min_radius_ratio_);
        for (const auto& t : chosen_) {
            if (dihedral_range(P(t[0]), P(t[1]), P(t[2]), P(t[3])).min_deg < dihedral)
                return Reason::Quality;
            if (ratio > 0 && radius_ratio(P(t[0]), P(t[1]), P(t[2]), P(t[3])) < ratio)
                return Reason::Quality;
        }
    }
    if (opt.scalar) {
        global_fill_.clear();
        for (const auto& t : chosen_)
            global_fill_.push_back(
                {star_.link[t[0]], star_.link[t[1]], star_.link[t[2]], star_.link[t[3]]});
        if (!opt.scalar->accepts(m, star_.v, star_.tets, global_fill_, opt.scalar_tolerance))
            return Reason::Criterion;
    }
    return Reason::None;
}

bool VolumeRemover::try_collapse(const TetMesh& m) {
    // Half-edge collapse v -> u: every star tet not containing u, with v replaced by u.
    const int k = static_cast<int>(star_.link.size());
    double best = 0;
    auto& candidate = collapse_candidate_;
    auto& best_tets = collapse_best_;
    best_tets.clear();
    for (int u = 0; u < k; ++u) {
        candidate.clear();
        double worst = 1;
        bool ok = true;
        for (const auto& f : star_.link_faces) {
            if (f[0] == u || f[1] == u || f[2] == u) continue;
            // f faces away from v, so (f reversed, u) is positive when u is on v's side.
            std::array<int, 4> t = {f[0], f[2], f[1], u};
            const Vec3d &a = m.points[star_.link[t[0]]], &b = m.points[star_.link[t[1]]],
                        &c = m.points[star_.link[t[2]]], &d = m.points[star_.link[t[3]]];
            if (orient3d(a, b, c, d) <= 0) {
                ok = false;
                break;
            }
            worst = std::min(worst, tet_shape_quality(a, b, c, d));
            candidate.push_back(t);
        }
        if (!ok || candidate.empty() || worst <= best) continue;
        chosen_ = candidate;
        if (!acceptable(m)) continue;
        best = worst;
        best_tets = candidate;
    }
    chosen_ = best_tets;
    return !chosen_.empty();
}

bool VolumeRemover::try_flips(const TetMesh& m) {
    const int k = static_cast<int>(star_.link.size());
    flip_points_ = link_pts_;
    flip_points_.push_back(m.points[star_.v]);
    flip_star_.clear();
    for (const auto& f : star_.link_faces)
        flip_star_.push_back({f[0], f[2], f[1], k}); // link faces face away from v
    return remove_by_flips(
        flip_points_, flip_star_, chosen_, flip_scratch_, [this, &m](const TetList& fill) {
            // Captures two pointers: std::function keeps them without allocating.
            return (opt_.allow_element_increase || fill.size() <= star_.tets.size()) &&
                   acceptable(m);
        });
}

Reason VolumeRemover::plan(const TetMesh& m, int v, const VolumeRemovalOptions& opt,
                           StepRecord* record) {
    path_ = RemovalPath::None;
    opt_ = opt;
    star_min_dihedral_ = star_min_radius_ratio_ = -1;
    chosen_.clear();
    local_.clear();
    classification_.clear();
    auto finish = [&](Reason r) {
        if (record) {
            fill_record(m, *record);
            record->candidate = v;
            record->candidate_position = m.points[v];
            record->outcome = r == Reason::None ? Outcome::Removed : Outcome::Rejected;
            record->reason = r;
        }
        return r;
    };
    if (record) record->clear();
    star_.link.clear();
    if (m.vertex_tet[v] < 0 || m.frozen[v]) return finish(Reason::Frozen);
    if (m.boundary[v]) return finish(Reason::Boundary);
    if (!gather_tet_star(m, v, star_, marks_, stamp_)) return finish(Reason::NonManifold);
    const int k = static_cast<int>(star_.link.size());
    link_pts_.resize(k);
    ids_.resize(k);
    order_.resize(k);
    for (int i = 0; i < k; ++i) {
        link_pts_[i] = m.points[star_.link[i]];
        ids_[i] = star_.link[i];
        order_[i] = i;
    }
    loop_keys_.clear();
    for (const auto& f : star_.link_faces)
        loop_keys_.push_back(face_key(f.data(), 3));

    Reason reason = Reason::Classification;
    bool seeded = false;
    if (dt_.build(link_pts_, ids_, order_)) {
        dt_.finite_tets(local_);
        flat_.clear();
        for (const auto& t : local_)
            flat_.insert(flat_.end(), t.begin(), t.end());
        classifier_.classify(4, flat_, loop_keys_, classification_);
        if (!classification_.ok() && opt.fallback) {
            // Beyond the thesis: seed Phase 1 by orientation. A local tet holding a link face
            // lies inside the link exactly when its fourth vertex is on v's side of that face
            // (link faces face away from v), which orient3d decides exactly. On Delaunay input
            // this recovers the tets the thesis's seeding misses (Figure 3.10's 3D cousin).
            seeds_.clear();
            // Link faces by key, to find the ones a local tet holds without a scan.
            face_index_.clear();
            for (size_t i = 0; i < star_.link_faces.size(); ++i)
                face_index_.emplace_back(loop_keys_[i], static_cast<int>(i));
            std::sort(face_index_.begin(), face_index_.end());
            for (size_t s = 0; s < local_.size(); ++s) {
                const auto& t = local_[s];
                for (int x = 0; x < 4; ++x) {
                    int fv[3], n = 0;
                    for (int i = 0; i < 4; ++i)
                        if (i != x) fv[n++] = t[i];
                    auto it = std::lower_bound(face_index_.begin(), face_index_.end(),
                                               std::make_pair(face_key(fv, 3), -1));
                    if (it == face_index_.end() || it->first != face_key(fv, 3)) continue;
                    const auto& f = star_.link_faces[it->second];
                    if (orient3d(link_pts_[f[0]], link_pts_[f[1]], link_pts_[f[2]],
                                 link_pts_[t[x]]) < 0) {
                        seeds_.push_back(static_cast<int>(s));
                        break;
                    }
                }
            }
            classifier_.classify(4, flat_, loop_keys_, classification_, seeds_);
            seeded = true;
        }
        if (classification_.ok()) {
            for (int s : classification_.valid)
                chosen_.push_back(local_[s]);
            reason = check(m);
            if (reason == Reason::None) reason = criteria(m);
            if (reason == Reason::None && chosen_.size() > star_.tets.size() &&
                !opt.allow_element_increase)
                reason = Reason::ElementIncrease;
            if (reason == Reason::None)
                path_ = seeded ? RemovalPath::Fallback : RemovalPath::Delaunay;
        }
    } else {
        reason = Reason::ProjectionDegenerate;
    }
    // The fallbacks run only in the decimator's fallback passes, after the thesis's path
    // alone stopped removing anything, so they back it up rather than take over (a collapse
    // loses the Delaunay property on Delaunay input). A collapse never adds tets.
    if (reason != Reason::None && opt.fallback) {
        if (try_collapse(m)) {
            path_ = RemovalPath::Collapse;
            reason = Reason::None;
        } else if (try_flips(m)) {
            path_ = RemovalPath::Flips;
            reason = Reason::None;
        }
    }
    if (reason != Reason::None) chosen_.clear();
    // The scalar bound keeps where each point went for the fill priced last. The thesis's
    // fill and the flips end on the fill they return; a collapse tries several after the
    // best, so its choice is priced once more.
    if (reason == Reason::None && opt.scalar && path_ == RemovalPath::Collapse) criteria(m);
    return finish(reason);
}

void VolumeRemover::prepare_apply() {
    outside_.clear();
    for (size_t i = 0; i < star_.link_faces.size(); ++i) {
        const auto& f = star_.link_faces[i];
        std::array<int, 3> k = {star_.link[f[0]], star_.link[f[1]], star_.link[f[2]]};
        std::sort(k.begin(), k.end());
        outside_.push_back({k, star_.link_outside[i][0], star_.link_outside[i][1]});
    }
    inserted_.clear();
    for (const auto& t : chosen_)
        inserted_.push_back(
            {star_.link[t[0]], star_.link[t[1]], star_.link[t[2]], star_.link[t[3]]});
}

void VolumeRemover::apply(TetMesh& m, VolumeUndo* undo) {
    const int v = star_.v;
    prepare_apply();
    if (undo) {
        undo->vertex = v;
        undo->old_tets.clear();
        for (int t : star_.tets)
            undo->old_tets.push_back(m.tets[t]);
        undo->old_ids = star_.tets;
        undo->outside = outside_;
    }
    fresh_ = replace_tets(m, star_.tets, inserted_, outside_);
    if (undo) undo->new_tets = fresh_;
    m.vertex_tet[v] = -1;
}

void VolumeRemover::apply_in_place(TetMesh& m, std::vector<int>& freed) {
    prepare_apply();
    replace_tets_in_place(m, star_.tets, inserted_, outside_, freed, fresh_);
    m.vertex_tet[star_.v] = -1;
}

void undo_volume_removal(TetMesh& m, const VolumeUndo& u) {
    // The old tets go back into their old slots, so ids recorded by earlier removals (their
    // new tets, their outside neighbours) stay valid as the history unwinds.
    replace_tets(m, u.new_tets, u.old_tets, u.outside, &u.old_ids); // also points v at a tet
    for (auto f = u.link_flips.rbegin(); f != u.link_flips.rend(); ++f)
        undo_link_flip(m, *f);
}

void VolumeRemover::fill_record(const TetMesh& m, StepRecord& r) const {
    r.loop = star_.link;
    r.loop_positions.clear();
    for (int g : star_.link)
        r.loop_positions.push_back(m.points[g]);
    r.vertices_per_simplex = 4;
    r.local_simplices.clear();
    r.spheres.clear();
    for (const auto& t : local_) {
        r.local_simplices.insert(r.local_simplices.end(), t.begin(), t.end());
        // Circumcentre relative to a: solve [b; c; d] u = (|b|^2, |c|^2, |d|^2) / 2 by Cramer.
        const Vec3d &a = m.points[star_.link[t[0]]], &b = m.points[star_.link[t[1]]],
                    &c = m.points[star_.link[t[2]]], &d = m.points[star_.link[t[3]]];
        const double M[3][3] = {{b.x - a.x, b.y - a.y, b.z - a.z},
                                {c.x - a.x, c.y - a.y, c.z - a.z},
                                {d.x - a.x, d.y - a.y, d.z - a.z}};
        double rhs[3];
        for (int i = 0; i < 3; ++i)
            rhs[i] = 0.5 * (M[i][0] * M[i][0] + M[i][1] * M[i][1] + M[i][2] * M[i][2]);
        auto det3 = [](const double(&q)[3][3]) {
            return q[0][0] * (q[1][1] * q[2][2] - q[1][2] * q[2][1]) -
                   q[0][1] * (q[1][0] * q[2][2] - q[1][2] * q[2][0]) +
                   q[0][2] * (q[1][0] * q[2][1] - q[1][1] * q[2][0]);
        };
        double det = det3(M), u[3] = {0, 0, 0};
        Sphere s;
        if (det != 0) {
            for (int col = 0; col < 3; ++col) {
                double q[3][3];
                for (int i = 0; i < 3; ++i)
                    for (int j = 0; j < 3; ++j)
                        q[i][j] = j == col ? rhs[i] : M[i][j];
                u[col] = det3(q) / det;
            }
            s.centre = {a.x + u[0], a.y + u[1], a.z + u[2]};
            s.radius = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
        }
        r.spheres.push_back(s);
    }
    r.loop_faces = loop_keys_;
    r.classification = classification_;
    r.classify_failure = classification_.failure;
    r.inserted.clear();
    for (const auto& t : chosen_)
        r.inserted.insert(r.inserted.end(), t.begin(), t.end());
    r.path = path_;
}

} // namespace decimo
