// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Shared by the benchmark programs of benchmark/: locating and loading the
// corpus meshes (once per process), the Loop-subdivided bunny (generated once,
// cached as an .off file), and the timed operations themselves
// (construction + flip_to_Delaunay for our traits, construction of CGAL's
// Heat_method_3 intrinsic Delaunay triangulation).
//
// Not a .cpp file on purpose: benchmark/CMakeLists.txt turns every
// benchmark/*.cpp into an executable.
#ifndef INTRINSIC_BENCHMARK_BENCH_COMMON_H
#define INTRINSIC_BENCHMARK_BENCH_COMMON_H

#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_triangulations/Intrinsic_triangulation_traits.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Heat_method_3/internal/Intrinsic_Delaunay_triangulation_3.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/subdivision_method_3.h>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <utility>
#include <vector>

#ifndef INTRINSIC_CGAL_MESHES_DIR
#define INTRINSIC_CGAL_MESHES_DIR ""
#endif

namespace intrinsic_bench {

namespace ITri = CGAL::Intrinsic_triangulations;
using Kernel = CGAL::Epick;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

/// The mesh of the Loop-subdivided bunny (two Loop steps on bunny00.off).
inline constexpr const char* loop_bunny_name = "bunny00_loop2";

/// The meshes of the standard benchmark set, in table order.
inline const std::vector<std::string>& standard_meshes() {
  static const std::vector<std::string> m{"refined_elephant", "bunny00", "blade", "armadillo", loop_bunny_name};
  return m;
}

/// The small mesh on which the (slow) exact kernel is timed.
inline constexpr const char* exact_kernel_mesh = "elephant";

/// Directory of the CGAL corpus: `$INTRINSIC_CGAL_MESHES_DIR` if set, else the
/// compile definition `INTRINSIC_CGAL_MESHES_DIR`, else the Debian extraction
/// used when building by hand.
inline std::string& meshes_dir() {
  static std::string dir = [] {
    if (const char* env = std::getenv("INTRINSIC_CGAL_MESHES_DIR"); env && *env) return std::string(env);
    if (std::string(INTRINSIC_CGAL_MESHES_DIR).size() > 0 &&
        std::filesystem::is_directory(INTRINSIC_CGAL_MESHES_DIR))
      return std::string(INTRINSIC_CGAL_MESHES_DIR);
    return std::string("/tmp/cgaldata/data/meshes");
  }();
  return dir;
}

/// Where the generated meshes are cached: `$INTRINSIC_BENCH_CACHE_DIR`, else
/// `<tmp>/intrinsic-bench-cache`.
inline std::filesystem::path cache_dir() {
  if (const char* env = std::getenv("INTRINSIC_BENCH_CACHE_DIR"); env && *env) return env;
  return std::filesystem::temp_directory_path() / "intrinsic-bench-cache";
}

inline Mesh read_mesh_file(const std::string& path) {
  Mesh m;
  ITri::IO::read_surface_mesh(path, m);
  return m;
}

// Writes `m` to `path` atomically (temporary file + rename), with enough
// digits to read back the same doubles.
inline void write_mesh_atomically(const std::filesystem::path& path, const Mesh& m) {
  std::filesystem::create_directories(path.parent_path());
  const std::filesystem::path tmp = path.string() + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream os(tmp);
    if (!os || !CGAL::IO::write_OFF(os, m, CGAL::parameters::stream_precision(17)))
      throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

// bunny00 after two Loop subdivision steps (16x the faces, about 1.2M),
// generated on first use and cached; a cached file with the wrong face count
// is regenerated.
inline Mesh make_loop_bunny(const Mesh& bunny) {
  const std::filesystem::path cached = cache_dir() / (std::string(loop_bunny_name) + ".off");
  const std::size_t expected_faces = 16 * std::size_t(num_faces(bunny));
  if (std::filesystem::exists(cached)) {
    try {
      Mesh m = read_mesh_file(cached.string());
      if (std::size_t(num_faces(m)) == expected_faces) return m;
      std::cerr << "[bench] " << cached << " has " << num_faces(m) << " faces, expected " << expected_faces
                << ": regenerating\n";
    } catch (const std::exception& e) {
      std::cerr << "[bench] cannot read " << cached << " (" << e.what() << "): regenerating\n";
    }
  }
  std::cerr << "[bench] generating " << cached << " (Loop subdivision x2 of bunny00)...\n";
  Mesh m = bunny;
  CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(2));
  write_mesh_atomically(cached, m);
  // Read it back so that the benchmarked mesh is exactly the cached file's.
  return read_mesh_file(cached.string());
}

/// Corpus mesh `base` (file name without `.off`) after `steps` Loop
/// subdivision steps (4^steps times the faces), generated on first use and
/// cached as `<cache_dir>/<base>_loop<steps>.off` like the Loop bunny.
inline Mesh make_loop_subdivided(const std::string& base, int steps) {
  const Mesh input = read_mesh_file(meshes_dir() + "/" + base + ".off");
  if (steps <= 0) return input;
  const std::filesystem::path cached = cache_dir() / (base + "_loop" + std::to_string(steps) + ".off");
  const std::size_t expected_faces = (std::size_t(1) << (2 * steps)) * std::size_t(num_faces(input));
  if (std::filesystem::exists(cached)) {
    try {
      Mesh m = read_mesh_file(cached.string());
      if (std::size_t(num_faces(m)) == expected_faces) return m;
    } catch (const std::exception&) {
    }
  }
  std::cerr << "[bench] generating " << cached << " (Loop subdivision x" << steps << " of " << base << ")...\n";
  Mesh m = input;
  CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(steps));
  write_mesh_atomically(cached, m);
  return read_mesh_file(cached.string());
}

