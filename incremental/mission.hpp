// Mission: the live state of one mission, changed one command at a time.
//
// It holds two things, kept apart (docs/incremental.md):
// - the certificate: the MVA spanning forest over UAVs and destinations
//   (IncrementalForest), its weight as a certified lower bound, and MVA's
//   routes on it (MvaRoute per UAV), all maintained exactly and verifiable
//   against a from-scratch rebuild;
// - the plan: the routes actually served (PlanRoute per UAV: an order and an
//   arrival heading at each stop). It persists across changes and is
//   repaired locally by each one — a new destination goes where it lengthens
//   the plan least among the places next to its neighbours, a removed one is
//   spliced out, a pose or home change re-flies one leg — and it is improved
//   by the optimiser (improve(), or a background worker through plan_job()
//   and apply_plan()). It minimises the mission's objective (total length
//   or makespan) and keeps every UAV's range (max_length, from its pose
//   back home): a route over its range loses stops, which go elsewhere or
//   are listed unassigned (reason `range`); unassigned destinations are
//   tried again after every change. It is never worse than MVA's routes
//   whenever those keep every range (less priority left out first, then
//   the objective): a repair that would leave it worse serves MVA's routes
//   instead (docs/incremental.md, "Objectives and ranges").
//
// Every change is validated completely before anything moves (commands.hpp)
// and returns the new version and the UAVs whose served routes changed.
// Small pose updates (under Options::coalesce_distance from where the forest
// holds the UAV, its anchor) leave the forest as it is; the reported lower
// bound stays valid by subtracting those displacements. In a mission with
// landing sites, whose certificate costs a CF repair when a depot moves, a
// UAV re-anchors only once it is Options::landing_anchor_slack × the
// certificate's weight / the number of UAVs away (docs/incremental.md).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/problem.hpp"
#include "incremental/commands.hpp"
#include "incremental/ct_forest.hpp"
#include "incremental/forest.hpp"
#include "incremental/landing.hpp"
#include "incremental/mission_values.hpp"
#include "incremental/mva_route.hpp"
#include "incremental/plan_objective.hpp"
#include "incremental/plan_route.hpp"

namespace uavroute {

/// A copy of what the optimiser needs, taken under the mission's lock and
/// searched without it (plan_job / apply_plan).
struct PlanJob {
  std::uint64_t epoch = 0;                // the mission's plan epoch when taken
  std::uint64_t layout = 0;               // its vertex numbering (compactions) when taken
  std::vector<std::string> uavs;          // vehicle v is uavs[v]
  std::vector<VertexId> destinations;     // destination index → vertex
  std::vector<Uav> vehicles;              // poses, homes, radii, speeds, ranges
  std::vector<Point> points;              // destination index → point
  std::vector<std::uint32_t> priorities;  // destination index → priority
  ObjectiveKind objective = ObjectiveKind::total;
  // the served orders, by index (unassigned destinations are in none)
  std::vector<std::vector<std::uint32_t>> routes;
  std::vector<std::vector<Angle>> headings;  // their arrival headings
  std::vector<char> settled;                 // PlanRoute::settled, per route
  Length cost = 0.0;                         // the served total when taken
  std::optional<std::size_t> max_uavs;       // at most this many routes with stops
};

class Mission {
 public:
  struct Options {
    double coalesce_distance = 1.0;  // metres; pose updates closer than this keep the forest
    // With landing sites: the bound may lose at most about this fraction of
    // the certificate's weight to UAVs that moved and kept their anchor.
    double landing_anchor_slack = 0.02;
  };

  Mission() = default;
  explicit Mission(Options options) : options_(options) {}

  /// Validates the command against this state (incremental/commands.hpp)
  /// and applies it: Error naming the field, and nothing changed, when it
  /// is not valid.
  ChangeResult apply(const Command& command);

