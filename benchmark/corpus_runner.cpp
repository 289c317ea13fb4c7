// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Corpus runner (target bench_corpus_runner): times, on each mesh,
//   filtered  Intrinsic_triangulation<Filtered_intrinsic_traits>(mesh) + flip_to_Delaunay()
//   double    the same with Double_intrinsic_traits
//   CGAL IDT  CGAL::Heat_method_3::Intrinsic_Delaunay_triangulation_3<Mesh>(mesh)
//   exact     (with --exact, on meshes of at most --exact-max-faces faces)
//             the same with Exact_intrinsic_traits<CORE::Expr>
// each --repeat times, interleaved (one run of every method, then the next
// round, starting with a different method each round), after --warmup untimed
// rounds, and prints Markdown tables of the medians (ms).
//
// Usage:
//   bench_corpus_runner [--repeat N] [--warmup N] [--exact] [--exact-max-faces N]
//                       [--filter-stats] [--breakdown] [--no-loop-bunny]
//                       [--meshes-dir DIR] [--all DIR] [mesh ...]
// Meshes: corpus names without extension (looked up in the meshes directory),
// paths to mesh files, or bunny00_loop2 (bunny00 after two Loop subdivision
// steps, generated once and cached). Default: refined_elephant bunny00 blade
// armadillo bunny00_loop2. --all DIR: every .off/.obj/.ply/.stl file in DIR.
//
// Timed: construction from the mesh and the flips. Not timed: reading the
// mesh, destroying the result, the checks.

#include "bench_common.h"

#include <CGAL/boost/graph/copy_face_graph.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <ctime>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace intrinsic_bench;

// ---------------------------------------------------------------------------
// Filter statistics: the default traits with counters, for an untimed run.
// The levels reproduce the decision order of Filtered_intrinsic_traits
// (semi-static filter, Interval_nt, Exact_rational) to count where each
// predicate call is decided; the returned sign is always the base traits'.
// ---------------------------------------------------------------------------
struct Filter_counts {
  std::uint64_t delaunay_calls = 0, delaunay_static = 0, delaunay_interval = 0, delaunay_exact = 0;
  std::uint64_t convex_calls = 0, convex_interval = 0, convex_exact = 0;
  std::uint64_t triangle_calls = 0, triangle_exact = 0;
  std::uint64_t flipped_length_calls = 0;
};
inline Filter_counts counts;

// Whether the interval stage decides `pred` on these inputs.
template <class Predicate>
bool interval_decides(const Predicate& pred, double a, double b, double c, double d, double e) {
  CGAL::Protect_FPU_rounding<true> protect;
  try {
    using I = CGAL::Interval_nt<false>;
    const I ia(a), ib(b), ic(c), id(d), ie(e);
    (void)pred(ia * ia, ib * ib, ic * ic, id * id, ie * ie);
    return true;
  } catch (CGAL::Uncertain_conversion_exception&) {
    return false;
  }
}

struct Counting_filtered_traits : ITri::Filtered_intrinsic_traits {
  using Base = ITri::Filtered_intrinsic_traits;
  static constexpr const char* name() { return "filtered-counting"; }

