// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The files and directories the tool creates for itself while a command runs
// (outputs under temporary names, CORE's diagnostics directory), and their
// removal however the process ends: by the owner's destructor on success or
// on an exception, by `remove_temporary_files()` before std::_Exit (the time
// limit), by an atexit handler when a library calls std::exit (CORE on an
// error), and by a handler of SIGINT, SIGTERM and SIGHUP, which removes them
// and re-raises the signal with its default action. The handler only reads
// atomic slots and calls unlink/rmdir, signal and raise: async-signal-safe.

#ifndef INTRINSIC_CLI_TEMPORARY_FILES_H
#define INTRINSIC_CLI_TEMPORARY_FILES_H

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

namespace {

class Temporary_files {
public:
  // What a slot names: a file (unlinked) or an empty-once-cleaned directory (rmdir).
  enum class Kind { file, directory };

  // Registers `path` for removal; returns its slot. Whoever takes a path out
  // of its slot (an atomic exchange) owns the copy: release() frees it, the
  // handler of a signal and the time limit, which end the process, leave it.
  static int add(const std::string& path, Kind kind) {
    install_handlers();
    for (int i = 0; i < capacity; ++i) {
      if (slots()[i].load() != nullptr) continue;
      char* copy = new char[path.size() + 2];
      copy[0] = kind == Kind::directory ? 'd' : 'f';
      std::memcpy(copy + 1, path.c_str(), path.size() + 1);
      slots()[i].store(copy);
      return i;
    }
    throw std::length_error("too many temporary files");
  }
  // What the command does now (a string literal), named by the messages of an interruption and of the time limit.
  static std::atomic<const char*>& phase() {
    static std::atomic<const char*> p{"starting"};
    return p;
  }
  // stderr is shared by the --progress line (progress.h) and the error lines of a signal or of the time
  // limit: a writer takes it (a spin lock on an atomic flag, async-signal-safe); an error line closes it
  // for the progress line, so that no update follows the error, and starts on a line of its own.
  static bool take_stderr() {
    while (stderr_busy().exchange(true)) {}
    if (!stderr_closed().load()) return true;
    release_stderr();
    return false;
  }
  static void release_stderr() { stderr_busy().store(false); }
  static std::atomic<bool>& progress_line_open() {
    static std::atomic<bool> open{false};
    return open;
  }
  static void end_progress_line_for_error() {
    // Bounded: the signal may have interrupted this thread's own progress update.
    for (long spins = 0; stderr_busy().exchange(true) && spins < 100000000; ++spins) {}
    stderr_closed().store(true);
    if (progress_line_open().exchange(false) && ::write(2, "\n", 1) < 0) {}
    release_stderr();
  }
  // Forgets the slot without removing its path (the file was renamed or removed by its owner).
  static void release(int slot) {
    if (slot >= 0) delete[] slots()[slot].exchange(nullptr);
  }
  // Removes every registered path (files first, then directories) and forgets
  // them; frees their copies unless called where freeing is not allowed (a
  // signal handler) or not needed (just before _Exit).
  static void remove_all(bool free_copies = true) {
    for (const char kind : {'f', 'd'})
      for (int i = 0; i < capacity; ++i) {
        if (const char* q = slots()[i].load(); q == nullptr || q[0] != kind) continue;
        char* p = slots()[i].exchange(nullptr);
        if (p == nullptr) continue;  // taken meanwhile by its owner
        if (kind == 'f') ::unlink(p + 1);
        else ::rmdir(p + 1);
        if (free_copies) delete[] p;
      }
  }

private:
  static constexpr int capacity = 16;
  static std::atomic<bool>& stderr_busy() {
    static std::atomic<bool> busy{false};
    return busy;
  }
  static std::atomic<bool>& stderr_closed() {
    static std::atomic<bool> closed{false};
    return closed;
  }
  static std::atomic<char*>* slots() {
    static std::atomic<char*> s[capacity] = {};
    return s;
  }
  static void on_signal(int sig) {
    remove_all(false);
    // One line, as every error of the tool: what it was doing when stopped (write(2) is async-signal-safe).
    const char* what = phase().load();
    end_progress_line_for_error();
    const char* name = sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "SIGHUP";
    for (const char* part : {"intrinsic: error: interrupted by ", name, " while ", what, "; no output file was left behind or half written\n"})
      if (::write(2, part, std::strlen(part)) < 0) break;
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
  static void at_exit() { remove_all(); }

public:
  // The signals whose default action ends the process and whose handler removes the paths first.
  static constexpr int handled_signals[3] = {SIGINT, SIGTERM, SIGHUP};

  // Installs the handlers of the signals (once): done by every command before
  // it starts, so that an interruption always says what it stopped.
  static void install_handlers() {
    static const bool installed = [] {
      for (const int sig : handled_signals) {
        struct sigaction now {};
        // A signal ignored by whoever started the tool (nohup) stays ignored.
        if (::sigaction(sig, nullptr, &now) == 0 && now.sa_handler == SIG_IGN) continue;
        std::signal(sig, &Temporary_files::on_signal);
      }
      std::atexit(&Temporary_files::at_exit);
      return true;
    }();
    (void)installed;
  }
};

// Before std::_Exit: removes what the command created for itself.
inline void remove_temporary_files() { Temporary_files::remove_all(false); }

} // namespace

#endif // INTRINSIC_CLI_TEMPORARY_FILES_H