  // Conveniences over apply(), one per command.
  ChangeResult add_destinations(const std::vector<Destination>& destinations);
  ChangeResult remove_destinations(const std::vector<std::string>& ids);
  ChangeResult add_uav(const Uav& uav);
  ChangeResult remove_uav(const std::string& id);
  /// A UAV's new pose, the destinations it reports visited (they leave),
  /// and its remaining range from that pose back home when reported.
  ChangeResult update_uav(const std::string& id, const Pose& pose,
                          const std::vector<std::string>& visited = {},
                          std::optional<double> max_length = std::nullopt);
  ChangeResult set_home(const std::string& id, const Pose& home);
  ChangeResult set_objective(ObjectiveKind objective);
  ChangeResult add_terminals(const std::vector<Terminal>& terminals);
  ChangeResult remove_terminals(const std::vector<std::string>& ids);

  // The engine's side of each command, for commands already validated
  // (validate() in commands.hpp): they do not check their input again.
  ChangeResult apply_add_destinations(const std::vector<Destination>& destinations);
  ChangeResult apply_remove_destinations(const std::vector<std::string>& ids);
  ChangeResult apply_add_uav(const Uav& uav);
  ChangeResult apply_remove_uav(const std::string& id);
  ChangeResult apply_update_uav(const std::string& id, const Pose& pose,
                                const std::vector<std::string>& visited,
                                std::optional<double> max_length = std::nullopt);
  ChangeResult apply_set_home(const std::string& id, const Pose& home);
  ChangeResult apply_set_objective(ObjectiveKind objective);
  /// The objective of a mission being created, before its first UAV (no
  /// version of its own).
  void start_with_objective(ObjectiveKind objective) { objective_ = objective; }
  /// The cap of a mission being created (mission.create's max_uavs), before
  /// its first UAV: at most p UAVs fly, and the certificate is CT's tree
  /// (mission_cap.cpp). Set once: a mission keeps its cap.
  void start_with_cap(std::size_t p) { max_uavs_ = p; }
  const std::optional<std::size_t>& max_uavs() const { return max_uavs_; }
  /// UAVs whose served route has stops (at most max_uavs).
  std::size_t flying() const;
  /// A capped mission's CT tree (its orders keyed by destination vertex, in
  /// the UAVs' order), for tests and diagnostics.
  const CtForest& ct_forest() const { return ct_; }
  // Landing sites (mission_landing.cpp). The first makes this a mission
  // with landing sites (mission.create with terminals).
  ChangeResult apply_start_landing(const std::vector<Terminal>& terminals);
  ChangeResult apply_add_terminals(const std::vector<Terminal>& terminals);
  ChangeResult apply_remove_terminals(const std::vector<std::string>& ids);

  std::uint64_t version() const { return version_; }
  /// The version of the last change of the state (improvements of the plan
  /// publish versions too, but change nothing else).
  std::uint64_t state_version() const { return state_version_; }
  std::size_t uav_count() const { return uav_order_.size(); }
  std::size_t destination_count() const { return dest_by_id_.size(); }
  bool has_uav(const std::string& id) const { return uav_by_id_.count(id) != 0; }
  bool has_destination(const std::string& id) const { return dest_by_id_.count(id) != 0; }
  /// Landing sites: every UAV's route ends at one, at most one UAV each.
  bool landing() const { return landing_; }
  bool has_terminal(const std::string& id) const;
  bool terminal_in_use(const std::string& id) const;
  std::size_t terminal_count() const { return sites_.size(); }
  std::size_t free_terminals() const;
  /// The certificate's constrained forest (landing missions; empty otherwise).
  const LandingForest& landing_forest() const { return landing_forest_; }
  /// The instance the certificate is over, built afresh from the mission's
  /// state (what the one kept change by change must equal; verify checks).
  LandingInstance landing_instance_rebuilt() const;

