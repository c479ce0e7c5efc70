// The only translation unit that includes CGAL: its headers are heavy, and
// every other file sees plain edge lists.
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>

#include "core/geometry.hpp"
#include "core/mst.hpp"

namespace uavroute {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<VertexId, Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, Tds>;

}  // namespace

std::vector<Edge> delaunay_edges(const std::vector<Point>& points) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    require_finite(points[i], ("points[" + std::to_string(i) + "]").c_str());
  }
  std::vector<Edge> edges;
  // A triangulation keeps one vertex per location: join every duplicate to
  // the first point at its location with a zero-length edge, and insert the
  // first copies only.
  std::vector<VertexId> order(points.size());
  for (VertexId i = 0; i < order.size(); ++i)
    order[i] = i;
  std::sort(order.begin(), order.end(), [&](VertexId a, VertexId b) {
    if (points[a].x != points[b].x) return points[a].x < points[b].x;
    if (points[a].y != points[b].y) return points[a].y < points[b].y;
    return a < b;
  });
  std::vector<std::pair<Kernel::Point_2, VertexId>> unique;
  unique.reserve(points.size());
  // Sorted by location then index, so the first of a run of equal points
  // is the copy with the smallest index: the one every tie-break prefers.
  VertexId group_first = kNoVertex;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const VertexId i = order[k];
    if (k > 0 && points[order[k - 1]] == points[i]) {
      edges.push_back(make_edge(group_first, i, 0.0));
      continue;
    }
    group_first = i;
    unique.emplace_back(Kernel::Point_2(points[i].x, points[i].y), i);
  }
  Delaunay dt;
  dt.insert(unique.begin(), unique.end());
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    const VertexId a = e->first->vertex(Delaunay::cw(e->second))->info();
    const VertexId b = e->first->vertex(Delaunay::ccw(e->second))->info();
    edges.push_back(make_edge(a, b, distance(points[a], points[b])));
  }
  return edges;
}

}  // namespace uavroute
