#include "decimate/decimate_stats.hpp"

#include <nlohmann/json.hpp>

namespace decimo {

std::string DecimateStats::to_json() const {
    nlohmann::json j;
    j["kind"] = kind;
    j["vertices_initial"] = vertices_initial;
    j["vertices_final"] = vertices_final;
    j["boundary_vertices"] = boundary_vertices;
    j["interior_vertices_initial"] = interior_vertices_initial;
    j["removed"] = removed;
    j["removed_pct_initial"] = vertices_initial ? 100.0 * removed / vertices_initial : 0.0;
    j["removed_pct_interior"] =
        interior_vertices_initial ? 100.0 * removed_interior / interior_vertices_initial : 0.0;
    j["elements_initial"] = elements_initial;
    j["elements_final"] = elements_final;
    nlohmann::json rej = nlohmann::json::object();
    for (int r = 1; r < kReasonCount; ++r)
        if (rejected[r]) rej[to_string(static_cast<Reason>(r))] = rejected[r];
    j["rejected"] = rej;
    j["passes"] = passes;
    j["threads"] = threads;
    j["parallel_removed"] = parallel_removed;
    if (kind == "volume") j["fallback_passes"] = fallback_passes;
    j["max_incident_initial"] = max_incident_initial;
    j["seconds"] = seconds;
    j["removals_per_second"] = removals_per_second();
    nlohmann::json paths_j = nlohmann::json::object();
    for (int p = 1; p < kPathCount; ++p)
        paths_j[to_string(static_cast<RemovalPath>(p))] = paths[p];
    j["paths"] = paths_j;
    if (features_relaxed_at >= 0) j["features_relaxed_at_vertices"] = features_relaxed_at;
    if (has_error) {
        j["max_error"] = max_error;
        j["mean_error"] = mean_error;
    }
    j["region_vertices"] = region_vertices;
    j["attempts"] = attempts;
    j["mean_local_simplices"] = plans.mean_local();
    j["mean_loop_size"] = attempts ? double(plans.loop_vertices) / attempts : 0.0;
    j["incident_histogram"] = incident_histogram;
    j["block_rates"] = block_rates;
    if (kind == "volume") {
        j["tets_initial"] = elements_initial;
        j["tets_final"] = elements_final;
        j["tets_removed_pct"] =
            elements_initial ? 100.0 * (elements_initial - elements_final) / elements_initial : 0.0;
        j["element_increase_rejections_per_pass"] = element_increase_per_pass;
        long long mx = 0;
        for (long long v : element_increase_per_pass)
            mx = std::max(mx, v);
        j["max_element_increase_rejections_per_pass"] = mx;
        auto quality = [](const TetQuality& q) {
            return nlohmann::json{{"min_dihedral_deg", q.min_dihedral_deg},
                                  {"max_dihedral_deg", q.max_dihedral_deg},
                                  {"min_radius_ratio", q.min_radius_ratio},
                                  {"mean_radius_ratio", q.mean_radius_ratio},
                                  {"radius_ratio_deciles", q.radius_ratio_deciles}};
        };
        if (quality_initial) j["quality_initial"] = quality(*quality_initial);
        if (quality_final) j["quality_final"] = quality(*quality_final);
    }
    return j.dump(2) + "\n";
}

} // namespace decimo
