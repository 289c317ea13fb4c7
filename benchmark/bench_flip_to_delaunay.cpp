// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Google Benchmark: Intrinsic_triangulation<Traits>(mesh) + flip_to_Delaunay()
// per traits model, beside the constructor of CGAL's
// Heat_method_3::Intrinsic_Delaunay_triangulation_3 (which copies the mesh and
// flips to Delaunay), on CGAL corpus meshes and a Loop-subdivided bunny.
//
//   BM_flip_to_Delaunay/<kernel>/<mesh>   kernel = filtered | double | exact
//   BM_CGAL_IDT/<mesh>
//
// Timed: construction from the Surface_mesh and the flips (milliseconds).
// Not timed: reading the mesh (once per process, cached, before the timing
// loop) and destroying the triangulation (PauseTiming). Counters: faces, flips.
//
// Meshes are read from $INTRINSIC_CGAL_MESHES_DIR, else the compile definition
// INTRINSIC_CGAL_MESHES_DIR (set by benchmark/CMakeLists.txt); the subdivided
// bunny is cached in $INTRINSIC_BENCH_CACHE_DIR (default <tmp>/intrinsic-bench-cache).
// Usual Google Benchmark flags apply (--benchmark_filter=..., --benchmark_repetitions=...).

#include "bench_common.h"

#include <benchmark/benchmark.h>

#include <exception>
#include <string>

namespace {

using namespace intrinsic_bench;

template <class Traits>
void BM_flip_to_Delaunay(benchmark::State& state, const std::string& name) {
  const Mesh* m = nullptr;
  try {
    m = &mesh(name);
  } catch (const std::exception& e) {
    state.SkipWithError(("cannot load " + name + ": " + e.what()).c_str());
    return;
  }
  std::size_t flips = 0;
  for (auto _ : state) {
    std::unique_ptr<ITri::Intrinsic_triangulation<Traits>> keep;
    flips = build_and_flip<Traits>(*m, keep);
    benchmark::DoNotOptimize(keep.get());
    state.PauseTiming();  // destruction is not timed
    keep.reset();
    state.ResumeTiming();
  }
  state.counters["faces"] = double(num_faces(*m));
  state.counters["flips"] = double(flips);
}

void BM_CGAL_IDT(benchmark::State& state, const std::string& name) {
  const Mesh* m = nullptr;
  try {
    m = &mesh(name);
  } catch (const std::exception& e) {
    state.SkipWithError(("cannot load " + name + ": " + e.what()).c_str());
    return;
  }
  for (auto _ : state) {
    std::unique_ptr<CGAL_IDT> keep;
    build_cgal_idt(*m, keep);
    benchmark::DoNotOptimize(keep.get());
    state.PauseTiming();
    keep.reset();
    state.ResumeTiming();
  }
  state.counters["faces"] = double(num_faces(*m));
}

template <class Traits>
void register_ours(const std::string& mesh_name) {
  benchmark::RegisterBenchmark(
      ("BM_flip_to_Delaunay/" + std::string(Traits::name()) + "/" + mesh_name).c_str(),
      [mesh_name](benchmark::State& s) { BM_flip_to_Delaunay<Traits>(s, mesh_name); })
      ->Unit(benchmark::kMillisecond);
}

void register_cgal(const std::string& mesh_name) {
  benchmark::RegisterBenchmark(("BM_CGAL_IDT/" + mesh_name).c_str(),
                               [mesh_name](benchmark::State& s) { BM_CGAL_IDT(s, mesh_name); })
      ->Unit(benchmark::kMillisecond);
}

} // namespace

int main(int argc, char** argv) {
  using namespace intrinsic_bench;
  for (const std::string& name : standard_meshes()) {
    register_ours<ITri::Filtered_intrinsic_traits>(name);
    register_ours<ITri::Double_intrinsic_traits>(name);
    register_cgal(name);
  }
  // The exact kernel only on a small mesh, with the other methods beside it.
  register_ours<ITri::Exact_intrinsic_traits<>>(exact_kernel_mesh);
  register_ours<ITri::Filtered_intrinsic_traits>(exact_kernel_mesh);
  register_ours<ITri::Double_intrinsic_traits>(exact_kernel_mesh);
  register_cgal(exact_kernel_mesh);

  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext("meshes_dir", meshes_dir());
  benchmark::AddCustomContext("cache_dir", cache_dir().string());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
