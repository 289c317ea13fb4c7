// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The exactness experiment (target bench_exactness; doc/exactness.md): on
// generated near-degenerate flat domains (exactness_families.h) and
// optionally on a corpus of meshes, for each kernel (double, filtered, exact)
// three steps, each in a forked child process under a wall-clock limit:
//   flips        Intrinsic_triangulation<Traits>(mesh) + flip_to_Delaunay();
//                then the edges left non-Delaunay by an oracle that does not
//                use the kernel under test: on flat inputs CGAL's exact
//                in-circle test on the input positions (and faces no longer
//                counterclockwise there: folded), on other inputs the exact
//                sign on the stored lengths (rationals for double lengths);
//                Non_termination is a flip cycle.
//   subdivision  Integer_coordinates_triangulation<Traits>(mesh) +
//                flip_to_Delaunay() + make_common_subdivision(); then the
//                integer coordinates' own validity check and the invariants
//                of test/integer_coordinates/common_subdivision_checks.h
//                (counts, Euler characteristic, areas against the input's,
//                traced lengths against the stored ones, roundabouts, traces).
//   refine       Intrinsic_triangulation<Traits>(mesh) + delaunay_refine() at
//                30 degrees; the guarantee is broken when it throws, stops at
//                its insertion budget, leaves a face that is not exempt below
//                the bound, or leaves an invalid triangulation.
// Times are the child's thread CPU time of the timed part (construction
// included, checks excluded). A step that runs past --time-limit is killed
// and reported as a timeout, or as "unchecked" with its time when only its
// untimed checks ran over; the later steps of the same kernel and input are
// skipped when the flips timed out (they start with the same flips).
//
// Usage: bench_exactness [--families cocircular,scrambled,fan,diamonds,cad,random] [--small]
//                        [--cases SUBSTRING,...] [--kernels double,filtered,exact]
//                        [--steps flips,subdivision,refine] [--time-limit S] [--memory-limit MB]
//                        [--corpus DIR] [--corpus-max-faces N] [--format markdown|csv] [--failures-only]
//                        [--list]
// Default: every generated case, every kernel and step, 60 s, 4096 MB,
// Markdown on stdout (progress on stderr); --failures-only keeps the rows of
// the inputs where some kernel failed. --corpus adds every .off/.obj/
// .ply/.stl mesh of DIR with at most --corpus-max-faces faces (default 20000),
// e.g. build/cgal-data/data/meshes. Exit status 0 unless the options are wrong.

#include "exactness_families.h"
#include "exactness_report.h"

#include <CGAL/Intrinsic_triangulations/IO/read_surface_mesh.h>

#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#ifndef INTRINSIC_SOURCE_DIR
#define INTRINSIC_SOURCE_DIR "."
#endif

namespace {

using namespace exactness;
namespace fs = std::filesystem;

struct Options {
  std::vector<std::string> families, kernels{"double", "filtered", "exact"}, steps{"flips", "subdivision", "refine"};
  std::vector<std::string> case_filters;
  bool small = false, list = false, csv = false, failures_only = false;
  double time_limit_s = 60;
  std::size_t memory_limit_mb = 4096;
  std::string corpus;
  std::size_t corpus_max_faces = 20000;
};

[[noreturn]] void usage(int code) {
  (code ? std::cerr : std::cout)
      << "usage: bench_exactness [--families cocircular,scrambled,fan,diamonds,cad,random] [--small] [--cases S,...]\n"
         "                       [--kernels double,filtered,exact] [--steps flips,subdivision,refine]\n"
         "                       [--time-limit S] [--memory-limit MB] [--corpus DIR] [--corpus-max-faces N]\n"
         "                       [--format markdown|csv] [--failures-only] [--list]\n";
  std::exit(code);
}

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> v;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) v.push_back(item);
  return v;
}

