// Builds every shape of generated_shapes.h and prints its statistics.
// Returns nonzero if a shape fails to build or does not match its own
// declared genus / closedness / connectivity / orientation.
//
//   g++ -O2 -std=c++17 generated_shapes_check.cpp -o shapes_check -lgmp -lmpfr

#include "generated_shapes.h"

#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <utility>
#include <vector>

int main() {
  using namespace gcs_test;
  std::vector<std::pair<std::string, std::function<Shape()>>> makers = {
      {"sphere", [] { return sphere(); }},
      {"capsule", [] { return capsule(); }},
      {"torus", [] { return torus(); }},
      {"genus2", [] { return genus2(); }},
      {"genus5", [] { return genus5(); }},
      {"tube_junction_3", [] { return tube_junction(3); }},
      {"tube_junction_4", [] { return tube_junction(4); }},
      {"tube_junction_5", [] { return tube_junction(5); }},
      {"tube_junction_6", [] { return tube_junction(6); }},
  };

  int failures = 0;
  double total = 0;
  std::printf("%-16s %7s %7s %5s %5s %6s %5s %6s %6s %6s %8s %9s\n", "name", "V", "F", "genus", "want", "closed",
              "comps", "volume", "leaves", "plines", "time[s]", "mean_edge");
  for (const auto& mk : makers) {
    const auto t0 = std::chrono::steady_clock::now();
    Shape s;
    try {
      s = mk.second();
    } catch (const std::exception& e) {
      std::printf("%-16s FAILED: %s\n", mk.first.c_str(), e.what());
      ++failures;
      continue;
    }
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    total += dt;
    const Mesh_topology t = mesh_topology(s.mesh);
    bool ok = t.closed && t.manifold && t.components == 1 && t.genus == s.genus && t.volume > 0 &&
              !s.skeleton.empty();
    for (const auto& pl : s.skeleton) ok = ok && !pl.points.empty() && pl.points.size() == pl.radius.size();
    std::printf("%-16s %7zu %7zu %5d %5d %6s %5zu %6s %6d %6zu %8.3f %9.4f%s\n", s.name.c_str(), t.vertices, t.faces,
                t.genus, s.genus, t.closed ? "yes" : "NO", t.components, t.volume > 0 ? "+" : "-", s.leaves,
                s.skeleton.size(), dt, t.mean_edge, ok ? "" : "  <-- FAIL");
    if (!ok) ++failures;
  }
  std::printf("total build time %.3f s, %d failure(s)\n", total, failures);
  return failures == 0 ? 0 : 1;
}
