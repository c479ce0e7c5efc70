// Flying a vehicle's order: the legs and lengths that are served.
//  - straight vehicles (turning radius 0): straight legs;
//  - given arrival headings: pose-to-pose Dubins legs through them, the
//    last leg home with a free heading;
//  - otherwise algorithm S (each leg the shortest path to the next point
//    with a free arrival heading), or arrival headings by dynamic
//    programming over k headings plus the alternating algorithm's and any
//    extra ones (headings.hpp), whichever is shorter.
#pragma once

#include <cstdint>
#include <vector>

#include "core/problem.hpp"
#include "core/search_instance.hpp"

namespace uavroute {

/// Vehicle v flies `stops` with the given arrival headings (one per stop;
/// empty: algorithm S for a Dubins vehicle, straight legs otherwise).
Route fly_route(const SearchInstance& instance, std::size_t v,
                const std::vector<std::uint32_t>& stops, const std::vector<Angle>& headings = {});

/// The shortest flight of `stops` that uavroute plans for a fixed order:
/// the better of algorithm S and the heading DP with k headings (plus the
/// alternating algorithm's headings and `extra`, one per stop, if given).
/// A closed route (home where the vehicle starts) is also flown the other
/// way round, and the shorter kept (its sequence is then reversed). Never
/// longer than fly_route with `extra` as headings.
Route plan_route(const SearchInstance& instance, std::size_t v,
                 const std::vector<std::uint32_t>& stops, int k,
                 const std::vector<Angle>& extra = {});

/// The arrival headings of a flown route (one per stop).
std::vector<Angle> arrival_headings(const Route& route);

}  // namespace uavroute