  static CGAL::Sign delaunay_sign(double a, double b, double e, double c, double d) {
    ++counts.delaunay_calls;
    const double a2 = a * a, b2 = b * b, e2 = e * e, c2 = c * c, d2 = d * d;
    const double x = a2 + b2 - e2, y = c2 + d2 - e2;
    const double sx = (a2 + b2 + e2), sy = (c2 + d2 + e2);
    bool decided = false;
    if (sx < 1e280 && sy < 1e280 && (std::min)({a2, b2, e2, c2, d2}) > ITri::internal::smallest_safe_square) {
      const double ex = sx * ITri::internal::sum_of_squares_error, ey = sy * ITri::internal::sum_of_squares_error;
      decided = (x > ex && y > ey) || (x < -ex && y < -ey);
    }
    if (decided) ++counts.delaunay_static;
    else if (interval_decides(ITri::internal::Delaunay_sign_predicate{}, a, b, e, c, d)) ++counts.delaunay_interval;
    else ++counts.delaunay_exact;
    return Base::delaunay_sign(a, b, e, c, d);
  }
  static CGAL::Sign convex_corner_sign(double ab, double ac, double bc, double ad, double bd) {
    ++counts.convex_calls;
    if (interval_decides(ITri::internal::Convex_corner_predicate{}, ab, ac, bc, ad, bd)) ++counts.convex_interval;
    else ++counts.convex_exact;
    return Base::convex_corner_sign(ab, ac, bc, ad, bd);
  }
  static bool strict_triangle_inequality(double a, double b, double c) {
    ++counts.triangle_calls;
    if (a > 0 && b > 0 && c > 0 && std::isfinite(a) && std::isfinite(b) && std::isfinite(c)) {
      const auto near = [](double x, double y, double z) {
        const double s = y + z, slack = s * std::numeric_limits<double>::epsilon();
        return !(x < s - slack) && !(x > s + slack);
      };
      if (near(a, b, c) || near(b, c, a) || near(c, a, b)) ++counts.triangle_exact;
    }
    return Base::strict_triangle_inequality(a, b, c);
  }
  static double flipped_length(double ab, double bc, double ca, double ad, double db) {
    ++counts.flipped_length_calls;
    return Base::flipped_length(ab, bc, ca, ad, db);
  }
};

// ---------------------------------------------------------------------------
// Methods
// ---------------------------------------------------------------------------
struct Outcome {
  double ms = 0;
  std::size_t flips = 0;
  std::string error;
};

struct Method {
  std::string name;
  std::function<Outcome(const Mesh&)> run;
};

template <class Traits>
Outcome run_ours(const Mesh& m) {
  Outcome o;
  std::unique_ptr<ITri::Intrinsic_triangulation<Traits>> keep;
  const auto t0 = Clock::now();
  try {
    o.flips = build_and_flip<Traits>(m, keep);
    o.ms = ms_since(t0);
  } catch (const std::exception& e) {
    o.error = e.what();
  }
  return o;  // `keep` is destroyed here, after the clock stopped
}

Outcome run_cgal(const Mesh& m) {
  Outcome o;
  std::unique_ptr<CGAL_IDT> keep;
  const auto t0 = Clock::now();
  try {
    build_cgal_idt(m, keep);
    o.ms = ms_since(t0);
  } catch (const std::exception& e) {
    o.error = e.what();
  }
  return o;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string fmt(double x, int digits = 1) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << x;
  return os.str();
}

std::string load_average() {
  std::ifstream is("/proc/loadavg");
  std::string a, b, c;
  if (is >> a >> b >> c) return a + " " + b + " " + c;
  return "n/a";
}

// Non-Delaunay edges of a (double-kernel) result, by the exact predicate of the
// filtered traits on the same stored lengths.
template <class Tri>
std::size_t exact_non_Delaunay_edges(const Tri& t) {
  std::vector<std::array<ITri::size_type, 3>> fv, fe;
  fv.reserve(t.number_of_faces());
  fe.reserve(t.number_of_faces());
  for (const auto f : t.faces()) {
    const auto h = t.halfedge(f), n = t.next(h), p = t.prev(h);
    fv.push_back({t.source(h).idx(), t.target(h).idx(), t.target(n).idx()});
    fe.push_back({t.edge(h).idx(), t.edge(n).idx(), t.edge(p).idx()});
  }
  ITri::Intrinsic_triangulation<ITri::Filtered_intrinsic_traits> check(
      t.number_of_vertices(), fv, fe, t.lengths(), ITri::Geometry_check::allow_degenerate_faces);
  return check.number_of_non_Delaunay_edges();
}

struct Options {
  int repeat = 7;
  int warmup = 1;
  bool exact = false;
  std::size_t exact_max_faces = 20000;
  bool filter_stats = false;
  bool breakdown = false;
  bool loop_bunny = true;
  std::vector<std::string> meshes;
};

