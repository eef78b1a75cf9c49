#include "homotopy/monodromy_graph.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "homotopy/monodromy.h"

namespace sixbar::homotopy {

std::vector<Complex> gaussian_parameters(std::mt19937_64& rng, std::size_t m) {
  std::normal_distribution<double> g;
  std::vector<Complex> p(m);
  for (auto& v : p) v = Complex(g(rng), g(rng)) / std::sqrt(2.0);
  return p;
}

Complex random_gamma(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  return std::polar(1.0, u(rng));
}

std::string monodromy_graph_problem(int nodes, int per_pair) {
  if (nodes < 2 || nodes > 8) return "the monodromy graph needs 2 to 8 nodes, not " + std::to_string(nodes);
  if (per_pair < 1) return "the monodromy graph needs at least one edge per pair of nodes";
  if ((nodes - 1) * per_pair > 8)
    return "at most 8 edges may meet at a node: " + std::to_string(nodes) + " nodes with " + std::to_string(per_pair) +
           " edges per pair give " + std::to_string((nodes - 1) * per_pair);
  const int edges = nodes * (nodes - 1) / 2 * per_pair;
  if (edges - nodes + 1 < 2)
    return "the monodromy graph needs two independent loops: " + std::to_string(nodes) + " nodes with " +
           std::to_string(per_pair) + " edge(s) per pair have " + std::to_string(edges - nodes + 1);
  return {};
}

void MonodromyGraph::reset(int nodes, int edges_per_pair, const std::vector<Complex>& gammas) {
  main_nodes_ = nodes;
  per_pair_ = edges_per_pair;
  nodes_.clear();
  edges_.clear();
  incident_.assign(static_cast<std::size_t>(main_nodes_), {});
  for (int u = 0; u < main_nodes_; ++u)
    for (int w = u + 1; w < main_nodes_; ++w)
      for (int r = 0; r < per_pair_; ++r) {
        const int id = static_cast<int>(edges_.size());
        edges_.push_back({u, w, gammas.at(static_cast<std::size_t>(id)), false});
        incident_[static_cast<std::size_t>(u)].push_back(id);
        incident_[static_cast<std::size_t>(w)].push_back(id);
      }
}

MonodromyNode& MonodromyGraph::add_node(std::vector<Complex> p) {
  nodes_.emplace_back(std::move(p), n_, tolerance_);
  return nodes_.back();
}

int MonodromyGraph::add_verification_triangle(std::vector<Complex> p1, std::vector<Complex> p2,
                                              const Complex (&gammas)[3]) {
  const int v1 = static_cast<int>(nodes_.size()), v2 = v1 + 1;
  add_node(std::move(p1));
  add_node(std::move(p2));
  const int out_edge = static_cast<int>(edges_.size());
  edges_.push_back({0, v1, gammas[0], true});
  edges_.push_back({v1, v2, gammas[1], true});
  edges_.push_back({v2, 0, gammas[2], true});
  return out_edge;
}

int MonodromyGraph::slot_of(int node, int edge) const {
  const auto& list = incident(node);
  return static_cast<int>(std::find(list.begin(), list.end(), edge) - list.begin());
}

}  // namespace sixbar::homotopy
