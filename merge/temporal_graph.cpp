#include "merge/temporal_graph.hpp"

#include <algorithm>
#include <utility>

#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/connected_components.hpp>

#include "kernel/exact_predicates.hpp"

namespace stillpoint {
namespace {

bool is_line(const ElementaryConstraint& e) {
  return e.kind == ElementaryKind::line;
}

// Both points of a at +-half_length from its point lie within r of line b.
bool parallel_within(const ElementaryConstraint& a, const ElementaryConstraint& b, double r,
                     double half_length) {
  const Eigen::Vector3d h = half_length * a.direction;
  return point_line_within(a.point + h, b.point, b.direction, r) &&
         point_line_within(a.point - h, b.point, b.direction, r);
}

}  // namespace

TemporalEdge temporal_edge(const ElementaryConstraint& a, const ElementaryConstraint& b,
                           double half_length) {
  if (b.step != a.step + 1) {
    return TemporalEdge::none;
  }
  if (!is_line(a) || !is_line(b)) {
    return TemporalEdge::union_;
  }
  const double r = a.radius + b.radius;
  if (parallel_within(a, b, r, half_length) && parallel_within(b, a, r, half_length)) {
    return TemporalEdge::union_;
  }
  if (lines_within(a.point, a.direction, b.point, b.direction, r)) {
    return TemporalEdge::intersection;
  }
  return TemporalEdge::none;
}

std::vector<TemporalComponent> temporal_components(
    const std::vector<ElementaryConstraint>& elementary, const Zone& zone) {
  // A compressed sparse row graph: built in one allocation from the sorted edge list (an
  // adjacency_list allocates per vertex and per edge). It is directed, so each edge is stored
  // both ways.
  using Graph =
      boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, TemporalEdge>;
  const std::size_t n = elementary.size();
  const double half_length = zone.extent();
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  std::vector<TemporalEdge> kinds;
  std::vector<TemporalEdge> next(n, TemporalEdge::none);  // edge from v to v + 1
  for (std::size_t v = 0; v + 1 < n; ++v) {
    next[v] = temporal_edge(elementary[v], elementary[v + 1], half_length);
  }
  for (std::size_t v = 0; v < n; ++v) {  // sorted by source: v - 1 before v + 1
    if (v > 0 && next[v - 1] != TemporalEdge::none) {
      edges.emplace_back(v, v - 1);
      kinds.push_back(next[v - 1]);
    }
    if (next[v] != TemporalEdge::none) {
      edges.emplace_back(v, v + 1);
      kinds.push_back(next[v]);
    }
  }
  const Graph g(boost::edges_are_sorted, edges.begin(), edges.end(), kinds.begin(), n);
  std::vector<std::size_t> id(n);
  const std::size_t count =
      n == 0 ? 0 : static_cast<std::size_t>(boost::connected_components(g, id.data()));
  std::vector<TemporalComponent> out(count);
  std::vector<bool> seen(count, false);
  for (std::size_t v = 0; v < n; ++v) {
    TemporalComponent& c = out[id[v]];
    if (!seen[id[v]]) {
      seen[id[v]] = true;
      c.first = v;
    }
    c.last = v;
    c.lines += is_line(elementary[v]);
  }
  for (std::size_t v = 0; v + 1 < n; ++v) {  // each edge once, from its first vertex
    out[id[v]].intersections += next[v] == TemporalEdge::intersection;
  }
  // Edges only join neighbours, so each component is a run; order the runs by step.
  std::sort(out.begin(), out.end(), [](const TemporalComponent& a, const TemporalComponent& b) {
    return a.first < b.first;
  });
  return out;
}

}  // namespace stillpoint
