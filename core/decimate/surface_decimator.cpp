#include "decimate/surface_decimator.hpp"

#include "decimate/parts.hpp"
#include "decimate/timed_batch.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_invoke.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <random>
#include <stdexcept>

namespace decimo {

namespace {

double bbox_diagonal(const TriMesh& mesh) {
    Vec3 lo(INFINITY, INFINITY, INFINITY), hi(-INFINITY, -INFINITY, -INFINITY);
    for (auto v : mesh.vertices()) {
        lo.minimize(mesh.point(v));
        hi.maximize(mesh.point(v));
    }
    return mesh.n_vertices() ? (hi - lo).norm() : 0.0;
}

// The input's counts for the statistics, in parallel: on a 1M-vertex disk they took a tenth
// of a run.
struct InitialCounts {
    long long alive = 0, boundary = 0, interior = 0, faces = 0;
    std::vector<long long> incident; // vertices by incident faces
    void add(const InitialCounts& o) {
        alive += o.alive, boundary += o.boundary, interior += o.interior, faces += o.faces;
        if (incident.size() < o.incident.size()) incident.resize(o.incident.size(), 0);
        for (size_t k = 0; k < o.incident.size(); ++k)
            incident[k] += o.incident[k];
    }
};

InitialCounts count_initial(const TriMesh& tm) {
    auto count_vertices = [&](const tbb::blocked_range<int>& r, InitialCounts c) {
        for (int i = r.begin(); i < r.end(); ++i) {
            const TriMesh::VertexHandle v(i);
            if (tm.status(v).deleted()) continue;
            ++c.alive;
            const auto incident = static_cast<size_t>(incident_faces(tm, v));
            if (c.incident.size() <= incident) c.incident.resize(incident + 1, 0);
            ++c.incident[incident];
            if (tm.is_isolated(v)) continue;
            ++(tm.is_boundary(v) ? c.boundary : c.interior);
        }
        return c;
    };
    auto count_faces = [&](const tbb::blocked_range<int>& r, long long c) {
        for (int f = r.begin(); f < r.end(); ++f)
            c += !tm.status(TriMesh::FaceHandle(f)).deleted();
        return c;
    };
    const tbb::blocked_range<int> vertices(0, static_cast<int>(tm.n_vertices())),
        faces(0, static_cast<int>(tm.n_faces()));
    if (runs_alone(static_cast<long long>(tm.n_vertices()))) {
        InitialCounts counts = count_vertices(vertices, InitialCounts{});
        counts.faces = count_faces(faces, 0LL);
        return counts;
    }
    InitialCounts counts = tbb::parallel_reduce(vertices, InitialCounts{}, count_vertices,
                                                [](InitialCounts a, const InitialCounts& b) {
                                                    a.add(b);
                                                    return a;
                                                });
    counts.faces = tbb::parallel_reduce(faces, 0LL, count_faces, std::plus<>());
    return counts;
}

} // namespace

SurfaceDecimator::SurfaceDecimator(SurfaceMesh& mesh, const DecimateOptions& options)
    : m_(mesh), opt_(options) {
    // The setup (features, the criterion's BVH, the first queue) is part of the run's time.
    const auto t0 = std::chrono::steady_clock::now();
    const TriMesh& tm = m_.mesh;
    const double diag = bbox_diagonal(tm);
    const bool has_target = opt_.target_vertices >= 0 || opt_.target_ratio >= 0;
    removal_.fallback = opt_.fallback;
    removal_.boundary_tolerance =
        std::isnan(opt_.boundary_tolerance) ? -1.0 : opt_.boundary_tolerance * diag;
    if ((opt_.order == Order::Rounds || (opt_.order == Order::Priority && opt_.threads > 0)) &&
        opt_.keep_history)
        throw std::invalid_argument("parallel rounds keep no undo history");
    if (opt_.order == Order::Priority && tm.n_vertices() >= kMaxPriorityVertices)
        throw std::invalid_argument("--order priority takes meshes under 2^29 vertices");
    if (m_.kind == MeshKind::Surface) removal_.features = &features_; // found below
    removal_.best_fill = opt_.fill == Fill::Best;
    for (const auto& aw : opt_.attribute_weights) {
        const std::string& name = aw.first;
        const double weight = aw.second;
        auto it = std::find_if(m_.attributes.begin(), m_.attributes.end(),
                               [&](const VertexAttribute& a) { return a.name == name; });
        if (it == m_.attributes.end())
            throw std::invalid_argument("--attribute-weight: the mesh has no vertex attribute '" +
                                        name + "'");
        removal_.attribute_weights.push_back({&it->values, weight});
    }
    removal_.min_angle = opt_.min_angle;
    removal_.max_normal_change = opt_.max_normal_change;
    diagonal_ = diag;

    auto make = [&](const std::string& name, std::optional<double> tol) {
        // The default: the thesis's plane distance, except for a surface run to a target
        // with no tolerance, where the greedy order takes the cheapest removals first and
        // the error quadrics price them closer to the input: on four CGAL meshes at 85%
        // and 95%, 0.3-0.6x plane's Hausdorff distance at 1.0-1.5x its time.
        std::string n = name;
        if (n.empty())
            n = m_.kind == MeshKind::Planar ? "pathological"
                : has_target && !tol        ? "quadric"
                                            : "plane";
        // With a target and no tolerance, vertices go in criterion order to the target.
        double t = tol ? *tol * diag : (has_target ? kUnlimited : 0.001 * diag);
        if (n == "pathological") return make_pathological();
        if (n == "plane") return make_plane(t);
        if (n == "original") return make_original(t, m_);
        if (n == "quadric") return make_quadric(t, m_);
        if (n == "guided") {
            // A run to a target without a tolerance: the quadrics first (measure_at_).
            // (Not with undo history: the viewer's undo would cross the switch.)
            const bool later = has_target && !tol && !opt_.keep_history;
            if (later) two_phase_ = true;
            return make_guided(t, m_, !later);
        }
        if (n == "scalar") {
            if (m_.scalar.empty())
                throw std::invalid_argument("criterion 'scalar' needs a per-vertex field");
            double th = std::isnan(opt_.scalar_threshold) ? kUnlimited : opt_.scalar_threshold;
            return make_scalar(th, m_.scalar);
        }
        throw std::invalid_argument("unknown criterion '" + n + "'");
    };
    std::optional<double> gtol;
    if (!std::isnan(opt_.tolerance)) gtol = opt_.tolerance;
    // The features, the criterion's setup (the quadrics, original's BVH), and the counts
    // and per-vertex state at once: all read only the mesh, and the quadrics' pass over the
    // faces is sequential (on the armadillo 3 ms beside the features' 2 ms on two threads).
    // The counts and state came after, 2.2 ms of the armadillo's setup (first touching the
    // arrays is page faults, about 10 us each on the VMs here). A mesh that runs alone
    // (parts.hpp) makes them one after the other.
    const int n = static_cast<int>(tm.n_vertices());
    InitialCounts counts;
    auto features = [&] {
        if (m_.kind == MeshKind::Surface)
            features_.find(tm, std::isnan(opt_.feature_angle) ? 30.0 : opt_.feature_angle);
    };
    auto criterion = [&] { criteria_.push_back(make(opt_.criterion, gtol)); };
    auto state = [&] {
        counts = count_initial(tm);
        dirty_.assign(n, 0);
        waiting_flag_.assign(n, 0);
        version_.assign(n, 0);
        cost_.assign(n, 0.0);
        corner_.assign(n, 0);
        if (opt_.order == Order::Priority) {
            kept_.assign(n, SurfaceRemover::KeptChoice{});
            kept_version_.assign(n, 0);
            least_triangle_.assign(n, kNoTriangle);
            heap_slot_.assign(n, -1);
        }
    };
    if (runs_alone(n))
        features(), criterion(), state();
    else
        with_threads(opt_.threads, [&] { tbb::parallel_invoke(features, criterion, state); });
    measures_error_ = criteria_[0]->name() == "plane" || criteria_[0]->name() == "original" ||
                      (criteria_[0]->name() == "guided" && !two_phase_);
    stats_.kind = to_string(m_.kind);

    region_of_.assign(n, -1);
    std::vector<int> winner(n, -1); // the region that holds each vertex (the later one wins)
    for (size_t r = 0; r < opt_.regions.size(); ++r) {
        const Region& g = opt_.regions[r];
        if (!g.frozen)
            criteria_.push_back(make(g.criterion.empty() ? opt_.criterion : g.criterion,
                                     g.tolerance ? g.tolerance : gtol));
        int16_t slot = g.frozen ? int16_t(-2) : int16_t(criteria_.size() - 1);
        for (int v = 0; v < n; ++v) {
            const Vec3& p = tm.point(TriMesh::VertexHandle(v));
            if (g.contains(v, {p[0], p[1], p[2]})) region_of_[v] = slot, winner[v] = int(r);
        }
    }
    const bool parallel =
        opt_.order == Order::Rounds || (opt_.order == Order::Priority && opt_.threads > 0);
    if (parallel && !rounds_allowed())
        throw std::invalid_argument(
            "parallel rounds do not work with the criterion '" + carrying_criterion() +
            "': it carries the removed points from removal to removal for the whole mesh (use "
            "one thread; 'guided' runs its first part in rounds when run to a target without "
            "a tolerance)");
    if (opt_.keep_history)
        for (auto& c : criteria_)
            c->keep_undo();
    stats_.region_vertices.assign(opt_.regions.size(), 0);
    for (int v = 0; v < n; ++v)
        if (winner[v] >= 0 && !tm.status(TriMesh::VertexHandle(v)).deleted())
            ++stats_.region_vertices[winner[v]];

    alive_ = counts.alive;
    stats_.boundary_vertices = counts.boundary;
    stats_.interior_vertices_initial = counts.interior;
    stats_.incident_histogram = counts.incident;
    stats_.max_incident_initial = counts.incident.empty() ? 0 : int(counts.incident.size()) - 1;
    stats_.vertices_initial = alive_;
    // Side faces (input OpenMesh cannot link) are elements of the output too.
    const auto side = static_cast<long long>(m_.side_faces.size());
    stats_.elements_initial = static_cast<long long>(tm.n_faces()) + side;
    faces_alive_ = side + counts.faces;
    if (opt_.target_vertices >= 0)
        target_ = opt_.target_vertices;
    else if (opt_.target_ratio >= 0)
        target_ = std::llround(opt_.target_ratio * alive_);
    else
        target_ = 0;
    // The guided criterion to a target: the quadrics take the first removals, the distances
    // the last ones, which set the error: from the target plus half of it, or plus a
    // twentieth of the input where that is more (see guided_distance.cpp).
    if (two_phase_) measure_at_ = std::min(alive_, target_ + std::max(target_ / 2, alive_ / 20));

    evaluator_->set_pricing_only(true);
    unfeatured_ = removal_;
    unfeatured_.features = nullptr;
    soft_corners_ = removal_.features && has_target && std::isnan(opt_.tolerance);
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    auto candidates = [&] { keep_in_parallel(order, [&](int v) { return candidate(v); }); };
    if (runs_alone(n))
        candidates();
    else
        with_threads(opt_.threads, candidates);
    if (opt_.order == Order::Shuffle) {
        std::mt19937_64 rng(opt_.seed);
        std::shuffle(order.begin(), order.end(), rng);
    }
    rounds_pending_ = opt_.order == Order::Rounds;
    if (opt_.order == Order::Priority && opt_.threads > 0) {
        fresh_.assign(n, 0); // priced by the rounds, in parallel
        heap_pending_ = true;
    } else if (opt_.order == Order::Priority) {
        // With a lower bound even the first pricing waits for the top of the heap. With
        // the bound in the stale keys too (mark_stale), quadric to 85% and 95% on four
        // CGAL meshes ran 1.3-1.7x faster at 0.82-1.09x the Hausdorff distance; the
        // stale keys made most of it, the first pricing left to the top another 5-15%.
        for (int v : order) {
            const double key = bound_key(v); // the bound alone: cost_ is 0 yet
            if (std::isnan(key))
                push_priority(v);
            else
                push_stale(v, key);
        }
    } else {
        current_.assign(order.begin(), order.end());
    }
    // The rates per block of removals (figures 7.2/7.3) time removals alone.
    busy_seconds_ = block_busy_start_ =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool SurfaceDecimator::candidate(int v) const {
    TriMesh::VertexHandle h(v);
    const TriMesh& tm = m_.mesh;
    if (tm.status(h).deleted() || tm.is_isolated(h)) return false;
    if (!m_.frozen.empty() && m_.frozen[v]) return false;
    if (region_of_[v] == -2) return false;
    if (tm.is_boundary(h) && removal_.boundary_tolerance < 0) return false;
    return true;
}

Criterion* SurfaceDecimator::criterion_for(int v) {
    int r = region_of_[v];
    return criteria_[r < 0 ? 0 : r].get();
}

// The key is the cost of the fill v would get now (a true greedy order); a vertex that
// cannot go now is not queued, and comes back when a neighbour's removal changes its star.
void SurfaceDecimator::push_priority(int v) {
    if (reprice(v)) heap_.push({cost_[v], v, version_[v], false});
}

bool SurfaceDecimator::reprice(int v, bool least) {
    ++version_[v];
    evaluated_ = -1;
    const bool bounded = v == bounded_;
    bounded_ = -1;
    if (!price(v, *evaluator_, bounded, least)) return false;
    evaluated_ = v;
    return true;
}

bool SurfaceDecimator::price(int v, SurfaceRemover& pricer, bool bounded, bool least) {
    const TriMesh::VertexHandle h(v);
    Criterion* crit = criterion_for(v);
    // A corner's least-cost key was bounded without the features, as it is priced.
    bool corner = bounded && pricer.bounded_corner();
    const uint16_t known = least && !bounded ? least_triangle_[v] : kNoTriangle;
    auto expect = [&] {
        if (known != kNoTriangle)
            pricer.expect_cheapest({known & 15, known >> 4 & 15, known >> 8 & 15});
    };
    expect();
    Reason r = bounded ? pricer.plan_bounded(m_, corner ? unfeatured_ : removal_, crit)
                       : pricer.plan(m_, h, removal_, crit, nullptr);
    if (r == Reason::Feature && soft_corners_) {
        expect();
        // A run to a target with no tolerance: a corner may go too, priced as if there
        // were no features and then made dearer, so that it goes only where the features'
        // own removals cost more (kCornerPenalty). Hard corners pinned a scan, whose
        // noise the feature angle marks as features, at dear removals along the lines.
        r = pricer.plan(m_, h, unfeatured_, crit, nullptr);
        corner = true;
    }
    corner_[v] = corner && r == Reason::None;
    if (r != Reason::None) return false;
    cost_[v] = (corner ? kCornerPenalty : 1.0) * pricer.cost();
    keep(v, pricer);
    return true;
}

// The least-cost key of a stale vertex (SurfaceRemover::least_cost_bound), a corner's made
// dearer as its price is; false where it has none. `least` is the key; `within` whether the
// removal it bounds is within the criterion's tolerance.
bool SurfaceDecimator::least_key(int v, SurfaceRemover& pricer, double& least, bool& within) {
    Criterion* crit = criterion_for(v);
    if (crit->has_partial_price()) {
        crit->price_partially(true);
        const bool ok = price(v, pricer, false, false);
        crit->price_partially(false);
        least_triangle_[v] = kNoTriangle;
        if (!ok) return false;
        least = cost_[v];
        within = least <= crit->tolerance() * (corner_[v] ? kCornerPenalty : 1.0);
        return true;
    }
    if (!pricer.least_cost_bound(m_, TriMesh::VertexHandle(v), removal_, crit, least,
                                 soft_corners_))
        return false;
    // Loop indices fit four bits: the least-cost fill takes loops of up to 12.
    static_assert(SurfaceRemover::kMaxLeastCostLoop <= 16);
    const std::array<int, 3>* t = pricer.bounded_triangle();
    least_triangle_[v] = t ? uint16_t((*t)[0] | (*t)[1] << 4 | (*t)[2] << 8) : kNoTriangle;
    within = least <= crit->tolerance();
    if (pricer.bounded_corner()) least *= kCornerPenalty;
    return true;
}

// Keeps the fill of v's pricing plan, if that plan weighed every fill as a removal's does.
void SurfaceDecimator::keep(int v, const SurfaceRemover& pricer) {
    if (kept_.empty()) return;
    if (pricer.planned_in_full() && pricer.keep_choice(kept_[v]))
        kept_version_[v] = version_[v];
    else
        kept_[v].count = 0;
}

// After a neighbour's removal v's price is stale. Pricing it again at once would plan every
// loop vertex of every removal; instead it is queued, marked stale, and priced when it comes
// to the top (lazy re-evaluation), keyed by its old price (prices here mostly grow as points
// and quadrics accumulate) or by the criterion's lower bound where that is larger.
void SurfaceDecimator::mark_stale(int v) {
    const double key = bound_key(v);
    push_stale(v, std::isnan(key) ? cost_[v] : key);
}

void SurfaceDecimator::push_stale(int v, double key) {
    ++version_[v];
    heap_.push({key, v, version_[v], true});
}

double SurfaceDecimator::bound_key(int v) {
    const double low = criterion_for(v)->lower_bound(m_, TriMesh::VertexHandle(v));
    return std::isnan(low) ? low : std::max(low, cost_[v]);
}

bool SurfaceDecimator::next_candidate(int& v) {
    if (opt_.order == Order::Priority) {
        while (!heap_.empty()) {
            Entry e = heap_.top();
            heap_.pop();
            if (e.version != version_[e.v] || !candidate(e.v)) continue;
            // As the greedy rounds do (run_priority_part): a cheap bound gives way to the
            // least-cost fill's price, and only that is priced in full.
            double least = 0;
            bool within = false;
            if (e.stale && !e.least && least_key(e.v, *evaluator_, least, within)) {
                evaluated_ = -1; // the evaluator's plan is gone
                bounded_ = -1;
                ++version_[e.v];
                // Its price on record, as in the rounds: when a neighbour's removal makes it
                // stale before it comes up, its bound key is at least this (prices mostly
                // grow), and fewer vertices are keyed again long before their turn. On the
                // shark to 5%, 3% fewer instructions; on three more CGAL meshes at 85% and
                // 95% no Hausdorff distance 0.5% larger, the shark's at 95% 14.2% against 16.8%.
                cost_[e.v] = least;
                if (within) {
                    heap_.push({least, e.v, version_[e.v], true, true});
                    if (evaluator_->holds_bound()) bounded_ = e.v;
                }
                continue;
            }
            if (e.stale) {
                if (!reprice(e.v, e.least)) continue;
                const Entry priced(cost_[e.v], e.v, version_[e.v], false);
                if (!comes_next(heap_, priced)) {
                    heap_.push(priced);
                    continue;
                }
                e = priced;
            }
            v = e.v;
            popped_version_ = e.version;
            ++version_[e.v]; // consumed; a neighbour's removal pushes it again
            return true;
        }
        if (stats_.passes == 0) stats_.passes = 1;
        if (relax_features()) {
            for (int w = 0; w < static_cast<int>(m_.mesh.n_vertices()); ++w)
                if (candidate(w)) push_priority(w);
            return next_candidate(v);
        }
        return false;
    }
    for (;;) {
        while (!current_.empty()) {
            v = current_.front();
            current_.pop_front();
            if (candidate(v)) return true;
        }
        ++stats_.passes;
        if (removed_in_pass_ == 0) {
            if (!relax_features()) return false;
            // Everything waiting gets another pass without the features.
            for (int w : waiting_)
                waiting_flag_[w] = 0, dirty_[w] = 0, current_.push_back(w);
            waiting_.clear();
            if (current_.empty()) return false;
            continue;
        }
        removed_in_pass_ = 0;
        // Next pass: only the rejected vertices whose neighbourhood changed since; the
        // others keep waiting.
        size_t kept = 0;
        for (int w : waiting_) {
            if (!candidate(w)) {
                waiting_flag_[w] = 0;
            } else if (dirty_[w]) {
                waiting_flag_[w] = 0;
                current_.push_back(w);
            } else {
                waiting_[kept++] = w;
            }
        }
        waiting_.resize(kept);
        for (int w : current_)
            dirty_[w] = 0;
        if (current_.empty()) return false;
    }
}

void SurfaceDecimator::requeue_neighbours() {
    for (auto h : remover_->star().loop) {
        int w = h.idx();
        dirty_[w] = 1;
        // With the thesis's fill alone a plan is cheap and costs move both ways, so the
        // loop is priced again at once; with the best fill pricing is dearer and lazily
        // deferred. Measured on fandisk to 15% (original): the thesis fill's Hausdorff
        // is 0.05% priced at once, 0.21% deferred; the best fill's 0.017% either way, in
        // 0.40 s deferred against 1.4 s at once.
        if (opt_.order == Order::Priority && candidate(w)) {
            if (removal_.best_fill)
                mark_stale(w);
            else
                push_priority(w);
        }
    }
}

Outcome SurfaceDecimator::step(StepRecord* record) {
    if (finished_) return Outcome::Finished;
    // A caller that steps without run() (the viewer's Step) takes one vertex: the greedy
    // heap is built, with no round.
    if (heap_pending_) run_priority_rounds(alive_, {});
    if (alive_ <= measure_at_) start_measuring();
    // run() times the whole loop; single steps (the GUI) time themselves.
    const bool timed = !in_run_;
    auto t0 = timed ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point{};
    int v = -1;
    if (alive_ <= target_ || !next_candidate(v)) {
        finished_ = true;
        if (record) {
            record->clear();
            record->outcome = Outcome::Finished;
        }
        return Outcome::Finished;
    }
    ++stats_.attempts;
    TriMesh::VertexHandle h(v);
    Criterion* crit = criterion_for(v);
    const bool corner = opt_.order == Order::Priority && corner_[v];
    Reason r = Reason::None;
    if (v == evaluated_ && !record && evaluator_->planned_in_full()) {
        // The pricing plan is the removal's: same star, same options, and the criterion's
        // last fill priced was its choice. The two removers trade places.
        std::swap(remover_, evaluator_);
        remover_->set_pricing_only(false);
        evaluator_->set_pricing_only(true);
    } else if (!record && !kept_.empty() && kept_version_[v] == popped_version_ &&
               remover_->replan(m_, h, corner ? unfeatured_ : removal_, crit, kept_[v])) {
        // Priced with a full plan on this same star: its fill, priced again, and applied.
    } else {
        r = remover_->plan(m_, h, corner ? unfeatured_ : removal_, crit, record);
    }
    evaluated_ = bounded_ = -1;
    stats_.plans.add(remover_->local_triangle_count(), remover_->star().loop.size());
    if (record) record->step = ++step_count_;
    Outcome out;
    if (r == Reason::None) {
        bool was_boundary = remover_->star().boundary;
        remover_->apply(m_, crit);
        note_changed_faces();
        count_faces_changed();
        if (opt_.keep_history) {
            record_history();
            redo_.clear();
        }
        --alive_;
        ++stats_.removed;
        if (!was_boundary) ++stats_.removed_interior;
        ++removed_in_pass_;
        ++stats_.paths[static_cast<int>(remover_->path())];
        note_error();
        note_feature_line();
        requeue_neighbours();
        out = Outcome::Removed;
        if (stats_.removed % 500 == 0) {
            // Busy time, not wall time: a viewer pauses between runs and steps.
            const double busy =
                busy_seconds_ + std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                                              (in_run_ ? batch_start_ : t0))
                                    .count();
            stats_.block_rates.push_back(
                busy > block_busy_start_ ? 500.0 / (busy - block_busy_start_) : 0.0);
            block_busy_start_ = busy;
        }
    } else {
        ++stats_.rejected[static_cast<int>(r)];
        if (opt_.order != Order::Priority && !waiting_flag_[v]) {
            waiting_flag_[v] = 1;
            dirty_[v] = 0;
            waiting_.push_back(v);
        } else if (opt_.order != Order::Priority) {
            dirty_[v] = 0;
        }
        out = Outcome::Rejected;
    }
    if (timed)
        busy_seconds_ +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

Reason SurfaceDecimator::preview(int v, StepRecord& record) {
    if (v < 0 || v >= static_cast<int>(m_.mesh.n_vertices())) return Reason::Frozen;
    return remover_->plan(m_, TriMesh::VertexHandle(v), removal_, criterion_for(v), &record);
}

void SurfaceDecimator::run(const std::function<void(long long, long long)>& progress) {
    long long goal = std::max<long long>(0, alive_ - target_);
    long long tick = 0;
    in_run_ = true;
    if (rounds_pending()) {
        run_parallel(std::max(target_, measure_at_), {});
        if (progress) progress(stats_.removed, goal);
    }
    const auto t0 = batch_start_ = std::chrono::steady_clock::now();
    while (step(nullptr) != Outcome::Finished) {
        if (progress && ++tick % 4096 == 0) progress(stats_.removed, goal);
    }
    busy_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    in_run_ = false;
    if (progress) progress(stats_.removed, goal);
}

void SurfaceDecimator::run_parallel(long long stop_at,
                                    const std::function<bool()>& between_rounds) {
    const bool was_in_run = in_run_;
    in_run_ = true;
    const auto t0 = std::chrono::steady_clock::now();
    if (heap_pending_)
        run_priority_rounds(stop_at, between_rounds);
    else
        run_rounds(stop_at, between_rounds);
    rounds_pending_ = false;
    const auto t1 = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(t1 - t0).count();
    stats_.add_parallel_block_rates(seconds);
    busy_seconds_ += seconds;
    block_busy_start_ = busy_seconds_;
    in_run_ = was_in_run;
}

bool SurfaceDecimator::run_for(double seconds, long long stop_at_vertices,
                               const std::function<bool()>& between_rounds) {
    if (rounds_pending()) {
        run_parallel(std::max({target_, measure_at_, stop_at_vertices}), between_rounds);
        return finished_ || alive_ <= stop_at_vertices;
    }
    in_run_ = true; // one timing for the batch instead of one per step
    const auto t0 = batch_start_ = std::chrono::steady_clock::now();
    const bool over = timed_batch(
        seconds, [&] { return alive_ <= stop_at_vertices || step(nullptr) == Outcome::Finished; });
    busy_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    in_run_ = false;
    return over;
}

void SurfaceDecimator::note_changed_faces() {
    if (!opt_.report_changes) return; // batch runs: nobody redraws
    // An interior removal reuses star faces for its new ones; a boundary removal appends
    // faces, and a full refresh is simpler.
    for (auto f : remover_->star().faces)
        changed_faces_.push_back(f.idx());
    if (remover_->star().boundary) structural_change_ = true;
}

void SurfaceDecimator::take_changed_faces(std::vector<int>& out, bool& structural) {
    structural = structural_change_;
    structural_change_ = false;
    out.clear();
    out.swap(changed_faces_);
}

void SurfaceDecimator::record_history() {
    const Star& s = remover_->star();
    for (auto h : s.loop)
        history_.push_back(h.idx());
    history_.push_back(s.v.idx());
    history_.push_back(static_cast<int>(s.loop.size()));
    // The boundary flag and, above it, the fill's path, so undo can take the path's count back.
    history_.push_back(int(s.boundary) | static_cast<int>(remover_->path()) << 1);
    ++history_entries_;
}

void SurfaceDecimator::count_faces_changed() {
    faces_alive_ += static_cast<long long>(remover_->fresh_faces().size()) -
                    static_cast<long long>(remover_->star().face_count());
}

bool SurfaceDecimator::undo() {
    if (history_entries_ == 0) return false;
    structural_change_ = true; // undo re-creates the old faces under new indices
    auto trailer = history_.end() - 3;
    const int d = trailer[1];
    RemovalUndo u;
    u.vertex = trailer[0];
    u.boundary = (trailer[2] & 1) != 0;
    const int path = trailer[2] >> 1;
    u.loop.assign(trailer - d, trailer);
    history_.erase(trailer - d, history_.end());
    --history_entries_;
    evaluated_ = bounded_ = -1; // the mesh changes under any pricing plan
    std::vector<TriMesh::FaceHandle> deleted, restored;
    faces_alive_ += undo_removal(m_, u, &deleted, &restored);
    criterion_for(u.vertex)->unremoved(deleted, restored);
    ++alive_;
    --stats_.removed;
    if (measures_error_ && measured_ > 0) --measured_; // as the removals count it
    if (!u.boundary) --stats_.removed_interior;
    --stats_.paths[path];
    finished_ = false;
    redo_.push_back(u.vertex);
    // The vertex is a candidate again, first in line; its loop's stars changed, so their
    // prices (and kept fills) are stale.
    if (opt_.order == Order::Priority) {
        for (int w : u.loop)
            if (candidate(w)) mark_stale(w);
        push_priority(u.vertex);
    } else
        current_.push_front(u.vertex);
    return true;
}

Reason SurfaceDecimator::remove(int v, StepRecord* record) {
    Reason r = remove_now(v, record);
    if (r == Reason::None) redo_.clear(); // a new edit: what was undone cannot be redone
    return r;
}

Reason SurfaceDecimator::remove_now(int v, StepRecord* record) {
    if (v < 0 || v >= static_cast<int>(m_.mesh.n_vertices()) || !candidate(v))
        return Reason::Frozen;
    evaluated_ = bounded_ = -1; // remover_ plans now, and its removal changes the mesh
    Reason r = remover_->plan(m_, TriMesh::VertexHandle(v), removal_, criterion_for(v), record);
    if (r != Reason::None) return r;
    remover_->apply(m_, criterion_for(v));
    note_changed_faces();
    count_faces_changed();
    if (opt_.keep_history) record_history();
    --alive_;
    ++stats_.removed;
    if (!remover_->star().boundary) ++stats_.removed_interior;
    ++stats_.paths[static_cast<int>(remover_->path())];
    note_error();
    note_feature_line();
    requeue_neighbours();
    if (record) record->step = ++step_count_;
    return Reason::None;
}

bool SurfaceDecimator::redo() {
    if (redo_.empty()) return false;
    int v = redo_.back();
    redo_.pop_back();
    return remove_now(v, nullptr) == Reason::None;
}

// A run to a target that runs out of candidates while features hold it back goes on
// without them: corners and feature lines then go too, cheapest first, rather than the run
// stopping short of what the user asked for (features on a scan can pin it at twice the
// target). Returns true if the features were on and are now off.
bool SurfaceDecimator::relax_features() {
    const bool has_target = opt_.target_vertices >= 0 || opt_.target_ratio >= 0;
    if (!has_target || !removal_.features || alive_ <= target_) return false;
    removal_.features = nullptr;
    stats_.features_relaxed_at = alive_;
    return true;
}

// A feature vertex's two feature edges were replaced by one: that edge carries the line.
void SurfaceDecimator::note_feature_line() {
    const Star& s = remover_->star();
    if (s.feature) features_.add(s.loop[s.feature_ends[0]].idx(), s.loop[s.feature_ends[1]].idx());
}

// The criterion's error of the removal just applied, for the run's max and mean.
void SurfaceDecimator::note_error() {
    if (!measures_error_) return;
    const double e = diagonal_ > 0 ? remover_->cost() / diagonal_ : 0;
    stats_.max_error = std::max(stats_.max_error, e);
    error_sum_ += e;
    ++measured_;
}

void SurfaceDecimator::start_measuring() {
    two_phase_ = false;
    measure_at_ = -1;
    bool started = false;
    with_threads(opt_.threads, [&] {
        for (auto& c : criteria_)
            started |= c->start_measuring(m_);
    });
    if (!started) return;
    if (criteria_[0]->name() == "guided" && diagonal_ > 0) {
        // From here on: the removed vertices' distance to the surface, then each removal's.
        measures_error_ = true;
        stats_.max_error = std::max(stats_.max_error, criteria_[0]->carried_error() / diagonal_);
    }
    evaluated_ = bounded_ = -1;
    if (opt_.order != Order::Priority) return;
    // Every vertex's price is stale: each is priced (partially) when it first comes up.
    // (Keyed first by its distance to its star's average plane instead, fandisk_large to
    // 15% came out at 0.106% Hausdorff against 0.055%, no faster.)
    std::vector<Entry> entries;
    for (int v = 0; v < static_cast<int>(m_.mesh.n_vertices()); ++v) {
        if (!candidate(v)) continue;
        ++version_[v];
        least_triangle_[v] = kNoTriangle;
        entries.push_back({0.0, v, version_[v], true});
    }
    heap_.assign(std::move(entries));
}

const DecimateStats& SurfaceDecimator::stats() {
    stats_.vertices_final = alive_;
    stats_.elements_final = faces_alive_;
    stats_.seconds = busy_seconds_;
    stats_.has_error = measures_error_;
    stats_.mean_error = measured_ ? error_sum_ / static_cast<double>(measured_) : 0;
    return stats_;
}

} // namespace decimo
