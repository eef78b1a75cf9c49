#pragma once
// The report's tables as HTML sections: Table 2 (coefficients), Table 4 (counts), the chosen generators
// with their dimensions, and the errors. A missing part becomes a note in its section.
#include <optional>
#include <string>
#include <vector>

#include "report/report_input.h"

namespace sixbar::report {

std::string table2_section(const std::optional<CoefficientTable>& table);
std::string table4_section(const std::optional<CountsTable>& table);
std::string generators_section(const std::vector<Generator>& generators, const std::string& units);
std::string errors_section(const std::optional<ErrorTable>& errors, const std::string& units);

}  // namespace sixbar::report
