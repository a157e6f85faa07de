// An ant colony on the abstraction (abstract_query.hpp): Ant Colony System's rules, as the
// library's colony on the grid has them (ops/transition.hpp, ops/pheromone_update.hpp), on the
// abstract graph's edges. Each ant walks from the start node to the goal node, never revisiting
// a node (tabu); the pseudo-random-proportional rule picks the next node among the unvisited
// neighbours by tau^alpha * eta^beta; ACS's local update pulls every edge an ant takes towards
// tau0; the global update reinforces the iteration's (or the run's) best route with Q / L; with
// `shortcut`, each route is cut where a node has an edge to a later one (the grid shortcut's
// rule on the graph).
//
// The heuristic (corridor_eta): on the grid every move is 1 or sqrt 2 long, so eq. 5's
// eta = C / distance(next, goal) ranks moves by where they lead alone; an abstract edge is 1 to
// about 30 cells long, and that rank sends ants along long detours to nodes a little nearer the
// goal; eta = C / (edge + distance(next, goal)), the default `through`, ranks an edge by the
// length of the shortest route it could be on (bench/README.md, "Corridor", measures both).
// The `goal` form is eq. 5's weight (ops::heuristic_weight).
//
// Why not the grid colony's operators themselves: TransitionRule and the pheromone field are
// built for eight directions a cell (a byte of candidates, a row of eight values), where a node
// here has any number of edges. What carries over unchanged is the rule's arithmetic (the q0
// draw, ties broken uniformly, the roulette), the heuristic's weight and the levels
// (ops::resolve_levels).
//
// Differences from the grid colony, and why: an ant with no unvisited neighbour steps back
// (depth-first: a route always exists when the goal is reachable, and the graph is small enough
// for that to be cheap); the ants walk one after the other, not in synchronous steps (the local
// update therefore acts within the iteration as well); and the model is ACS whatever
// `pheromone` says.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "acoga/abstract_query.hpp"
#include "acoga/ops/heuristic.hpp"
#include "acoga/ops/pheromone.hpp"
#include "acoga/params.hpp"
#include "acoga/rng.hpp"

namespace acoga::ops {

struct AbstractColonyConfig {
  int ants = 20, iterations = 50, stall = 10, routes = 1;
  double alpha = 1, beta = 5, q0 = 0.9, rho = 0.5, rate = 0.5, Q = 1, C = 1, walk_limit = 6;
  Reinforce reinforce = Reinforce::iteration_best;
  bool shortcut = true;
  bool through = true;  // eta = C / (edge + distance(node, goal)) instead of C / distance(node, goal)

  static AbstractColonyConfig of(const Params& p) noexcept {
    return {p.ants, p.corridor_iterations, p.corridor_stall, p.corridor_routes, p.alpha, p.beta, p.q0,
            p.rho,  p.global_rate,         p.Q,              p.C,     p.walk_limit, p.reinforce,
            p.shortcut == Switch::on, p.corridor_eta == CorridorEta::through};
  }
};

struct AbstractColonyResult {
  AbstractRoute route;
  double length = std::numeric_limits<double>::infinity();
  int found_iteration = 0;  // 1-based
  int iterations = 0;
  long long steps = 0;  // ant moves, backtracking included
  // The shortest route of each corridor kept (config `routes`), `route` first, then by length.
  std::vector<AbstractRoute> routes;
};

class AbstractColony {
 public:
  explicit AbstractColony(const AbstractColonyConfig& config) : c_(config) {}