  /// Served routes of the given UAVs (all when empty), in UAV insertion
  /// order. Unknown ids are an Error naming the field `uavs[i]`.
  std::vector<MissionRoute> routes(const std::vector<std::string>& uavs = {}) const;
  ObjectiveKind objective() const { return objective_; }
  /// The served total length.
  Length cost() const;
  /// The served routes' largest time (length / speed), in seconds.
  double makespan() const;
  /// The objective's value of the served plan: cost() for total,
  /// makespan() for makespan.
  double objective_cost() const;
  /// MVA's total on the same state (the guarantee).
  Length mva_cost() const;
  /// A certified lower bound on the objective's optimum for this state
  /// (metres for total, seconds for makespan; docs/incremental.md).
  Length lower_bound() const;
  /// Live destinations in no served route, by priority (highest first),
  /// then id.
  std::vector<MissionUnassigned> unassigned() const;
  std::size_t unassigned_count() const { return unassigned_.size(); }
  /// The forest's vertex slots (live or not): stays within twice what is
  /// live, plus a constant, however long the mission runs.
  std::size_t vertex_slots() const { return forest_.slot_count(); }
  /// The current problem (UAV poses and homes, destinations), e.g. to solve.
  /// With landing sites: the sites in use as terminals, and each UAV's home
  /// is the site its route ends at now.
  Problem problem() const;
  /// A WGS84 mission's origin (its plane is GeographicLib's LocalCartesian
  /// there: core/geo_frame.hpp); none for a planar mission. Set once, by
  /// mission.create, and kept by snapshot and restore.
  const std::optional<LatLon>& origin() const { return origin_; }
  void set_origin(const std::optional<LatLon>& origin) { origin_ = origin; }

  VerifyReport verify();

  /// The optimiser on the plan for up to budget_ms, synchronously (arrival
  /// headings by dynamic programming over `headings` per destination). A new
  /// version when a served route changed.
  ChangeResult improve(double budget_ms, int headings = 16);
  /// Changes to the set of destinations or UAVs advance the epoch; an
  /// optimised plan applies only to the epoch it was made for.
  std::uint64_t plan_epoch() const { return epoch_; }
  PlanJob plan_job() const;
  /// Serves an optimised plan for `job` (orders by destination index and
  /// arrival headings, per vehicle) when the epoch is still the job's and
  /// the plan, flown from the current poses, is shorter than what is served.
  ChangeResult apply_plan(const PlanJob& job, const std::vector<std::vector<std::uint32_t>>& routes,
                          const std::vector<std::vector<Angle>>& headings);
  /// apply_plan for a job of an older epoch (a long search while changes
  /// came): the plan's stops that are still live keep their order, the
  /// destinations added since are inserted as a change would insert them,
  /// and the result is served only if better than what is served. Only for
  /// missions without ranges, the same UAVs and vertex numbering as the
  /// job's (otherwise nothing happens).
  ChangeResult apply_rebased_plan(const PlanJob& job,
                                  const std::vector<std::vector<std::uint32_t>>& routes,
                                  const std::vector<std::vector<Angle>>& headings);

  /// For a one-UAV mission, computes the Held–Karp bound of the current
  /// state and keeps it until the next change: lower_bound() then reports
  /// the tighter of it and the forest's. Does nothing for several UAVs.
  /// Returns the bound in use.
  Length tighten_bound();
  /// Keeps a bound computed elsewhere for the state of `version` (ignored
  /// when the mission has changed since; improvements of the plan do not
  /// change the state).
  void set_tight_bound(std::uint64_t version, Length bound);

  /// The state that determines the certificate, as plain values (to store).
  MissionSnapshot snapshot() const;
  /// A mission in exactly the state a snapshot was taken of: the same
  /// forest (vertex ids compacted in order, which keeps every tie-break and
  /// child order), the same MVA routes and version. The plan starts as
  /// MVA's routes (the optimiser improves it again).
  static Mission restore(const MissionSnapshot& snapshot, Options options);
  /// Raises the version to at least v (versions only grow: after a restart
  /// the count resumes above every version served before).
  void raise_version(std::uint64_t v) { version_ = std::max(version_, v); }

