// Mission::verify: the incremental state against a from-scratch rebuild.
#include <chrono>
#include <cmath>

#include "core/constrained_forest.hpp"
#include "core/tour.hpp"
#include "incremental/mission.hpp"

namespace uavroute {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

bool close(Length a, Length b) {
  return std::fabs(a - b) <= 1e-9 * std::max(1.0, std::fabs(b));
}

}  // namespace

bool verify_passed(const VerifyReport& r) {
  return r.edges_match && r.weight_match && r.forest_weight_match && r.ct_weight_match &&
         r.allocation_match && r.mva_cache_match && r.plan_flown_match && r.within_ranges &&
         r.served_within_mva && r.destinations_once && r.bound_within_cost && r.certificate_ok &&
         r.within_cap;
}

std::string verify_failures(const VerifyReport& r) {
  return std::string(r.edges_match ? "" : "edges differ; ") +
         (r.weight_match ? "" : "weights differ; ") +
         (r.forest_weight_match ? "" : "the MVA forest's weight differs from a rebuilt one; ") +
         (r.ct_weight_match ? "" : "CT's tree's weight differs from solve_ct's; ") +
         (r.allocation_match ? "" : "allocation differs; ") +
         (r.mva_cache_match ? "" : "cached MVA routes differ; ") +
         (r.plan_flown_match ? "" : "served legs differ from their flight; ") +
         (r.within_ranges ? "" : "a route breaks its range; ") +
         (r.served_within_mva ? "" : "served plan worse than MVA's; ") +
         (r.destinations_once ? "" : "a destination is not in exactly one route; ") +
         (r.bound_within_cost ? "" : "lower bound above the served cost; ") +
         (r.certificate_ok ? "" : "the constrained forest fails its certificate; ") +
         (r.within_cap ? "" : "more routes with stops than max_uavs; ");
}

void Mission::verify_landing(VerifyReport& r, std::vector<MvaRoute>& fallbacks) const {
  // The constrained forest solved from scratch on the same instance: the
  // same integer weight (forests of equal weight may differ on ties), and
  // the incremental one proven optimal by its own dual against every pair.
  r.landing = true;
  if (landing_forest_.empty()) return;
  const ConstrainedForest& mine = landing_forest_.forest();
  const ConstrainedForest again = landing_forest_.rebuilt();
  r.incremental_weight = mine.weight;
  r.rebuilt_weight = again.weight;
  r.weight_match = mine.units == again.units;
  r.certificate_ok = check_constrained_forest(landing_forest_.instance().points, mine).ok;
  if (!(landing_forest_.instance() == landing_instance_rebuilt())) {
    r.weight_match = false;  // the instance kept change by change is not the state's
    r.detail += "landing instance differs from the mission's state; ";
  }
  fallbacks = landing_fallbacks();
}

void Mission::verify_uav(const UavState& u, const std::vector<Edge>& rebuilt, VerifyReport& r,
                         std::vector<int>& served, const MvaRoute* fallback) const {
  const std::size_t n = forest_.slot_count();
  const std::string& id = u.uav.id;
  MvaRoute fresh;
  if (fallback) {
    fresh = *fallback;  // CF's route on the certified forest, flown afresh
  } else {
    const Tour order = tree_preorder(n, rebuilt, u.vertex);
    Pose pose = u.uav.pose;
    for (std::size_t i = 1; i < order.size(); ++i) {
      fresh.sequence.push_back(order[i]);
      fresh.legs.push_back(fly_free(pose, forest_.position(order[i]), u.uav.turn_radius, order[i]));
      if (forest_.owner(order[i]) != u.vertex) r.allocation_match = false;
    }
    fresh.legs.push_back(fly_free(pose, u.uav.home_pose().point(), u.uav.turn_radius, kNoVertex));
    for (const Leg& l : fresh.legs)
      fresh.length += l.length;
  }
  r.mva_cost += fresh.length;
  if (fresh.sequence != u.mva.sequence || !close(u.mva.length, fresh.length)) {
    r.mva_cache_match = false;
    r.detail += "cached fallback route of " + id + " differs from a fresh one; ";
  }
  // The served route, flown again from its order and headings.
  PlanRoute again{u.plan.stops, {}, 0.0};
  std::vector<Angle> headings;
  for (std::size_t i = 0; i < u.plan.stops.size(); ++i)
    headings.push_back(u.plan.legs[i].arrival_heading);
  flyer(u).fly(again, headings);
  bool flown = again.legs.size() == u.plan.legs.size() && close(again.length, u.plan.length);
  for (std::size_t i = 0; flown && i < again.legs.size(); ++i)
    flown =
        close(again.legs[i].length, u.plan.legs[i].length) && again.legs[i].to == u.plan.legs[i].to;
  if (!flown) {
    r.plan_flown_match = false;
    r.detail += "served route of " + id + " differs from a fresh flight of it; ";
  }
  // Within its range as flown; a UAV whose way home is beyond it flies home
  // with no stops.
  if (!fits(u, again.length) && !(again.stops.empty() && range_short(u))) {
    r.within_ranges = false;
    r.detail += "served route of " + id + " is longer than its max_length; ";
  }
  for (VertexId v : u.plan.stops) {
    if (v < n) ++served[v];
    if (v >= plan_owner_.size() || plan_owner_[v] != u.slot) r.plan_flown_match = false;
  }
}

