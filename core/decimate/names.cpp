// String names of the core enums, used in stats JSON, CLI messages and the GUI.
#include "decimate/step_record.hpp"
#include "mesh/tri_mesh.hpp"

namespace decimo {

const char* to_string(MeshKind k) {
    switch (k) {
    case MeshKind::Planar:
        return "planar";
    case MeshKind::Surface:
        return "surface";
    case MeshKind::Volume:
        return "volume";
    }
    return "unknown";
}

const char* to_string(Reason r) {
    switch (r) {
    case Reason::None:
        return "none";
    case Reason::Boundary:
        return "boundary";
    case Reason::Frozen:
        return "frozen";
    case Reason::NonManifold:
        return "non_manifold";
    case Reason::Criterion:
        return "criterion";
    case Reason::ProjectionDegenerate:
        return "projection_degenerate";
    case Reason::Classification:
        return "classification";
    case Reason::CountMismatch:
        return "count_mismatch";
    case Reason::EdgeExists:
        return "edge_exists";
    case Reason::Flipped:
        return "flipped";
    case Reason::MeasureChanged:
        return "measure_changed";
    case Reason::OriginalDistance:
        return "original_distance";
    case Reason::ElementIncrease:
        return "element_increase";
    case Reason::Feature:
        return "feature";
    case Reason::Quality:
        return "quality";
    }
    return "unknown";
}

const char* to_string(RemovalPath p) {
    switch (p) {
    case RemovalPath::None:
        return "none";
    case RemovalPath::Delaunay:
        return "delaunay";
    case RemovalPath::Fallback:
        return "fallback";
    case RemovalPath::Collapse:
        return "collapse";
    case RemovalPath::Fan:
        return "fan";
    case RemovalPath::Shape:
        return "shape";
    case RemovalPath::Flips:
        return "flips";
    case RemovalPath::LinkFlips:
        return "link_flips";
    case RemovalPath::LeastCost:
        return "least_cost";
    }
    return "unknown";
}

} // namespace decimo
