// Removal by flips of a vertex's link edges (link_flips.hpp), on a star no fill removes.
#include "decimate/link_flips.hpp"
#include "decimate/volume_decimator.hpp"
#include "io/volume_io.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace decimo;

namespace {

// Met while decimating TetGen's mesh of CGAL's anchor: vertex 0 (a star of 44 tets, its
// link almost all on the boundary) with every tet round a link vertex, 210 in all. Neither
// the thesis's fill, a collapse nor the flips inside the star removes vertex 0.
TetMesh hard_star() {
    return load_volume(std::string(DECIMO_SOURCE_DIR) + "/tests/data/link-flip-star.node");
}

// As vertex sets: a redo may make the same tets with their vertices in another even order.
std::vector<std::array<int, 4>> tet_sets(const TetMesh& m) {
    std::vector<std::array<int, 4>> out;
    for (size_t t = 0; t < m.tets.size(); ++t)
        if (m.alive[t]) {
            out.push_back(m.tets[t]);
            std::sort(out.back().begin(), out.back().end());
        }
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<std::array<int, 4>> sorted_tets(const TetMesh& m) {
    std::vector<std::array<int, 4>> out;
    for (size_t t = 0; t < m.tets.size(); ++t)
        if (m.alive[t]) out.push_back(m.tets[t]); // undo and redo restore them exactly
    std::sort(out.begin(), out.end());
    return out;
}

VolumeRemovalOptions fallbacks() {
    VolumeRemovalOptions o;
    o.fallback = true;
    o.allow_element_increase = true;
    return o;
}

} // namespace

TEST(LinkFlips, AStarNoFillRemovesGoesAfterFlipsOfItsLinkEdges) {
    TetMesh m = hard_star();
    ASSERT_FALSE(m.boundary[0]);
    const auto boundary = boundary_by_position(m);
    const double volume = total_volume(m);
    VolumeRemover r;
    ASSERT_NE(r.plan(m, 0, fallbacks(), nullptr), Reason::None);

    std::vector<LinkFlip> done;
    LinkFlipScratch s;
    ASSERT_TRUE(remove_by_link_flips(m, 0, kept_edge_keys(m), done, s, [&] {
        return r.plan(m, 0, fallbacks(), nullptr) == Reason::None;
    }));
    EXPECT_FALSE(done.empty());
    r.apply(m);
    EXPECT_LT(m.vertex_tet[0], 0);
    const auto problems = check_volume(m);
    EXPECT_TRUE(problems.empty()) << problems.front();
    EXPECT_EQ(boundary_by_position(m), boundary);
    EXPECT_NEAR(total_volume(m), volume, 1e-12 * volume);
}

TEST(LinkFlips, ASearchThatFailsLeavesTheMeshAsItWas) {
    TetMesh m = hard_star();
    const auto before = sorted_tets(m);
    std::vector<LinkFlip> done;
    LinkFlipScratch s;
    int asked = 0;
    EXPECT_FALSE(remove_by_link_flips(m, 0, kept_edge_keys(m), done, s, [&] {
        ++asked;
        return false;
    }));
    EXPECT_GT(asked, 0); // the search did flip, and undid it
    EXPECT_TRUE(done.empty());
    EXPECT_EQ(sorted_tets(m), before);
    EXPECT_TRUE(check_volume(m).empty());
}

TEST(LinkFlips, AKeptEdgeIsNeverFlipped) {
    TetMesh m = hard_star();
    VolumeRemover r;
    r.plan(m, 0, fallbacks(), nullptr);
    const TetStar star = r.star();
    // Every edge of the star's link faces kept, as a kept triangle.
    for (const auto& f : star.link_faces)
        m.kept_elements.push_back({{star.link[f[0]], star.link[f[1]], star.link[f[2]]}, 3, 1});
    const auto kept = kept_edge_keys(m);
    LinkFlipScratch s;
    LinkFlip flip;
    int flippable = 0;
    for (size_t i = 0; i < star.link_faces.size(); ++i) {
        const int a = star.link[star.link_faces[i][0]], b = star.link[star.link_faces[i][1]];
        EXPECT_EQ(link_edge_ring(m, star.tets[i], a, b, kept, s), 0);
        EXPECT_FALSE(flip_link_edge(m, star.tets[i], a, b, 0, kept, flip, s));
        flippable += link_edge_ring(m, star.tets[i], a, b, {}, s) > 0;
    }
    EXPECT_GT(flippable, 0); // without the kept edges some are flippable
}

// Through the decimator: a fallback pass removes vertex 0 by link flips, and the history
// puts the flips back too.
TEST(LinkFlips, TheDecimatorUsesThemAndUndoesThem) {
    TetMesh m = hard_star();
    const auto before = sorted_tets(m);
    DecimateOptions opt;
    opt.keep_history = true;
    VolumeDecimator d(m, opt);
    d.run();
    EXPECT_LT(m.vertex_tet[0], 0);
    EXPECT_GT(d.stats().paths[static_cast<int>(RemovalPath::LinkFlips)], 0);
    EXPECT_TRUE(check_volume(m).empty());
    const auto after = tet_sets(m);
    while (d.undo()) {
    }
    EXPECT_EQ(sorted_tets(m), before);
    while (d.redo()) {
    }
    EXPECT_EQ(tet_sets(m), after);
    EXPECT_LT(m.vertex_tet[0], 0);
    EXPECT_TRUE(check_volume(m).empty());
}