VerifyReport Mission::verify() {
  VerifyReport r;
  auto t0 = Clock::now();
  const SpanningTree mine = forest_.forest();
  r.incremental_weight = forest_.weight();
  r.served_cost = cost();
  r.incremental_ms = ms_since(t0);

  t0 = Clock::now();
  const std::size_t n = forest_.slot_count();
  const std::vector<Edge> rebuilt = forest_.rebuilt_forest().edges;
  for (const Edge& e : rebuilt)
    r.rebuilt_weight += e.w;
  r.edges_match = rebuilt.size() == mine.edges.size();
  for (std::size_t i = 0; r.edges_match && i < rebuilt.size(); ++i)
    r.edges_match = rebuilt[i].u == mine.edges[i].u && rebuilt[i].v == mine.edges[i].v;
  r.forest_weight = r.incremental_weight;
  r.forest_rebuilt_weight = r.rebuilt_weight;
  r.forest_weight_match = close(r.forest_weight, r.forest_rebuilt_weight);
  r.weight_match = r.forest_weight_match;  // landing: CF's, capped: CT's, below
  // MVA's routes on the rebuilt forest, compared both ways with the cached
  // ones: the same sequence, the same length.
  r.allocation_match = true;
  r.mva_cache_match = true;
  r.plan_flown_match = true;
  r.within_ranges = true;
  std::vector<int> served(n, 0);
  std::vector<MvaRoute> fallbacks;
  if (landing_) verify_landing(r, fallbacks);
  if (capped()) verify_cap(r, fallbacks);
  r.weight_match = r.weight_match && r.forest_weight_match;  // the certificate's and MVA's
  const bool fallback = (landing_ && !landing_forest_.empty()) || capped();
  for (std::size_t i = 0; i < uav_order_.size(); ++i)
    verify_uav(uav_by_id_.at(uav_order_[i]), rebuilt, r, served,
               fallback ? &fallbacks[i] : nullptr);
  r.rebuild_ms = ms_since(t0);
  // MVA's routes are the guarantee where they keep every range: then the
  // plan leaves nothing out and is no worse under the objective.
  const double mva = mva_value();
  r.served_within_mva =
      !mva_within_ranges() ||
      (unassigned_.empty() && plan_objective().value() <= mva + 1e-9 * std::max(1.0, mva));
  r.destinations_once = true;
  std::size_t total_served = 0;
  for (int c : served)
    total_served += static_cast<std::size_t>(c);
  std::size_t out = 0;
  for (const auto& [id, d] : dest_by_id_) {
    const bool left = unassigned_.count(d.vertex) != 0;
    out += left ? 1 : 0;
    r.destinations_once = r.destinations_once && served[d.vertex] == (left ? 0 : 1);
  }
  r.destinations_once =
      r.destinations_once && out == unassigned_.size() && total_served + out == dest_by_id_.size();
  const double objective = objective_cost();
  r.bound_within_cost = lower_bound() <= objective + 1e-9 * std::max(1.0, objective);
  r.ok = verify_passed(r);
  if (!r.ok) {
    r.detail += verify_failures(r);
    rebuild_from_scratch();
    r.replaced = true;
  }
  return r;
}

}  // namespace uavroute