bool contains(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

// Runs `step` in a child process: at most `limit_s` seconds of wall-clock
// time and `memory_mb` of address space. The child sends its result through
// a pipe; a child killed or dead without a result is a timeout or a crash.
Step_result run_in_child(const std::function<Step_result()>& step, double limit_s, std::size_t memory_mb) {
  int fd[2];
  if (pipe(fd) != 0) throw std::runtime_error("pipe failed");
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    close(fd[0]);
    result_fd = fd[1];
    rlimit lim{};
    lim.rlim_cur = lim.rlim_max = rlim_t(memory_mb) * 1024 * 1024;
    setrlimit(RLIMIT_AS, &lim);
    Step_result r;
    try {
      r = step();
    } catch (const std::bad_alloc&) {
      r.status = "out of memory";
    } catch (const std::exception& e) {
      r.status = "error";
      r.message = e.what();
    }
    send_result(r);
    close(fd[1]);
    _exit(0);
  }
  close(fd[1]);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_s);
  std::string data;
  bool timed_out = false;
  char buf[4096];
  for (;;) {
    const double left_ms =
        std::chrono::duration<double, std::milli>(deadline - std::chrono::steady_clock::now()).count();
    if (left_ms <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{fd[0], POLLIN, 0};
    const int ready = poll(&p, 1, int(std::min(left_ms, 1e9)) + 1);
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) continue;  // the deadline is checked above
    const ssize_t k = read(fd[0], buf, sizeof buf);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) break;
    data.append(buf, std::size_t(k));
  }
  close(fd[0]);
  if (timed_out) kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  Step_result r;
  if (timed_out) {
    if (parse(data, r) && r.status == "unchecked") {
      r.message = "its checks ran over " + format_number(limit_s, 0) + " s";
    } else {
      r = Step_result{};
      r.status = "timeout";
      r.message = "over " + format_number(limit_s, 0) + " s";
    }
  } else if (!parse(data, r) || r.status == "unchecked") {
    const bool in_checks = r.status == "unchecked";
    r.status = "crash";
    r.message = std::string(in_checks ? "in its checks: " : "") +
                (WIFSIGNALED(status) ? std::string("signal ") + strsignal(WTERMSIG(status)) : "no result");
  }
  return r;
}

template <class Traits>
Step_result run_step(const std::string& step, const Case& c) {
  if (step == "flips") return run_flips<Traits>(c);
  if (step == "subdivision") return run_subdivision<Traits>(c);
  return run_refinement<Traits>(c);
}

Step_result run_step(const std::string& kernel, const std::string& step, const Case& c) {
  if (kernel == "double") return run_step<IT::Double_intrinsic_traits>(step, c);
  if (kernel == "filtered") return run_step<IT::Filtered_intrinsic_traits>(step, c);
  return run_step<IT::Exact_intrinsic_traits<>>(step, c);
}

std::string kernel_display_name(const std::string& kernel) {
  if (kernel == "double") return IT::Double_intrinsic_traits::name();
  if (kernel == "filtered") return IT::Filtered_intrinsic_traits::name();
  return IT::Exact_intrinsic_traits<>::name();
}

std::vector<Case> corpus_cases(const std::string& dir, std::size_t max_faces) {
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
    if (entry.is_regular_file() && (ext == ".off" || ext == ".obj" || ext == ".ply" || ext == ".stl"))
      files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  std::vector<Case> v;
  for (const std::string& f : files) {
    Case c;
    c.family = "corpus";
    c.name = fs::path(f).filename().string();
    c.flat = false;
    try {
      IT::IO::read_surface_mesh(f, c.mesh);
    } catch (const std::exception& e) {
      std::cerr << "[exactness] " << c.name << ": cannot read: " << e.what() << "\n";
      continue;
    }
    if (c.mesh.number_of_faces() > max_faces) continue;
    v.push_back(std::move(c));
  }
  return v;
}

std::string git_commit() {
  const std::string cmd = std::string("git -C '") + INTRINSIC_SOURCE_DIR + "' rev-parse --short HEAD 2>/dev/null";
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[128];
    while (fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out.empty() ? "unknown" : out;
}

} // namespace