[[noreturn]] void usage(const char* argv0, int code) {
  std::cerr << "usage: " << argv0
            << " [--repeat N] [--warmup N] [--exact] [--exact-max-faces N] [--filter-stats] [--breakdown]\n"
               "       [--no-loop-bunny] [--meshes-dir DIR] [--all DIR] [mesh ...]\n";
  std::exit(code);
}

struct Row {
  std::string mesh;
  std::size_t faces = 0;
  std::vector<std::vector<double>> times;  // per method
  std::vector<std::size_t> flips;
  std::vector<std::string> errors;
  std::optional<std::size_t> double_non_Delaunay;
  Filter_counts stats;
  // --breakdown: build only, flips only (filtered, double), CGAL's mesh copy only
  double build_ms = 0, flip_filtered_ms = 0, flip_double_ms = 0, build_double_ms = 0, cgal_copy_ms = 0;
};

// A sink the optimizer cannot see through.
volatile std::size_t bench_sink = 0;
void benchmark_keep(std::size_t x) { bench_sink = bench_sink + x; }

template <class Traits>
std::pair<double, double> build_then_flip_medians(const Mesh& m, int repeat) {
  std::vector<double> b, f;
  for (int r = 0; r < repeat; ++r) {
    const auto t0 = Clock::now();
    ITri::Intrinsic_triangulation<Traits> t(m);
    b.push_back(ms_since(t0));
    const auto t1 = Clock::now();
    benchmark_keep(t.flip_to_Delaunay());
    f.push_back(ms_since(t1));
  }
  return {median(b), median(f)};
}

} // namespace

