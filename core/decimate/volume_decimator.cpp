#include "decimate/volume_decimator.hpp"

#include "decimate/timed_batch.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <random>
#include <stdexcept>

namespace decimo {

VolumeDecimator::VolumeDecimator(TetMesh& mesh, const DecimateOptions& options)
    : m_(mesh), opt_(options) {
    removal_ =
        options_for(opt_.criterion, opt_.min_dihedral, opt_.tolerance, opt_.scalar_tolerance);
    removal_.allow_element_increase = opt_.allow_element_increase;
    stats_.kind = "volume";
    const int n = static_cast<int>(m_.points.size());
    // Regions: frozen ones keep their vertices; the others bring their own criteria, each
    // field they leave out taken from the run's. Kept here, not in the mesh, so a later
    // decimator with other regions starts clean.
    region_frozen_.assign(n, 0);
    region_options_.assign(n, -1);
    for (const Region& g : opt_.regions)
        region_removal_.push_back(
            options_for(g.criterion.empty() ? opt_.criterion : g.criterion,
                        g.min_dihedral ? *g.min_dihedral : opt_.min_dihedral,
                        g.tolerance ? *g.tolerance : opt_.tolerance,
                        g.scalar_tolerance ? *g.scalar_tolerance : opt_.scalar_tolerance));
    std::vector<int> winner(n, -1); // the region that holds each vertex (the later one wins)
    for (size_t r = 0; r < opt_.regions.size(); ++r)
        for (int v = 0; v < n; ++v)
            if (opt_.regions[r].contains(v, m_.points[v])) winner[v] = int(r);
    stats_.region_vertices.assign(opt_.regions.size(), 0);
    for (int v = 0; v < n; ++v)
        if (winner[v] >= 0 && m_.vertex_tet[v] >= 0) {
            region_frozen_[v] = opt_.regions[winner[v]].frozen;
            region_options_[v] = static_cast<int16_t>(winner[v]);
            ++stats_.region_vertices[winner[v]];
        }
    std::vector<int> incident(n, 0);
    for (size_t t = 0; t < m_.tets.size(); ++t)
        if (m_.alive[t])
            for (int v : m_.tets[t])
                ++incident[v];
    for (int v = 0; v < n; ++v) {
        if (m_.vertex_tet[v] < 0) continue;
        ++alive_;
        // Region interfaces count with the boundary: like it, they are kept.
        if (m_.boundary[v] || m_.interface[v])
            ++stats_.boundary_vertices;
        else
            ++stats_.interior_vertices_initial;
        stats_.max_incident_initial = std::max(stats_.max_incident_initial, incident[v]);
        if (static_cast<int>(stats_.incident_histogram.size()) <= incident[v])
            stats_.incident_histogram.resize(incident[v] + 1, 0);
        ++stats_.incident_histogram[incident[v]];
    }
    stats_.vertices_initial = alive_;
    stats_.elements_initial = static_cast<long long>(m_.tet_count());
    stats_.quality_initial = tet_quality(m_);
    target_ = opt_.target_vertices >= 0 ? opt_.target_vertices
              : opt_.target_ratio >= 0  ? std::llround(opt_.target_ratio * alive_)
                                        : 0;
    if (opt_.order == Order::Priority)
        throw std::invalid_argument("--order priority applies to surface and planar meshes "
                                    "(tets: queue, shuffle or rounds)");
    rounds_pending_ = opt_.order == Order::Rounds;
    if (rounds_pending_ && !rounds_allowed())
        throw std::invalid_argument(
            opt_.keep_history ? "--order rounds keeps no undo history"
                              : "--order rounds does not work with the criterion 'scalar': it "
                                "carries the removed points from removal to removal for the "
                                "whole mesh (use the default order)");
    dirty_.assign(n, 0);
    waiting_flag_.assign(n, 0);
    fallback_failed_.assign(n, 0);
    removal_.fallback = false; // the first passes are the thesis's path alone
    kept_edges_ = kept_edge_keys(m_);
    for (int v = 0; v < n; ++v)
        if (candidate(v)) current_.push_back(v);
    if (opt_.order == Order::Shuffle) {
        std::mt19937_64 rng(opt_.seed);
        std::shuffle(current_.begin(), current_.end(), rng);
    }
}

// The removal options for a criterion list, all of which must hold.
VolumeRemovalOptions VolumeDecimator::options_for(const std::string& criteria, double min_dihedral,
                                                  double tolerance, double scalar_tolerance) {
    VolumeRemovalOptions o;
    for (const std::string& name : criterion_list(criteria)) {
        if (name == "pathological") continue;
        if (name == "quality") {
            o.quality = true;
            o.min_dihedral = min_dihedral;
            o.min_radius_ratio = opt_.min_radius_ratio;
        } else if (name == "scalar") {
            if (!scalar_) scalar_ = std::make_unique<VolumeScalarBound>(scalar_field().values);
            o.scalar = scalar_.get();
            o.scalar_tolerance = this->scalar_tolerance(tolerance, scalar_tolerance);
        } else {
            throw std::invalid_argument("criterion '" + name +
                                        "' does not apply to tets (pathological, quality, "
                                        "scalar)");
        }
    }
    return o;
}

// The field of `--criterion scalar`: the named point field, or the first one-component one.
const PointField& VolumeDecimator::scalar_field() const {
    const PointField* pick = find_point_field(m_.point_fields, opt_.scalar_property);
    if (!pick)
        throw std::invalid_argument(
            opt_.scalar_property.empty()
                ? "criterion 'scalar' needs a one-component point field (VTK POINT_DATA, Gmsh "
                  "$NodeData, Medit .sol, TetGen node attribute)"
                : "the mesh has no point field '" + opt_.scalar_property + "'");
    if (pick->components != 1)
        throw std::invalid_argument("point field '" + pick->name + "' has " +
                                    std::to_string(pick->components) +
                                    " components; criterion 'scalar' needs one");
    return *pick;
}

double VolumeDecimator::scalar_tolerance(double fraction, double absolute) const {
    if (!std::isnan(absolute)) return absolute;
    const std::vector<double>& f = scalar_field().values;
    double lo = INFINITY, hi = -INFINITY;
    for (int v = 0; v < static_cast<int>(f.size()); ++v)
        if (m_.vertex_tet[v] >= 0) lo = std::min(lo, f[v]), hi = std::max(hi, f[v]);
    if (std::isnan(fraction)) fraction = 0.001;
    return hi > lo ? fraction * (hi - lo) : 0.0;
}

bool VolumeDecimator::candidate(int v) const {
    return m_.vertex_tet[v] >= 0 && !m_.boundary[v] && !m_.frozen[v] && !region_frozen_[v];
}

Outcome VolumeDecimator::step(StepRecord* record) {
    if (finished_) return Outcome::Finished;
    auto t0 = std::chrono::steady_clock::now();
    int v = -1;
    for (;;) {
        if (alive_ <= target_) break;
        while (!current_.empty() && v < 0) {
            int w = current_.front();
            current_.pop_front();
            if (candidate(w)) v = w;
        }
        if (v >= 0) break;
        // End of a pass.
        ++stats_.passes;
        stats_.element_increase_per_pass.push_back(increase_in_pass_);
        increase_in_pass_ = 0;
        bool stalled = removed_in_pass_ == 0, over = false;
        removed_in_pass_ = 0;
        // Passes of the thesis's path retry the vertices whose star changed. When one
        // removes nothing (or has nothing to retry), a pass with the fallbacks retries every
        // waiting vertex they have not failed on since its star last changed; after it, the
        // thesis's path again. The run ends when a fallback pass removes nothing.
        for (;;) {
            if (stalled && (fallback_pass_ || !opt_.fallback)) {
                over = true;
                break;
            }
            fallback_pass_ = stalled;
            // The thesis refused fills with more tets than the star as a limit of its
            // implementation (chapter 6, "Surface Algorithm Departure": "the general algorithm
            // accounts for this detail"); the fallback passes take them, so that high-degree stars
            // go too.
            removal_.fallback = fallback_pass_;
            removal_.allow_element_increase = opt_.allow_element_increase || fallback_pass_;
            size_t kept = 0;
            for (int w : waiting_) {
                const bool retry = fallback_pass_ ? !fallback_failed_[w] : dirty_[w];
                if (!candidate(w))
                    waiting_flag_[w] = 0;
                else if (retry)
                    waiting_flag_[w] = 0, dirty_[w] = 0, current_.push_back(w);
                else
                    waiting_[kept++] = w;
            }
            waiting_.resize(kept);
            if (!current_.empty()) break;
            stalled = true;
        }
        if (over) break;
        if (fallback_pass_) ++stats_.fallback_passes;
    }
    if (v < 0) {
        finished_ = true;
        if (record) record->clear();
        return Outcome::Finished;
    }
    ++stats_.attempts;
    const VolumeRemovalOptions o = removal_for(v);
    Reason r = remover_.plan(m_, v, o, record);
    stats_.plans.add(remover_.local_tet_count(), remover_.star().link.size());
    RemovalPath path = remover_.path();
    if (r != Reason::None && fallback_pass_ && remove_by_link_flip(v, o)) {
        r = Reason::None;
        path = RemovalPath::LinkFlips;
        if (record) remover_.plan(m_, v, o, record); // the same plan, now with its record
    }
    if (record) record->step = ++step_count_;
    Outcome out;
    if (r == Reason::None) {
        ++stats_.paths[static_cast<int>(path)];
        apply_plan(path, path == RemovalPath::LinkFlips ? &link_flips_ : nullptr);
        redo_.clear();
        ++removed_in_pass_;
        out = Outcome::Removed;
    } else {
        ++stats_.rejected[static_cast<int>(r)];
        if (r == Reason::ElementIncrease) ++increase_in_pass_;
        if (!waiting_flag_[v]) waiting_flag_[v] = 1, waiting_.push_back(v);
        dirty_[v] = 0;
        if (fallback_pass_) fallback_failed_[v] = 1;
        out = Outcome::Rejected;
    }
    seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (out == Outcome::Removed && stats_.removed % 500 == 0) {
        stats_.block_rates.push_back(seconds_ > block_start_ ? 500.0 / (seconds_ - block_start_)
                                                             : 0.0);
        block_start_ = seconds_;
    }
    return out;
}

void VolumeDecimator::run(const std::function<void(long long, long long)>& progress) {
    long long goal = std::max<long long>(0, alive_ - target_), tick = 0;
    if (rounds_pending_) {
        run_parallel(target_, {});
        if (progress) progress(stats_.removed, goal);
    }
    while (step(nullptr) != Outcome::Finished)
        if (progress && ++tick % 1024 == 0) progress(stats_.removed, goal);
    if (progress) progress(stats_.removed, goal);
}

bool VolumeDecimator::run_for(double seconds, long long stop_at_vertices,
                              const std::function<bool()>& between_rounds) {
    if (rounds_pending_) {
        run_parallel(std::max(target_, stop_at_vertices), between_rounds);
        return finished_ || alive_ <= stop_at_vertices;
    }
    return timed_batch(
        seconds, [&] { return alive_ <= stop_at_vertices || step(nullptr) == Outcome::Finished; });
}

bool VolumeDecimator::undo() {
    if (history_.empty()) return false;
    undo_volume_removal(m_, history_.back());
    stats_.quality_final.reset();
    if (scalar_)
        scalar_->restore(history_.back().old_ids, history_.back().new_tets,
                         history_.back().carried);
    int v = history_.back().vertex;
    --stats_.paths[static_cast<int>(history_.back().path)];
    redo_.push_back({v, std::move(history_.back().link_flips)});
    history_.pop_back();
    ++alive_;
    --stats_.removed;
    --stats_.removed_interior;
    finished_ = false;
    current_.push_front(v);
    return true;
}

// In a fallback pass, for a vertex no fill of its star removes: flip edges of its link
// until a plan goes through (link_flips.hpp). The flips stay with the removal, in
// link_flips_; a vertex that cannot go leaves the mesh as it was. Only for the pathological
// criterion: the flipped tets outside the star are priced by none of the star's criteria.
bool VolumeDecimator::remove_by_link_flip(int v, const VolumeRemovalOptions& o) {
    if (o.quality || o.scalar) return false;
    return remove_by_link_flips(m_, v, kept_edges_, link_flips_, link_flip_scratch_,
                                [&] { return remover_.plan(m_, v, o, nullptr) == Reason::None; });
}

void VolumeDecimator::apply_plan(RemovalPath path, const std::vector<LinkFlip>* flips) {
    for (int w : remover_.star().link)
        dirty_[w] = 1, fallback_failed_[w] = 0;
    if (flips) // they changed the stars of their rings' vertices outside the link too
        for (const LinkFlip& f : *flips)
            for (const auto& t : f.old_tets)
                for (int w : t)
                    dirty_[w] = 1, fallback_failed_[w] = 0;
    if (opt_.keep_history) {
        history_.emplace_back();
        history_.back().path = path;
        if (flips) history_.back().link_flips = *flips;
        if (scalar_) history_.back().carried = scalar_->carried(remover_.star().tets);
        const std::vector<int> star_tets = remover_.star().tets;
        remover_.apply(m_, &history_.back());
        if (scalar_) scalar_->removed(star_tets, remover_.new_tet_ids());
    } else {
        const std::vector<int>& star_tets = remover_.star().tets;
        remover_.apply(m_);
        if (scalar_) scalar_->removed(star_tets, remover_.new_tet_ids());
    }
    --alive_;
    ++stats_.removed;
    ++stats_.removed_interior;
    stats_.quality_final.reset();
}

bool VolumeDecimator::redo() {
    if (redo_.empty()) return false;
    Redo r = std::move(redo_.back());
    redo_.pop_back();
    for (const LinkFlip& f : r.link_flips)
        redo_link_flip(m_, f);
    if (remover_.plan(m_, r.vertex, removal_for(r.vertex), nullptr) != Reason::None) {
        for (auto f = r.link_flips.rbegin(); f != r.link_flips.rend(); ++f)
            undo_link_flip(m_, *f);
        return false;
    }
    const bool flipped = !r.link_flips.empty();
    const RemovalPath path = flipped ? RemovalPath::LinkFlips : remover_.path();
    ++stats_.paths[static_cast<int>(path)];
    apply_plan(path, flipped ? &r.link_flips : nullptr);
    return true;
}

// Why v cannot even be planned, or None: gone or frozen, or on the boundary (which is
// a reason of its own, not a freeze).
Reason VolumeDecimator::not_a_candidate(int v) const {
    if (v < 0 || v >= static_cast<int>(m_.vertex_tet.size()) || m_.vertex_tet[v] < 0)
        return Reason::Frozen;
    if (m_.boundary[v]) return Reason::Boundary;
    return candidate(v) ? Reason::None : Reason::Frozen;
}

Reason VolumeDecimator::preview(int v, StepRecord& record) {
    if (Reason r = not_a_candidate(v); r != Reason::None) return r;
    return remover_.plan(m_, v, removal_for(v), &record);
}

Reason VolumeDecimator::remove(int v, StepRecord* record) {
    if (Reason r = not_a_candidate(v); r != Reason::None) return r;
    Reason r = remover_.plan(m_, v, removal_for(v), record);
    if (r != Reason::None) return r;
    ++stats_.paths[static_cast<int>(remover_.path())];
    apply_plan(remover_.path());
    redo_.clear();
    if (record) record->step = ++step_count_;
    return Reason::None;
}

const DecimateStats& VolumeDecimator::stats() {
    stats_.vertices_final = alive_;
    stats_.elements_final = static_cast<long long>(m_.tet_count());
    stats_.seconds = seconds_;
    // Measured once a run is over (a pass over every tet), again after an undo or an edit.
    if (finished_ && !stats_.quality_final) stats_.quality_final = tet_quality(m_);
    return stats_;
}

std::vector<std::string> check_volume(const TetMesh& m) {
    std::vector<std::string> problems;
    static const int face[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
    std::map<std::array<int, 3>, std::pair<int, std::array<int, 3>>> faces;
    for (size_t t = 0; t < m.tets.size(); ++t) {
        if (!m.alive[t]) continue;
        const auto& v = m.tets[t];
        int o = orient3d(m.points[v[0]], m.points[v[1]], m.points[v[2]], m.points[v[3]]);
        bool frozen = m.frozen[v[0]] && m.frozen[v[1]] && m.frozen[v[2]] && m.frozen[v[3]];
        if (o < 0 || (o == 0 && !frozen)) {
            if (problems.size() < 10)
                problems.push_back("tet " + std::to_string(t) + " is inverted or flat");
        }
        for (int i = 0; i < 4; ++i) {
            std::array<int, 3> f = {v[face[i][0]], v[face[i][1]], v[face[i][2]]};
            std::array<int, 3> k = f;
            std::sort(k.begin(), k.end());
            auto [it, fresh] = faces.emplace(k, std::make_pair(1, f));
            if (fresh) continue;
            ++it->second.first;
            // Opposite orientation: the same cyclic order reversed.
            const auto& g = it->second.second;
            bool opposite = false;
            for (int r = 0; r < 3; ++r)
                if (g[0] == f[r] && g[1] == f[(r + 2) % 3] && g[2] == f[(r + 1) % 3])
                    opposite = true;
            if (it->second.first > 2 || !opposite)
                if (problems.size() < 10)
                    problems.push_back("face shared badly (non-conforming) at tet " +
                                       std::to_string(t));
        }
    }
    return problems;
}

std::vector<std::array<double, 9>> boundary_by_position(const TetMesh& m) {
    std::vector<std::array<int, 3>> tri;
    boundary_triangles(m, tri);
    std::vector<std::array<double, 9>> out;
    for (const auto& t : tri) {
        std::array<std::array<double, 3>, 3> p;
        for (int k = 0; k < 3; ++k)
            p[k] = {m.points[t[k]].x, m.points[t[k]].y, m.points[t[k]].z};
        std::sort(p.begin(), p.end());
        out.push_back(
            {p[0][0], p[0][1], p[0][2], p[1][0], p[1][1], p[1][2], p[2][0], p[2][1], p[2][2]});
    }
    std::sort(out.begin(), out.end());
    return out;
}

double total_volume(const TetMesh& m) {
    double v = 0;
    for (size_t t = 0; t < m.tets.size(); ++t)
        if (m.alive[t]) {
            const auto& q = m.tets[t];
            v += tet_volume(m.points[q[0]], m.points[q[1]], m.points[q[2]], m.points[q[3]]);
        }
    return v;
}

long long count_non_delaunay_faces(const TetMesh& m) {
    long long bad = 0;
    for (size_t t = 0; t < m.tets.size(); ++t) {
        if (!m.alive[t]) continue;
        const auto& v = m.tets[t];
        for (int i = 0; i < 4; ++i) {
            int n = m.nb[t][i];
            if (n < 0 || n < static_cast<int>(t)) continue;
            int far = -1;
            for (int x : m.tets[n])
                if (std::find(v.begin(), v.end(), x) == v.end()) far = x;
            const auto& P = m.points;
            if (insphere_sos(P[v[0]], P[v[1]], P[v[2]], P[v[3]], P[far], v[0], v[1], v[2], v[3],
                             far) > 0)
                ++bad;
        }
    }
    return bad;
}

} // namespace decimo
