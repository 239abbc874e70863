#include "decimate/regions.hpp"

#include "io/input_error.hpp"
#include "io/path_checks.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

namespace decimo {

bool is_criterion_name(const std::string& name) {
    for (const char* known :
         {"pathological", "plane", "original", "guided", "quadric", "quality", "scalar"})
        if (name == known) return true;
    return false;
}

std::vector<std::string> criterion_list(const std::string& list) {
    std::vector<std::string> out;
    for (size_t start = 0; start < list.size();) {
        size_t comma = list.find(',', start);
        if (comma == std::string::npos) comma = list.size();
        out.push_back(list.substr(start, comma - start));
        start = comma + 1;
    }
    return out;
}

bool Region::contains(int id, const Vec3d& p) const {
    switch (shape) {
    case Shape::Box:
        return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z &&
               p.z <= hi.z;
    case Shape::Sphere: {
        double dx = p.x - centre.x, dy = p.y - centre.y, dz = p.z - centre.z;
        return dx * dx + dy * dy + dz * dz <= radius * radius;
    }
    case Shape::Vertices:
        return std::binary_search(vertices.begin(), vertices.end(), id);
    }
    return false;
}

namespace {

Vec3d vec3(const nlohmann::json& j, const std::string& path, const std::string& what) {
    if (!j.is_array() || j.size() < 2 || j.size() > 3)
        throw InputError(path, what + " must be an array of 2 or 3 numbers");
    double c[3] = {0, 0, 0};
    for (size_t i = 0; i < j.size(); ++i) {
        if (!j[i].is_number()) throw InputError(path, what + " must hold numbers");
        c[i] = j[i].get<double>();
        if (!std::isfinite(c[i])) throw InputError(path, what + " is not finite");
    }
    return {c[0], c[1], c[2]};
}

void require_keys(const nlohmann::json& obj, std::initializer_list<const char*> known,
                  const std::string& path, const std::string& where) {
    for (const auto& [key, value] : obj.items()) {
        bool ok = false;
        for (const char* k : known)
            ok = ok || key == k;
        if (!ok) throw InputError(path, where + ": unknown key \"" + key + "\"");
    }
}

std::vector<Region> parse_regions_unchecked(const std::string& text, const std::string& path) {
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw InputError(path, std::string("invalid JSON: ") + e.what());
    }
    if (!doc.is_object() || !doc.contains("regions") || !doc["regions"].is_array())
        throw InputError(path, "expected an object with a \"regions\" array");
    std::vector<Region> out;
    int k = 0;
    for (const auto& r : doc["regions"]) {
        std::string where = "region " + std::to_string(k++);
        if (!r.is_object()) throw InputError(path, where + " is not an object");
        Region g;
        if (r.contains("name")) {
            if (!r["name"].is_string()) throw InputError(path, where + ": name must be a string");
            g.name = r["name"].get<std::string>();
            where += " ('" + g.name + "')";
        } else {
            g.name = where;
        }
        // A misspelt key would otherwise be ignored and the region silently do less.
        require_keys(r,
                     {"name", "box", "sphere", "vertices", "frozen", "hidden", "criterion",
                      "tolerance", "min_dihedral", "scalar_tolerance"},
                     path, where);
        if (r.contains("box") + r.contains("sphere") + r.contains("vertices") > 1)
            throw InputError(path,
                             where + " has more than one of \"box\", \"sphere\", \"vertices\"");
        if (r.contains("box")) {
            g.shape = Region::Shape::Box;
            const auto& b = r["box"];
            if (!b.is_object()) throw InputError(path, where + ": box must be an object");
            require_keys(b, {"min", "max"}, path, where + ": box");
            g.lo = vec3(b.value("min", nlohmann::json()), path, where + ": box.min");
            g.hi = vec3(b.value("max", nlohmann::json()), path, where + ": box.max");
            const double lo[3] = {g.lo.x, g.lo.y, g.lo.z}, hi[3] = {g.hi.x, g.hi.y, g.hi.z};
            for (int i = 0; i < 3; ++i)
                if (lo[i] > hi[i])
                    throw InputError(path, where + ": box is inverted (box.min." + "xyz"[i] +
                                               " > box.max." + "xyz"[i] + ")");
            if (lo[0] == hi[0] && lo[1] == hi[1] && lo[2] == hi[2])
                throw InputError(path, where + ": box is empty (box.min == box.max)");
        } else if (r.contains("sphere")) {
            g.shape = Region::Shape::Sphere;
            const auto& sp = r["sphere"];
            if (!sp.is_object()) throw InputError(path, where + ": sphere must be an object");
            require_keys(sp, {"center", "radius"}, path, where + ": sphere");
            g.centre = vec3(sp.value("center", nlohmann::json()), path, where + ": sphere.center");
            if (!sp.contains("radius") || !sp["radius"].is_number())
                throw InputError(path, where + ": sphere.radius must be a number");
            g.radius = sp["radius"].get<double>();
            if (!(g.radius > 0) || !std::isfinite(g.radius))
                throw InputError(path, where + ": sphere.radius must be positive and finite");
        } else if (r.contains("vertices")) {
            g.shape = Region::Shape::Vertices;
            if (!r["vertices"].is_array())
                throw InputError(path, where + ": vertices must be an array");
            for (const auto& v : r["vertices"]) {
                if (!v.is_number_integer() || v.get<long long>() < 0)
                    throw InputError(path, where + ": vertex ids must be non-negative integers");
                if (v.get<long long>() > std::numeric_limits<int>::max())
                    throw InputError(path, where + ": vertex id " + v.dump() + " is out of range");
                g.vertices.push_back(v.get<int>());
            }
            std::sort(g.vertices.begin(), g.vertices.end());
        } else {
            throw InputError(path, where + " needs a \"box\", \"sphere\" or \"vertices\" entry");
        }
        for (const char* flag : {"frozen", "hidden"})
            if (r.contains(flag) && !r[flag].is_boolean())
                throw InputError(path, where + ": " + flag + " must be true or false");
        g.frozen = r.value("frozen", false);
        g.hidden = r.value("hidden", false);
        if (r.contains("criterion")) {
            if (!r["criterion"].is_string())
                throw InputError(path, where + ": criterion must be a string");
            g.criterion = r["criterion"].get<std::string>();
            for (const std::string& c : criterion_list(g.criterion))
                if (!is_criterion_name(c))
                    throw InputError(path, where + ": unknown criterion '" + c + "'");
        }
        if (r.contains("min_dihedral")) {
            const auto& d = r["min_dihedral"];
            if (!d.is_number() || d.get<double>() < 0 || d.get<double>() > 70.6)
                throw InputError(path, where + ": min_dihedral must be a number of degrees in "
                                               "[0, 70.6]");
            g.min_dihedral = d.get<double>();
        }
        if (r.contains("scalar_tolerance")) {
            if (!r["scalar_tolerance"].is_number() || r["scalar_tolerance"].get<double>() < 0)
                throw InputError(path, where + ": scalar_tolerance must be a non-negative number");
            g.scalar_tolerance = r["scalar_tolerance"].get<double>();
        }
        if (r.contains("tolerance")) {
            if (!r["tolerance"].is_number() || r["tolerance"].get<double>() < 0)
                throw InputError(path, where + ": tolerance must be a non-negative number");
            g.tolerance = r["tolerance"].get<double>();
        }
        out.push_back(std::move(g));
    }
    return out;
}

} // namespace

