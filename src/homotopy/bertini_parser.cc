#include "homotopy/bertini_parser.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "io/input_error.h"

namespace sixbar::homotopy {
namespace {

enum class Tok { identifier, number, symbol, end };

struct Token {
  Tok kind = Tok::end;
  std::string text;
  int line = 1, column = 1;
};

class Lexer {
 public:
  Lexer(std::string_view text, std::string origin) : text_(text), origin_(std::move(origin)) {}

  [[noreturn]] void fail(int line, int column, const std::string& message) const {
    throw io::InputError(origin_ + ": line " + std::to_string(line) + ", column " + std::to_string(column) +
                         ": " + message);
  }

  Token next() {
    skip_space_and_comments();
    Token t;
    t.line = line_;
    t.column = column_;
    if (pos_ >= text_.size()) return t;
    char c = text_[pos_];
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      t.kind = Tok::identifier;
      while (pos_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_'))
        t.text.push_back(advance());
      return t;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) ||
        (c == '.' && pos_ + 1 < text_.size() && std::isdigit(static_cast<unsigned char>(text_[pos_ + 1])))) {
      t.kind = Tok::number;
      while (pos_ < text_.size() && (std::isdigit(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '.'))
        t.text.push_back(advance());
      if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
        t.text.push_back(advance());
        if (pos_ < text_.size() && (text_[pos_] == '+' || text_[pos_] == '-')) t.text.push_back(advance());
        while (pos_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[pos_])))
          t.text.push_back(advance());
      }
      return t;
    }
    if (std::string_view("+-*/^(),;=:").find(c) != std::string_view::npos) {
      t.kind = Tok::symbol;
      t.text.push_back(advance());
      return t;
    }
    fail(t.line, t.column, std::string("unexpected character '") + c + "'");
  }

  // Raw text up to the next ';' (for CONFIG settings); the ';' is consumed.
  std::string raw_until_semicolon(int line, int column) {
    std::string out;
    while (pos_ < text_.size() && text_[pos_] != ';') {
      if (text_[pos_] == '%') {
        skip_space_and_comments();
        continue;
      }
      out.push_back(advance());
    }
    if (pos_ >= text_.size()) fail(line, column, "CONFIG setting without ';' (or CONFIG without END;)");
    advance();
    return out;
  }

  void skip_space_and_comments() {
    while (pos_ < text_.size()) {
      char c = text_[pos_];
      if (c == '%') {
        while (pos_ < text_.size() && text_[pos_] != '\n') advance();
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        advance();
      } else {
        break;
      }
    }
  }

 private:
  char advance() {
    char c = text_[pos_++];
    if (c == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    return c;
  }

  std::string_view text_;
  std::string origin_;
  std::size_t pos_ = 0;
  int line_ = 1, column_ = 1;
};

std::string format_exponent(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", value);
  return buf;
}

