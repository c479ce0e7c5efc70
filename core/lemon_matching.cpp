#include "core/lemon_matching.hpp"

#include <lemon/list_graph.h>
#include <lemon/matching.h>

namespace uavroute::detail {

bool lemon_max_weight_perfect_matching(
    std::size_t k, const std::vector<std::pair<std::size_t, std::size_t>>& pairs,
    const std::vector<std::int64_t>& weights, std::vector<char>& matched) {
  lemon::ListGraph g;
  std::vector<lemon::ListGraph::Node> nodes(k);
  for (auto& node : nodes)
    node = g.addNode();
  lemon::ListGraph::EdgeMap<std::int64_t> weight(g);
  std::vector<lemon::ListGraph::Edge> edges(pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    edges[i] = g.addEdge(nodes[pairs[i].first], nodes[pairs[i].second]);
    weight[edges[i]] = weights[i];
  }
  lemon::MaxWeightedPerfectMatching<lemon::ListGraph, lemon::ListGraph::EdgeMap<std::int64_t>> mwpm(
      g, weight);
  if (!mwpm.run()) return false;
  matched.assign(pairs.size(), 0);
  for (std::size_t i = 0; i < pairs.size(); ++i)
    matched[i] = mwpm.matching(edges[i]) ? 1 : 0;
  return true;
}

}  // namespace uavroute::detail
