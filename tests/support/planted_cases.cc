#include "support/planted_cases.h"

#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "io/linkage_file.h"

namespace sixbar::mechanism {

std::vector<PlantedCase> read_planted_cases(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::vector<PlantedCase> cases;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = path + ":" + std::to_string(number);
    const nlohmann::json json = nlohmann::json::parse(line);
    const io::LinkageJoints j = io::parse_linkage(json.at("linkage"), where + ": linkage");
    const nlohmann::json tasks = {{"phi", json.at("phi")}, {"psi", json.at("psi")}};
    const io::TaskList list = io::parse_tasks(tasks, where);
    PlantedCase c;
    c.linkage = {j.C, j.D, j.F, j.G, j.H};
    std::copy(list.phi.begin(), list.phi.end(), c.tasks.phi.begin());
    std::copy(list.psi.begin(), list.psi.end(), c.tasks.psi.begin());
    cases.push_back(c);
  }
  return cases;
}

}  // namespace sixbar::mechanism
