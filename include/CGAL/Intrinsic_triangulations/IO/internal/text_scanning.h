// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_TEXT_SCANNING_H
#define CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_TEXT_SCANNING_H

// Character and number scanning for the pre-validation of text files
// (file_format_checks.h). The rules deliberately mirror the `std::istream >>`
// extraction (libstdc++'s num_get) used by CGAL's readers: the pre-validation
// must accept exactly what CGAL's reader parses, and name the line and token
// of anything it would not.

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <limits>
#include <string>
#include <system_error>
#include <vector>

namespace CGAL {
namespace Intrinsic_triangulations {
namespace IO {
namespace internal {

inline bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}
inline bool is_blank(char c) {  // whitespace inside a line
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// `glued`: a number directly followed by other characters (`0.30-017`, `0abc`),
// which `>>` would split silently into a number and the rest.
enum class Number_status { ok, non_finite, failed, glued };

// Parses a floating point number at `p` (no leading whitespace). On success
// advances `p`. Detects words that `>>` would reject but that denote
// non-finite values (nan, inf, infinity, 1e999).
inline Number_status parse_double(const char*& p, const char* e, double& v) {
  if (p >= e) return Number_status::failed;
  const char* q = p;
  const char* tok_end = q;
  while (tok_end < e && !is_space(*tok_end)) ++tok_end;
  {
    const char* w = q;
    if (w < tok_end && (*w == '+' || *w == '-')) ++w;
    const char first = w < tok_end ? static_cast<char>(std::tolower(static_cast<unsigned char>(*w))) : '0';
    std::string word;
    if (first == 'n' || first == 'i')  // the words below; the test runs for every number of a file
    for (const char* c = w; c < tok_end && word.size() < 9; ++c)
      word += static_cast<char>(std::tolower(static_cast<unsigned char>(*c)));
    if (word == "nan" || word == "inf" || word == "infinity" || word.rfind("nan(", 0) == 0)
      return Number_status::non_finite;
  }
  // libstdc++'s num_get accumulates [sign] digits [. digits] [(e|E) [sign] digits]
  // (the exponent only after some mantissa digit), then converts the whole
  // accumulated string or fails: "0E" and "1e+" fail, "1." and ".5" succeed.
  const char* r = q;
  if (r < e && (*r == '+' || *r == '-')) ++r;
  bool mantissa = false;
  while (r < e && *r >= '0' && *r <= '9') { ++r; mantissa = true; }
  if (r < e && *r == '.') {
    ++r;
    while (r < e && *r >= '0' && *r <= '9') { ++r; mantissa = true; }
  }
  if (mantissa && r < e && (*r == 'e' || *r == 'E')) {
    ++r;
    if (r < e && (*r == '+' || *r == '-')) ++r;
    while (r < e && *r >= '0' && *r <= '9') ++r;
  }
  if (!mantissa) return Number_status::failed;
  const char* conv_begin = (*q == '+') ? q + 1 : q;
  const auto res = std::from_chars(conv_begin, r, v, std::chars_format::general);
  if (res.ec == std::errc::invalid_argument || res.ptr != r) return Number_status::failed;
  if (res.ec == std::errc::result_out_of_range) {
    const std::string tok(conv_begin, r);
    const double d = std::strtod(tok.c_str(), nullptr);
    if (std::isinf(d)) return Number_status::non_finite;  // `>>` fails on overflow
    v = d;                                                // underflow is accepted by `>>`
  }
  if (!std::isfinite(v)) return Number_status::non_finite;
  p = r;
  return Number_status::ok;
}

// Parses an integer like `std::istream >> int` (after whitespace skipping).
inline bool parse_int(const char*& p, const char* e, long long& v) {
  const char* q = p;
  if (q < e && *q == '+') ++q;
  const auto res = std::from_chars(q, e, v);
  if (res.ec != std::errc()) return false;
  if (v > std::numeric_limits<int>::max() || v < std::numeric_limits<int>::min()) return false;
  p = res.ptr;
  return true;
}

struct Line_numbers {
  const char* begin;
  std::size_t line_of(const char* p) const {
    return 1 + static_cast<std::size_t>(std::count(begin, p, '\n'));
  }
  std::string at(const char* p) const { return "line " + std::to_string(line_of(p)); }
};

inline bool only_whitespace(const char* p, const char* e) {
  for (; p < e; ++p)
    if (!is_space(*p)) return false;
  return true;
}

// Reads all numbers of a line [p, e) like CGAL's OFF scanner (`while(iss >> d)`),
// stopping at the first token that is not a number (or a number with other
// characters glued after it). `stop` and `stop_at`
// receive the status and position of that token, if any.
inline void scan_line_numbers(const char* p, const char* e, std::vector<double>& out,
                              Number_status& stop, const char*& stop_at) {
  out.clear();
  stop = Number_status::ok;
  stop_at = nullptr;
  for (;;) {
    while (p < e && is_space(*p)) ++p;
    if (p >= e) return;
    double d = 0;
    const char* q = p;
    const Number_status s = parse_double(q, e, d);
    if (s == Number_status::ok && q < e && !is_space(*q)) {
      stop = Number_status::glued;
      stop_at = p;
      return;
    }
    if (s != Number_status::ok) {
      stop = s;
      stop_at = p;
      return;
    }
    out.push_back(d);
    p = q;
  }
}

// Looks for a whole-word nan/inf token in text data, used to explain a failure
// of CGAL's PLY or STL reader.
inline bool has_non_finite_token(const std::string& data, std::size_t from) {
  const char* b = data.data() + std::min(from, data.size());
  const char* e = data.data() + data.size();
  for (const char* p = b; p < e;) {
    while (p < e && is_space(*p)) ++p;
    const char* ts = p;
    while (p < e && !is_space(*p)) ++p;
    if (p == ts) continue;
    double d;
    const char* q = ts;
    if ((*ts == 'n' || *ts == 'N' || *ts == 'i' || *ts == 'I' || *ts == '-' || *ts == '+' ||
         (*ts >= '0' && *ts <= '9')) &&
        parse_double(q, p, d) == Number_status::non_finite)
      return true;
  }
  return false;
}

}  // namespace internal
}  // namespace IO
}  // namespace Intrinsic_triangulations
}  // namespace CGAL

#endif  // CGAL_INTRINSIC_TRIANGULATIONS_IO_INTERNAL_TEXT_SCANNING_H
