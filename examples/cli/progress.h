// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// --progress: one updating line on stderr while a command runs (doc/cli.md,
// "Progress"). Every update is a carriage return and the line
//
//   intrinsic: PHASE[: COUNTS], T s[, eta E s]
//
// (PHASE as named by Time_limit::set_phase; COUNTS and the ETA for refinement,
// simplification and the common subdivision, from the library's progress
// callbacks), padded with spaces over the previous one; the last update is
// `intrinsic: done in T s` (or `stopped after T s while PHASE` when the
// command fails) followed by the last counts of each counted phase, and ends
// the line with a newline, so that an error line starts a line of its own.
//
// The library's callbacks only store the counts (under a mutex, every few dozen
// steps); a thread draws the line at most 10 times a second. stdout is not
// touched: it carries the JSON line alone.
#ifndef INTRINSIC_CLI_PROGRESS_H
#define INTRINSIC_CLI_PROGRESS_H

#include <CGAL/Intrinsic_triangulations/Common_subdivision/make_common_subdivision.h>
#include <CGAL/Intrinsic_triangulations/Refinement/Refinement_statistics.h>
#include <CGAL/Intrinsic_triangulations/Simplification/Simplification_policies.h>

#include "temporary_files.h"

#include <array>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdio>
#include <exception>
#include <mutex>
#include <string>
#include <thread>

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

namespace {

namespace IT = CGAL::Intrinsic_triangulations;

class Progress_display {
  using Clock = std::chrono::steady_clock;
  enum Kind { refinement, simplification, subdivision, number_of_kinds };

  // The last counts of one kind of work, with what the ETA needs.
  struct Counts {
    bool seen = false;
    const char* phase = "";
    std::array<std::size_t, 5> n{};
    Clock::time_point start, peak_time;
    std::size_t peak = 0;  // refinement: the largest queue of bad faces seen
  };

public:
  // Draws nothing unless `enabled`.
  explicit Progress_display(bool enabled) {
    if (!enabled) return;
    start_ = Clock::now();
    active() = this;
    thread_ = std::thread([this] { draw_until_stopped(); });
  }
  ~Progress_display() {
    if (!thread_.joinable()) return;
    {
      const std::lock_guard<std::mutex> lock(m_);
      stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
    active() = nullptr;
    const bool failed = std::uncaught_exceptions() > exceptions_;
    std::string line = failed ? "stopped after " + seconds(Clock::now() - start_) + " while " +
                                    Temporary_files::phase().load()
                              : "done in " + seconds(Clock::now() - start_);
    {
      const std::lock_guard<std::mutex> lock(m_);
      for (int k = 0; k < number_of_kinds; ++k)
        if (counts_[k].seen) line += std::string("; ") + counts_[k].phase + ": " + describe(Kind(k), counts_[k]);
    }
    draw(line, true);
  }
  Progress_display(const Progress_display&) = delete;
  Progress_display& operator=(const Progress_display&) = delete;

  // The `progress` callback of delaunay_refine() and make_common_subdivision().
  struct Listener {
    void operator()(const IT::Refinement_progress& p) const {
      if (Progress_display* d = active())
        d->update(refinement, {p.inserted_vertices, p.segment_splits, p.removed_vertices, p.bad_faces_queued,
                               p.max_insertions});
    }
    void operator()(const IT::Common_subdivision_progress& p) const {
      if (Progress_display* d = active()) d->update(subdivision, {p.edges_traced, p.edges, p.faces_done, p.faces, 0});
    }
  };
  // The visitor of simplify(): its optional on_progress().
  struct Simplification_visitor : IT::Simplification::Default_visitor {
    template <class Tri>
    void on_progress(const Tri&, const IT::Simplification::Simplification_progress& p) {
      if (Progress_display* d = active())
        d->update(simplification, {p.removed_vertices, p.skipped_vertices, p.vertices, p.initial_vertices,
                                   p.target_vertices});
    }
  };
  static Listener listener() { return {}; }

private:
  static Progress_display*& active() {
    static Progress_display* a = nullptr;
    return a;
  }

  void update(Kind kind, const std::array<std::size_t, 5>& n) {
    const Clock::time_point now = Clock::now();
    const std::lock_guard<std::mutex> lock(m_);
    Counts& c = counts_[kind];
    if (!c.seen) {
      c.seen = true;
      c.start = now;
      c.phase = Temporary_files::phase().load();
    }
    c.n = n;
    if (kind == refinement && n[3] >= c.peak) {
      c.peak = n[3];
      c.peak_time = now;
    }
  }

  static std::string seconds(Clock::duration d) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f s", std::chrono::duration<double>(d).count());
    return buf;
  }
  static std::string count(std::size_t n) { return std::to_string(n); }

