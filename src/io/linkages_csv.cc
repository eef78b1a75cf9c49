#include "io/linkages_csv.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace sixbar::io {

namespace {

constexpr const char* kHeader = "re_C,im_C,re_D,im_D,re_F,im_F,re_G,im_G,re_H,im_H";

LinkageJoints parse_row(const std::string& line, const std::string& where) {
  double v[10];
  std::istringstream in(line);
  std::string cell;
  int n = 0;
  while (std::getline(in, cell, ',')) {
    if (n == 10) throw InputError(where + ": more than ten columns");
    char* end = nullptr;
    v[n] = std::strtod(cell.c_str(), &end);
    if (cell.empty() || end != cell.c_str() + cell.size() || !std::isfinite(v[n]))
      throw InputError(where + ": column " + std::to_string(n + 1) + ": not a finite number: '" + cell + "'");
    ++n;
  }
  if (n != 10) throw InputError(where + ": expected ten numbers, found " + std::to_string(n));
  return {{v[0], v[1]}, {v[2], v[3]}, {v[4], v[5]}, {v[6], v[7]}, {v[8], v[9]}};
}

}  // namespace

void write_linkages_csv(const std::filesystem::path& path, const std::vector<LinkageJoints>& linkages) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw InputError(path.string() + ": cannot write file");
  std::fprintf(f, "%s\n", kHeader);
  for (const auto& L : linkages)
    std::fprintf(f, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", L.C.real(), L.C.imag(),
                 L.D.real(), L.D.imag(), L.F.real(), L.F.imag(), L.G.real(), L.G.imag(), L.H.real(), L.H.imag());
  if (std::fclose(f) != 0) throw InputError(path.string() + ": write failed");
}

std::vector<LinkageJoints> read_linkages_csv(const std::filesystem::path& path) {
  if (std::filesystem::is_directory(path)) throw InputError(path.string() + ": is a folder, expected linkages.csv");
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot read file");
  std::string line;
  if (!std::getline(in, line) || line != kHeader)
    throw InputError(path.string() + ": line 1: expected the header " + std::string(kHeader));
  std::vector<LinkageJoints> out;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    out.push_back(parse_row(line, path.string() + ": line " + std::to_string(number)));
  }
  return out;
}

}  // namespace sixbar::io
