// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Errors that say how to go on: when a flag of the running command would
// accept the input it refused, the one error line names it (doc/cli.md,
// "Errors"). The library cannot name the CLI's flags: it tells what would
// accept the input by a code (IT::Remedy), and this header turns the code, the
// type of the exception and the command's options into the flag.
#ifndef INTRINSIC_CLI_ERROR_HINTS_H
#define INTRINSIC_CLI_ERROR_HINTS_H

#include "cli_common.h"

#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <string>
#include <string_view>

namespace {

// What to append to the message of `e` from `command`: a parenthesis naming the flag, or nothing.
inline std::string hint_for(const IT::Intrinsic_error& e, std::string_view command) {
  const Common_options& o = options_of_running_command();
  const std::string what = e.what();
  const auto names = [&](const char* flag) { return what.find(flag) != std::string::npos; };
  switch (e.remedy()) {
  case IT::Remedy::repair:
    return o.repair ? "" : " (rerun without --no-repair: the reader repairs it)";
  case IT::Remedy::split_non_manifold:
    if (!o.repair) return " (rerun without --no-repair and with --allow-non-manifold, which splits it)";
    if (names("--allow-non-manifold")) return "";
    return command == "delaunay"
               ? " (rerun with --allow-non-manifold, which splits it, or with --tufted, which keeps it)"
               : " (rerun with --allow-non-manifold, which splits it)";
  case IT::Remedy::mollify:
    return names("--mollify") ? "" : " (rerun with --mollify)";
  case IT::Remedy::none: break;
  }
  // Lawson's flips can cycle on the rounding of inexact predicates only.
  if (dynamic_cast<const IT::Non_termination*>(&e) != nullptr && o.kernel == "double")
    return " (rerun with --kernel filtered: its exact predicates end the flips)";
  return "";
}

} // namespace

#endif // INTRINSIC_CLI_ERROR_HINTS_H
