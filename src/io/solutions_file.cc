#include "io/solutions_file.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "io/json_file.h"

namespace sixbar::io {
namespace {

// The count line is padded to a fixed width so that close() can fill it in after streaming.
constexpr int kCountWidth = 20;

std::string format_complex(Complex z) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17e %.17e", z.real(), z.imag());
  return buf;
}

struct NumberToken {
  std::string text;
  int line;
};

std::vector<NumberToken> read_tokens(const std::filesystem::path& path) {
  std::istringstream in(read_input_file(path));  // names a folder or an unreadable file
  std::vector<NumberToken> tokens;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream words(line);
    std::string word;
    while (words >> word) tokens.push_back({word, number});
  }
  return tokens;
}

double to_number(const std::filesystem::path& path, const NumberToken& t) {
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(t.text.c_str(), &end);
  if (end != t.text.c_str() + t.text.size())
    throw InputError(path.string() + ": line " + std::to_string(t.line) + ": '" + t.text + "' is not a number");
  if (!std::isfinite(v))
    throw InputError(path.string() + ": line " + std::to_string(t.line) + ": '" + t.text +
                     "' is not a finite number (NaN and infinity are refused)");
  return v;
}

// A count: a non-negative decimal integer that fits a long (strtol saturates on overflow).
bool is_count(const NumberToken& t, long& value) {
  char* end = nullptr;
  errno = 0;
  value = std::strtol(t.text.c_str(), &end, 10);
  return end == t.text.c_str() + t.text.size() && !t.text.empty() && value >= 0 && errno != ERANGE;
}

}  // namespace

SolutionTextWriter::SolutionTextWriter(const std::filesystem::path& path, int num_variables)
    : path_(path), out_(path), num_variables_(num_variables) {
  if (!out_) throw InputError(path.string() + ": cannot write the file");
  out_ << std::string(kCountWidth, ' ') << "\n\n";
}

SolutionTextWriter::~SolutionTextWriter() {
  if (closed_) return;
  try {
    close();
  } catch (const InputError&) {
    // A destructor must not throw; close() reports the failure to callers that ask.
  }
}

void SolutionTextWriter::add(const Complex* x) {
  for (int i = 0; i < num_variables_; ++i) out_ << format_complex(x[i]) << '\n';
  out_ << '\n';
  ++count_;
}

void SolutionTextWriter::close() {
  if (closed_) return;
  closed_ = true;
  out_.seekp(0);
  std::string count = std::to_string(count_);
  out_ << count;
  out_.close();
  if (!out_) throw InputError(path_.string() + ": write failed");
}

std::vector<std::vector<Complex>> read_solutions_text(const std::filesystem::path& path, int num_variables) {
  std::vector<NumberToken> tokens = read_tokens(path);
  if (tokens.empty()) throw InputError(path.string() + ": empty file (expected the number of solutions first)");
  long count = 0;
  if (!is_count(tokens[0], count))
    throw InputError(path.string() + ": line " + std::to_string(tokens[0].line) + ": expected the number of " +
                     "solutions, found '" + tokens[0].text + "'");
  const std::size_t per_solution = 2 * static_cast<std::size_t>(num_variables);
  if (static_cast<std::size_t>(count) > tokens.size())  // also keeps count * per_solution from overflowing
    throw InputError(path.string() + ": the file announces " + std::to_string(count) + " solutions of " +
                     std::to_string(num_variables) + " variables but holds only " + std::to_string(tokens.size() - 1) +
                     " numbers");
  const std::size_t expected = 1 + static_cast<std::size_t>(count) * per_solution;
  if (tokens.size() < expected) {
    std::size_t complete = (tokens.size() - 1) / per_solution;
    throw InputError(path.string() + ": the file announces " + std::to_string(count) + " solutions of " +
                     std::to_string(num_variables) + " variables (re im per line) but holds only " +
                     std::to_string(complete) + " complete ones");
  }
  if (tokens.size() > expected)
    throw InputError(path.string() + ": line " + std::to_string(tokens[expected].line) + ": more numbers than " +
                     std::to_string(count) + " solutions of " + std::to_string(num_variables) + " variables");
  std::vector<std::vector<Complex>> solutions(count, std::vector<Complex>(num_variables));
  std::size_t k = 1;
  for (auto& s : solutions)
    for (auto& v : s) {
      double re = to_number(path, tokens[k++]);
      double im = to_number(path, tokens[k++]);
      v = {re, im};
    }
  return solutions;
}

std::vector<Complex> read_parameters_text(const std::filesystem::path& path, int num_parameters) {
  std::vector<NumberToken> tokens = read_tokens(path);
  const std::size_t pairs = 2 * static_cast<std::size_t>(num_parameters);
  long count = 0;
  std::size_t first = 0;
  if (tokens.size() == pairs + 1 && is_count(tokens[0], count)) {  // a count line, which must be right
    if (count != num_parameters)
      throw InputError(path.string() + ": line " + std::to_string(tokens[0].line) + ": the count line says " +
                       std::to_string(count) + " parameters, the system has " + std::to_string(num_parameters));
    first = 1;
  }
  if (tokens.size() - first != pairs)
    throw InputError(path.string() + ": expected " + std::to_string(num_parameters) + " parameter values as " +
                     "\"re im\" pairs (" + std::to_string(pairs) + " numbers, optionally after a count line), found " +
                     std::to_string(tokens.size()) + " numbers");
  std::vector<Complex> values(num_parameters);
  for (int l = 0; l < num_parameters; ++l) {
    double re = to_number(path, tokens[first + 2 * l]);
    double im = to_number(path, tokens[first + 2 * l + 1]);
    values[l] = {re, im};
  }
  return values;
}

void write_parameters_text(const std::filesystem::path& path, const std::vector<Complex>& values) {
  std::ofstream out(path);
  if (!out) throw InputError(path.string() + ": cannot write the file");
  out << values.size() << "\n\n";
  for (Complex v : values) out << format_complex(v) << '\n';
  if (!out) throw InputError(path.string() + ": write failed");
}

SolutionCsvWriter::SolutionCsvWriter(const std::filesystem::path& path, const std::vector<std::string>& names)
    : path_(path), out_(path), num_variables_(names.size()) {
  if (!out_) throw InputError(path.string() + ": cannot write the file");
  out_ << "path,class,residual,condition";
  for (const auto& name : names) out_ << ',' << name << "_re," << name << "_im";
  out_ << ",real,duplicate\n";
}

void SolutionCsvWriter::add(std::size_t path, const std::string& classification, double residual,
                            double condition, const Complex* x, bool is_real, bool duplicate) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%zu,%s,%.3e,%.3e", path, classification.c_str(), residual, condition);
  out_ << buf;
  for (std::size_t i = 0; i < num_variables_; ++i) {
    std::snprintf(buf, sizeof buf, ",%.17e,%.17e", x[i].real(), x[i].imag());
    out_ << buf;
  }
  out_ << ',' << (is_real ? 1 : 0) << ',' << (duplicate ? 1 : 0) << '\n';
}

void SolutionCsvWriter::close() {
  out_.close();
  if (!out_) throw InputError(path_.string() + ": write failed");
}

}  // namespace sixbar::io
