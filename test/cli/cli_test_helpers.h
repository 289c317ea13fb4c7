// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// What the CLI tests (test/cli/*.cpp) share: running `intrinsic`
// (INTRINSIC_CLI_PATH, or $INTRINSIC_CLI) as a subprocess with stdout and stderr captured to
// scratch files, a small JSON reader for its one output line, plain key
// look-ups in that line, and the error contract (non-zero exit, nothing on
// stdout, exactly one `intrinsic: error: ` line on stderr). One copy, so that
// every test file checks the contract the same way.
//
// Include only where INTRINSIC_CLI_PATH is defined (the CLI target is built).

#ifndef INTRINSIC_TEST_CLI_TEST_HELPERS_H
#define INTRINSIC_TEST_CLI_TEST_HELPERS_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/helpers.h>

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <atomic>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace cli_test {

namespace fs = std::filesystem;

// The CLI under test: $INTRINSIC_CLI when set (the sanitizer build runs the
// Release build's CLI tests against its own instrumented CLI), else this
// build's.
inline const std::string& cli_path() {
  static const std::string path = [] {
    const char* e = std::getenv("INTRINSIC_CLI");
    return std::string(e && *e ? e : INTRINSIC_CLI_PATH);
  }();
  return path;
}

// Whether that CLI is built with the sanitizers ($INTRINSIC_CLI_SANITIZED set
// to anything but 0 says so for a CLI of another build).
inline bool cli_is_sanitized() {
#ifdef INTRINSIC_SANITIZE
  return true;
#else
  const char* e = std::getenv("INTRINSIC_CLI_SANITIZED");
  return e && *e && std::string(e) != "0";
#endif
}

// The CLI's test meshes (test/data/cli).
inline const fs::path cli_data = fs::path(INTRINSIC_TEST_DATA_DIR) / "cli";

// ---------------------------------------------------------------------------
// A small JSON reader, enough for the CLI's output.

struct Json {
  enum class Type { null, boolean, number, string, object, array } type = Type::null;
  bool b = false;
  double num = 0;
  std::string str;
  std::map<std::string, Json> obj;
  std::vector<Json> arr;

  bool has(const std::string& k) const { return type == Type::object && obj.count(k) > 0; }
  const Json& operator[](const std::string& k) const {
    const auto it = obj.find(k);
    if (it == obj.end()) throw std::runtime_error("missing JSON key '" + k + "'");
    return it->second;
  }
  double number() const {
    if (type != Type::number) throw std::runtime_error("JSON value is not a number");
    return num;
  }
  std::size_t count() const {
    const double x = number();
    if (x < 0 || x != double(std::size_t(x))) throw std::runtime_error("JSON value is not a count");
    return std::size_t(x);
  }
};

class Json_parser {
public:
  explicit Json_parser(const std::string& s) : s_(s) {}
  Json parse_document() {
    Json v = value();
    ws();
    if (i_ != s_.size()) fail("trailing characters");
    return v;
  }

private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("JSON: " + what + " at offset " + std::to_string(i_));
  }
  void ws() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r')) ++i_;
  }
  bool eat(char c) {
    ws();
    if (i_ < s_.size() && s_[i_] == c) { ++i_; return true; }
    return false;
  }
  void expect(char c) {
    if (!eat(c)) fail(std::string("expected '") + c + "'");
  }
  std::string string_literal() {
    expect('"');
    std::string o;
    while (i_ < s_.size() && s_[i_] != '"') {
      char c = s_[i_++];
      if (static_cast<unsigned char>(c) < 0x20) fail("control character in string");
      if (c == '\\') {
        if (i_ >= s_.size()) fail("bad escape");
        c = s_[i_++];
        switch (c) {
        case '"': case '\\': case '/': o += c; break;
        case 'n': o += '\n'; break;
        case 't': o += '\t'; break;
        case 'r': o += '\r'; break;
        case 'b': o += '\b'; break;
        case 'f': o += '\f'; break;
        case 'u': {
          if (i_ + 4 > s_.size()) fail("bad \\u escape");
          const unsigned cp = static_cast<unsigned>(std::stoul(s_.substr(i_, 4), nullptr, 16));
          i_ += 4;
          o += cp < 0x80 ? static_cast<char>(cp) : '?';
          break;
        }
        default: fail("bad escape");
        }
      } else {
        o += c;
      }
    }
    expect('"');
    return o;
  }
  Json value() {
    ws();
    if (i_ >= s_.size()) fail("unexpected end");
    Json v;
    const char c = s_[i_];
    if (c == '{') {
      ++i_;
      v.type = Json::Type::object;
      if (eat('}')) return v;
      do {
        ws();
        const std::string k = string_literal();
        if (v.obj.count(k)) fail("duplicate key '" + k + "'");
        expect(':');
        v.obj[k] = value();
      } while (eat(','));
      expect('}');
    } else if (c == '[') {
      ++i_;
      v.type = Json::Type::array;
      if (eat(']')) return v;
      do v.arr.push_back(value());
      while (eat(','));
      expect(']');
    } else if (c == '"') {
      v.type = Json::Type::string;
      v.str = string_literal();
    } else if (s_.compare(i_, 4, "true") == 0) {
      i_ += 4;
      v.type = Json::Type::boolean;
      v.b = true;
    } else if (s_.compare(i_, 5, "false") == 0) {
      i_ += 5;
      v.type = Json::Type::boolean;
    } else if (s_.compare(i_, 4, "null") == 0) {
      i_ += 4;
    } else {
      const std::size_t b = i_;
      if (i_ < s_.size() && s_[i_] == '-') ++i_;
      while (i_ < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[i_])) || s_[i_] == '.' || s_[i_] == 'e' ||
                                s_[i_] == 'E' || s_[i_] == '+' || s_[i_] == '-'))
        ++i_;
      if (b == i_) fail("unexpected character");
      std::size_t used = 0;
      v.type = Json::Type::number;
      v.num = std::stod(s_.substr(b, i_ - b), &used);
      if (used != i_ - b) fail("bad number");
    }
    return v;
  }
  const std::string& s_;
  std::size_t i_ = 0;
};