/// The mesh called `name` (a corpus file name without `.off`, a path to a
/// mesh file, or `bunny00_loop2`), loaded once per process.
inline const Mesh& mesh(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Mesh>> cache;
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  if (auto it = cache.find(name); it != cache.end()) return *it->second;
  std::unique_ptr<Mesh> m;
  if (name == loop_bunny_name) {
    // bunny00 is read from its file (not through this cache: the lock is held).
    const std::string bunny_path = meshes_dir() + "/bunny00.off";
    m = std::make_unique<Mesh>(make_loop_bunny(read_mesh_file(bunny_path)));
  } else if (std::filesystem::exists(name)) {
    m = std::make_unique<Mesh>(read_mesh_file(name));
  } else {
    m = std::make_unique<Mesh>(read_mesh_file(meshes_dir() + "/" + name + ".off"));
  }
  return *cache.emplace(name, std::move(m)).first->second;
}

/// The timed operation for our package: build from the mesh, then flip to
/// Delaunay. Returns the number of flips; the triangulation is handed back
/// through `keep` so that its destruction is not timed.
template <class Traits>
std::size_t build_and_flip(const Mesh& m, std::unique_ptr<ITri::Intrinsic_triangulation<Traits>>& keep) {
  keep = std::make_unique<ITri::Intrinsic_triangulation<Traits>>(m);
  return keep->flip_to_Delaunay();
}

using CGAL_IDT = CGAL::Heat_method_3::Intrinsic_Delaunay_triangulation_3<Mesh>;

/// The timed operation for CGAL: its constructor copies the mesh, computes the
/// lengths, mollifies if some face is degenerate, flips to Delaunay and lays
/// out every face in 2D.
inline void build_cgal_idt(const Mesh& m, std::unique_ptr<CGAL_IDT>& keep) { keep = std::make_unique<CGAL_IDT>(m); }

using Clock = std::chrono::steady_clock;
inline double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/// CPU time of the calling thread (user + system), in ms. On a shared machine
/// it is much less sensitive than wall-clock time to other jobs.
inline double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

/// A wall-clock and a CPU-time stopwatch started together.
struct Stopwatch {
  Clock::time_point wall0 = Clock::now();
  double cpu0 = thread_cpu_ms();
  double wall_ms() const { return ms_since(wall0); }
  double cpu_ms() const { return thread_cpu_ms() - cpu0; }
};

} // namespace intrinsic_bench

#endif
