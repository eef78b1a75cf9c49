#include "homotopy/monodromy_checkpoint.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "homotopy/monodromy.h"
#include "homotopy/set_file.h"
#include "io/input_error.h"

namespace sixbar::homotopy {
namespace {

MonodromyCheckpointCounts load_checked(const std::filesystem::path& path, const System& system, int group_order,
                                       const std::vector<Complex>& base, MonodromyGraph& graph) {
  const SetFile file = read_set_file(path);
  const std::string where = path.string() + ": ";
  const int n = system.num_variables();
  const auto m = static_cast<std::size_t>(system.num_parameters());
  const auto& h = file.header;
  if (h.value("kind", "") != "monodromy-checkpoint" || h.value("system", "") != system.name() ||
      h.value("variables", 0) != n || h.value("parameters", std::size_t{0}) != m ||
      h.value("group_order", 0) != group_order)
    throw io::InputError(where + "checkpoint of a different system or group");
  const int main_nodes = h.at("nodes").get<int>();
  const int per_pair = h.value("edges_per_pair", 1);  // checkpoints before edges_per_pair had complete graphs
  MonodromyCheckpointCounts counts;
  counts.paths_tracked = h.at("paths_tracked").get<std::size_t>();
  counts.paths_failed = h.at("paths_failed").get<std::size_t>();
  counts.seconds = h.at("seconds").get<double>();
  if (std::string problem = monodromy_graph_problem(main_nodes, per_pair); !problem.empty())
    throw io::InputError(where + problem);
  graph.reset(main_nodes, per_pair, file.complex_blocks.at("edges.gamma"));
  for (int k = 0; k < main_nodes; ++k) {
    const std::string prefix = "node" + std::to_string(k) + ".";
    const auto& parameters = file.complex_blocks.at(prefix + "parameters");
    const auto& sols = file.complex_blocks.at(prefix + "solutions");
    if (parameters.size() != m)
      throw io::InputError(where + "block '" + prefix + "parameters': expected " + std::to_string(m) + " values, found " +
                           std::to_string(parameters.size()));
    if (sols.size() % static_cast<std::size_t>(n) != 0)
      throw io::InputError(where + "block '" + prefix + "solutions': not whole solutions of " + std::to_string(n) +
                           " unknowns");
    MonodromyNode& node = graph.add_node(parameters);
    const std::size_t count = sols.size() / static_cast<std::size_t>(n);
    node.store.reserve(count);
    for (std::size_t i = 0; i < count; ++i) node.store.insert(sols.data() + i * static_cast<std::size_t>(n));
    const auto& done = file.byte_blocks.at(prefix + "done");
    for (std::size_t i = 0; i < node.store.size(); ++i) node.done.emplace_back(i < done.size() ? done[i] : 0);
  }
  const std::vector<Complex>& p0 = graph.node(0).p;
  if (!base.empty() && (p0.size() != base.size() ||
      !std::equal(base.begin(), base.end(), p0.begin(),
                  [](const Complex& a, const Complex& b) { return std::abs(a - b) <= 1e-12 * (1 + std::abs(a)); })))
    throw io::InputError(where + "checkpoint was made for other base parameters");
  return counts;
}

}  // namespace

void save_monodromy_checkpoint(const std::filesystem::path& path, const System& system, int group_order,
                               std::uint64_t seed, const MonodromyGraph& graph, const MonodromyCheckpointCounts& counts) {
  SetFile file;
  file.header = {{"kind", "monodromy-checkpoint"},
                 {"system", system.name()},
                 {"variables", system.num_variables()},
                 {"parameters", static_cast<std::size_t>(system.num_parameters())},
                 {"group_order", group_order},
                 {"nodes", graph.main_nodes()},
                 {"edges_per_pair", graph.edges_per_pair()},
                 {"seed", seed},
                 {"paths_tracked", counts.paths_tracked},
                 {"paths_failed", counts.paths_failed},
                 {"seconds", counts.seconds}};
  std::vector<Complex> gammas;
  for (std::size_t e = 0; e < graph.num_edges(); ++e)
    if (!graph.edge(static_cast<int>(e)).verification) gammas.push_back(graph.edge(static_cast<int>(e)).gamma);
  file.complex_blocks["edges.gamma"] = gammas;
  for (int k = 0; k < graph.main_nodes(); ++k) {
    const MonodromyNode& node = graph.node(k);
    const std::string prefix = "node" + std::to_string(k) + ".";
    file.complex_blocks[prefix + "parameters"] = node.p;
    file.complex_blocks[prefix + "solutions"] = node.store.data();
    std::vector<std::uint8_t> done(node.done.size());
    for (std::size_t i = 0; i < done.size(); ++i) done[i] = node.done[i].load();
    file.byte_blocks[prefix + "done"] = std::move(done);
  }
  write_set_file(path, file);
}

MonodromyCheckpointCounts load_monodromy_checkpoint(const std::filesystem::path& path, const System& system,
                                                    int group_order, const std::vector<Complex>& base,
                                                    MonodromyGraph& graph) {
  // A checkpoint whose checksum holds but whose header lacks a field or mistypes it (edited, or of another
  // version) is bad input, named, not an internal json exception.
  try {
    return load_checked(path, system, group_order, base, graph);
  } catch (const nlohmann::json::exception& e) {
    throw io::InputError(path.string() + ": malformed checkpoint header: " + e.what());
  } catch (const std::out_of_range& e) {
    throw io::InputError(path.string() + ": malformed checkpoint: a block is missing");
  }
}

}  // namespace sixbar::homotopy