int main(int argc, char** argv) {
  Options opt;
  std::string all_dir;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(argv[0], 2);
      return argv[++i];
    };
    if (a == "--repeat") opt.repeat = std::max(1, std::stoi(value()));
    else if (a == "--warmup") opt.warmup = std::max(0, std::stoi(value()));
    else if (a == "--exact") opt.exact = true;
    else if (a == "--exact-max-faces") opt.exact_max_faces = std::stoul(value());
    else if (a == "--filter-stats") opt.filter_stats = true;
    else if (a == "--breakdown") opt.breakdown = true;
    else if (a == "--no-loop-bunny") opt.loop_bunny = false;
    else if (a == "--meshes-dir") meshes_dir() = value();
    else if (a == "--all") all_dir = value();
    else if (a == "-h" || a == "--help") usage(argv[0], 0);
    else if (!a.empty() && a[0] == '-') usage(argv[0], 2);
    else opt.meshes.push_back(a);
  }
  if (!all_dir.empty()) {
    std::vector<std::string> files;
    for (const auto& entry : std::filesystem::directory_iterator(all_dir)) {
      std::string ext = entry.path().extension().string();
      std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
      if (entry.is_regular_file() && (ext == ".off" || ext == ".obj" || ext == ".ply" || ext == ".stl"))
        files.push_back(entry.path().string());
    }
    std::sort(files.begin(), files.end());
    opt.meshes.insert(opt.meshes.end(), files.begin(), files.end());
  }
  if (opt.meshes.empty()) {
    for (const std::string& m : standard_meshes())
      if (opt.loop_bunny || m != loop_bunny_name) opt.meshes.push_back(m);
  }

  std::vector<Method> methods{{"filtered", run_ours<ITri::Filtered_intrinsic_traits>},
                              {"double", run_ours<ITri::Double_intrinsic_traits>},
                              {"CGAL IDT", run_cgal}};
  if (opt.exact) methods.push_back({"exact", run_ours<ITri::Exact_intrinsic_traits<>>});
  const std::size_t exact_index = 3;

  const std::string load_before = load_average();
  const std::time_t start = std::time(nullptr);
  std::vector<Row> rows;
  for (const std::string& name : opt.meshes) {
    Row row;
    row.mesh = std::filesystem::path(name).stem().string();
    const Mesh* m = nullptr;
    try {
      m = &mesh(name);
    } catch (const std::exception& e) {
      std::cerr << "[runner] " << name << ": cannot load: " << e.what() << "\n";
      continue;
    }
    row.faces = num_faces(*m);
    row.times.assign(methods.size(), {});
    row.flips.assign(methods.size(), 0);
    row.errors.assign(methods.size(), "");
    const auto enabled = [&](std::size_t k) {
      return !(opt.exact && k == exact_index && row.faces > opt.exact_max_faces);
    };
    std::cerr << "[runner] " << row.mesh << " (" << row.faces << " faces)" << std::flush;
    for (int r = -opt.warmup; r < opt.repeat; ++r) {
      const std::size_t first = std::size_t(r + opt.warmup) % methods.size();
      for (std::size_t j = 0; j < methods.size(); ++j) {
        const std::size_t k = (first + j) % methods.size();
        if (!enabled(k) || !row.errors[k].empty()) continue;
        const Outcome o = methods[k].run(*m);
        if (!o.error.empty()) { row.errors[k] = o.error; continue; }
        row.flips[k] = o.flips;
        if (r >= 0) row.times[k].push_back(o.ms);
      }
      std::cerr << '.' << std::flush;
    }
    std::cerr << "\n";
    // Untimed: exact check of the double result.
    try {
      ITri::Intrinsic_triangulation<ITri::Double_intrinsic_traits> t(*m);
      t.flip_to_Delaunay();
      row.double_non_Delaunay = exact_non_Delaunay_edges(t);
    } catch (const std::exception&) {
    }
    if (opt.filter_stats) {
      counts = {};
      try {
        ITri::Intrinsic_triangulation<Counting_filtered_traits> t(*m);
        t.flip_to_Delaunay();
      } catch (const std::exception& e) {
        std::cerr << "[runner] filter stats on " << row.mesh << ": " << e.what() << "\n";
      }
      row.stats = counts;
    }
    if (opt.breakdown) {
      try {
        std::tie(row.build_ms, row.flip_filtered_ms) =
            build_then_flip_medians<ITri::Filtered_intrinsic_traits>(*m, opt.repeat);
        std::tie(row.build_double_ms, row.flip_double_ms) =
            build_then_flip_medians<ITri::Double_intrinsic_traits>(*m, opt.repeat);
        std::vector<double> c;
        for (int r = 0; r < opt.repeat; ++r) {
          Mesh copy;
          const auto t0 = Clock::now();
          CGAL::copy_face_graph(*m, copy);
          c.push_back(ms_since(t0));
        }
        row.cgal_copy_ms = median(c);
      } catch (const std::exception& e) {
        std::cerr << "[runner] breakdown on " << row.mesh << ": " << e.what() << "\n";
      }
    }
    rows.push_back(std::move(row));
  }
  const std::time_t end = std::time(nullptr);

  // ----------------------------------------------------------------- output
  const auto cell = [&](const Row& row, std::size_t k) -> std::string {
    if (k >= methods.size()) return "";
    if (!row.errors[k].empty()) return "error";
    if (row.times[k].empty()) return "—";
    return fmt(median(row.times[k]));
  };
  const auto ratio = [&](const Row& row, std::size_t num, std::size_t den) -> std::string {
    if (!row.errors[num].empty() || !row.errors[den].empty() || row.times[num].empty() || row.times[den].empty())
      return "—";
    return fmt(median(row.times[num]) / median(row.times[den]), 2);
  };

  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M", std::localtime(&start));
  std::cout << "Medians of " << opt.repeat << " interleaved runs (after " << opt.warmup
            << " warm-up round), ms; build + flip_to_Delaunay, mesh reading excluded. " << date << ", "
            << std::thread::hardware_concurrency() << " hardware threads, load average " << load_before
            << " (start) / " << load_average() << " (end), " << (end - start) << " s.\n\n";
  std::cout << "| mesh | faces | filtered | double | CGAL IDT |";
  if (opt.exact) std::cout << " exact |";
  std::cout << " CGAL/filtered | filtered/double |\n";
  std::cout << "|---|---:|---:|---:|---:|";
  if (opt.exact) std::cout << "---:|";
  std::cout << "---:|---:|\n";
  for (const Row& row : rows) {
    std::cout << "| " << row.mesh << " | " << row.faces << " | " << cell(row, 0) << " | " << cell(row, 1) << " | "
              << cell(row, 2) << " |";
    if (opt.exact) std::cout << " " << cell(row, exact_index) << " |";
    std::cout << " " << ratio(row, 2, 0) << " | " << ratio(row, 0, 1) << " |\n";
  }

  std::cout << "\n| mesh | flips filtered | flips double |";
  if (opt.exact) std::cout << " flips exact |";
  std::cout << " double: non-Delaunay edges left (exact check) | min-max filtered | min-max double | min-max CGAL |\n";
  std::cout << "|---|---:|---:|";
  if (opt.exact) std::cout << "---:|";
  std::cout << "---:|---:|---:|---:|\n";
  const auto range = [&](const Row& row, std::size_t k) -> std::string {
    if (row.times[k].empty()) return "—";
    const auto [lo, hi] = std::minmax_element(row.times[k].begin(), row.times[k].end());
    return fmt(*lo) + "-" + fmt(*hi);
  };
  for (const Row& row : rows) {
    const auto flips = [&](std::size_t k) {
      return row.errors[k].empty() ? (row.times[k].empty() ? std::string("—") : std::to_string(row.flips[k]))
                                   : std::string("error");
    };
    std::cout << "| " << row.mesh << " | " << flips(0) << " | " << flips(1) << " |";
    if (opt.exact) std::cout << " " << flips(exact_index) << " |";
    std::cout << " " << (row.double_non_Delaunay ? std::to_string(*row.double_non_Delaunay) : "—") << " | "
              << range(row, 0) << " | " << range(row, 1) << " | " << range(row, 2) << " |\n";
  }

  bool any_error = false;
  for (const Row& row : rows)
    for (std::size_t k = 0; k < methods.size(); ++k)
      if (!row.errors[k].empty()) {
        if (!any_error) std::cout << "\nErrors:\n";
        any_error = true;
        std::cout << "- " << row.mesh << ", " << methods[k].name << ": " << row.errors[k] << "\n";
      }

  if (opt.filter_stats) {
    std::cout << "\nPredicate decisions of the filtered kernel (one untimed run):\n\n"
                 "| mesh | delaunay_sign calls | static filter | interval | exact rational | convex_corner_sign calls "
                 "| interval | exact rational | triangle ineq. calls | exact | flipped lengths |\n"
                 "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const Row& row : rows) {
      const Filter_counts& c = row.stats;
      std::cout << "| " << row.mesh << " | " << c.delaunay_calls << " | " << c.delaunay_static << " | "
                << c.delaunay_interval << " | " << c.delaunay_exact << " | " << c.convex_calls << " | "
                << c.convex_interval << " | " << c.convex_exact << " | " << c.triangle_calls << " | "
                << c.triangle_exact << " | " << c.flipped_length_calls << " |\n";
    }
  }
  if (opt.breakdown) {
    std::cout << "\nBreakdown (medians of " << opt.repeat
              << " runs, ms): construction only, flip_to_Delaunay only, and CGAL::copy_face_graph of the mesh "
                 "(the first step of CGAL's IDT constructor):\n\n"
                 "| mesh | build (filtered) | flip (filtered) | build (double) | flip (double) | "
                 "CGAL copy_face_graph |\n|---|---:|---:|---:|---:|---:|\n";
    for (const Row& row : rows)
      std::cout << "| " << row.mesh << " | " << fmt(row.build_ms) << " | " << fmt(row.flip_filtered_ms) << " | "
                << fmt(row.build_double_ms) << " | " << fmt(row.flip_double_ms) << " | " << fmt(row.cgal_copy_ms)
                << " |\n";
  }
  return any_error ? 1 : 0;
}
