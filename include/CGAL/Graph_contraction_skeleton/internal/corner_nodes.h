// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Algorithm 1, line 7 (refinement), after the medial edge subdivision: the
// node at a tube's bend moves to the corner, where the axes of the straight
// stretches on either side meet.
//
// Where a tube turns a corner (a rectangular loop, a ladder's rail, an elbow)
// the depth has a ridge along each stretch's axis, and nothing marks the
// corner on it: the bend's node sits wherever its piece's cross-section and
// the edge subdivision's climb left it, up to a radius from the corner, and
// its edges cut the corner by a different amount on every copy of the mesh.
// The lines fitted to the nodes of the two stretches cross at the corner.
// A junction is a corner of three arms or more: where every arm's line is
// long enough to trust, its node moves to the point nearest all of them.

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_CORNER_NODES_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_CORNER_NODES_H

#include <CGAL/Graph_contraction_skeleton/internal/Lloyd_clustering.h>
#include <CGAL/Graph_contraction_skeleton/internal/Refined_skeleton.h>
#include <CGAL/Graph_contraction_skeleton/internal/axis_lines.h>
#include <CGAL/Graph_contraction_skeleton/internal/point_geometry.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Graph_contraction_skeleton {
namespace internal {

/// Moves nodes of two edges in `r` whose arms turn by more than `min_turn`
/// radians to where the arms' axis lines meet. An arm's line is fitted
/// (fit_axis_line(), within 0.15 of the node's depth `d0`) to the arm's
/// nodes between `near` and `far` times `d0` from the node, at most four,
/// walking on through a junction to its neighbour straightest ahead (a
/// ladder's rail goes on past a rung) and stopping after a node where the
/// arm turns by more than `min_turn` (steps shorter than `near` times `d0`
/// are not measured: two nodes side by side); where the points leave the
/// line, the nearest of them that still make one (at least two). The point
/// is nearest_point_to_lines(); it is a candidate if it is farther than 0.1
/// `d0` and at most `reach` times `d0` away, inside (`inside(p)`), at least
/// 0.95 times as deep (`depth(p)`), within a quarter of its depth of both
/// lines, in sight of both neighbours (`sees(p, q)`: the segment stays
/// inside), and if each line runs deep from the nearest of its nodes to the
/// point (at four points between them, inside and at least `deep` times the
/// lesser of `d0` and that node's depth). A junction (three to six edges)
/// is a candidate on the same tests, with one line per arm, if every arm
/// has a line fitted to nodes spanning at least `junction_span` times `d0`
/// and two of the lines cross at more than `min_turn` (the arms of a
/// junction often hold a few nodes side by side at the next junction, whose
/// line points anywhere). One node per corner moves: the candidates whose
/// lines hold the most nodes first, then the nearest to their point; a node
/// next to one that moved stays. A moved node's vertices lose what
/// r.sight_node recorded of their sight of it. Returns the number moved.
template <class Inside, class Depth, class Sees>
std::size_t place_corners_where_arms_meet(Refined_skeleton& r, const Inside& inside, const Depth& depth,
                                          const Sees& sees, double min_turn = 0.35, double reach = 2,
                                          double near = 0.5, double far = 6, double junction_span = 3,
                                          double deep = 0.7)
{
  const std::size_t nodes = r.number_of_nodes();
  // Adjacency, compressed.
  std::vector<Index> begin(nodes + 1, 0), adjacent(2 * r.edges.size());
  for(const auto& e : r.edges) { ++begin[e[0] + 1]; ++begin[e[1] + 1]; }
  for(std::size_t c = 0; c < nodes; ++c) begin[c + 1] += begin[c];
  {
    std::vector<Index> fill(begin.begin(), begin.end() - 1);
    for(const auto& e : r.edges) { adjacent[fill[e[0]]++] = e[1]; adjacent[fill[e[1]]++] = e[0]; }
  }
  auto degree = [&](Index c) { return begin[c + 1] - begin[c]; };
  const double parallel = std::cos(min_turn);
  // The cosine of the turn at p1 from p0 -> p1 to p1 -> p2 (-1 for a
  // step of length 0).
  auto turn_cosine = [](const double* p0, const double* p1, const double* p2) {
    double in = 0, out = 0, dot = 0;
    for(int j = 0; j < 3; ++j)
    {
      in += (p1[j] - p0[j]) * (p1[j] - p0[j]);
      out += (p2[j] - p1[j]) * (p2[j] - p1[j]);
      dot += (p1[j] - p0[j]) * (p2[j] - p1[j]);
    }
    return in > 0 && out > 0 ? dot / std::sqrt(in * out) : -1.;
  };
  // The neighbour of `cur` (not `prev`) straightest on from the direction
  // `from` -> cur.
  auto straightest = [&](Index cur, Index prev, const double* from) {
    Index best = no_index;
    double best_cos = -2;
    for(Index i = begin[cur]; i < begin[cur + 1]; ++i)
    {
      const Index q = adjacent[i];
      if(q == prev) continue;
      const double cosine = turn_cosine(from, r.point(cur), r.point(q));
      if(cosine > best_cos) { best_cos = cosine; best = q; }
    }
    return best;
  };
  // The line of the arm from c through its neighbour `first`; `fitted`
  // receives the nodes it is fitted to.
  auto arm_line = [&](Index c, Index first, const double* x0, double d0, double span, Axis_line& l,
                      std::vector<const double*>& fitted) {
    std::vector<const double*> pts;
    Index prev = c, cur = first;
    const double* back = nullptr;  // the last node walked at least near * d0 before cur
    for(int steps = 0; steps < 64 && cur != c && pts.size() < 4; ++steps)
    {
      const double d = length_between(r.point(cur), x0);
      if(d > far * d0) break;
      if(d >= near * d0) pts.push_back(r.point(cur));
      if(degree(cur) < 2) break;
      if(prev != c && (back == nullptr || length_between(r.point(prev), r.point(cur)) >= near * d0)) back = r.point(prev);
      Index next;
      if(degree(cur) == 2) next = adjacent[begin[cur]] == prev ? adjacent[begin[cur] + 1] : adjacent[begin[cur]];
      else next = straightest(cur, prev, back != nullptr ? back : r.point(prev));
      if(next == no_index) break;
      if(back != nullptr && length_between(r.point(cur), r.point(next)) >= near * d0 &&
         !(turn_cosine(back, r.point(cur), r.point(next)) > parallel))
        break;
      prev = cur;
      cur = next;
    }
    for(; pts.size() >= 2; pts.pop_back())
      if(length_between(pts.front(), pts.back()) >= span * d0 && fit_axis_line(pts, 0.15 * d0, l))
      {
        fitted = pts;
        return true;
      }
    return false;
  };
  // Whether the line runs deep from the nearest of its nodes to the point
  // y: at four points evenly between them, inside and at least `deep`
  // times as deep as the lesser of d0 and that node's depth. A line fitted
  // to two nodes a little off the axis on either side leans, and far beyond
  // them it leaves the axis (a ladder's rung on a coarse mesh, two nodes
  // 0.5 apart: its line met the rail's 0.23 from the rung's axis, 0.8 of
  // the radius), where a line along the axis stays deep up to the corner.
  auto deep_to = [&](const double* y, const std::vector<const double*>& pts, double d0) {
    const double* nearest = pts.front();
    for(const double* p : pts)
      if(length_between(y, p) < length_between(y, nearest)) nearest = p;
    const double floor = deep * std::min(d0, depth(nearest));
    for(int k = 1; k <= 4; ++k)
    {
      double x[3];
      along_segment(nearest, y, 0.2 * k, x);
      if(!inside(x) || depth(x) < floor) return false;
    }
    return true;
  };
  auto crosses = [&](const Axis_line& l, const Axis_line& m) {
    return std::abs(l.u[0] * m.u[0] + l.u[1] * m.u[1] + l.u[2] * m.u[2]) < parallel;
  };

  // Per node, where it would go, and how far that is.
  std::vector<double> target(r.xyz.size());
  std::vector<double> shift(nodes, -1), support(nodes, 0);
  std::vector<Axis_line> lines;
  std::vector<std::vector<const double*> > fitted;
  for(Index c = 0; c < nodes; ++c)
  {
    const std::size_t arms = degree(c);
    if(arms < 2 || arms > 6) continue;
    const double* x0 = r.point(c);
    if(!inside(x0)) continue;
    const double d0 = depth(x0);
    const double span = arms == 2 ? 0. : junction_span;
    lines.resize(arms);
    fitted.resize(arms);
    bool all = true, crossing = false;
    for(std::size_t i = 0; i < arms && all; ++i)
      all = arm_line(c, adjacent[begin[c] + i], x0, d0, span, lines[i], fitted[i]);
    if(!all) continue;
    for(std::size_t i = 0; i < arms; ++i)
      for(std::size_t j = i + 1; j < arms; ++j) crossing = crossing || crosses(lines[i], lines[j]);
    if(!crossing) continue;
    double* y = &target[3 * std::size_t(c)];
    if(!nearest_point_to_lines(lines, x0, y)) continue;
    const double moved_by = length_between(y, x0);
    if(!(moved_by > 0.1 * d0 && moved_by <= reach * d0) || !inside(y)) continue;
    const double dy = depth(y);
    bool fits = dy >= 0.95 * d0;
    for(std::size_t i = 0; i < arms && fits; ++i)
      fits = distance_to_line(y, lines[i].m, lines[i].u) <= 0.25 * dy && sees(y, r.point(adjacent[begin[c] + i])) &&
             deep_to(y, fitted[i], d0);
    if(!fits) continue;
    shift[c] = moved_by;
    support[c] = 0;
    for(const Axis_line& l : lines) support[c] += l.weight;
  }
  // One node per corner: the one whose lines have the most nodes, then the
  // nearest to its corner, moves first, and a node next to one that moved
  // stays.
  std::vector<Index> order;
  for(Index c = 0; c < nodes; ++c)
    if(shift[c] >= 0) order.push_back(c);
  std::sort(order.begin(), order.end(), [&](Index x, Index y) {
    if(support[x] != support[y]) return support[x] > support[y];
    return shift[x] < shift[y] || (shift[x] == shift[y] && x < y);
  });
  std::vector<double> placed(r.xyz);
  std::vector<char> moved(nodes, 0);
  std::size_t count = 0;
  for(Index c : order)
  {
    bool beside_moved = false;
    for(Index i = begin[c]; i < begin[c + 1]; ++i) beside_moved = beside_moved || moved[adjacent[i]];
    if(beside_moved) continue;
    for(int j = 0; j < 3; ++j) placed[3 * std::size_t(c) + j] = target[3 * std::size_t(c) + j];
    moved[c] = 1;
    ++count;
  }
  r.xyz.swap(placed);
  if(count > 0 && r.sight_node.size() == r.vertex_node.size())
    for(std::size_t v = 0; v < r.vertex_node.size(); ++v)
      if(r.sight_node[v] != no_index && moved[r.sight_node[v]]) r.sight_node[v] = no_index;
  return count;
}

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif // CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_CORNER_NODES_H