std::vector<Region> parse_regions(const std::string& text, const std::string& path) {
    try {
        return parse_regions_unchecked(text, path);
    } catch (const nlohmann::json::exception& e) {
        // Wrong types inside an otherwise valid document (a number where a box goes).
        throw InputError(path, std::string("malformed regions: ") + e.what());
    }
}

void validate_regions(const std::vector<Region>& regions, size_t vertex_count, bool volume,
                      const std::string& path) {
    for (size_t k = 0; k < regions.size(); ++k) {
        const Region& g = regions[k];
        std::string where = "region " + std::to_string(k);
        if (g.name != where) where += " ('" + g.name + "')";
        if (!g.vertices.empty() && static_cast<size_t>(g.vertices.back()) >= vertex_count)
            throw InputError(path, where + ": vertex id " + std::to_string(g.vertices.back()) +
                                       " is out of range (the mesh has " +
                                       std::to_string(vertex_count) + " vertices)");
        const auto criteria = criterion_list(g.criterion);
        auto has = [&](const char* c) {
            return std::find(criteria.begin(), criteria.end(), c) != criteria.end();
        };
        for (const std::string& c : criteria) {
            const bool volume_only = c == "quality",
                       surface_only = c == "plane" || c == "original" || c == "quadric";
            if ((volume && surface_only) || (!volume && volume_only))
                throw InputError(path, where + ": criterion '" + c + "' does not apply to " +
                                           (volume ? "tetrahedral" : "surface") + " meshes");
        }
        if (!volume && criteria.size() > 1)
            throw InputError(path, where + ": a surface region takes one criterion");
        if (!volume && (g.min_dihedral || g.scalar_tolerance))
            throw InputError(path, where + ": min_dihedral and scalar_tolerance apply to "
                                           "tetrahedral meshes only");
        if (volume && g.min_dihedral && !has("quality"))
            throw InputError(path, where + ": min_dihedral needs the criterion quality");
        if (volume && (g.tolerance || g.scalar_tolerance) && !has("scalar"))
            throw InputError(path, where + ": a tolerance on tets needs the criterion scalar");
    }
}

std::vector<Region> load_regions(const std::string& path) {
    require_input_file(path);
    std::ifstream in(path);
    if (!in) throw InputError(path, "cannot open regions file");
    std::stringstream ss;
    ss << in.rdbuf();
    return parse_regions(ss.str(), path);
}

std::string regions_to_json(const std::vector<Region>& regions) {
    nlohmann::json arr = nlohmann::json::array();
    for (const auto& g : regions) {
        nlohmann::json r;
        r["name"] = g.name;
        switch (g.shape) {
        case Region::Shape::Box:
            r["box"] = {{"min", {g.lo.x, g.lo.y, g.lo.z}}, {"max", {g.hi.x, g.hi.y, g.hi.z}}};
            break;
        case Region::Shape::Sphere:
            r["sphere"] = {{"center", {g.centre.x, g.centre.y, g.centre.z}}, {"radius", g.radius}};
            break;
        case Region::Shape::Vertices:
            r["vertices"] = g.vertices;
            break;
        }
        if (g.frozen) r["frozen"] = true;
        if (g.hidden) r["hidden"] = true;
        if (!g.criterion.empty()) r["criterion"] = g.criterion;
        if (g.tolerance) r["tolerance"] = *g.tolerance;
        if (g.min_dihedral) r["min_dihedral"] = *g.min_dihedral;
        if (g.scalar_tolerance) r["scalar_tolerance"] = *g.scalar_tolerance;
        arr.push_back(r);
    }
    return nlohmann::json{{"regions", arr}}.dump(2) + "\n";
}

} // namespace decimo