 private:
  // tests/incremental/mission_test_access.hpp: a state made inconsistent on
  // purpose, the one way to reach what verify does when a check fails.
  friend struct MissionTestAccess;
  static constexpr std::uint32_t kNoSlot = static_cast<std::uint32_t>(-1);
  struct UavState {
    Uav uav;  // id, latest pose, radius, home
    VertexId vertex;
    Point anchor;        // where the forest holds it
    std::uint32_t slot;  // a number of its own for the plan's owner table
    MvaRoute mva;        // the fallback: MVA's route, or CF's for a landing mission
    PlanRoute plan;
    std::string site;  // a landing mission: the site its routes end at
    // range_short's last answer and what it was computed from: asked for
    // every candidate gap of a repair, it is flown again only when the
    // pose, the home, the range or the radius has changed.
    struct ShortMemo {
      Pose pose{};
      Point home{};
      double range = -1.0;
      double radius = -1.0;
      bool value = false;
    };
    mutable ShortMemo short_memo{};
    // A capped mission: what its CT fallback was last flown from.
    struct FlownFrom {
      Pose pose{};
      Pose home{};
      double radius = -1.0;
    };
    FlownFrom fallback_from{};
  };
  struct SiteState {
    Terminal site;
    std::uint64_t serial = 0;  // its key in the certificate's instances
    bool in_use = false;
  };
  struct DestState {
    Destination dest;
    VertexId vertex;
  };

  void collect_touched(std::vector<VertexId>& owners) const;
  void refresh_mva(std::vector<VertexId> owners);
  void name_vertex(VertexId v, const std::string& id);
  void remove_destination(VertexId v, std::vector<VertexId>& owners,
                          std::vector<std::string>& changed);
  // A new version; `state` is false for an improvement of the plan alone.
  ChangeResult commit(std::vector<std::string> changed, bool state = true);
  UavState& uav_in_slot(std::uint32_t slot);
  RouteFlyer flyer(const UavState& u) const { return RouteFlyer(forest_, u.uav); }

  // The plan's repairs (mission_plan.cpp). plan_insert puts z where the
  // objective grows least within the ranges, or lists it unassigned (false).
  // `only`, when given, limits it to the routes of the slots marked there.
  bool plan_insert(VertexId z, std::vector<std::string>& changed, std::uint32_t skip = kNoSlot,
                   bool local = true, const std::vector<char>* only = nullptr);
  void plan_remove(VertexId z, std::vector<std::string>& changed);
  void plan_take_over(UavState& fresh, std::vector<std::string>& changed);
  void plan_set(UavState& u, PlanRoute route);
  // Serves MVA's routes when the plan has become worse than them and they
  // keep every range.
  void plan_within_mva(std::vector<std::string>& changed);
  bool mva_within_ranges() const;
  double mva_value() const;  // MVA's routes under the objective (PlanObjective)

  // Ranges and the objective (mission_range.cpp).
  bool ranged() const { return ranged_count_ > 0; }
  bool fits(const UavState& u, Length length) const {
    return !u.uav.max_length || length <= *u.uav.max_length;
  }
  bool range_short(const UavState& u) const;
  PlanObjective plan_objective() const;
  // The gaps of every route where z could go within the range (a straight
  // lower bound on the insertion filters them before any Dubins flight).
  void range_gaps(VertexId z, std::uint32_t skip,
                  std::vector<std::pair<std::uint32_t, std::size_t>>& gaps,
                  const std::vector<char>* only = nullptr) const;
  // Both ends of every route with stops and the gaps beside its stop
  // nearest to z: where a full cap leaves z to go.
  void flying_gaps(VertexId z, std::uint32_t skip,
                   std::vector<std::pair<std::uint32_t, std::size_t>>& gaps) const;
  // Routes over their range lose stops (lowest priority first, then the one
  // whose removal saves most), which go elsewhere or are unassigned.
  void plan_keep_ranges(std::vector<std::string>& changed);
  // Unassigned destinations, highest priority first, where they now fit:
  // in the routes of `changed` (the others are as they were when each was
  // found to fit nowhere), or in every route after reassign_all_ is set.
  void plan_reassign(std::vector<std::string>& changed);
  // The plan from scratch by insertion (a restore of a constrained mission).
  void plan_rebuild();
  void track_range(const Uav& before, const Uav& after);
  double unassigned_priority() const;
  // The forest's bound on the total length (with the Held–Karp bound of a
  // one-UAV mission when it is current).
  Length total_bound() const;
  /// How far a reported pose must be from its anchor to re-anchor the UAV.
  double anchor_distance() const;

