// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// --time-limit S: a wall-clock limit on a command. An exact computation has
// no point where it could give up by itself (CORE decides a tie at whatever
// precision its root bounds ask), so a watchdog thread ends the process with
// the CLI's one error line, naming what the command was doing, after removing
// the temporary files of the outputs (temporary_files.h). It covers writing the
// outputs too and is disarmed before they are renamed into place, so that past
// the limit no output exists, half written or not.
#ifndef INTRINSIC_CLI_TIME_LIMIT_H
#define INTRINSIC_CLI_TIME_LIMIT_H

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <thread>

#include "temporary_files.h"

#include <pthread.h>
#include <signal.h>

namespace {

class Time_limit {
public:
  // No limit for `seconds <= 0`.
  // `exact_kernel`: the message then suggests the filtered kernel.
  explicit Time_limit(double seconds, bool exact_kernel = false) : seconds_(seconds), exact_kernel_(exact_kernel) {
    if (seconds > 0) {
      active() = this;
      watchdog_ = std::thread([this] { watch(); });
    }
  }
  ~Time_limit() {
    disarm();
    if (watchdog_.joinable()) watchdog_.join();
    if (active() == this) active() = nullptr;
  }
  Time_limit(const Time_limit&) = delete;
  Time_limit& operator=(const Time_limit&) = delete;

  // What the command does now, for the message (a string literal).
  static void set_phase(const char* phase) { Temporary_files::phase().store(phase); }
  // Ends the limit of the running command, if any (before renaming its outputs into place).
  static void disarm_active() {
    if (Time_limit* t = active()) t->disarm();
  }

private:
  static Time_limit*& active() {
    static Time_limit* a = nullptr;
    return a;
  }
  void disarm() {
    {
      const std::lock_guard<std::mutex> lock(m_);
      done_ = true;
    }
    cv_.notify_all();
  }
  void watch() {
    // The signals that remove temporary files go to the main thread, which holds them back while renaming outputs.
    sigset_t held;
    sigemptyset(&held);
    for (const int sig : Temporary_files::handled_signals) sigaddset(&held, sig);
    pthread_sigmask(SIG_BLOCK, &held, nullptr);
    std::unique_lock<std::mutex> lock(m_);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds_);
    if (cv_.wait_until(lock, deadline, [this] { return done_; })) return;
    // The lock is kept until _Exit: a disarm() that returned means the limit never fires.
    remove_temporary_files();
    Temporary_files::end_progress_line_for_error();
    // stderr directly: the command silences the C++ streams while it runs.
    std::fprintf(stderr, "intrinsic: error: time limit of %g s reached while %s; nothing was written (raise --time-limit%s)\n",
                 seconds_, Temporary_files::phase().load(),
                 exact_kernel_ ? ", or use --kernel filtered: the exact kernel can take very long on exact ties, see "
                                 "doc/exactness.md"
                               : "");
    std::fflush(stderr);
    std::_Exit(1);
  }

  double seconds_;
  bool exact_kernel_;
  std::mutex m_;
  std::condition_variable cv_;
  bool done_ = false;
  std::thread watchdog_;
};

} // namespace

#endif
