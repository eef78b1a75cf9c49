#include "homotopy/double_double.h"

#include <cctype>
#include <cstdio>
#include <stdexcept>

namespace sixbar::homotopy {
namespace {

DD pow10(int e) {
  DD r(1.0), base(e < 0 ? 0.1 : 10.0);
  // 0.1 is inexact in binary; build negative powers by division to keep full precision.
  if (e < 0) {
    for (int i = 0; i < -e; ++i) r = r / DD(10.0);
    return r;
  }
  for (int i = 0; i < e; ++i) r = r * base;
  return r;
}

}  // namespace

std::string to_string(DD x, int digits) {
  if (!std::isfinite(x.hi)) return x.hi != x.hi ? "nan" : (x.hi > 0 ? "inf" : "-inf");
  if (digits < 1) digits = 1;
  if (digits > 32) digits = 32;
  std::string out;
  if (x.hi < 0) {
    out = "-";
    x = -x;
  }
  if (x.hi == 0) return out + "0.0e+00";
  int e = static_cast<int>(std::floor(std::log10(x.hi)));
  DD m = x / pow10(e);  // m in [1, 10), up to rounding
  if (m.hi >= 10) m = m / DD(10.0), ++e;
  if (m.hi < 1) m = m * DD(10.0), --e;
  std::string mant;
  for (int i = 0; i < digits + 1; ++i) {
    int d = static_cast<int>(std::floor(m.hi));
    if (d < 0) d = 0;
    if (d > 9) d = 9;
    mant.push_back(static_cast<char>('0' + d));
    m = (m - DD(static_cast<double>(d))) * DD(10.0);
  }
  // Round on the extra digit.
  if (mant.back() >= '5') {
    int i = digits - 1;
    while (i >= 0 && mant[i] == '9') mant[i--] = '0';
    if (i >= 0) {
      ++mant[i];
    } else {
      mant.insert(mant.begin(), '1');
      ++e;
    }
  }
  mant.resize(digits);
  out += mant.substr(0, 1) + "." + (digits > 1 ? mant.substr(1) : "0");
  char buf[16];
  std::snprintf(buf, sizeof buf, "e%+03d", e);
  return out + buf;
}

DD parse_dd(const std::string& text) {
  std::size_t i = 0, n = text.size();
  while (i < n && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  bool negative = false;
  if (i < n && (text[i] == '+' || text[i] == '-')) negative = text[i++] == '-';
  DD value(0.0);
  int exponent = 0, digits = 0;
  bool dot = false;
  for (; i < n; ++i) {
    char c = text[i];
    if (std::isdigit(static_cast<unsigned char>(c))) {
      value = value * DD(10.0) + DD(static_cast<double>(c - '0'));
      if (dot) --exponent;
      ++digits;
    } else if (c == '.' && !dot) {
      dot = true;
    } else {
      break;
    }
  }
  if (digits == 0) throw std::invalid_argument("not a number: '" + text + "'");
  if (i < n && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    bool eneg = false;
    if (i < n && (text[i] == '+' || text[i] == '-')) eneg = text[i++] == '-';
    int e = 0, edigits = 0;
    for (; i < n && std::isdigit(static_cast<unsigned char>(text[i])); ++i, ++edigits) e = 10 * e + (text[i] - '0');
    if (edigits == 0) throw std::invalid_argument("bad exponent in '" + text + "'");
    exponent += eneg ? -e : e;
  }
  while (i < n && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  if (i != n) throw std::invalid_argument("trailing characters in '" + text + "'");
  value = exponent >= 0 ? value * pow10(exponent) : value / pow10(-exponent);
  return negative ? -value : value;
}

}  // namespace sixbar::homotopy
