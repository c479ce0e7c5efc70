// A mission with landing sites: the sites, which of them are in use, and
// the certificate — CF's constrained forest over the UAVs' anchors, the
// sites in use and the destinations, repaired after every change of the
// state, with CF's routes on it as the fallback (docs/incremental.md,
// "Landing sites").
#include <algorithm>
#include <limits>

#include "core/geometry.hpp"
#include "incremental/mission.hpp"

namespace uavroute {

namespace {

Pose site_pose(const Terminal& t) {
  return {t.at.x, t.at.y, 0.0};  // a route's last leg arrives with a free heading
}

// A CF route of the instance as a UAV's fallback, in the mission's vertices.
MvaRoute as_fallback(const Route& r, const LandingInstance& inst) {
  MvaRoute f;
  for (std::size_t d : r.sequence)
    f.sequence.push_back(inst.destination_keys[d]);
  for (Leg l : r.legs) {
    l.to = l.to == Leg::kEnd ? kNoVertex : inst.destination_keys[l.to];
    f.legs.push_back(l);
  }
  f.length = r.length;
  return f;
}

}  // namespace

bool Mission::has_terminal(const std::string& id) const {
  return std::any_of(sites_.begin(), sites_.end(),
                     [&](const SiteState& s) { return s.site.id == id; });
}

bool Mission::terminal_in_use(const std::string& id) const {
  return std::any_of(sites_.begin(), sites_.end(),
                     [&](const SiteState& s) { return s.site.id == id && s.in_use; });
}

std::size_t Mission::free_terminals() const {
  return static_cast<std::size_t>(
      std::count_if(sites_.begin(), sites_.end(), [](const SiteState& s) { return !s.in_use; }));
}

Mission::SiteState* Mission::site(const std::string& id) {
  for (SiteState& s : sites_) {
    if (s.site.id == id) return &s;
  }
  return nullptr;
}

void Mission::take_free_site(UavState& u) {
  // The free site nearest to the UAV (the first in insertion order on
  // ties) comes into use; validation made sure there is one.
  SiteState* best = nullptr;
  double best_d = std::numeric_limits<double>::infinity();
  for (SiteState& s : sites_) {
    const double d = distance(s.site.at, u.anchor);
    if (!s.in_use && d < best_d) best = &s, best_d = d;
  }
  best->in_use = true;
  u.site = best->site.id;
  u.uav.home = site_pose(best->site);
}

void Mission::add_sites(const std::vector<Terminal>& terminals) {
  for (const Terminal& t : terminals)
    sites_.push_back({t, next_site_serial_++, false});
}

ChangeResult Mission::apply_start_landing(const std::vector<Terminal>& terminals) {
  landing_ = true;
  add_sites(terminals);
  return commit({});
}

ChangeResult Mission::apply_add_terminals(const std::vector<Terminal>& terminals) {
  if (terminals.empty()) return {version_, {}};  // nothing to do: no new version
  add_sites(terminals);  // free: the sites in use, hence the certificate, stay
  return commit({});
}

ChangeResult Mission::apply_remove_terminals(const std::vector<std::string>& ids) {
  if (ids.empty()) return {version_, {}};
  std::vector<std::string> gone = ids;
  std::sort(gone.begin(), gone.end());
  auto going = [&](const SiteState& s) {
    return std::binary_search(gone.begin(), gone.end(), s.site.id);
  };
  // Each site in use that goes hands over to the free site (not going)
  // nearest to it; validation made sure there are enough.
  for (const SiteState& s : sites_) {
    if (!s.in_use || !going(s)) continue;
    SiteState* best = nullptr;
    double best_d = std::numeric_limits<double>::infinity();
    for (SiteState& t : sites_) {
      const double d = distance(t.site.at, s.site.at);
      if (!t.in_use && !going(t) && d < best_d) best = &t, best_d = d;
    }
    best->in_use = true;
  }
  sites_.erase(std::remove_if(sites_.begin(), sites_.end(), going), sites_.end());
  ++epoch_;
  return commit({});
}

Problem Mission::landing_problem() const {
  // Only what CF's routes read: the UAVs' latest poses and radii, the
  // points of the instance's destinations and sites.
  const LandingInstance& inst = landing_forest_.instance();
  Problem p;
  for (const std::string& id : uav_order_)
    p.uavs.push_back(uav_by_id_.at(id).uav);
  for (Point at : inst.points.destinations)
    p.destinations.push_back({{}, at, 1});
  for (Point at : inst.points.terminals)
    p.terminals.push_back({{}, at});
  return p;
}

std::vector<MvaRoute> Mission::landing_fallbacks() const {
  const LandingInstance& inst = landing_forest_.instance();
  std::vector<MvaRoute> out;
  for (const Route& r : landing_routes(landing_problem(), landing_forest_.forest()))
    out.push_back(as_fallback(r, inst));
  return out;
}

LandingInstance Mission::landing_instance_rebuilt() const {
  LandingInstance inst;
  for (const std::string& id : uav_order_) {
    const UavState& u = uav_by_id_.at(id);
    inst.depot_keys.push_back(u.vertex);
    inst.points.depots.push_back(u.anchor);
  }
  for (const SiteState& s : sites_) {
    if (!s.in_use) continue;
    inst.terminal_keys.push_back(s.serial);
    inst.points.terminals.push_back(s.site.at);
  }
  std::vector<std::pair<VertexId, Point>> ds;
  ds.reserve(dest_by_id_.size());
  for (const auto& [id, d] : dest_by_id_)
    ds.emplace_back(d.vertex, d.dest.at);
  std::sort(ds.begin(), ds.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [v, at] : ds) {
    inst.destination_keys.push_back(v);
    inst.points.destinations.push_back(at);
  }
  return inst;
}

void Mission::landing_keep(VertexId v, const Point* added) {
  // Vertices are never reused and grow, so an added destination nearly
  // always goes last; either way its place is found by binary search.
  if (!landing_kept_) return;
  const auto it = std::lower_bound(landing_keys_.begin(), landing_keys_.end(), v);
  const auto at = landing_points_.begin() + (it - landing_keys_.begin());
  if (added != nullptr) {
    landing_points_.insert(at, *added);
    landing_keys_.insert(it, v);
  } else if (it != landing_keys_.end() && *it == v) {
    landing_points_.erase(at);
    landing_keys_.erase(it);
  } else {
    landing_kept_ = false;  // not kept as it should be: rebuilt at the next refresh
  }
}

void Mission::landing_refresh(std::vector<std::string>& changed) {
  // The instance from the UAVs, the sites in use and the destinations kept
  // change by change (O(N) to copy, no map walked, nothing sorted).
  if (!landing_kept_ || landing_keys_.size() != dest_by_id_.size()) {
    LandingInstance all = landing_instance_rebuilt();
    landing_keys_ = std::move(all.destination_keys);
    landing_points_ = std::move(all.points.destinations);
    landing_kept_ = true;
  }
  LandingInstance next;
  for (const std::string& id : uav_order_) {
    const UavState& u = uav_by_id_.at(id);
    next.depot_keys.push_back(u.vertex);
    next.points.depots.push_back(u.anchor);
  }
  for (const SiteState& s : sites_) {
    if (!s.in_use) continue;
    next.terminal_keys.push_back(s.serial);
    next.points.terminals.push_back(s.site.at);
  }
  next.destination_keys = landing_keys_;
  next.points.destinations = landing_points_;
  landing_forest_.update(std::move(next));
  if (landing_forest_.empty()) return;
  // Only the UAVs whose tree, site, pose or radius changed fly their
  // fallback again; the others' CF routes are what flying them would give.
  std::vector<const Uav*> uavs;
  for (const std::string& id : uav_order_)
    uavs.push_back(&uav_by_id_.at(id).uav);
  bool moved = false;
  for (std::size_t i = 0; i < uav_order_.size(); ++i) {
    UavState& u = uav_by_id_.at(uav_order_[i]);
    const std::uint64_t key = landing_forest_.terminal_key(i);
    const auto s = std::find_if(sites_.begin(), sites_.end(),
                                [&](const SiteState& t) { return t.serial == key; });
    if (u.site != s->site.id) {
      // The certificate assigns it another site: the plan's last leg follows.
      u.site = s->site.id;
      u.uav.home = site_pose(s->site);
      if (u.plan.legs.empty()) {
        flyer(u).fly(u.plan);  // a restored UAV: its plan is set from the fallback next
      } else {
        flyer(u).refly_ends(u.plan);
      }
      changed.push_back(u.uav.id);
      moved = true;
    }
  }
  const std::vector<char> stale = landing_forest_.stale_routes(uavs);
  const LandingInstance& inst = landing_forest_.instance();
  const auto& adjacency = landing_forest_.adjacency();
  for (std::size_t i = 0; i < uav_order_.size(); ++i) {
    if (!stale[i]) continue;
    // CF's order for its tree, flown again only where it changed.
    UavState& u = uav_by_id_.at(uav_order_[i]);
    const Route r = landing_order(inst.points, landing_forest_.forest(), adjacency, i);
    std::vector<VertexId> seq;
    std::vector<Point> at;
    for (std::size_t d : r.sequence) {
      seq.push_back(inst.destination_keys[d]);
      at.push_back(inst.points.destinations[d]);
    }
    refly_fallback(u.mva, std::move(seq), at, inst.points.terminals[*r.terminal], u.uav,
                   stale[i] == 1, stale[i] <= 2);
  }
  if (moved) ++epoch_;  // an optimised plan for the old ends applies no more
}

}  // namespace uavroute