  // One UAV's routes against the rebuilt forest (mission_verify.cpp): its
  // MVA route flown afresh, its served route flown again, its stops counted.
  // `fallback`: a landing mission's CF route for it, flown afresh.
  void verify_uav(const UavState& u, const std::vector<Edge>& rebuilt, VerifyReport& r,
                  std::vector<int>& served, const MvaRoute* fallback) const;
  // A landing mission's constrained forest against a full solve.
  void verify_landing(VerifyReport& r, std::vector<MvaRoute>& fallbacks) const;
  // A capped mission's CT tree against solve_ct's, and the cap (mission_cap.cpp).
  void verify_cap(VerifyReport& r, std::vector<MvaRoute>& fallbacks) const;
  void compact_if_sparse();
  void rebuild_from_scratch();

  // Landing sites (mission_landing.cpp).
  SiteState* site(const std::string& id);
  void take_free_site(UavState& u);
  void add_sites(const std::vector<Terminal>& terminals);
  // Brings the constrained forest and CF's fallback routes up to date; a
  // UAV whose site changed re-flies its plan's last leg (reported changed).
  void landing_refresh(std::vector<std::string>& changed);
  Problem landing_problem() const;
  std::vector<MvaRoute> landing_fallbacks() const;
  // The destinations by vertex, kept with every add and remove.
  void landing_keep(VertexId v, const Point* added);

  // The cap (mission_cap.cpp).
  bool capped() const { return max_uavs_.has_value(); }
  // Another UAV may get stops: fewer than max_uavs fly (counted only when
  // the cap is below the fleet: O(m)).
  bool may_open() const {
    return !capped() || *max_uavs_ >= uav_by_id_.size() || flying() < *max_uavs_;
  }
  // Brings CT's tree and its fallback routes up to date.
  void ct_refresh();
  std::vector<Point> anchors() const;

  Options options_;
  IncrementalForest forest_;
  std::map<std::string, UavState> uav_by_id_;
  std::vector<std::string> uav_order_;  // insertion order
  std::vector<std::string> uav_of_slot_;
  std::map<std::string, DestState> dest_by_id_;
  std::vector<std::string> id_of_vertex_;  // vertex → destination or UAV id
  std::vector<std::uint32_t> plan_owner_;  // destination vertex → slot of its served route
  std::set<VertexId> unassigned_;          // live destinations in no served route
  // The next commit tries the unassigned in every route: the plan was
  // replaced (the optimiser's, a rebuild), not repaired route by route.
  bool reassign_all_ = true;
  ObjectiveKind objective_ = ObjectiveKind::total;
  std::size_t ranged_count_ = 0;  // UAVs with a max_length
  std::uint64_t version_ = 0;
  std::uint64_t epoch_ = 0;
  std::uint64_t compactions_ = 0;    // vertex renumberings (PlanJob::layout)
  std::uint64_t state_version_ = 0;  // the version of the last change of the state
  std::optional<LatLon> origin_;
  std::uint64_t tight_version_ = static_cast<std::uint64_t>(-1);  // the state it bounds
  Length tight_bound_ = 0.0;
  bool landing_ = false;
  std::vector<SiteState> sites_;  // insertion order
  std::uint64_t next_site_serial_ = 0;
  LandingForest landing_forest_;
  // A landing mission's destinations by vertex (the instance's order), kept
  // by landing_keep when `landing_kept_`; rebuilt by landing_refresh when
  // not (at the first refresh, after a restore or a compaction).
  std::vector<VertexId> landing_keys_;
  std::vector<Point> landing_points_;
  bool landing_kept_ = false;
  std::optional<std::size_t> max_uavs_;
  CtForest ct_;  // a capped mission's certificate
};

}  // namespace uavroute
