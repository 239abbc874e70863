// Counters of a decimation run: what `--stats` writes and the GUI's panels plot.
#pragma once

#include "decimate/step_record.hpp"

#include "mesh/tet_quality.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace decimo {

// What the attempts' plans built: local tessellation sizes summed over the attempts that
// built one (a least-cost fill and the other shortcuts build none), and loop (or link)
// sizes summed over every attempt.
struct PlanSizes {
    long long local_simplices = 0, local_tessellations = 0, loop_vertices = 0;
    void add(size_t local, size_t loop) {
        local_simplices += static_cast<long long>(local);
        local_tessellations += local > 0;
        loop_vertices += static_cast<long long>(loop);
    }
    void add(const PlanSizes& o) {
        local_simplices += o.local_simplices;
        local_tessellations += o.local_tessellations;
        loop_vertices += o.loop_vertices;
    }
    double mean_local() const {
        return local_tessellations ? double(local_simplices) / local_tessellations : 0.0;
    }
};

struct DecimateStats {
    std::string kind;
    long long vertices_initial = 0, vertices_final = 0;
    long long boundary_vertices = 0, interior_vertices_initial = 0;
    long long elements_initial = 0, elements_final = 0;
    long long removed = 0, removed_interior = 0, attempts = 0;
    std::array<long long, kReasonCount> rejected{};
    std::array<long long, kPathCount> paths{}; // by RemovalPath
    long long passes = 0;
    // --order rounds: the threads that ran the parts, and the removals the parts made (the
    // rest came from the sequential tail).
    int threads = 1;
    long long parallel_removed = 0;
    long long fallback_passes = 0;          // volumes: passes with the fallbacks on
    std::vector<long long> region_vertices; // per region of the options: vertices it holds
    int max_incident_initial = 0;
    std::vector<long long> incident_histogram; // initial: count of vertices by incident elements
    double seconds = 0;
    std::vector<double> block_rates; // removals per second for each block of 500 removals
    PlanSizes plans;
    // Surfaces with a distance criterion: the achieved error, as fractions of the
    // bounding-box diagonal (max over the removals, mean over the removed vertices).
    double max_error = 0, mean_error = 0;
    bool has_error = false;
    // Surfaces run to a target: the vertex count at which features were let go because
    // nothing else could be removed (-1: never).
    long long features_relaxed_at = -1;
    // Volumes (Tables 6.1-6.3)
    std::vector<long long> element_increase_per_pass;
    std::optional<TetQuality> quality_initial, quality_final; // final: once a run is over

    double removals_per_second() const { return seconds > 0 ? removed / seconds : 0; }
    // After parallel rounds that took `rounds_seconds`: one rate for all their blocks of
    // 500, since they ran at once, not one after another.
    void add_parallel_block_rates(double rounds_seconds) {
        for (long long b = 0; b < parallel_removed / 500; ++b)
            block_rates.push_back(rounds_seconds > 0 ? parallel_removed / rounds_seconds : 0);
    }
    std::string to_json() const;
};

} // namespace decimo