  // The best route the colony finds, or none when no ant reached the goal.
  std::optional<AbstractColonyResult> operator()(const AbstractQuery& q, const PheromoneLevels& levels, Rng& rng) {
    return (*this)(q, levels, rng, [] { return false; });
  }
  // The same, ending before an iteration (but the first) when `stop()` says so: the run's
  // time_limit is spent.
  template <class Stop>
  std::optional<AbstractColonyResult> operator()(const AbstractQuery& q, const PheromoneLevels& levels, Rng& rng,
                                                 Stop&& stop) {
    return (*this)(q, levels, rng, stop, [](const AbstractRoute&, double length) { return length; });
  }
  // The same with each iteration's best route (the shortest of its ants' on the abstract graph)
  // scored by `score(route, length)`: the length the best-so-far comparison, the stall count and
  // the global update's deposit Q / L then use (corridor_score = grid: the route's length once
  // refined and repaired on the grid). `length` in the result is the score.
  template <class Stop, class Score>
  std::optional<AbstractColonyResult> operator()(const AbstractQuery& q, const PheromoneLevels& levels, Rng& rng,
                                                 Stop&& stop, Score&& score) {
    levels_ = levels;
    tau_.assign(q.edge_count(), levels.tau0);
    eta_.assign(static_cast<std::size_t>(q.node_count()), -1.0);
    visited_.assign(static_cast<std::size_t>(q.node_count()), 0);
    stamp_ = 0;
    kept_.clear();
    AbstractColonyResult best;
    std::vector<std::size_t> best_edges;
    for (int it = 1; it <= c_.iterations; ++it) {
      if (c_.stall > 0 && best.found_iteration > 0 && it - best.found_iteration > c_.stall) break;
      if (it > 1 && stop()) break;
      best.iterations = it;
      double row_length = std::numeric_limits<double>::infinity();
      AbstractRoute row_route;
      std::vector<std::size_t> row_edges;
      const long long cap = c_.walk_limit > 0 && !best.route.empty()
                                ? static_cast<long long>(std::ceil(c_.walk_limit * double(best.route.size() - 1)))
                                : 0;
      for (int k = 0; k < c_.ants; ++k) {
        double length = 0;
        if (!walk(q, rng, cap, length, best.steps)) continue;
        if (c_.routes > 1) keep(q, length);
        if (!(length < row_length)) continue;
        row_length = length, row_route = route_, row_edges = edges_;
      }
      if (row_route.empty()) continue;
      row_length = score(row_route, row_length);
      if (row_length < best.length - 1e-9) {
        best.length = row_length, best.route = row_route, best.found_iteration = it;
        best_edges = row_edges;
      }
      const bool run_best = c_.reinforce == Reinforce::best_so_far;
      const double deposit = c_.Q / (run_best ? best.length : row_length);
      for (std::size_t e : run_best ? best_edges : row_edges) set(e, (1 - c_.rate) * tau_[e] + c_.rate * deposit);
    }
    if (best.route.empty()) return std::nullopt;
    best.routes.push_back(best.route);
    std::stable_sort(kept_.begin(), kept_.end(), [](const Kept& a, const Kept& b) { return a.length < b.length; });
    for (Kept& k : kept_)
      if (k.route != best.route) best.routes.push_back(std::move(k.route));
    best.routes.resize(std::min(best.routes.size(), static_cast<std::size_t>(std::max(c_.routes, 1))));
    return best;
  }