std::string trim(const std::string& s) {
  std::size_t b = s.find_first_not_of(" \t\r\n"), e = s.find_last_not_of(" \t\r\n");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

enum class NameKind { variable, parameter, constant, function, subfunction, path_variable };

struct NameInfo {
  NameKind kind;
  int index = -1;         // variable / parameter / function index
  int node = -1;          // defined value (constant, subfunction, function)
  int line = 0, column = 0;
};

class Parser {
 public:
  Parser(std::string_view text, const std::string& origin, std::uint64_t seed)
      : lex_(text, origin), rng_(seed) {
    tok_ = lex_.next();
  }

  ParsedSystem run() {
    bool seen_input = false;
    while (tok_.kind != Tok::end) {
      if (is_identifier("CONFIG")) {
        parse_config();
      } else if (is_identifier("INPUT")) {
        if (seen_input) fail("a second INPUT section");
        seen_input = true;
        advance();
        parse_input();
      } else {
        fail("expected CONFIG or INPUT, found '" + tok_.text + "'");
      }
    }
    if (!seen_input) fail("no INPUT section (expected INPUT ... END;)");
    finish();
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(const std::string& message) const { lex_.fail(tok_.line, tok_.column, message); }
  [[noreturn]] void fail_at(const Token& t, const std::string& message) const {
    lex_.fail(t.line, t.column, message);
  }
  void advance() { tok_ = lex_.next(); }
  bool is_identifier(const char* word) const { return tok_.kind == Tok::identifier && tok_.text == word; }
  bool is_symbol(char c) const { return tok_.kind == Tok::symbol && tok_.text[0] == c; }
  void expect_symbol(char c, const std::string& context) {
    if (!is_symbol(c))
      fail(std::string("expected '") + c + "' " + context + ", found " +
           (tok_.kind == Tok::end ? std::string("end of file") : "'" + tok_.text + "'"));
    advance();
  }

  void parse_config() {
    // CONFIG settings "KEY: value;" up to END; — read raw so any value syntax is accepted.
    while (true) {
      lex_.skip_space_and_comments();
      Token start = lex_.next();
      if (start.kind == Tok::end) fail_at(start, "CONFIG section without END;");
      if (start.kind == Tok::identifier && start.text == "END") {
        tok_ = lex_.next();
        expect_symbol(';', "after END");
        return;
      }
      if (start.kind != Tok::identifier) fail_at(start, "expected a setting name in CONFIG, found '" + start.text + "'");
      std::string rest = lex_.raw_until_semicolon(start.line, start.column);
      std::string value = trim(rest);
      if (!value.empty() && value[0] == ':') value = trim(value.substr(1));
      out_.config.emplace_back(start.text, value);
    }
  }

  void parse_input() {
    while (true) {
      if (tok_.kind == Tok::end) fail("INPUT section without END;");
      if (tok_.kind != Tok::identifier) fail("expected a declaration or a definition, found '" + tok_.text + "'");
      if (tok_.text == "END") {
        advance();
        expect_symbol(';', "after END");
        return;
      }
      const std::string word = tok_.text;
      if (word == "variable_group" || word == "parameter" || word == "constant" || word == "function" ||
          word == "pathvariable" || word == "random" || word == "random_real") {
        advance();
        parse_declaration(word);
      } else if (word == "hom_variable_group") {
        fail("hom_variable_group is not supported: declare the variables with variable_group (affine)");
      } else if (word == "variable") {
        fail("'variable' (Bertini's user-defined homotopy) is not supported: use variable_group");
      } else if (word == "subfunction") {
        advance();
        parse_names();  // subfunctions need no declaration; accept and forget one
      } else {
        parse_definition();
      }
    }
  }

  std::vector<Token> parse_names() {
    std::vector<Token> names;
    while (true) {
      if (tok_.kind != Tok::identifier) fail("expected a name, found '" + tok_.text + "'");
      names.push_back(tok_);
      advance();
      if (is_symbol(',')) {
        advance();
        continue;
      }
      expect_symbol(';', "after the list of names");
      return names;
    }
  }

  void declare(const Token& t, NameInfo info) {
    if (t.text == "I" || t.text == "Pi")
      fail_at(t, "'" + t.text + "' is reserved (the imaginary unit / pi)");
    auto it = names_.find(t.text);
    if (it != names_.end())
      fail_at(t, "'" + t.text + "' is already declared (line " + std::to_string(it->second.line) + ")");
    info.line = t.line;
    info.column = t.column;
    names_.emplace(t.text, info);
  }

  void parse_declaration(const std::string& word) {
    std::vector<Token> names = parse_names();
    ExpressionGraph& g = out_.graph;
    if (word == "variable_group") {
      std::vector<int> group;
      for (const Token& t : names) {
        int index = static_cast<int>(out_.variables.size());
        declare(t, {NameKind::variable, index, g.variable(index)});
        out_.variables.push_back(t.text);
        group.push_back(index);
      }
      out_.variable_groups.push_back(group);
    } else if (word == "parameter") {
      for (const Token& t : names) {
        int index = static_cast<int>(out_.parameters.size());
        declare(t, {NameKind::parameter, index, g.parameter(index)});
        out_.parameters.push_back(t.text);
        out_.parameter_defaults.emplace_back();
      }
    } else if (word == "constant") {
      for (const Token& t : names) declare(t, {NameKind::constant, -1, -1});
    } else if (word == "function") {
      for (const Token& t : names) {
        int index = static_cast<int>(out_.functions.size());
        declare(t, {NameKind::function, index, -1});
        out_.functions.push_back(t.text);
        function_tokens_.push_back(t);
      }
    } else if (word == "pathvariable") {
      for (const Token& t : names) declare(t, {NameKind::path_variable, -1, -1});
    } else {  // random, random_real: fixed once, from the seed
      std::normal_distribution<double> normal;
      for (const Token& t : names) {
        double re = normal(rng_), im = word == "random" ? normal(rng_) : 0.0;
        double scale = word == "random" ? std::hypot(re, im) : 1.0;
        ComplexDD value = word == "random" ? ComplexDD(DD(re / scale), DD(im / scale)) : ComplexDD(DD(re));
        declare(t, {NameKind::constant, -1, g.constant(value)});
      }
    }
  }

  void parse_definition() {
    Token name = tok_;
    advance();
    expect_symbol('=', "after '" + name.text + "' (a definition name = expression;)");
    uses_path_variable_ = false;
    int node = parse_expression();
    expect_symbol(';', "at the end of the definition of '" + name.text + "'");
    ExpressionGraph& g = out_.graph;
    auto it = names_.find(name.text);
    if (it == names_.end()) {
      if (uses_path_variable_) fail_at(name, "the path variable may only appear in parameter definitions");
      declare(name, {NameKind::subfunction, -1, node});
      return;
    }
    NameInfo& info = it->second;
    auto redefined = [&] {
      fail_at(name, "'" + name.text + "' is defined twice (first definition line " + std::to_string(info.line) + ")");
    };
    switch (info.kind) {
      case NameKind::variable: fail_at(name, "'" + name.text + "' is a variable and cannot be assigned");
      case NameKind::path_variable: fail_at(name, "'" + name.text + "' is the path variable and cannot be assigned");
      case NameKind::parameter: {
        auto& def = out_.parameter_defaults[info.index];
        if (uses_path_variable_) {
          out_.notes.push_back("parameter '" + name.text + "' is defined through the path variable (line " +
                               std::to_string(name.line) + "); that definition is ignored: sixbar sets " +
                               "parameters from the command line or a parameters file");
          return;
        }
        if (!g.is_constant(node))
          fail_at(name, "parameter '" + name.text + "' may only be given a number as its default value");
        if (def) redefined();
        def = g.node(node).value;
        return;
      }
      case NameKind::constant:
        if (uses_path_variable_ || !g.is_constant(node))
          fail_at(name, "constant '" + name.text + "' must be defined by numbers and other constants");
        if (info.node >= 0) redefined();
        info.node = node;
        info.line = name.line;
        return;
      case NameKind::function:
        if (uses_path_variable_) fail_at(name, "the path variable may only appear in parameter definitions");
        if (info.node >= 0) redefined();
        info.node = node;
        return;
      case NameKind::subfunction: redefined();
    }
  }

  // Nesting (parentheses, unary signs, exponents: each passes through parse_unary) is bounded: the parser
  // recurses five frames per level, and 20000 levels overflowed the stack (issue 26); under AddressSanitizer
  // 2000 did (scripts/sanitize.sh). No real system nests a tenth as deep as 500.
  static constexpr int kMaxNesting = 500;
  struct Nesting {
    Parser& parser;
    explicit Nesting(Parser& p) : parser(p) {
      if (++parser.depth_ > kMaxNesting)
        parser.fail("the expression nests deeper than " + std::to_string(kMaxNesting) +
                    " levels (parentheses, unary signs and exponents together)");
    }
    ~Nesting() { --parser.depth_; }
  };

  // A constant folded from numbers must stay finite (1e200^2 overflows a double).
  int finite_constant(int node, const Token& op) {
    const ExprNode& n = out_.graph.node(node);
    if (out_.graph.is_constant(node) &&
        !(std::isfinite(double(n.value.re)) && std::isfinite(double(n.value.im))))
      fail_at(op, "the number computed at this '" + op.text + "' overflows a double (it is not finite)");
    return node;
  }

  int parse_expression() {
    int left = parse_term();
    while (is_symbol('+') || is_symbol('-')) {
      bool plus = is_symbol('+');
      Token op = tok_;
      advance();
      int right = parse_term();
      left = finite_constant(plus ? out_.graph.add(left, right) : out_.graph.sub(left, right), op);
    }
    return left;
  }

  int parse_term() {
    int left = parse_unary();
    while (is_symbol('*') || is_symbol('/')) {
      bool times = is_symbol('*');
      Token op = tok_;
      advance();
      int right = parse_unary();
      if (times) {
        left = finite_constant(out_.graph.mul(left, right), op);
      } else {
        int q = out_.graph.div(left, right);
        if (q < 0) fail_at(op, "division by zero");
        left = finite_constant(q, op);
      }
    }
    return left;
  }

  int parse_unary() {
    const Nesting nesting(*this);
    if (is_symbol('-')) {
      advance();
      return out_.graph.neg(parse_unary());
    }
    if (is_symbol('+')) {
      advance();
      return parse_unary();
    }
    return parse_power();
  }

  int parse_power() {
    int base = parse_primary();
    if (!is_symbol('^')) return base;
    Token op = tok_;
    advance();
    Token exponent_start = tok_;
    int e = parse_unary();  // right-associative: a^b^c = a^(b^c); -x^2 = -(x^2)
    ExpressionGraph& g = out_.graph;
    const ExprNode& n = g.node(e);
    double value = double(n.value.re);
    if (!g.is_constant(e)) fail_at(exponent_start, "an exponent must be a number, not an expression in the unknowns");
    if (n.value.im.hi != 0 || value != std::floor(value))
      fail_at(exponent_start, "an exponent must be an integer; found a non-integer exponent");
    if (std::abs(value) > 10000)
      fail_at(exponent_start, "an exponent may be at most 10000 in magnitude; found " + format_exponent(value));
    int p = g.pow(base, static_cast<int>(value));
    if (p < 0) fail_at(op, "zero to a negative power");
    return finite_constant(p, op);
  }

  int parse_primary() {
    ExpressionGraph& g = out_.graph;
    Token t = tok_;
    if (t.kind == Tok::number) {
      advance();
      return g.constant(ComplexDD(parse_number(t)));
    }
    if (is_symbol('(')) {
      advance();
      int e = parse_expression();
      expect_symbol(')', "to close the parenthesis");
      return e;
    }
    if (t.kind != Tok::identifier)
      fail(tok_.kind == Tok::end ? "unexpected end of file in an expression"
                                 : "expected a number, a name or '(' in an expression, found '" + t.text + "'");
    advance();
    if (is_symbol('('))
      fail_at(t, "function calls such as '" + t.text + "(...)' are not supported (polynomial and rational "
                 "systems only)");
    if (t.text == "I") return g.constant(ComplexDD(DD(0.0), DD(1.0)));
    if (t.text == "Pi") return g.constant(ComplexDD(DD(3.141592653589793116, 1.224646799147353207e-16)));
    auto it = names_.find(t.text);
    if (it == names_.end()) fail_at(t, "undefined name '" + t.text + "'");
    const NameInfo& info = it->second;
    switch (info.kind) {
      case NameKind::path_variable:
        uses_path_variable_ = true;
        return g.constant(0.0);
      case NameKind::function:
        if (info.node < 0) fail_at(t, "function '" + t.text + "' is used before it is defined");
        return info.node;
      case NameKind::constant:
        if (info.node < 0) fail_at(t, "constant '" + t.text + "' is used before it is defined");
        return info.node;
      default: return info.node;
    }
  }

  DD parse_number(const Token& t) {
    // A token like "1.2.3" or "1e" is malformed; strtod guards against non-finite values like 1e999.
    char* end = nullptr;
    double approx = std::strtod(t.text.c_str(), &end);
    if (end != t.text.c_str() + t.text.size()) fail_at(t, "malformed number '" + t.text + "'");
    if (!std::isfinite(approx)) fail_at(t, "the number '" + t.text + "' is not finite");
    std::size_t e = t.text.find_first_of("eE");
    if (e != std::string::npos && t.text.size() - e > 6) return DD(approx);  // tiny or huge exponent
    try {
      return parse_dd(t.text);
    } catch (const std::invalid_argument&) {
      fail_at(t, "malformed number '" + t.text + "'");
    }
  }

  void finish() {
    for (std::size_t i = 0; i < out_.functions.size(); ++i) {
      const NameInfo& info = names_.at(out_.functions[i]);
      if (info.node < 0)
        fail_at(function_tokens_[i], "function '" + out_.functions[i] + "' is declared but never defined");
      out_.function_roots.push_back(info.node);
    }
    if (out_.variables.empty()) fail("no variables declared (variable_group x, y;)");
    if (out_.functions.empty()) fail("no functions declared (function f1, f2;)");
    if (out_.functions.size() != out_.variables.size())
      lex_.fail(function_tokens_[0].line, function_tokens_[0].column,
                "the system is not square: " + std::to_string(out_.functions.size()) + " functions in " +
                    std::to_string(out_.variables.size()) + " variables");
  }

  Lexer lex_;
  Token tok_;
  std::mt19937_64 rng_;
  ParsedSystem out_;
  std::map<std::string, NameInfo> names_;
  std::vector<Token> function_tokens_;
  bool uses_path_variable_ = false;
  int depth_ = 0;
};

}  // namespace

ParsedSystem parse_bertini(std::string_view text, const std::string& origin, std::uint64_t random_seed) {
  ParsedSystem system = Parser(text, origin, random_seed).run();
  system.name = origin;
  system.origin = origin;
  return system;
}

ParsedSystem parse_bertini_file(const std::filesystem::path& path, std::uint64_t random_seed) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw io::InputError(path.string() + ": is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw io::InputError(path.string() + ": cannot open the file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw io::InputError(path.string() + ": cannot read the file");
  ParsedSystem system = parse_bertini(buffer.str(), path.string(), random_seed);
  system.name = path.stem().string();
  return system;
}

}  // namespace sixbar::homotopy
