// The reference for plans that rank fills by shape and check them best first: a criterion
// that says it prices each fill but gives every fill the same price, so a plan with it
// weighs every fill in turn, checks each and chooses by shape.
#pragma once

#include "decimate/criteria.hpp"
#include "decimate/feature_edges.hpp"
#include "decimate/surface_removal.hpp"

#include <gtest/gtest.h>

#include <string>

namespace decimo::testing {

struct SamePriceForEveryFill final : Criterion {
    std::string name() const override { return "same"; }
    double value(const SurfaceMesh&, const Star&) const override { return 0; }
    bool accepts(const SurfaceMesh&, const Star&) const override { return true; }
    bool prices_fill() const override { return true; }
    double cost(const SurfaceMesh&, const Star&, NewTriangles, double) override { return 0; }
};

// Plans every vertex of m with `criterion` and with SamePriceForEveryFill (the best fill,
// m's features at feature_angle); both must give the same verdict. For each vertex both
// plans remove, compare(v, ranked, reference) with the two records.
template <class Compare>
void plan_against_same_price(const SurfaceMesh& m, double feature_angle, Criterion& criterion,
                             Compare&& compare) {
    FeatureEdges features;
    features.find(m.mesh, feature_angle);
    RemovalOptions opt;
    opt.best_fill = true;
    opt.features = &features;
    SamePriceForEveryFill same;
    SurfaceRemover ranked, every;
    StepRecord a, b;
    for (auto v : m.mesh.vertices()) {
        const Reason ra = ranked.plan(m, v, opt, &criterion, &a);
        const Reason rb = every.plan(m, v, opt, &same, &b);
        ASSERT_EQ(ra, rb) << "vertex " << v.idx();
        if (ra == Reason::None) compare(v.idx(), a, b);
    }
}

} // namespace decimo::testing
