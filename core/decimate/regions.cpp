#include "decimate/regions.hpp"

#include "io/input_error.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace decimo {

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

Vec3d vec3(const nlohmann::json& j, const std::string& path, const char* what) {
    if (!j.is_array() || j.size() < 2 || j.size() > 3)
        throw InputError(path, std::string(what) + " must be an array of 2 or 3 numbers");
    double c[3] = {0, 0, 0};
    for (size_t i = 0; i < j.size(); ++i) {
        if (!j[i].is_number()) throw InputError(path, std::string(what) + " must hold numbers");
        c[i] = j[i].get<double>();
        if (!std::isfinite(c[i])) throw InputError(path, std::string(what) + " is not finite");
    }
    return {c[0], c[1], c[2]};
}

} // namespace

namespace {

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
        g.name = r.value("name", where);
        if (r.contains("box")) {
            g.shape = Region::Shape::Box;
            g.lo = vec3(r["box"].value("min", nlohmann::json()), path, "box.min");
            g.hi = vec3(r["box"].value("max", nlohmann::json()), path, "box.max");
        } else if (r.contains("sphere")) {
            g.shape = Region::Shape::Sphere;
            g.centre = vec3(r["sphere"].value("center", nlohmann::json()), path, "sphere.center");
            if (!r["sphere"].contains("radius") || !r["sphere"]["radius"].is_number())
                throw InputError(path, where + ": sphere.radius must be a number");
            g.radius = r["sphere"]["radius"].get<double>();
        } else if (r.contains("vertices")) {
            g.shape = Region::Shape::Vertices;
            if (!r["vertices"].is_array())
                throw InputError(path, where + ": vertices must be an array");
            for (const auto& v : r["vertices"]) {
                if (!v.is_number_integer() || v.get<long long>() < 0)
                    throw InputError(path, where + ": vertex ids must be non-negative integers");
                g.vertices.push_back(v.get<int>());
            }
            std::sort(g.vertices.begin(), g.vertices.end());
        } else {
            throw InputError(path, where + " needs a \"box\", \"sphere\" or \"vertices\" entry");
        }
        g.frozen = r.value("frozen", false);
        g.hidden = r.value("hidden", false);
        if (r.contains("criterion")) {
            if (!r["criterion"].is_string())
                throw InputError(path, where + ": criterion must be a string");
            g.criterion = r["criterion"].get<std::string>();
            if (g.criterion != "pathological" && g.criterion != "plane" &&
                g.criterion != "original")
                throw InputError(path, where + ": unknown criterion '" + g.criterion + "'");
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

std::vector<Region> load_regions(const std::string& path) {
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
        arr.push_back(r);
    }
    return nlohmann::json{{"regions", arr}}.dump(2) + "\n";
}

} // namespace decimo
