#pragma once
// Solution files of `sixbar solve-system`, in the formats other solvers read and write:
//  - Bertini-style text (finite_solutions, nonsingular_solutions, ...): the number of solutions, a blank
//    line, then each solution as one "re im" line per variable followed by a blank line. Also the format
//    of start solutions for a parameter homotopy.
//  - Parameter values: "re im" per parameter, optionally preceded by a count line (Bertini's
//    start_parameters / final_parameters files).
//  - CSV, one row per path: path, class, residual, condition, Re/Im of each variable, real, duplicate.
// Writers stream (one solution at a time, nothing held in memory), so millions of paths fit.
#include <complex>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/input_error.h"

namespace sixbar::io {

using Complex = std::complex<double>;

class SolutionTextWriter {
 public:
  // Throws InputError when the file cannot be written.
  SolutionTextWriter(const std::filesystem::path& path, int num_variables);
  ~SolutionTextWriter();
  SolutionTextWriter(const SolutionTextWriter&) = delete;
  SolutionTextWriter& operator=(const SolutionTextWriter&) = delete;

  void add(const Complex* x);
  // Writes the count into the header and closes the file (the destructor does it too, without throwing).
  void close();
  std::size_t count() const { return count_; }

 private:
  std::filesystem::path path_;
  std::ofstream out_;
  int num_variables_;
  std::size_t count_ = 0;
  bool closed_ = false;
};

// Reads a Bertini-style solution file of num_variables variables. Throws InputError naming the file and
// line for a malformed count, a missing or non-numeric value, NaN or infinity, or extra numbers.
std::vector<std::vector<Complex>> read_solutions_text(const std::filesystem::path& path, int num_variables);

// Reads num_parameters values "re im" (a leading count line is accepted). Throws InputError as above.
std::vector<Complex> read_parameters_text(const std::filesystem::path& path, int num_parameters);
// Writes parameter values in the format read_parameters_text reads (with a count line).
void write_parameters_text(const std::filesystem::path& path, const std::vector<Complex>& values);

class SolutionCsvWriter {
 public:
  SolutionCsvWriter(const std::filesystem::path& path, const std::vector<std::string>& variable_names);
  void add(std::size_t path, const std::string& classification, double residual, double condition,
           const Complex* x, bool is_real, bool duplicate);
  void close();

 private:
  std::filesystem::path path_;
  std::ofstream out_;
  std::size_t num_variables_;
};

}  // namespace sixbar::io