int main(int argc, char** argv) {
  Options opt;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(2);
      return argv[++i];
    };
    try {
      if (a == "--families") opt.families = split_list(value());
      else if (a == "--kernels") opt.kernels = split_list(value());
      else if (a == "--steps") opt.steps = split_list(value());
      else if (a == "--cases") opt.case_filters = split_list(value());
      else if (a == "--small") opt.small = true;
      else if (a == "--list") opt.list = true;
      else if (a == "--failures-only") opt.failures_only = true;
      else if (a == "--time-limit") opt.time_limit_s = std::stod(value());
      else if (a == "--memory-limit") opt.memory_limit_mb = std::stoul(value());
      else if (a == "--corpus") opt.corpus = value();
      else if (a == "--corpus-max-faces") opt.corpus_max_faces = std::stoul(value());
      else if (a == "--format") {
        const std::string f = value();
        if (f != "markdown" && f != "csv") usage(2);
        opt.csv = f == "csv";
      } else if (a == "-h" || a == "--help") usage(0);
      else usage(2);
    } catch (const std::logic_error&) {  // std::stod / std::stoul on a bad number
      usage(2);
    }
  }
  for (const std::string& k : opt.kernels)
    if (k != "double" && k != "filtered" && k != "exact") usage(2);
  for (const std::string& s : opt.steps)
    if (s != "flips" && s != "subdivision" && s != "refine") usage(2);
  if (!(opt.time_limit_s > 0)) usage(2);

  std::vector<Case> cases;
  for (Case& c : generated_cases()) {
    if (!opt.families.empty() && !contains(opt.families, c.family)) continue;
    if (opt.small && !c.small) continue;
    cases.push_back(std::move(c));
  }
  if (!opt.corpus.empty()) {
    if (!fs::is_directory(opt.corpus)) {
      std::cerr << "bench_exactness: --corpus " << opt.corpus << " is not a directory\n";
      return 2;
    }
    for (Case& c : corpus_cases(opt.corpus, opt.corpus_max_faces)) cases.push_back(std::move(c));
  }
  if (!opt.case_filters.empty())
    std::erase_if(cases, [&](const Case& c) {
      return std::none_of(opt.case_filters.begin(), opt.case_filters.end(),
                          [&](const std::string& s) { return c.name.find(s) != std::string::npos; });
    });
  if (opt.list) {
    for (const Case& c : cases)
      std::cout << c.name << " " << c.mesh.number_of_vertices() << " vertices " << c.mesh.number_of_faces()
                << " faces\n";
    return 0;
  }

  const std::time_t start = std::time(nullptr);
  std::vector<Row> rows;
  for (const Case& c : cases)
    for (const std::string& kernel : opt.kernels) {
      Row row;
      row.case_name = c.name;
      row.faces = c.mesh.number_of_faces();
      row.kernel = kernel_display_name(kernel);
      for (const std::string& step : opt.steps) {
        Step_result r;
        if (step == "refine" && !c.refine) r.status = "n/a";
        else if (step != "flips" && row.results.count("flips") && row.results["flips"].status == "timeout")
          r.status = "skipped";
        else {
          std::cerr << "[exactness] " << c.name << " " << kernel << " " << step << "..." << std::flush;
          r = run_in_child([&] { return run_step(kernel, step, c); }, opt.time_limit_s, opt.memory_limit_mb);
          std::cerr << " " << r.status << " " << format_number(r.cpu_ms, 1) << " ms\n";
        }
        row.results[step] = r;
      }
      rows.push_back(std::move(row));
    }
  const std::time_t end = std::time(nullptr);

  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&start));
  if (opt.csv) {
    print_csv(std::cout, rows);
  } else {
    std::cout << "Measured on commit " << git_commit() << ", " << date << ", time limit " << format_number(opt.time_limit_s, 0)
              << " s per step, " << (end - start) << " s in all.\n\n";
    print_summary(std::cout, rows, opt.kernels);
    std::cout << "\n";
    print_markdown(std::cout, rows, opt.failures_only);
  }
  return 0;
}
