#include "test_meshes.hpp"

#include "decimate/surface_decimator.hpp"
#include "io/surface_io.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <tuple>

namespace decimo::testing {

namespace {

void add_tri(RawMesh& m, int a, int b, int c) {
    m.indices.insert(m.indices.end(), {a, b, c});
    m.face_offsets.push_back(static_cast<int>(m.indices.size()));
}

} // namespace

RawMesh make_wavy_sphere(int subdivisions) {
    RawMesh r = make_sphere(subdivisions);
    for (auto& p : r.points) {
        const double k = 1 + 0.1 * std::sin(5 * p.x) * std::cos(4 * p.y) + 0.05 * std::sin(9 * p.z);
        p = {p.x * k, p.y * k, p.z * k};
    }
    return r;
}

std::vector<std::array<int, 3>> fan_of(const Star& s, int apex) {
    const int d = static_cast<int>(s.loop.size());
    std::vector<std::array<int, 3>> tris;
    for (int i = 1; i + 1 < d; ++i)
        tris.push_back(
            {s.loop[apex].idx(), s.loop[(apex + i) % d].idx(), s.loop[(apex + i + 1) % d].idx()});
    return tris;
}

RawMesh make_sphere(int subdivisions) {
    RawMesh m;
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<Vec3d> p = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                            {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                            {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    std::vector<std::array<int, 3>> f = {
        {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
        {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
        {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    auto norm = [](Vec3d v) {
        double l = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
        return Vec3d{v.x / l, v.y / l, v.z / l};
    };
    for (auto& q : p)
        q = norm(q);
    for (int s = 0; s < subdivisions; ++s) {
        std::map<std::pair<int, int>, int> mid;
        auto midpoint = [&](int a, int b) {
            auto key = std::minmax(a, b);
            auto it = mid.find(key);
            if (it != mid.end()) return it->second;
            Vec3d c{(p[a].x + p[b].x) / 2, (p[a].y + p[b].y) / 2, (p[a].z + p[b].z) / 2};
            p.push_back(norm(c));
            return mid[key] = static_cast<int>(p.size()) - 1;
        };
        std::vector<std::array<int, 3>> g;
        for (auto& tri : f) {
            int a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]),
                c = midpoint(tri[2], tri[0]);
            g.push_back({tri[0], a, c});
            g.push_back({tri[1], b, a});
            g.push_back({tri[2], c, b});
            g.push_back({a, b, c});
        }
        f.swap(g);
    }
    m.points = p;
    for (auto& tri : f)
        add_tri(m, tri[0], tri[1], tri[2]);
    return m;
}

RawMesh make_torus(int nu, int nv) {
    RawMesh m;
    const double R = 1.0, r = 0.35, two_pi = 2 * std::acos(-1.0);
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            double u = two_pi * i / nu, v = two_pi * j / nv;
            m.points.push_back({(R + r * std::cos(v)) * std::cos(u),
                                (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
        }
    auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            add_tri(m, id(i, j), id(i + 1, j), id(i + 1, j + 1));
            add_tri(m, id(i, j), id(i + 1, j + 1), id(i, j + 1));
        }
    return m;
}

RawMesh make_sheet(int nx, int ny, double wave) {
    RawMesh m;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            double x = double(i) / (nx - 1), y = double(j) / (ny - 1);
            m.points.push_back({x, y, wave * std::sin(3 * x) * std::cos(2 * y)});
        }
    for (int j = 0; j + 1 < ny; ++j)
        for (int i = 0; i + 1 < nx; ++i) {
            int a = j * nx + i;
            add_tri(m, a, a + 1, a + nx + 1);
            add_tri(m, a, a + nx + 1, a + nx);
        }
    return m;
}

RawMesh make_bracket(int holes, int res) {
    // Voxel plate (3*holes+1) x 4 x 1 with a 1x2 hole every 3 voxels along x... each hole
    // is one voxel wide, leaving solid bars between, so no two voxels touch by an edge only.
    const int X = 3 * holes + 1, Y = 4, Z = 1;
    auto solid = [&](int x, int y, int z) {
        if (x < 0 || y < 0 || z < 0 || x >= X || y >= Y || z >= Z) return false;
        for (int h = 0; h < holes; ++h)
            if (x == 3 * h + 2 && (y == 1 || y == 2)) return false;
        return true;
    };
    RawMesh m;
    std::map<std::tuple<int, int, int>, int> ids;
    // Grid points at resolution res per voxel edge.
    auto vid = [&](int x, int y, int z) {
        auto key = std::make_tuple(x, y, z);
        auto it = ids.find(key);
        if (it != ids.end()) return it->second;
        m.points.push_back({double(x) / res, double(y) / res, double(z) / res});
        return ids[key] = static_cast<int>(m.points.size()) - 1;
    };
    for (int x = 0; x < X; ++x)
        for (int y = 0; y < Y; ++y)
            for (int z = 0; z < Z; ++z) {
                if (!solid(x, y, z)) continue;
                for (int axis = 0; axis < 3; ++axis)
                    for (int dir = -1; dir <= 1; dir += 2) {
                        int n[3] = {x, y, z};
                        n[axis] += dir;
                        if (solid(n[0], n[1], n[2])) continue;
                        // Face on plane axis at (coordinate + (dir > 0)), subdivided res x res.
                        int u = (axis + 1) % 3, w = (axis + 2) % 3;
                        int base[3] = {x * res, y * res, z * res};
                        base[axis] += dir > 0 ? res : 0;
                        for (int a = 0; a < res; ++a)
                            for (int b = 0; b < res; ++b) {
                                int c[4][3];
                                for (int k = 0; k < 4; ++k) {
                                    for (int q = 0; q < 3; ++q)
                                        c[k][q] = base[q];
                                    c[k][u] += a + (k == 1 || k == 2);
                                    c[k][w] += b + (k >= 2);
                                }
                                int i0 = vid(c[0][0], c[0][1], c[0][2]),
                                    i1 = vid(c[1][0], c[1][1], c[1][2]);
                                int i2 = vid(c[2][0], c[2][1], c[2][2]),
                                    i3 = vid(c[3][0], c[3][1], c[3][2]);
                                // u x w points along +axis; flip for the negative side.
                                if (dir > 0) {
                                    add_tri(m, i0, i1, i2);
                                    add_tri(m, i0, i2, i3);
                                } else {
                                    add_tri(m, i0, i2, i1);
                                    add_tri(m, i0, i3, i2);
                                }
                            }
                    }
            }
    return m;
}

std::vector<Vec3d> make_cube_points(int n, uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<Vec3d> p;
    for (int c = 0; c < 8; ++c)
        p.push_back({double(c & 1), double((c >> 1) & 1), double((c >> 2) & 1)});
    while (static_cast<int>(p.size()) < n)
        p.push_back({u(rng), u(rng), u(rng)});
    return p;
}

std::vector<std::array<int, 3>> canonical_triangles(const std::vector<int>& faces) {
    std::vector<std::array<int, 3>> t;
    for (size_t i = 0; i + 2 < faces.size(); i += 3) {
        std::array<int, 3> a{faces[i], faces[i + 1], faces[i + 2]};
        std::rotate(a.begin(), std::min_element(a.begin(), a.end()), a.end());
        t.push_back(a);
    }
    std::sort(t.begin(), t.end());
    return t;
}

SurfaceMesh coarsened_by_plane(const RawMesh& raw, double feature_angle) {
    SurfaceMesh m = build_surface(raw, "mesh");
    DecimateOptions coarsen;
    coarsen.criterion = "plane";
    coarsen.target_ratio = 0.3;
    coarsen.feature_angle = feature_angle;
    SurfaceDecimator(m, coarsen).run();
    return m;
}

} // namespace decimo::testing
