// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Corpus runner (target bench_corpus_runner): times, on each mesh,
//   filtered  Intrinsic_triangulation<Filtered_intrinsic_traits>(mesh) + flip_to_Delaunay()
//   double    the same with Double_intrinsic_traits
//   CGAL IDT  CGAL::Heat_method_3::Intrinsic_Delaunay_triangulation_3<Mesh>(mesh)
//   exact     (with --exact, on meshes of at most --exact-max-faces faces)
//             the same with Exact_intrinsic_traits<> (the time tables then add
//             the ratio exact/filtered per mesh and its median over the meshes)
// each --repeat times (default 7), interleaved (one run of every method per
// round, the rounds taking every order of the methods in turn, so that each
// method follows each other one equally often: a run right after CGAL's IDT
// was measured up to 15% slower on bunny00 than after one of ours), after
// --warmup untimed rounds (default 1), with more rounds until every method's
// timed runs add up to --min-time ms of CPU time (default 200: a small mesh
// is timed over hundreds of runs, so that a burst of load on the shared
// machine moves its medians little) or one method's to ten times that, and
// prints Markdown tables of the
// medians in ms: CPU time of the benchmark thread (CLOCK_THREAD_CPUTIME_ID,
// the robust number on a shared machine) and wall-clock time; then flips, an
// exact Delaunay check of the filtered and double results, and min-max.
//
// Usage:
//   bench_corpus_runner [--repeat N] [--warmup N] [--min-time MS] [--exact] [--exact-max-faces N]
//                       [--methods filtered,double,cgal,exact] [--filter-stats]
//                       [--breakdown] [--no-loop-bunny] [--no-checks]
//                       [--meshes-dir DIR] [--all DIR] [mesh ...]
//   --exact            adds the exact kernel, on meshes of at most
//                      --exact-max-faces faces (default 20000)
//   --methods          runs only these methods (e.g. for a profiler)
//   --filter-stats     one untimed run with counting traits: predicate calls
//                      and true ties (exact sign zero)
//   --breakdown        construction and flips timed separately, and
//                      CGAL::copy_face_graph alone (CGAL's first step)
//   --no-checks        skips the untimed exact Delaunay checks
// Meshes: corpus names without extension (looked up in --meshes-dir, default
// $INTRINSIC_CGAL_MESHES_DIR or the build's INTRINSIC_CGAL_MESHES_DIR), paths
// to mesh files, or bunny00_loop2 (bunny00 after two Loop subdivision steps,
// about 1.2M faces, generated once and cached in $INTRINSIC_BENCH_CACHE_DIR,
// default <tmp>/intrinsic-bench-cache). Default: refined_elephant bunny00
// blade armadillo bunny00_loop2. --all DIR: every .off/.obj/.ply/.stl in DIR.
//
// Timed: construction from the Surface_mesh and the flips (for CGAL: its
// constructor, which copies the mesh, flips and lays out every face). Not
// timed: reading the mesh, destroying the result, the checks. Exit status 1
// if some method threw on some mesh (reported under "Errors").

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
#include <numeric>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace intrinsic_bench;

// ---------------------------------------------------------------------------
// Predicate statistics: the default traits with counters, for an untimed run.
// Independent of how the filter is implemented: it counts the calls of each
// predicate and the true ties (exact sign zero, evaluated here on rationals),
// which no floating-point stage can decide. The returned sign is always the
// base traits' one.
// ---------------------------------------------------------------------------
struct Filter_counts {
  std::uint64_t delaunay_calls = 0, delaunay_ties = 0;
  std::uint64_t convex_calls = 0, convex_ties = 0;
  std::uint64_t triangle_calls = 0;
  std::uint64_t flipped_length_calls = 0;
};
inline Filter_counts counts;

struct Counting_filtered_traits : ITri::Filtered_intrinsic_traits {
  using Base = ITri::Filtered_intrinsic_traits;
  using Q = CGAL::Exact_rational;
  static constexpr const char* name() { return "filtered-counting"; }

