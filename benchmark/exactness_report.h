// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The tables of bench_exactness: a summary per kernel, one Markdown row per
// input and kernel with the notes that explain its failures, or CSV with one
// line per step. doc/exactness.md says what each column means.
//
// Not a .cpp file on purpose: benchmark/CMakeLists.txt turns every
// benchmark/*.cpp into an executable.
#ifndef INTRINSIC_BENCHMARK_EXACTNESS_REPORT_H
#define INTRINSIC_BENCHMARK_EXACTNESS_REPORT_H

#include "exactness_steps.h"

#include <cmath>
#include <map>
#include <ostream>
#include <set>
#include <string>
#include <vector>

namespace exactness {

/// The results of one kernel on one input, by step name.
struct Row {
  std::string case_name, kernel;
  std::size_t faces = 0;
  std::map<std::string, Step_result> results;
  const Step_result* find(const std::string& step) const {
    const auto it = results.find(step);
    return it == results.end() ? nullptr : &it->second;
  }
};

inline bool not_run(const Step_result& r) { return r.status == "skipped" || r.status == "n/a" || r.status == "-"; }
// A rejected input is counted once, as rejected, not as a broken refinement.
inline bool refinement_broken(const Step_result& r) {
  return r.status == "ok" ? r.broken == 1
                          : !(not_run(r) || r.status == "timeout" || r.status == "unchecked" || r.status == "rejected");
}

// Whether some step of the row failed (what the table sets in bold).
inline bool has_failure(const Row& row) {
  for (const auto& [step, r] : row.results) {
    if (r.status == "cycle" || r.status == "rejected" || r.status == "error" || r.status == "crash" ||
        r.status == "out of memory")
      return true;
    if (step == "flips" && r.status == "ok" && (r.non_Delaunay > 0 || r.folded > 0)) return true;
    if (step == "subdivision" && r.status == "ok" && r.subdivision_invalid == 1) return true;
    if (step == "refine" && refinement_broken(r)) return true;
  }
  return false;
}

inline std::string bold_if(bool b, const std::string& s) { return b ? "**" + s + "**" : s; }

inline std::string time_cell(const Step_result& r) {
  if (r.status == "timeout") return "timeout";
  if (r.status == "unchecked") return format_number(r.cpu_ms, r.cpu_ms < 10 ? 2 : 0);
  if (not_run(r) || r.status == "crash" || r.status == "out of memory") return "—";
  return format_number(r.cpu_ms, r.cpu_ms < 10 ? 2 : 0);
}

inline std::string status_cell(const Step_result& r) {
  if (r.status == "cycle") return "**cycle**";
  if (r.status == "rejected") return "**rejected**";
  if (r.status == "error" || r.status == "crash" || r.status == "out of memory") return "**" + r.status + "**";
  return r.status == "-" ? "—" : r.status;
}

/// With `failures_only`, only the inputs where some kernel failed somewhere (all their kernels' rows).
inline void print_markdown(std::ostream& os, const std::vector<Row>& rows, bool failures_only = false) {
  std::set<std::string> failing;
  for (const Row& row : rows)
    if (has_failure(row)) failing.insert(row.case_name);
  os << "| input | faces | kernel | flips | non-Delaunay left | folded | flip ms | subdivision | subdivision ms | "
        "refined min angle | inserted | 30° guarantee | refine ms |\n"
        "|---|---:|---|---:|---:|---:|---:|---|---:|---:|---:|---|---:|\n";
  std::vector<std::string> notes;
  for (const Row& row : rows) {
    if (failures_only && !failing.count(row.case_name)) continue;
    os << "| " << row.case_name << " | " << row.faces << " | " << row.kernel << " |";
    if (const Step_result* f = row.find("flips")) {
      if (f->status == "ok") {
        const bool lengths = f->oracle == "lengths";
        os << " " << f->flips << " | " << bold_if(f->non_Delaunay > 0, std::to_string(f->non_Delaunay))
           << (lengths ? " (lengths)" : "") << " | "
           << (lengths ? std::string("—") : bold_if(f->folded > 0, std::to_string(f->folded))) << " |";
      } else {
        os << " " << status_cell(*f) << " | — | — |";
      }
      os << " " << time_cell(*f) << " |";
      if (!f->message.empty()) notes.push_back(row.case_name + ", " + row.kernel + ", flips: " + f->message);
    } else {
      os << " — | — | — | — |";
    }
    if (const Step_result* s = row.find("subdivision")) {
      if (s->status == "ok") os << " " << (s->subdivision_invalid ? "**invalid**" : "valid") << " |";
      else os << " " << status_cell(*s) << " |";
      os << " " << time_cell(*s) << " |";
      if (!s->message.empty()) notes.push_back(row.case_name + ", " + row.kernel + ", subdivision: " + s->message);
    } else {
      os << " — | — |";
    }
    if (const Step_result* r = row.find("refine")) {
      if (r->status == "ok")
        os << " " << (std::isnan(r->min_angle_deg) ? std::string("—") : format_number(r->min_angle_deg, 2)) << " | "
           << r->inserted << " | " << (r->broken ? "**broken**" : "kept") << " |";
      else
        os << " — | — | " << (refinement_broken(*r) ? "**broken** (" + r->status + ")" : status_cell(*r)) << " |";
      os << " " << time_cell(*r) << " |";
      if (!r->message.empty()) notes.push_back(row.case_name + ", " + row.kernel + ", refine: " + r->message);
    } else {
      os << " — | — | — | — |";
    }
    os << "\n";
  }
  if (!notes.empty()) {
    os << "\nNotes:\n\n";
    for (std::string n : notes) {
      if (n.size() > 300) n = n.substr(0, 300) + "...";
      os << "- " << n << "\n";
    }
  }
}

/// Per kernel: the inputs it ran on and what went wrong, summed.
inline void print_summary(std::ostream& os, const std::vector<Row>& rows, const std::vector<std::string>& kernels) {
  os << "| kernel | inputs | inputs rejected | non-Delaunay edges left (inputs) | folded faces | flip cycles | "
        "subdivisions invalid | refinements broken | steps timed out |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const std::string& key : kernels) {
    std::size_t inputs = 0, rejected = 0, bad_inputs = 0, cycles = 0, invalid = 0, broken = 0, timeouts = 0;
    long long non_Delaunay = 0, folded = 0;
    std::string name;
    for (const Row& row : rows) {
      const bool match = (key == "double" && row.kernel == IT::Double_intrinsic_traits::name()) ||
                         (key == "filtered" && row.kernel == IT::Filtered_intrinsic_traits::name()) ||
                         (key == "exact" && row.kernel == IT::Exact_intrinsic_traits<>::name());
      if (!match) continue;
      name = row.kernel;
      ++inputs;
      bool input_rejected = false;
      for (const auto& [step, r] : row.results) {
        if (r.status == "timeout" || r.status == "unchecked") ++timeouts;
        if (r.status == "rejected") input_rejected = true;
        if (r.status == "cycle") ++cycles;
        if (step == "subdivision" && r.status == "ok" && r.subdivision_invalid == 1) ++invalid;
        if (step == "refine" && r.status != "rejected" && refinement_broken(r)) ++broken;
      }
      rejected += input_rejected;
      if (const Step_result* f = row.find("flips"); f && f->status == "ok") {
        non_Delaunay += f->non_Delaunay;
        bad_inputs += f->non_Delaunay > 0;
        if (f->folded > 0) folded += f->folded;
      }
    }
    if (inputs == 0) continue;
    os << "| " << name << " | " << inputs << " | " << rejected << " | " << non_Delaunay << " (" << bad_inputs << ") | "
       << folded << " | " << cycles << " | " << invalid << " | " << broken << " | " << timeouts << " |\n";
  }
}

inline void print_csv(std::ostream& os, const std::vector<Row>& rows) {
  os << "input,faces,kernel,step,status,cpu_ms,flips,non_Delaunay,folded,oracle,subdivision_faces,"
        "subdivision_invalid,min_angle_deg,inserted,broken,message\n";
  for (const Row& row : rows)
    for (const auto& [step, r] : row.results) {
      std::string message = r.message;
      for (char& ch : message)
        if (ch == '"') ch = '\'';
      os << row.case_name << "," << row.faces << "," << row.kernel << "," << step << "," << r.status << ","
         << format_number(r.cpu_ms, 3) << "," << r.flips << "," << r.non_Delaunay << "," << r.folded << ","
         << r.oracle << "," << r.subdivision_faces << "," << r.subdivision_invalid << ","
         << (std::isnan(r.min_angle_deg) ? std::string("") : format_number(r.min_angle_deg, 6)) << ","
         << r.inserted << "," << r.broken << ",\"" << message << "\"\n";
    }
}

} // namespace exactness

#endif