 private:
  double eta(const AbstractQuery& q, std::int32_t n) {
    double& w = eta_[static_cast<std::size_t>(n)];
    if (w < 0) {
      const Grid& grid = q.problem().grid();
      const Cell c = q.cell(n), g = q.problem().goal();
      const double dx = grid.x_of(c) - grid.x_of(g), dy = grid.y_of(c) - grid.y_of(g);
      w = heuristic_weight(dx * dx + dy * dy, c_.C, c_.beta);
    }
    return w;
  }
  // C / (cost + d), d the node's distance to the goal (eta_ holds d here), to the beta.
  double eta_through(const AbstractQuery& q, std::int32_t n, double cost) {
    double& d = eta_[static_cast<std::size_t>(n)];
    if (d < 0) {
      const Grid& grid = q.problem().grid();
      const Cell c = q.cell(n), g = q.problem().goal();
      const double dx = grid.x_of(c) - grid.x_of(g), dy = grid.y_of(c) - grid.y_of(g);
      d = std::sqrt(dx * dx + dy * dy);
    }
    const double e = c_.C / std::max(cost + d, goal_distance_floor);
    return acoga::detail::multiplied(c_.beta) ? acoga::detail::integer_power(e, static_cast<int>(c_.beta)) : std::pow(e, c_.beta);
  }
  // The corridors (config `routes`): the clusters a route crosses, sorted, and the shortest route
  // seen crossing them. A route is one with a kept corridor when they share more than half the
  // clusters of whichever of the two crosses fewer; it replaces those it is one with when it is
  // shorter than each, or is a corridor of its own, in place of the longest kept once there are
  // `routes` of them. So the colony's best route is always kept, and the others are the best of
  // routes that go other ways: what the corridor's refinement on the grid (corridor.hpp) chooses
  // among, since a route's length on the abstract graph only estimates its length once refined
  // and improved.
  struct Kept {
    double length;
    AbstractRoute route;
    std::vector<int> clusters;
  };
  void keep(const AbstractQuery& q, double length) {
    clusters_.clear();
    for (std::int32_t n : route_) clusters_.push_back(q.graph().cluster_of(q.problem().grid(), q.cell(n)));
    std::sort(clusters_.begin(), clusters_.end());
    clusters_.erase(std::unique(clusters_.begin(), clusters_.end()), clusters_.end());
    // The kept corridors this route is one with: it takes their place if it is shorter than all
    // of them (then no two kept routes are of one corridor), else it adds nothing.
    bool matched = false;
    for (const Kept& k : kept_) {
      if (!same_corridor(k.clusters, clusters_)) continue;
      if (!(length < k.length - 1e-9)) return;
      matched = true;
    }
    if (matched) {
      kept_.erase(std::remove_if(kept_.begin(), kept_.end(), [&](const Kept& k) { return same_corridor(k.clusters, clusters_); }),
                  kept_.end());
      kept_.push_back({length, route_, clusters_});
      return;
    }
    if (kept_.size() < static_cast<std::size_t>(c_.routes)) {
      kept_.push_back({length, route_, clusters_});
      return;
    }
    auto longest = std::max_element(kept_.begin(), kept_.end(), [](const Kept& a, const Kept& b) { return a.length < b.length; });
    if (length < longest->length - 1e-9) *longest = {length, route_, clusters_};
  }
  static bool same_corridor(const std::vector<int>& a, const std::vector<int>& b) {
    std::size_t shared = 0;
    for (std::size_t i = 0, j = 0; i < a.size() && j < b.size();) {
      if (a[i] == b[j]) ++shared, ++i, ++j;
      else if (a[i] < b[j]) ++i;
      else ++j;
    }
    return 2 * shared > std::min(a.size(), b.size());
  }

  void set(std::size_t e, double v) { tau_[e] = std::min(std::max(v, levels_.tau_min), levels_.tau_max); }

  // One ant's walk into route_ and edges_; false when it ran out of nodes or over `cap` moves.
  bool walk(const AbstractQuery& q, Rng& rng, long long cap, double& length, long long& steps) {
    ++stamp_;
    route_.assign(1, q.start_node());
    edges_.clear();
    costs_.clear();
    visited_[static_cast<std::size_t>(q.start_node())] = stamp_;
    long long moves = 0;
    while (route_.back() != q.goal_node()) {
      if (cap > 0 && moves >= cap) return false;
      to_.clear(), via_.clear(), cost_.clear(), weight_.clear();
      q.for_each_edge(route_.back(), [&](std::int32_t to, double cost, std::size_t e) {
        if (visited_[static_cast<std::size_t>(to)] == stamp_) return;
        const double t = c_.alpha == 1 ? tau_[e] : std::pow(tau_[e], c_.alpha);
        to_.push_back(to), via_.push_back(e), cost_.push_back(cost);
        weight_.push_back(t * (c_.through ? eta_through(q, to, cost) : eta(q, to)));
      });
      ++steps;
      if (to_.empty()) {  // a dead end: back one node, which stays tabu
        route_.pop_back();
        if (route_.empty()) return false;
        edges_.pop_back(), costs_.pop_back();
        continue;
      }
      const std::size_t i = choose(rng);
      set(via_[i], (1 - c_.rho) * tau_[via_[i]] + c_.rho * levels_.tau0);  // ACS local update (eq. 6)
      visited_[static_cast<std::size_t>(to_[i])] = stamp_;
      route_.push_back(to_[i]), edges_.push_back(via_[i]), costs_.push_back(cost_[i]);
      ++moves;
    }
    if (c_.shortcut) cut(q);
    length = 0;
    for (double c : costs_) length += c;
    return true;
  }

