// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The `intrinsic` command-line tool:
//
//   intrinsic delaunay|refine|simplify IN [options]
//   intrinsic help [COMMAND] | --help | --version
//
// reads a surface mesh (OFF, OBJ, PLY or STL), runs the command on its
// intrinsic triangulation and prints one JSON line of statistics on stdout.
// Errors print exactly one line on stderr (`intrinsic: error: ...`), nothing
// on stdout, and exit non-zero: 2 for a usage error, 1 for anything else.

// Each subcommand is a header command_<name>.h; what they share (options,
// reading, kernel dispatch, statistics, JSON) is cli_common.h.
#include "cli_common.h"
#include "command_batch.h"
#include "command_delaunay.h"
#include "command_distance.h"
#include "command_path.h"
#include "command_refine.h"
#include "command_simplify.h"
#include "command_parameterize.h"
#include "command_view.h"
#include "error_hints.h"

#include <cerrno>
#include <cstring>
#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <string_view>

#ifndef INTRINSIC_VERSION
#define INTRINSIC_VERSION "0.1.0"
#endif

namespace {

constexpr const char* usage_text =
    "usage: intrinsic <command> [options]\n"
    "\n"
    "Intrinsic triangulations of surface meshes (CGAL).\n"
    "\n"
    "commands:\n"
    "  delaunay IN [options]   build the intrinsic triangulation of the mesh IN\n"
    "                          (OFF, OBJ, PLY or STL), flip it to intrinsic Delaunay\n"
    "                          and print one JSON line of statistics on stdout\n"
    "  refine IN [options]     intrinsic Delaunay refinement (see 'intrinsic refine --help')\n"
    "  simplify IN --target-vertices N [options]  intrinsic simplification of IN\n"
    "  view IN [--refine DEG | --simplify N] [--out VIEW.html]  an HTML page (three.js) of the result\n"
    "  distance IN --source V[,V...] [--refine DEG] [--out DIST.csv]  heat-method geodesic distances\n"
    "  batch MANIFEST --command \"SUBCOMMAND [OPTIONS]\" --out RESULTS.jsonl  a subcommand on every mesh of a list\n"
    "  path IN --from A --to B [--out PATH.obj]  a geodesic path by FlipOut\n"
    "  parameterize IN --target disk [--boundary circle|fixed]  a discrete conformal map of a disk\n"
    "  help [COMMAND]          print this help (or the help of COMMAND)\n"
    "\n"
    "  --help, -h              print this help\n"
    "  --version               print the version\n"
    "\n"
    "Every command takes --kernel filtered|double|exact (the number traits;\n"
    "default filtered). Run 'intrinsic COMMAND --help' for the options of COMMAND.\n"
    "Errors print one line on stderr and exit with status 2 (usage) or 1 (input).\n"
    "Every command also takes --progress: one updating line of progress on stderr.\n";

// One line: newlines and other control characters of a message become spaces.
std::string one_line(std::string s) {
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 0x20) c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s.empty() ? std::string("unknown error") : s;
}

int error(const std::string& what, int status) {
  std::cerr << "intrinsic: error: " << one_line(what) << '\n' << std::flush;
  return status;
}

int run(int argc, char** argv) {
  if (argc < 2) throw Usage_error("missing command (try 'intrinsic --help')");
  const std::string_view cmd = argv[1];
  if (is_help(cmd) || cmd == "help") {
    if (cmd == "help" && argc > 2) {
      const std::string_view topic = argv[2];
      if (topic == "delaunay") {
        std::cout << delaunay_usage_text;
        return 0;
      }
      if (topic == "refine") {
        std::cout << refine_usage_text;
        return 0;
      }
      if (topic == "simplify") {
        std::cout << simplify_usage_text;
        return 0;
      }
      if (topic == "distance") {
        std::cout << distance_usage_text;
        return 0;
      }
      if (topic == "path") {
        std::cout << path_usage_text;
        return 0;
      }
      if (topic == "view") {
        std::cout << view_usage_text;
        return 0;
      }
      if (topic == "parameterize") {
        std::cout << parameterize_usage_text;
        return 0;
      }
      if (topic == "batch") {
        std::cout << batch_usage_text;
        return 0;
      }
      if (topic != "help")
        throw Usage_error("unknown command '" + std::string(topic) + "' (expected delaunay, refine, simplify or view)");
    }
    std::cout << usage_text;
    return 0;
  }
  if (cmd == "--version" || cmd == "version") {
    std::cout << "intrinsic " << INTRINSIC_VERSION << '\n';
    return 0;
  }
  if (cmd == "delaunay") return command_delaunay(argc, argv);
  if (cmd == "refine") return command_refine(argc, argv);
  if (cmd == "simplify") return command_simplify(argc, argv);
  if (cmd == "view") return command_view(argc, argv);
  if (cmd == "distance") return command_distance(argc, argv);
  if (cmd == "batch") return command_batch(argc, argv);
  if (cmd == "path") return command_path(argc, argv);
  if (cmd == "parameterize") return command_parameterize(argc, argv);
  if (cmd.size() > 1 && cmd[0] == '-') throw Usage_error("unknown option '" + std::string(cmd) + "' (try 'intrinsic --help')");
  throw Usage_error("unknown command '" + std::string(cmd) + "' (expected delaunay, refine, simplify, view or help)");
}

} // namespace

int main(int argc, char** argv) {
  try {
    errno = 0;
    const int status = run(argc, argv);
    // The help and the version too: a standard output that cannot take them is an error, not silence.
    if (!(std::cout << std::flush)) {
      const int e = errno;
      return error(std::string("cannot write to standard output: ") + (e != 0 ? std::strerror(e) : "write error"), 1);
    }
    return status;
  } catch (const Usage_error& e) {
    return error(e.what(), 2);
  } catch (const IT::Exact_computation_limit& e) {
    return error(std::string(e.what()) + " (rerun with --kernel filtered: exact predicates on double lengths)", 1);
  } catch (const IT::Intrinsic_error& e) {
    return error(std::string(e.what()) + hint_for(e, argc > 1 ? argv[1] : ""), 1);
  } catch (const std::bad_alloc&) {
    return error("out of memory", 1);
  } catch (const std::exception& e) {
    return error(e.what(), 1);
  } catch (...) {
    return error("unknown exception", 1);
  }
}