  static CGAL::Sign delaunay_sign(double a, double b, double e, double c, double d) {
    ++counts.delaunay_calls;
    const Q qa(a), qb(b), qe(e), qc(c), qd(d);
    if (ITri::internal::delaunay_sign_from_squares<Q>(qa * qa, qb * qb, qe * qe, qc * qc, qd * qd) == CGAL::ZERO)
      ++counts.delaunay_ties;
    return Base::delaunay_sign(a, b, e, c, d);
  }
  static CGAL::Sign convex_corner_sign(double ab, double ac, double bc, double ad, double bd) {
    ++counts.convex_calls;
    const Q qab(ab), qac(ac), qbc(bc), qad(ad), qbd(bd);
    if (ITri::internal::convex_corner_sign_from_squares<Q>(qab * qab, qac * qac, qbc * qbc, qad * qad, qbd * qbd) ==
        CGAL::ZERO)
      ++counts.convex_ties;
    return Base::convex_corner_sign(ab, ac, bc, ad, bd);
  }
  static bool strict_triangle_inequality(double a, double b, double c) {
    ++counts.triangle_calls;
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
  double cpu_ms = 0, wall_ms = 0;
  std::size_t flips = 0;
  std::string error;
};

struct Method {
  std::string name;
  std::string key;  // for --methods
  std::function<Outcome(const Mesh&)> run;
};

template <class Traits>
Outcome run_ours(const Mesh& m) {
  Outcome o;
  std::unique_ptr<ITri::Intrinsic_triangulation<Traits>> keep;
  const Stopwatch watch;
  try {
    o.flips = build_and_flip<Traits>(m, keep);
    o.cpu_ms = watch.cpu_ms();
    o.wall_ms = watch.wall_ms();
  } catch (const std::exception& e) {
    o.error = e.what();
  }
  return o;  // `keep` is destroyed here, after the clock stopped
}

Outcome run_cgal(const Mesh& m) {
  Outcome o;
  std::unique_ptr<CGAL_IDT> keep;
  const Stopwatch watch;
  try {
    build_cgal_idt(m, keep);
    o.cpu_ms = watch.cpu_ms();
    o.wall_ms = watch.wall_ms();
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
  double min_time_ms = 200;
  bool exact = false;
  std::size_t exact_max_faces = 20000;
  bool filter_stats = false;
  bool breakdown = false;
  bool loop_bunny = true;
  bool checks = true;
  std::vector<std::string> methods;  // empty: all
  std::vector<std::string> meshes;
};

[[noreturn]] void usage(const char* argv0, int code) {
  std::cerr << "usage: " << argv0
            << " [--repeat N] [--warmup N] [--min-time MS] [--exact] [--exact-max-faces N] [--filter-stats]\n"
               "       [--breakdown] [--no-loop-bunny] [--no-checks] [--methods filtered,double,cgal,exact]\n"
               "       [--meshes-dir DIR] [--all DIR] [mesh ...]\n";
  std::exit(code);
}

struct Row {
  std::string mesh;
  std::size_t faces = 0;
  std::vector<std::vector<double>> times;       // per method, CPU time
  std::vector<std::vector<double>> wall_times;  // per method, wall-clock time
  std::vector<std::size_t> flips;
  std::vector<std::string> errors;
  int rounds = 0;  // timed rounds
  std::optional<std::size_t> double_non_Delaunay, filtered_non_Delaunay;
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
    const Stopwatch w0;
    ITri::Intrinsic_triangulation<Traits> t(m);
    b.push_back(w0.cpu_ms());
    const Stopwatch w1;
    benchmark_keep(t.flip_to_Delaunay());
    f.push_back(w1.cpu_ms());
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
    else if (a == "--min-time") opt.min_time_ms = std::max(0.0, std::stod(value()));
    else if (a == "--exact") opt.exact = true;
    else if (a == "--exact-max-faces") opt.exact_max_faces = std::stoul(value());
    else if (a == "--filter-stats") opt.filter_stats = true;
    else if (a == "--breakdown") opt.breakdown = true;
    else if (a == "--no-loop-bunny") opt.loop_bunny = false;
    else if (a == "--no-checks") opt.checks = false;
    else if (a == "--methods") {
      std::stringstream ss(value());
      for (std::string item; std::getline(ss, item, ',');) opt.methods.push_back(item);
    }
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

  if (std::find(opt.methods.begin(), opt.methods.end(), "exact") != opt.methods.end()) opt.exact = true;
  std::vector<Method> methods{{"filtered", "filtered", run_ours<ITri::Filtered_intrinsic_traits>},
                              {"double", "double", run_ours<ITri::Double_intrinsic_traits>},
                              {"CGAL IDT", "cgal", run_cgal}};
  if (opt.exact) methods.push_back({"exact", "exact", run_ours<ITri::Exact_intrinsic_traits<>>});
  const std::size_t exact_index = 3;

  const std::string load_before = load_average();
  const std::time_t start = std::time(nullptr);
  std::vector<Row> rows;
  for (const std::string& name : opt.meshes) {
    Row row;
    // Corpus names as given; files by their file name (pig.off and pig.ply differ).
    row.mesh = std::filesystem::exists(name) ? std::filesystem::path(name).filename().string() : name;
    const Mesh* m = nullptr;
    try {
      m = &mesh(name);
    } catch (const std::exception& e) {
      std::cerr << "[runner] " << name << ": cannot load: " << e.what() << "\n";
      continue;
    }
    row.faces = num_faces(*m);
    row.times.assign(methods.size(), {});
    row.wall_times.assign(methods.size(), {});
    row.flips.assign(methods.size(), 0);
    row.errors.assign(methods.size(), "");
    const auto enabled = [&](std::size_t k) {
      if (!opt.methods.empty() &&
          std::find(opt.methods.begin(), opt.methods.end(), methods[k].key) == opt.methods.end())
        return false;
      return !(opt.exact && k == exact_index && row.faces > opt.exact_max_faces);
    };
    std::cerr << "[runner] " << row.mesh << " (" << row.faces << " faces)" << std::flush;
    // At least --repeat rounds, then more until every method has --min-time
    // ms of timed runs, or one has ten times that (a slow method does not
    // run for the fast ones), at most 100000 rounds.
    const auto enough = [&](int r) {
      if (r < opt.repeat) return false;
      if (r >= 100000) return true;
      bool all = true;
      for (std::size_t k = 0; k < methods.size(); ++k) {
        if (!enabled(k) || !row.errors[k].empty()) continue;
        double total = 0;
        for (const double t : row.times[k]) total += t;
        if (total >= 10 * opt.min_time_ms) return true;
        all = all && total >= opt.min_time_ms;
      }
      return all;
    };
    int dots = 0;
    std::vector<std::size_t> order(methods.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    for (int r = -opt.warmup; !enough(r); ++r, std::next_permutation(order.begin(), order.end())) {
      for (const std::size_t k : order) {
        if (!enabled(k) || !row.errors[k].empty()) continue;
        const Outcome o = methods[k].run(*m);
        if (!o.error.empty()) { row.errors[k] = o.error; continue; }
        row.flips[k] = o.flips;
        if (r >= 0) {
          row.times[k].push_back(o.cpu_ms);
          row.wall_times[k].push_back(o.wall_ms);
        }
      }
      if (r >= 0) row.rounds = r + 1;
      if (dots < 40) {
        std::cerr << '.' << std::flush;
        ++dots;
      }
    }
    std::cerr << "\n";
    // Untimed: exact check of the results of the double and filtered kernels.
    if (opt.checks) {
      try {
        ITri::Intrinsic_triangulation<ITri::Double_intrinsic_traits> t(*m);
        t.flip_to_Delaunay();
        row.double_non_Delaunay = exact_non_Delaunay_edges(t);
      } catch (const std::exception&) {
      }
      try {
        ITri::Intrinsic_triangulation<ITri::Filtered_intrinsic_traits> t(*m);
        t.flip_to_Delaunay();
        row.filtered_non_Delaunay = t.number_of_non_Delaunay_edges();
      } catch (const std::exception&) {
      }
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
          const Stopwatch w;
          CGAL::copy_face_graph(*m, copy);
          c.push_back(w.cpu_ms());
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
  using Times = std::vector<std::vector<double>> Row::*;
  const auto cell = [&](const Row& row, Times times, std::size_t k) -> std::string {
    if (k >= methods.size()) return "";
    if (!row.errors[k].empty()) return "error";
    if ((row.*times)[k].empty()) return "—";
    return fmt(median((row.*times)[k]));
  };
  const auto ratio = [&](const Row& row, Times times, std::size_t num, std::size_t den) -> std::string {
    const auto& t = row.*times;
    if (!row.errors[num].empty() || !row.errors[den].empty() || t[num].empty() || t[den].empty()) return "—";
    return fmt(median(t[num]) / median(t[den]), 2);
  };
  const auto table = [&](Times times) {
    std::cout << "| mesh | faces | filtered | double | CGAL IDT |";
    if (opt.exact) std::cout << " exact |";
    std::cout << " CGAL/filtered | filtered/double |";
    if (opt.exact) std::cout << " exact/filtered |";
    std::cout << "\n|---|---:|---:|---:|---:|";
    if (opt.exact) std::cout << "---:|";
    std::cout << "---:|---:|";
    if (opt.exact) std::cout << "---:|";
    std::cout << "\n";
    std::vector<double> exact_ratios;
    for (const Row& row : rows) {
      std::cout << "| " << row.mesh << " | " << row.faces << " | " << cell(row, times, 0) << " | "
                << cell(row, times, 1) << " | " << cell(row, times, 2) << " |";
      if (opt.exact) std::cout << " " << cell(row, times, exact_index) << " |";
      std::cout << " " << ratio(row, times, 2, 0) << " | " << ratio(row, times, 0, 1) << " |";
      if (opt.exact) {
        std::cout << " " << ratio(row, times, exact_index, 0) << " |";
        const auto& t = row.*times;
        if (row.errors[exact_index].empty() && row.errors[0].empty() && !t[exact_index].empty() && !t[0].empty() &&
            median(t[0]) > 0)
          exact_ratios.push_back(median(t[exact_index]) / median(t[0]));
      }
      std::cout << "\n";
    }
    // The ratio of the exact kernel's cost to the default's is the number the
    // exact kernel's targets are about: its median over the meshes it ran on.
    if (opt.exact)
      std::cout << "\nexact/filtered: median " << (exact_ratios.empty() ? std::string("—") : fmt(median(exact_ratios), 2))
                << " over " << exact_ratios.size() << " meshes\n";
  };

  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M", std::localtime(&start));
  std::cout << "Build + flip_to_Delaunay (mesh reading excluded), medians of at least " << opt.repeat
            << " interleaved runs, more until each method has " << opt.min_time_ms
            << " ms of runs or one has ten times that (the runs column), after " << opt.warmup << " warm-up round(s), ms. " << date << ", "
            << std::thread::hardware_concurrency() << " hardware threads, load average " << load_before
            << " (start) / " << load_average() << " (end), " << (end - start) << " s.\n\n";
  std::cout << "CPU time of the benchmark thread:\n\n";
  table(&Row::times);
  std::cout << "\nWall-clock time:\n\n";
  table(&Row::wall_times);
  std::cout << "\n| mesh | flips filtered | flips double |";
  if (opt.exact) std::cout << " flips exact |";
  std::cout << " non-Delaunay edges left, exact check: filtered | double | CPU min-max filtered | min-max double | "
               "min-max CGAL | runs |\n";
  std::cout << "|---|---:|---:|";
  if (opt.exact) std::cout << "---:|";
  std::cout << "---:|---:|---:|---:|---:|---:|\n";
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
    std::cout << " " << (row.filtered_non_Delaunay ? std::to_string(*row.filtered_non_Delaunay) : "—") << " | "
              << (row.double_non_Delaunay ? std::to_string(*row.double_non_Delaunay) : "—") << " | "
              << range(row, 0) << " | " << range(row, 1) << " | " << range(row, 2) << " | " << row.rounds << " |\n";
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
    std::cout << "\nPredicate calls of the filtered kernel (one untimed run; ties = exact sign zero, which only "
                 "the exact stage can decide):\n\n"
                 "| mesh | delaunay_sign calls | ties | convex_corner_sign calls | ties | triangle ineq. calls | "
                 "flipped lengths |\n|---|---:|---:|---:|---:|---:|---:|\n";
    for (const Row& row : rows) {
      const Filter_counts& c = row.stats;
      std::cout << "| " << row.mesh << " | " << c.delaunay_calls << " | " << c.delaunay_ties << " | "
                << c.convex_calls << " | " << c.convex_ties << " | " << c.triangle_calls << " | "
                << c.flipped_length_calls << " |\n";
    }
  }
  if (opt.breakdown) {
    std::cout << "\nBreakdown (CPU time, medians of " << opt.repeat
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
