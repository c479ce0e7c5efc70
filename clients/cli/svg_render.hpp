// A map as an SVG picture, for reports and the README: routes drawn along
// their sampled arcs, one colour per UAV, destinations coloured by the UAV
// that serves them, unassigned ones as grey crosses, each UAV as an arrow
// on its heading, homes as squares, a scale bar and a title with the cost,
// the lower bound and the gap. Geographic views are drawn in local metres
// around their origin (equirectangular; at a mission's extent it differs
// from the plane by far less than a line's width).
#pragma once

#include <string>

#include "server/protocol/map_view.hpp"

namespace uavroute::cli {

struct SvgOptions {
  int width = 1000;
  int height = 800;
  bool labels = true;  // ids beside UAVs and destinations
};

std::string render_svg(const protocol::MapView& view, const SvgOptions& options = {});

}  // namespace uavroute::cli
