// A mission that flies at most max_uavs = p of its UAVs (GMTSP): the
// certificate is algorithm CT's tree over the UAVs' anchors and the
// destinations, kept by CtForest and recomputed by the exchange method after
// every change of the state, with CT's routes on it as the fallback
// (docs/incremental.md, "At most p UAVs").
#include <algorithm>
#include <cmath>

#include "incremental/mission.hpp"

namespace uavroute {

namespace {

bool close(Length a, Length b) {
  return std::fabs(a - b) <= 1e-9 * std::max(1.0, std::fabs(b));
}

bool same_pose(const Pose& a, const Pose& b) {
  return a.x == b.x && a.y == b.y && a.heading == b.heading;
}

}  // namespace

std::size_t Mission::flying() const {
  return static_cast<std::size_t>(
      std::count_if(uav_by_id_.begin(), uav_by_id_.end(),
                    [](const auto& e) { return !e.second.plan.stops.empty(); }));
}

std::vector<Point> Mission::anchors() const {
  std::vector<Point> out;
  out.reserve(uav_order_.size());
  for (const std::string& id : uav_order_)
    out.push_back(uav_by_id_.at(id).anchor);
  return out;
}

void Mission::ct_refresh() {
  ct_.update(anchors(), *max_uavs_);
  // A UAV's fallback is flown again when its order, pose, home or radius
  // changed; otherwise it is what flying it would give.
  for (std::size_t i = 0; i < uav_order_.size(); ++i) {
    UavState& u = uav_by_id_.at(uav_order_[i]);
    const std::vector<VertexId>& order = ct_.order(i);
    UavState::FlownFrom& from = u.fallback_from;
    const Pose home = u.uav.home_pose();
    if (order == u.mva.sequence && same_pose(from.pose, u.uav.pose) && same_pose(from.home, home) &&
        from.radius == u.uav.turn_radius && u.mva.legs.size() == order.size() + 1) {
      continue;
    }
    refresh_route(u.mva, order, forest_, u.uav);
    from = {u.uav.pose, home, u.uav.turn_radius};
  }
}

void Mission::verify_cap(VerifyReport& r, std::vector<MvaRoute>& fallbacks) const {
  // CT's tree from scratch (solve_ct over the same anchors, destinations and
  // cap): the same weight (trees of equal weight may differ on ties); the
  // fallback routes flown afresh on the incremental tree; the cap kept by
  // both the served plan and the fallback.
  r.capped = true;
  const std::vector<Point> at = anchors();
  r.incremental_weight = ct_.weight();
  r.rebuilt_weight = ct_.rebuilt_weight(at, *max_uavs_);
  r.ct_weight_match = close(r.incremental_weight, r.rebuilt_weight);
  r.weight_match = r.ct_weight_match;  // and the MVA forest's, in verify()
  std::size_t fallback_flying = 0;
  for (std::size_t i = 0; i < uav_order_.size(); ++i) {
    MvaRoute fresh;
    refresh_route(fresh, ct_.order(i), forest_, uav_by_id_.at(uav_order_[i]).uav);
    fallback_flying += fresh.sequence.empty() ? 0 : 1;
    fallbacks.push_back(std::move(fresh));
  }
  r.within_cap = flying() <= *max_uavs_ && fallback_flying <= *max_uavs_;
  if (!r.within_cap) {
    r.detail += std::to_string(flying()) + " routes served and " + std::to_string(fallback_flying) +
                " fallback routes with stops, over max_uavs " + std::to_string(*max_uavs_) + "; ";
  }
}

}  // namespace uavroute
