// A thin wall around LEMON's maximum-weight perfect matching.
//
// LEMON 1.3 (Debian's liblemon-dev) uses std::allocator members that C++20
// removed, so its one translation unit is compiled as C++17; this header is
// written to compile as both and names no uavroute type.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace uavroute::detail {

/// Maximum-weight perfect matching on k vertices and the edges `pairs`
/// (weights integer, exact arithmetic). Returns false when the graph has no
/// perfect matching; otherwise sets matched[i] for each edge in the matching.
bool lemon_max_weight_perfect_matching(
    std::size_t k, const std::vector<std::pair<std::size_t, std::size_t>>& pairs,
    const std::vector<std::int64_t>& weights, std::vector<char>& matched);

}  // namespace uavroute::detail
