#include "homotopy/bertini_parser.h"

#include <string>

#include <gtest/gtest.h>

#include "homotopy/polynomial_system.h"
#include "io/input_error.h"

namespace sixbar::homotopy {
namespace {

Complex value_at(const std::string& text, std::vector<Complex> x, std::vector<Complex> p = {}) {
  PolynomialSystem s(parse_bertini(text, "test.input"));
  std::vector<Complex> f(s.num_variables());
  s.evaluate(x.data(), p.data(), f.data(), nullptr, nullptr);
  return f[0];
}

// The message of the InputError that parsing `text` throws ("" when it parses).
std::string error_of(const std::string& text) {
  try {
    parse_bertini(text, "bad.input");
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(BertiniParser, ReadsDeclarationsGroupsAndConfig) {
  ParsedSystem s = parse_bertini(
      "CONFIG\n  TRACKTYPE: 0;\n  MPTYPE: 2; % comment\nEND;\n"
      "INPUT\n variable_group x, y;\n variable_group z;\n function f, g, h;\n"
      " f = x + y; g = y*z; h = z - 1;\nEND;\n",
      "sys");
  EXPECT_EQ(s.variables, (std::vector<std::string>{"x", "y", "z"}));
  ASSERT_EQ(s.variable_groups.size(), 2u);
  EXPECT_EQ(s.variable_groups[1], std::vector<int>{2});
  EXPECT_EQ(s.functions, (std::vector<std::string>{"f", "g", "h"}));
  ASSERT_EQ(s.config.size(), 2u);
  EXPECT_EQ(s.config[0].first, "TRACKTYPE");
  EXPECT_EQ(s.config[1].second, "2");
}

TEST(BertiniParser, PrecedenceAndAssociativityFollowTheUsualRules) {
  const std::string head = "INPUT variable_group x; function f; f = ";
  const Complex x = {0.7, -0.3};
  EXPECT_NEAR(std::abs(value_at(head + "-x^2; END;", {x}) - (-(x * x))), 0, 1e-15);
  EXPECT_NEAR(std::abs(value_at(head + "2^3^2*x; END;", {x}) - 512.0 * x), 0, 1e-12);  // 2^(3^2)
  EXPECT_NEAR(std::abs(value_at(head + "x - 1 - 2; END;", {x}) - (x - 3.0)), 0, 1e-15);
  EXPECT_NEAR(std::abs(value_at(head + "x/2/4; END;", {x}) - x / 8.0), 0, 1e-15);
  EXPECT_NEAR(std::abs(value_at(head + "x^-2 + 2^-1; END;", {x}) - (1.0 / (x * x) + 0.5)), 0, 1e-14);
  EXPECT_NEAR(std::abs(value_at(head + "(x+1)*(x-1); END;", {x}) - (x * x - 1.0)), 0, 1e-15);
  EXPECT_NEAR(std::abs(value_at(head + "+x*-x; END;", {x}) - (-x * x)), 0, 1e-15);
}

TEST(BertiniParser, NumbersConstantsAndTheImaginaryUnit) {
  const std::string text =
      "INPUT\n variable_group x;\n constant c, d;\n c = 1.5 + 2*I;\n d = c*.5e1 - 3.;\n"
      " function f;\n a = x*c; % subfunction\n f = a + d + 1.5e-3 + Pi; \nEND;";
  const Complex x = {0.25, 2.0}, c = {1.5, 2.0};
  Complex expected = x * c + (c * 5.0 - 3.0) + 1.5e-3 + 3.14159265358979323846;
  EXPECT_NEAR(std::abs(value_at(text, {x}) - expected), 0, 1e-14);
}

TEST(BertiniParser, ParametersWithDefaultsAndThePathVariable) {
  ParsedSystem s = parse_bertini(
      "INPUT variable_group x; parameter p, q; pathvariable t; p = t; q = 2 - I;\n"
      "function f; f = p*x^2 - q; END;",
      "param");
  ASSERT_EQ(s.parameters.size(), 2u);
  EXPECT_FALSE(s.parameter_defaults[0].has_value());  // defined through t: ignored, with a note
  ASSERT_TRUE(s.parameter_defaults[1].has_value());
  EXPECT_EQ(static_cast<Complex>(*s.parameter_defaults[1]), Complex(2, -1));
  ASSERT_EQ(s.notes.size(), 1u);
  EXPECT_NE(s.notes[0].find("'p'"), std::string::npos);
  const Complex x = {1.0, 1.0}, p = {0.5, 0.25}, q = {-1.0, 3.0};
  EXPECT_NEAR(std::abs(value_at("INPUT variable_group x; parameter p, q; function f; f = p*x^2 - q; END;",
                                {x}, {p, q}) - (p * x * x - q)),
              0, 1e-15);
}

TEST(BertiniParser, RandomConstantsAreFixedBySeed) {
  const std::string text = "INPUT variable_group x; random r; random_real s; function f; f = r*x + s; END;";
  PolynomialSystem a(parse_bertini(text, "a", 5)), b(parse_bertini(text, "b", 5)), c(parse_bertini(text, "c", 6));
  Complex x = 1.0, fa, fb, fc, ja, jc;
  a.evaluate(&x, nullptr, &fa, &ja, nullptr);
  b.evaluate(&x, nullptr, &fb, nullptr, nullptr);
  c.evaluate(&x, nullptr, &fc, &jc, nullptr);
  EXPECT_EQ(fa, fb);
  EXPECT_NE(fa, fc);
  EXPECT_NEAR(std::abs(ja), 1.0, 1e-15);  // random: on the unit circle
  EXPECT_NEAR(std::abs(jc), 1.0, 1e-15);
  EXPECT_EQ((fa - ja).imag(), 0.0);       // random_real: real
}

struct BadInput {
  const char* text;
  const char* message_part;  // what the error must say
  const char* position;      // "line L, column C"
};

void PrintTo(const BadInput& c, std::ostream* os) { *os << '"' << c.message_part << '"'; }

class BertiniParserErrors : public ::testing::TestWithParam<BadInput> {};

TEST_P(BertiniParserErrors, NameLineColumnAndCause) {
  std::string message = error_of(GetParam().text);
  ASSERT_FALSE(message.empty()) << "parsed without error: " << GetParam().text;
  EXPECT_NE(message.find("bad.input: "), std::string::npos) << message;
  EXPECT_NE(message.find(GetParam().message_part), std::string::npos) << message;
  EXPECT_NE(message.find(GetParam().position), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BertiniParserErrors,
    ::testing::Values(
        BadInput{"INPUT\nvariable_group x;\nfunction f;\nf = x + y;\nEND;", "undefined name 'y'", "line 4, column 9"},
        BadInput{"INPUT\nvariable_group x;\nfunction f;\nf = x + ;\nEND;", "expected a number", "line 4, column 9"},
        BadInput{"INPUT\nvariable_group x;\nfunction f;\nf = x\nEND;", "expected ';'", "line 5, column 1"},
        BadInput{"INPUT\nvariable_group x, y, z;\nfunction f, g;\nf = x; g = y;\nEND;",
                 "not square: 2 functions in 3 variables", "line 3, column 10"},
        BadInput{"INPUT\nvariable_group x, y;\nfunction f, g;\nf = x;\nEND;", "'g' is declared but never defined",
                 "line 3, column 13"},
        BadInput{"INPUT\nhom_variable_group x, y;\nEND;", "hom_variable_group is not supported", "line 2, column 1"},
        BadInput{"INPUT\nvariable_group x;\nfunction f;\nf = sin(x);\nEND;", "function calls", "line 4, column 5"},
        BadInput{"INPUT\nvariable_group x;\nfunction f;\nf = x^1.5;\nEND;", "integer", "line 4, column 7"},
        BadInput{"INPUT\nvariable_group x;\nfunction f;\nf = x^y;\nEND;", "undefined name 'y'", "line 4, column 7"},
        BadInput{"INPUT\nvariable_group x;\nfunction f;\nf = x/(2-2);\nEND;", "division by zero", "line 4, column 6"},
        BadInput{"INPUT\nvariable_group x;\nfunction f;\nf = x*1e999;\nEND;", "not finite", "line 4, column 7"},
        BadInput{"INPUT\nvariable_group x;\nfunction f;\nf = x;\nf = x;\nEND;", "defined twice", "line 5, column 1"},
        BadInput{"INPUT\nvariable_group x;\nvariable_group x;\nEND;", "already declared", "line 3, column 16"},
        BadInput{"INPUT\nvariable_group x;\nconstant c;\nc = x;\nEND;", "constant 'c' must be defined by numbers",
                 "line 4, column 1"},
        BadInput{"INPUT\nvariable_group x;\nfunction f;\nf = x # 2;\nEND;", "unexpected character '#'",
                 "line 4, column 7"},
        BadInput{"INPUT\nvariable_group x;\nfunction f;\nf = x;\n", "without END", "line 5, column 1"},
        BadInput{"variable_group x;", "expected CONFIG or INPUT", "line 1, column 1"},
        BadInput{"INPUT\nvariable_group x;\nfunction f;\nf = 1.2.3*x;\nEND;", "malformed number", "line 4, column 5"}));

// Each nesting level (parenthesis, unary sign, exponent) costs stack frames: bounded, reported with the
// place, and the bound is the same for the three (issue 26: 20,000 parentheses overflowed the stack).
TEST(BertiniParser, NestingIsBoundedAndReported) {
  auto nested = [](const std::string& open, const std::string& close, int depth) {
    std::string text = "INPUT\nvariable_group x;\nfunction f;\nf = ";
    for (int i = 0; i < depth; ++i) text += open;
    text += "x";
    for (int i = 0; i < depth; ++i) text += close;
    return text + " - 1;\nEND;\n";
  };
  // The expression itself is the first level: 499 parentheses inside it make 500.
  EXPECT_EQ(error_of(nested("(", ")", 499)), "");
  EXPECT_NE(error_of(nested("(", ")", 500)).find("bad.input: line 4, column 505: "), std::string::npos);
  EXPECT_NE(error_of(nested("(", ")", 20000)).find("nests deeper than 500 levels"), std::string::npos);
  EXPECT_NE(error_of(nested("-", "", 200000)).find("nests deeper"), std::string::npos);
  EXPECT_NE(error_of(nested("", "^1", 50000)).find("nests deeper"), std::string::npos);
  // Deep parentheses within the bound evaluate like none: ((x)) - 1 at x = 3 is 2.
  EXPECT_NEAR(std::abs(value_at(nested("(", ")", 499), {3.0}) - Complex(2.0)), 0, 1e-15);
}

TEST(BertiniParser, OverflowingConstantsAndCoefficientsAreRefused) {
  EXPECT_EQ(error_of("INPUT\nvariable_group x;\nfunction f;\nf = 1e200^2*x - 1;\nEND;\n"),
            "bad.input: line 4, column 10: the number computed at this '^' overflows a double (it is not finite)");
  EXPECT_NE(error_of("INPUT\nvariable_group x;\nfunction f;\nf = 1e300*1e300*x;\nEND;\n").find("'*' overflows"),
            std::string::npos);
  // 1e200^1 and 1e-200 * 1e-200 (underflow to 0) are finite and accepted.
  EXPECT_EQ(error_of("INPUT\nvariable_group x;\nfunction f;\nf = 1e200^1*x - 1e-200*1e-200;\nEND;\n"), "");
  try {
    PolynomialSystem(parse_bertini("INPUT\nvariable_group x;\nfunction f;\nf = (1e200*x)^2 - 1;\nEND;\n", "e.input"));
    ADD_FAILURE() << "(1e200 x)^2 was accepted";
  } catch (const io::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "e.input: f: a coefficient of its expanded form overflows a double (it is not finite)");
  }
}

TEST(BertiniParser, ExponentMessagesSayWhatIsWrong) {
  auto with = [](const std::string& power) {
    return error_of("INPUT\nvariable_group x;\nfunction f;\nf = x^" + power + ";\nEND;\n");
  };
  EXPECT_NE(with("100000").find("at most 10000 in magnitude; found 100000"), std::string::npos);
  EXPECT_NE(with("1.5").find("must be an integer"), std::string::npos);
  EXPECT_NE(with("x").find("must be a number, not an expression"), std::string::npos);
}

}  // namespace
}  // namespace sixbar::homotopy
