#pragma once
// linkages.csv, the physical linkages of a synthesis: a header
// re_C,im_C,re_D,im_D,re_F,im_F,re_G,im_G,re_H,im_H, then one linkage a row (A = 0, B = 1, initial
// configuration; docs/mechanism.md).
#include <filesystem>
#include <vector>

#include "io/linkage_file.h"

namespace sixbar::io {

void write_linkages_csv(const std::filesystem::path& path, const std::vector<LinkageJoints>& linkages);

// Throws InputError naming the file and the line: a wrong header, a row without ten finite numbers.
std::vector<LinkageJoints> read_linkages_csv(const std::filesystem::path& path);

}  // namespace sixbar::io
