#pragma once
// Reader for Bertini's input-file format, so users can bring their own polynomial systems and cross-check
// them with other solvers (issue 3, item 1a). Accepted:
//   CONFIG ... END;            settings "KEY: value;", recorded, none required (this section is optional)
//   INPUT ... END;             the system:
//     variable_group x, y;     affine variables (several groups are recorded; solved as one affine group)
//     function f1, f2;         the equations, each defined once: f1 = ...;
//     parameter p;             a user parameter of F(x; p), set at solve time (not a function of the path
//                              variable as in Bertini); "p = <number>;" gives its default value
//     constant c;  c = 1.5 + 2*I;
//     random r; random_real s; constants drawn once from the parse seed
//     pathvariable t;          accepted; parameter definitions that use it are ignored (see notes)
//     a = x*y;                 subfunctions: any other assigned name, defined before use
//   expressions: + - * / ^ (integer exponent), unary minus, parentheses, I, Pi, numbers like 1.5e-3;
//   '%' starts a comment that runs to the end of the line.
// Refused with io::InputError naming file, line and column: syntax errors, undefined or redefined names,
// hom_variable_group and user homotopies (variable), function calls (sin, exp, ...), non-integer
// exponents, division by zero, non-finite numbers and constants (1e200^2), expressions nested deeper than
// 500 levels, a declared function never defined, a non-square system.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "homotopy/expression.h"

namespace sixbar::homotopy {

struct ParsedSystem {
  std::string name;                              // the file's stem, or the origin given
  std::string origin;                            // the file (or origin) as error messages name it
  std::vector<std::string> variables;            // in declaration order, all groups together
  std::vector<std::vector<int>> variable_groups; // indices into `variables`, one list per group
  std::vector<std::string> parameters;
  std::vector<std::optional<ComplexDD>> parameter_defaults;  // from "p = <number>;" where given
  std::vector<std::string> functions;
  std::vector<int> function_roots;               // node of each function in `graph`
  ExpressionGraph graph;
  std::vector<std::pair<std::string, std::string>> config;  // CONFIG settings, in file order
  std::vector<std::string> notes;                // things accepted but not honored, for the user
};

// Parses Bertini input text; `origin` names it in error messages ("FILE: line L, column C: ...").
// `random_seed` fixes the values of `random` and `random_real` constants.
ParsedSystem parse_bertini(std::string_view text, const std::string& origin, std::uint64_t random_seed = 1);
// Reads and parses a file; throws io::InputError when it cannot be read.
ParsedSystem parse_bertini_file(const std::filesystem::path& path, std::uint64_t random_seed = 1);

}  // namespace sixbar::homotopy