  static std::string describe(Kind kind, const Counts& c) {
    const auto& n = c.n;
    switch (kind) {
    case refinement:
      return count(n[0]) + " inserted (" + count(n[1]) + " segment splits, " + count(n[2]) + " removed), " +
             count(n[3]) + " bad faces queued";
    case simplification:
      return count(n[0]) + (n[4] > 0 && n[3] > n[4] ? " of " + count(n[3] - n[4]) : std::string()) + " removed, " +
             count(n[1]) + " skipped, " + count(n[2]) + " vertices";
    case subdivision:
      return count(n[0]) + " of " + count(n[1]) + " edges traced, " + count(n[2]) + " of " + count(n[3]) +
             " faces";
    default: return "";
    }
  }

  // Whether the counted work is done (what follows in its phase is not counted).
  static bool complete(Kind kind, const Counts& c) {
    const auto& n = c.n;
    switch (kind) {
    case refinement: return n[3] == 0;
    case simplification: return n[4] > 0 && n[2] <= n[4];
    case subdivision: return n[0] == n[1] && n[2] == n[3];
    default: return false;
    }
  }

  // The estimated time left, in seconds, or a negative number if there is no estimate.
  static double eta(Kind kind, const Counts& c, Clock::time_point now) {
    if (complete(kind, c)) return -1.0;
    const double elapsed = std::chrono::duration<double>(now - c.start).count();
    const auto& n = c.n;
    const auto by_fraction = [&](double done, double total) {
      return done > 0 && total >= done ? elapsed * (total - done) / done : -1.0;
    };
    switch (kind) {
    case refinement: {
      // The bad faces are not known in advance: the rate at which the queue
      // shrank since its peak, capped by the time the rest of the budget takes.
      const double since_peak = std::chrono::duration<double>(now - c.peak_time).count();
      if (!(c.peak > n[3]) || !(since_peak > 0)) return -1.0;
      double e = double(n[3]) * since_peak / double(c.peak - n[3]);
      const double budget = by_fraction(double(n[0]), double(n[4]));
      if (budget >= 0 && budget < e) e = budget;
      return e;
    }
    case simplification:
      return n[4] > 0 && n[3] > n[4] ? by_fraction(double(n[0]), double(n[3] - n[4])) : -1.0;
    case subdivision: return by_fraction(double(n[0] + n[2]), double(n[1] + n[3]));
    default: return -1.0;
    }
  }

  std::string current_line(Clock::time_point now) {
    const char* phase = Temporary_files::phase().load();
    if (phase != phase_) {
      phase_ = phase;
      phase_start_ = now;
    }
    std::string line = phase;
    const std::lock_guard<std::mutex> lock(m_);
    for (int k = 0; k < number_of_kinds; ++k) {
      const Counts& c = counts_[k];
      if (!c.seen || c.phase != phase) continue;
      line += ": " + describe(Kind(k), c) + ", " + seconds(now - c.start);
      if (const double e = eta(Kind(k), c, now); e >= 0)
        line += ", eta " + seconds(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(e)));
      return line;
    }
    return line + ", " + seconds(now - phase_start_);
  }

  void draw_until_stopped() {
    // The signals that remove temporary files go to the main thread (temporary_files.h).
    sigset_t held;
    sigemptyset(&held);
    for (const int sig : Temporary_files::handled_signals) sigaddset(&held, sig);
    pthread_sigmask(SIG_BLOCK, &held, nullptr);
    std::unique_lock<std::mutex> lock(m_);
    while (!stop_) {
      lock.unlock();
      draw(current_line(Clock::now()), false);
      lock.lock();
      cv_.wait_for(lock, std::chrono::milliseconds(100), [this] { return stop_; });
    }
  }

  // Rewrites the line (a newline after it if `last`), unless an error line took stderr.
  void draw(const std::string& line, bool last) {
    std::string out = "\r" + std::string("intrinsic: ") + line;
    const std::size_t width = out.size();
    if (width < drawn_width_) out.append(drawn_width_ - width, ' ');
    drawn_width_ = width;
    if (last) out += '\n';
    if (!Temporary_files::take_stderr()) return;
    std::size_t written = 0;
    while (written < out.size()) {
      const ssize_t w = ::write(2, out.data() + written, out.size() - written);
      if (w <= 0) break;
      written += std::size_t(w);
    }
    Temporary_files::progress_line_open().store(!last);
    Temporary_files::release_stderr();
  }

  Clock::time_point start_;
  int exceptions_ = std::uncaught_exceptions();
  std::mutex m_;  // counts_ and stop_
  std::condition_variable cv_;
  bool stop_ = false;
  std::array<Counts, number_of_kinds> counts_{};
  const char* phase_ = nullptr;  // the drawing thread's
  Clock::time_point phase_start_;
  std::size_t drawn_width_ = 0;
  std::thread thread_;
};

} // namespace

#endif // INTRINSIC_CLI_PROGRESS_H
