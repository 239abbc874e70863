// meshoptimizer's meshopt_simplify as a peer for surface_peers.sh (optional: built only
// when Debian's libmeshoptimizer-dev is installed). Reads a surface with Decimo's reader,
// simplifies to KEEP of its vertices and writes the used vertices and the triangles.
//   meshopt_peer IN OUT KEEP   (prints the simplification's seconds on stdout)
#include "io/surface_io.hpp"

#include <meshoptimizer.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <vector>

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: meshopt_peer IN OUT KEEP\n");
        return 2;
    }
    const double keep = std::atof(argv[3]);
    decimo::SurfaceMesh m = decimo::load_surface(argv[1]);
    std::vector<decimo::Vec3d> points;
    std::vector<int> faces;
    decimo::compact_surface(m, points, faces);
    std::vector<float> xyz;
    for (const auto& p : points)
        xyz.insert(xyz.end(), {float(p.x), float(p.y), float(p.z)});
    std::vector<unsigned> in(faces.begin(), faces.end()), out(in.size());
    // A vertex count goal as triangles (about two per vertex on a closed surface), with the
    // border locked, as Decimo keeps boundaries; no error bound, so the count decides.
    const size_t target = static_cast<size_t>(in.size() * keep) / 3 * 3;
    const auto t0 = std::chrono::steady_clock::now();
    const size_t n =
        meshopt_simplify(out.data(), in.data(), in.size(), xyz.data(), points.size(),
                         3 * sizeof(float), target, 1.0f, meshopt_SimplifyLockBorder, nullptr);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out.resize(n);
    std::vector<int> remap(points.size(), -1);
    std::vector<unsigned> used;
    for (unsigned& v : out) {
        if (remap[v] < 0) remap[v] = static_cast<int>(used.size()), used.push_back(v);
        v = static_cast<unsigned>(remap[v]);
    }
    std::ofstream o(argv[2]);
    o << "OFF\n" << used.size() << ' ' << out.size() / 3 << " 0\n";
    for (unsigned v : used)
        o << points[v].x << ' ' << points[v].y << ' ' << points[v].z << '\n';
    for (size_t t = 0; t < out.size(); t += 3)
        o << "3 " << out[t] << ' ' << out[t + 1] << ' ' << out[t + 2] << '\n';
    std::printf("%.4f\n", seconds);
    return o ? 0 : 1;
}
