// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The three steps of bench_exactness (flips, common subdivision, refinement)
// for one kernel on one input, their oracles, and their result as the child
// process sends it to the parent (lines "key=value").
//
// Not a .cpp file on purpose: benchmark/CMakeLists.txt turns every
// benchmark/*.cpp into an executable.
#ifndef INTRINSIC_BENCHMARK_EXACTNESS_STEPS_H
#define INTRINSIC_BENCHMARK_EXACTNESS_STEPS_H

#include "exactness_families.h"
// The invariant checks of the unit tests, reused as the benchmark's oracle.
#include "../test/integer_coordinates/common_subdivision_checks.h"

#include <CGAL/Intrinsic_triangulations/Common_subdivision/Common_subdivision.h>
#include <CGAL/Intrinsic_triangulations/Correspondence/Integer_coordinates.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation_traits.h>
#include <CGAL/Intrinsic_triangulations/Refinement/delaunay_refine.h>
#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <CGAL/Exact_rational.h>

#include <cmath>
#include <ctime>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <type_traits>

#include <unistd.h>

namespace exactness {

namespace IT = CGAL::Intrinsic_triangulations;

inline constexpr double refinement_bound_deg = 30;

/// What one step reports. Counts are -1 when not measured.
struct Step_result {
  std::string status = "-";  // ok, cycle, rejected, error, out of memory, timeout, unchecked, crash, skipped, n/a
  std::string message;
  double cpu_ms = 0;
  long long flips = -1, non_Delaunay = -1, folded = -1;
  std::string oracle;  // "positions" or "lengths"
  long long subdivision_faces = -1;
  int subdivision_invalid = -1;
  double min_angle_deg = std::numeric_limits<double>::quiet_NaN();
  long long inserted = -1;
  int broken = -1;
};

inline std::string format_number(double x, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << x;
  return os.str();
}

inline std::string serialize(const Step_result& r) {
  std::ostringstream os;
  os << std::setprecision(17);
  std::string message = r.message;
  for (char& ch : message)
    if (ch == '\n' || ch == '\r') ch = ' ';
  os << "status=" << r.status << "\ncpu_ms=" << r.cpu_ms << "\nflips=" << r.flips << "\nnon_Delaunay=" << r.non_Delaunay
     << "\nfolded=" << r.folded << "\noracle=" << r.oracle << "\nsubdivision_faces=" << r.subdivision_faces
     << "\nsubdivision_invalid=" << r.subdivision_invalid << "\nmin_angle_deg=" << r.min_angle_deg
     << "\ninserted=" << r.inserted << "\nbroken=" << r.broken << "\nmessage=" << message << "\nend=1\n";
  return os.str();
}

// The last complete result in `data` (a step sends a provisional one before
// its untimed checks); false when there is none (the child died before).
inline bool parse(const std::string& data, Step_result& r) {
  std::map<std::string, std::string> kv, current;
  std::istringstream is(data);
  for (std::string line; std::getline(is, line);) {
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    current[line.substr(0, eq)] = line.substr(eq + 1);
    if (line == "end=1") kv = std::move(current), current.clear();
  }
  if (kv["end"] != "1") return false;
  r.status = kv["status"];
  r.message = kv["message"];
  r.oracle = kv["oracle"];
  r.cpu_ms = std::stod(kv["cpu_ms"]);
  r.flips = std::stoll(kv["flips"]);
  r.non_Delaunay = std::stoll(kv["non_Delaunay"]);
  r.folded = std::stoll(kv["folded"]);
  r.subdivision_faces = std::stoll(kv["subdivision_faces"]);
  r.subdivision_invalid = std::stoi(kv["subdivision_invalid"]);
  const std::string a = kv["min_angle_deg"];
  r.min_angle_deg = (a == "nan" || a == "-nan") ? std::numeric_limits<double>::quiet_NaN() : std::stod(a);
  r.inserted = std::stoll(kv["inserted"]);
  r.broken = std::stoi(kv["broken"]);
  return true;
}

/// Where a step sends its results: the pipe to the parent (set in the child).
inline int result_fd = -1;

inline void send_result(const Step_result& r) {
  if (result_fd < 0) return;
  const std::string s = serialize(r);
  std::size_t written = 0;
  while (written < s.size()) {
    const ssize_t k = write(result_fd, s.data() + written, s.size() - written);
    if (k <= 0) break;
    written += std::size_t(k);
  }
}

// Sent after the timed part: if the checks run past the time limit, the
// parent still has the time, under the status "unchecked".
inline void send_provisional(Step_result r) {
  r.status = "unchecked";
  send_result(r);
}

inline double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

// The exception of a step, as its status.
template <class F>
Step_result guarded(F&& body) {
  Step_result r;
  const double t0 = thread_cpu_ms();
  try {
    body(r);
    if (r.status == "-") r.status = "ok";
  } catch (const IT::Non_termination& e) {
    r.status = "cycle";
    r.message = e.what();
    r.cpu_ms = thread_cpu_ms() - t0;
  } catch (const IT::Invalid_geometry& e) {
    r.status = "rejected";
    r.message = e.what();
    r.cpu_ms = thread_cpu_ms() - t0;
  } catch (const std::bad_alloc&) {
    r.status = "out of memory";
    r.cpu_ms = thread_cpu_ms() - t0;
  } catch (const std::exception& e) {
    r.status = "error";
    r.message = e.what();
    r.cpu_ms = thread_cpu_ms() - t0;
  }
  return r;
}

/// Edges of `t` (whose vertices are the input's, as after flips only) that
/// CGAL's exact in-circle test on the input positions finds non-Delaunay, and
/// faces that are not counterclockwise there (folded or flat).
template <class Tri>
std::pair<long long, long long> positional_oracle(const Tri& t, const Mesh& m) {
  const auto P = [&](IT::Vertex_index v) { return xy(m.point(Mesh::Vertex_index(Mesh::size_type(v.idx())))); };
  long long non_Delaunay = 0, folded = 0;
  for (const auto f : t.faces()) {
    const auto h = t.halfedge(f);
    if (CGAL::orientation(P(t.source(h)), P(t.target(h)), P(t.target(t.next(h)))) != CGAL::LEFT_TURN) ++folded;
  }
  for (const auto e : t.edges()) {
    if (t.is_boundary(e) || t.is_constrained(e)) continue;
    const auto h = t.halfedge(e), o = t.opposite(h);
    if (CGAL::side_of_oriented_circle(P(t.source(h)), P(t.target(h)), P(t.target(t.next(h))),
                                      P(t.target(t.next(o)))) == CGAL::ON_POSITIVE_SIDE)
      ++non_Delaunay;
  }
  return {non_Delaunay, folded};
}

/// Edges of `t` that are non-Delaunay by the exact sign on its stored
/// lengths: on rationals for double lengths (independent of both double
/// kernels), with the exact kernel's own predicate for exact lengths.
template <class Tri>
long long length_oracle(const Tri& t) {
  using FT = typename Tri::FT;
  using Traits = typename Tri::Traits_type;
  long long n = 0;
  for (const auto e : t.edges()) {
    if (t.is_boundary(e) || t.is_constrained(e)) continue;
    const auto h = t.halfedge(e), o = t.opposite(h);
    const FT &a = t.length(t.next(h)), &b = t.length(t.prev(h)), &l = t.length(h), &c = t.length(t.next(o)),
             &d = t.length(t.prev(o));
    CGAL::Sign s;
    if constexpr (std::is_same_v<FT, double>) {
      using Q = CGAL::Exact_rational;
      const Q qa(a), qb(b), ql(l), qc(c), qd(d);
      s = IT::internal::delaunay_sign_from_squares<Q>(qa * qa, qb * qb, ql * ql, qc * qc, qd * qd);
    } else {
      s = Traits::delaunay_sign(a, b, l, c, d);
    }
    if (s == CGAL::NEGATIVE) ++n;
  }
  return n;
}

// Each kernel in the configuration it is meant for (the CLI's): the exact kernel
// with integer coordinates, through which a flip of a deeply nested diamond
// measures its new length on the input; the others without a correspondence.
template <class Traits>
using Triangulation_for = std::conditional_t<Traits::has_exact_constructions,
                                             IT::Intrinsic_triangulation<Traits, IT::Integer_coordinates<Traits>>,
                                             IT::Intrinsic_triangulation<Traits>>;

template <class Traits>
Step_result run_flips(const Case& c) {
  return guarded([&](Step_result& r) {
    const double t0 = thread_cpu_ms();
    Triangulation_for<Traits> t(c.mesh);
    r.flips = (long long)t.flip_to_Delaunay();
    r.cpu_ms = thread_cpu_ms() - t0;
    send_provisional(r);
    if (c.flat) {
      std::tie(r.non_Delaunay, r.folded) = positional_oracle(t, c.mesh);
      r.oracle = "positions";
    } else {
      r.non_Delaunay = length_oracle(t);
      r.oracle = "lengths";
    }
  });
}

// The relative tolerance of the subdivision's floating-point invariants:
// double lengths fix a face of height h and longest side L only to about
// eps L / h, so lengths measured through it carry that error whatever the kernel.
inline double subdivision_tolerance(const Mesh& m) {
  double worst = 0;
  for (const auto f : faces(m)) {
    const auto h = m.halfedge(f);
    const Point_3 &a = m.point(m.source(h)), &b = m.point(m.target(h)), &c = m.point(m.target(m.next(h)));
    const double longest2 =
        (std::max)({CGAL::squared_distance(a, b), CGAL::squared_distance(b, c), CGAL::squared_distance(c, a)});
    const double twice_area = std::sqrt(CGAL::cross_product(b - a, c - a).squared_length());
    if (twice_area > 0) worst = (std::max)(worst, longest2 / twice_area);
  }
  return (std::max)(1e-9, 8 * std::numeric_limits<double>::epsilon() * worst);
}

template <class Traits>
Step_result run_subdivision(const Case& c) {
  return guarded([&](Step_result& r) {
    using Tri = IT::Integer_coordinates_triangulation<Traits>;
    const double t0 = thread_cpu_ms();
    Tri tri(c.mesh);
    r.flips = (long long)tri.flip_to_Delaunay();
    r.subdivision_faces = (long long)IT::make_common_subdivision(tri).number_of_faces();
    r.cpu_ms = thread_cpu_ms() - t0;
    send_provisional(r);
    std::string problems = IT::check_validity(tri);
    if (!problems.empty()) problems = " integer coordinates: " + problems + ";";
    problems += intrinsic_test::check_common_subdivision(tri, c.mesh, subdivision_tolerance(c.mesh)).problems;
    r.subdivision_invalid = problems.empty() ? 0 : 1;
    r.message = problems;
  });
}

template <class Traits>
Step_result run_refinement(const Case& c) {
  return guarded([&](Step_result& r) {
    const double t0 = thread_cpu_ms();
    Triangulation_for<Traits> t(c.mesh);
    const IT::Refinement_statistics st = IT::delaunay_refine(t, IT::parameters::min_angle(refinement_bound_deg));
    r.cpu_ms = thread_cpu_ms() - t0;
    r.inserted = (long long)st.inserted_vertices;
    r.min_angle_deg = st.min_angle_refinable_deg;
    send_provisional(r);
    std::string why;
    if (st.max_insertions_reached) why += " insertion budget reached;";
    if (st.bad_faces_left > 0) why += " " + std::to_string(st.bad_faces_left) + " bad faces left;";
    // The refiner measures angles in double: a margin for their rounding.
    if (std::isfinite(st.min_angle_refinable_deg) && st.min_angle_refinable_deg < refinement_bound_deg - 1e-6)
      why += " a face that is not exempt below the bound;";
    const std::string valid = t.check_validity();
    if (!valid.empty()) why += " invalid triangulation: " + valid + ";";
    r.broken = why.empty() ? 0 : 1;
    r.message = why;
  });
}

} // namespace exactness

#endif