// ---------------------------------------------------------------------------
// Running the CLI

struct Cli_run {
  int status = -1;  // exit status, or -1 if killed by a signal
  std::string out, err;
  std::string command;

  std::vector<std::string> err_lines() const { return lines(err); }
  std::vector<std::string> out_lines() const { return lines(out); }
  static std::vector<std::string> lines(const std::string& s) {
    std::vector<std::string> v;
    std::istringstream is(s);
    std::string l;
    while (std::getline(is, l)) v.push_back(l);
    return v;
  }
  Json json() const {
    const auto l = out_lines();
    if (l.size() != 1) throw std::runtime_error("expected one line on stdout, got " + std::to_string(l.size()));
    return Json_parser(l[0]).parse_document();
  }
};

inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline fs::path scratch_dir() {
  const fs::path d = fs::path(INTRINSIC_BINARY_DIR) / "test_scratch" / "cli";
  fs::create_directories(d);
  return d;
}

// A file name unique to this process and call.
inline fs::path scratch_file(const std::string& stem, const std::string& ext) {
  static std::atomic<int> counter{0};
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string test = info ? std::string(info->name()) : std::string("test");
  return scratch_dir() / (test + "_" + stem + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ext);
}

inline std::string slurp(const fs::path& p) {
  std::ifstream is(p, std::ios::binary);
  std::ostringstream os;
  os << is.rdbuf();
  return os.str();
}

