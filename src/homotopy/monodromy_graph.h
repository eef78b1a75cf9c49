#pragma once
// The loop graph of a monodromy run (docs/generic-set.md, "How sixbar computes it"): main nodes
// 0..K-1, every pair joined by m gamma arcs (K = 2, m = 3 by default: two loops, three paths per orbit),
// carried in both directions (the reverse of (p_u -> p_w, gamma) is (p_w -> p_u, 1 / gamma): the same
// arc, so a path carried back retraces itself). Each verification loop adds two nodes v1, v2 and the
// one-way triangle 0 -> v1 -> v2 -> 0 of fresh arcs. Every node keeps the solutions known there.
#include <atomic>
#include <cstdint>
#include <deque>
#include <random>
#include <vector>

#include "homotopy/solution_store.h"
#include "homotopy/system.h"

namespace sixbar::homotopy {

struct MonodromyEdge {
  int u, w;
  Complex gamma;
  bool verification;
};

struct MonodromyNode {
  std::vector<Complex> p;
  SolutionStore store;
  // Per solution: bit s set when its main edge slot s is carried (by its own path along that edge or by
  // a path that arrived along it). Atomic, and in a deque for stable addresses: a worker about to track a
  // queued task first checks whether an arrival has carried its slot meanwhile (the arc is a bijection,
  // so the path would only find the solution that arrival came from).
  std::deque<std::atomic<std::uint8_t>> done;
  MonodromyNode(std::vector<Complex> params, int n, double tol) : p(std::move(params)), store(n, tol) {}
};

// Independent complex Gaussians of variance 1: a generic parameter point.
std::vector<Complex> gaussian_parameters(std::mt19937_64& rng, std::size_t m);
// The gamma of an edge: its arc tau(t) = gamma t / (1 + (gamma - 1) t) bulges off the segment by an
// amount set by arg(gamma); |arg| < 2.5 keeps it away from passing through infinity.
Complex random_gamma(std::mt19937_64& rng);

class MonodromyGraph {
 public:
  MonodromyGraph(int n, double duplicate_tolerance) : n_(n), tolerance_(duplicate_tolerance) {}

  // The main graph's edges: `gammas` per pair of nodes in order, edges_per_pair each. Clears what was
  // there; the main nodes are then added in order (the base first).
  void reset(int nodes, int edges_per_pair, const std::vector<Complex>& gammas);
  MonodromyNode& add_node(std::vector<Complex> p);
  // A fresh one-way triangle 0 -> v1 -> v2 -> 0 of verification arcs; returns the edge out of the base.
  int add_verification_triangle(std::vector<Complex> p1, std::vector<Complex> p2, const Complex (&gammas)[3]);

  MonodromyNode& node(int k) { return nodes_[static_cast<std::size_t>(k)]; }
  const MonodromyNode& node(int k) const { return nodes_[static_cast<std::size_t>(k)]; }
  const MonodromyEdge& edge(int e) const { return edges_[static_cast<std::size_t>(e)]; }
  std::size_t num_edges() const { return edges_.size(); }
  int main_nodes() const { return main_nodes_; }
  int edges_per_pair() const { return per_pair_; }
  int main_edges() const { return main_nodes_ * (main_nodes_ - 1) / 2 * per_pair_; }
  bool is_main(int node) const { return node < main_nodes_; }
  // The main edges at a main node, in a fixed order; a solution's slot s is the s-th of them.
  const std::vector<int>& incident(int node) const { return incident_[static_cast<std::size_t>(node)]; }
  int slot_of(int node, int edge) const;
  std::uint8_t slot_bit(int node, int edge) const { return static_cast<std::uint8_t>(1u << slot_of(node, edge)); }

 private:
  int n_;
  double tolerance_;
  // Deques: queued tasks hold pointers into them while the coordinator appends verification nodes.
  std::deque<MonodromyNode> nodes_;
  std::deque<MonodromyEdge> edges_;
  int main_nodes_ = 0, per_pair_ = 1;
  std::vector<std::vector<int>> incident_;
};

}  // namespace sixbar::homotopy