  // The grid colony's shortcut (ops/shortcut.hpp) on a route: from each node, on to the last
  // node of the route it has an edge to, when that edge is shorter than the stretch it skips
  // (within a cluster it always is, but for a tie: its lengths are shortest paths there).
  void cut(const AbstractQuery& q) {
    if (mark_.size() != visited_.size()) mark_.assign(visited_.size(), 0), mark_cost_.assign(visited_.size(), 0), mark_edge_.assign(visited_.size(), 0);
    prefix_.assign(1, 0.0);  // prefix_[k]: the route's length up to its node k
    for (double c : costs_) prefix_.push_back(prefix_.back() + c);
    std::size_t out = 0;
    for (std::size_t i = 0; i + 1 < route_.size();) {
      ++mark_stamp_;
      q.for_each_edge(route_[i], [&](std::int32_t to, double cost, std::size_t e) {
        mark_[static_cast<std::size_t>(to)] = mark_stamp_, mark_cost_[static_cast<std::size_t>(to)] = cost;
        mark_edge_[static_cast<std::size_t>(to)] = e;
      });
      std::size_t j = route_.size() - 1;
      for (; j > i + 1; --j) {
        const auto v = static_cast<std::size_t>(route_[j]);
        if (mark_[v] == mark_stamp_ && mark_cost_[v] < prefix_[j] - prefix_[i] - 1e-9) break;
      }
      route_[out] = route_[i];
      if (j > i + 1) {
        edges_[out] = mark_edge_[static_cast<std::size_t>(route_[j])], costs_[out] = mark_cost_[static_cast<std::size_t>(route_[j])];
      } else {
        edges_[out] = edges_[i], costs_[out] = costs_[i];
      }
      ++out;
      i = j;
    }
    route_[out] = route_.back();
    route_.resize(out + 1), edges_.resize(out), costs_.resize(out);
  }

  // The pseudo-random-proportional rule over weight_ (ops/transition.hpp's arithmetic).
  std::size_t choose(Rng& rng) {
    const std::size_t n = weight_.size();
    if (n == 1) return 0;
    const double u = rng.uniform();
    if (u <= c_.q0) {
      double top = weight_[0];
      for (std::size_t i = 1; i < n; ++i) top = std::max(top, weight_[i]);
      if (!(top > 0)) return static_cast<std::size_t>(rng.below(n));
      ties_.clear();
      for (std::size_t i = 0; i < n; ++i)
        if (weight_[i] == top) ties_.push_back(i);
      return ties_.size() == 1 ? ties_[0] : ties_[static_cast<std::size_t>(rng.below(ties_.size()))];
    }
    double total = 0;
    for (double w : weight_) total += w;
    if (!(total > 0)) return static_cast<std::size_t>(rng.below(n));
    double r = (u - c_.q0) / (1 - c_.q0) * total;
    for (std::size_t i = 0; i + 1 < n; ++i)
      if ((r -= weight_[i]) < 0) return i;
    return n - 1;
  }

  AbstractColonyConfig c_;
  PheromoneLevels levels_{};
  // A colony belongs to one run: scratch kept between iterations, never shared between threads.
  std::vector<double> tau_, eta_;
  std::vector<std::uint32_t> visited_;
  std::uint32_t stamp_ = 0;
  AbstractRoute route_;
  std::vector<std::size_t> edges_, via_, ties_;
  std::vector<double> costs_, cost_, weight_;
  std::vector<std::int32_t> to_;
  std::vector<Kept> kept_;
  std::vector<int> clusters_;
  std::vector<std::uint32_t> mark_;  // the shortcut's: neighbours of the node it cuts from
  std::vector<double> mark_cost_, prefix_;
  std::vector<std::size_t> mark_edge_;
  std::uint32_t mark_stamp_ = 0;
};

}  // namespace acoga::ops