// Runs `prefix` (shell words before the tool, e.g. "cd DIR && TMPDIR=... ") and
// the tool with `args`, stdin from /dev/null, stdout to `stdout_to` (captured
// from a scratch file if empty), stderr captured.
inline Cli_run run_cli_with(const std::string& prefix, const std::vector<std::string>& args,
                            const std::string& stdout_to = "") {
  const fs::path out = scratch_file("stdout", ".txt"), err = scratch_file("stderr", ".txt");
  Cli_run r;
  r.command = prefix + shell_quote(cli_path());
  // Appended piecewise: `" " + std::string&&` trips a GCC 12 -Wrestrict false positive.
  for (const auto& a : args) {
    r.command += ' ';
    r.command += shell_quote(a);
  }
  std::string cmd = r.command;
  cmd.append(" </dev/null >").append(shell_quote(stdout_to.empty() ? out.string() : stdout_to));
  cmd.append(" 2>").append(shell_quote(err.string()));
  const int w = std::system(cmd.c_str());
  r.status = (w != -1 && WIFEXITED(w)) ? WEXITSTATUS(w) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

inline Cli_run run_cli(const std::vector<std::string>& args) { return run_cli_with("", args); }

inline std::string describe(const Cli_run& r) {
  return "command: " + r.command + "\nstatus: " + std::to_string(r.status) + "\nstdout: " + r.out +
         "\nstderr: " + r.err;
}

// The error contract: non-zero exit, nothing on stdout, one line on stderr.
inline void expect_error(const std::vector<std::string>& args, const std::string& needle = "") {
  const Cli_run r = run_cli(args);
  SCOPED_TRACE(describe(r));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.status, -1) << "killed by a signal";
  EXPECT_TRUE(r.out.empty());
  const auto lines = r.err_lines();
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_FALSE(r.err.empty() || r.err.back() != '\n') << "stderr line not terminated";
  EXPECT_EQ(lines[0].rfind("intrinsic: error: ", 0), 0u);
  if (!needle.empty()) {
    EXPECT_NE(lines[0].find(needle), std::string::npos) << "expected '" << needle << "'";
  }
}

// The exit status of a usage error (2), with the rest of the error contract.
inline void expect_usage_error(const Cli_run& r) {
  SCOPED_TRACE(describe(r));
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind("intrinsic: error: ", 0), 0u) << r.err;
}

inline std::size_t count_lines(const std::string& s) { return std::size_t(std::count(s.begin(), s.end(), '\n')); }

// Plain look-ups of the first `"key":` in the CLI's one-line JSON output (the
// keys the tests ask for are unique in it, nested ones included). No
// std::regex: it trips a GCC 12 -Wmaybe-uninitialized false positive under
// sanitizers.

// The raw text of the value: numbers, booleans, strings; objects up to their
// closing brace. Empty if the key is missing.
inline std::string json_raw_value(const std::string& json, const std::string& key) {
  const std::string k = "\"" + key + "\":";
  const auto p = json.find(k);
  if (p == std::string::npos) return {};
  std::size_t depth = 0;
  std::string v;
  for (std::size_t i = p + k.size(); i < json.size(); ++i) {
    const char c = json[i];
    if (c == '{') ++depth;
    if (c == '}' && depth == 0) break;
    if (c == '}') --depth;
    if (c == ',' && depth == 0) break;
    v += c;
  }
  return v;
}

// The numeric value; throws if the key is missing or not a number.
inline double json_number(const std::string& json, const std::string& key) {
  const std::string v = json_raw_value(json, key);
  if (v.empty()) throw std::runtime_error("no key " + key + " in " + json);
  std::size_t used = 0;
  const double x = std::stod(v, &used);
  if (used == 0) throw std::runtime_error("key " + key + " is not a number");
  return x;
}

// The area of a mesh of convex planar polygons (a fan per face), such as the
// common subdivisions the CLI writes, read back with CGAL's reader.
template <class Polygon_mesh>
double polygon_mesh_area(const Polygon_mesh& m) {
  double a = 0;
  for (const auto f : faces(m)) {
    const auto h0 = halfedge(f, m);
    const auto& p0 = m.point(source(h0, m));
    for (auto h = next(h0, m); target(h, m) != source(h0, m); h = next(h, m))
      a += std::sqrt(CGAL::squared_area(p0, m.point(source(h, m)), m.point(target(h, m))));
  }
  return a;
}

} // namespace cli_test

#endif // INTRINSIC_TEST_CLI_TEST_HELPERS_H
