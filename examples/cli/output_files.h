// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The output files of a command (--out, --common-subdivision, --prolongation):
// checked before any work, written under temporary names beside their targets
// and renamed onto them only when the whole command has succeeded, so that a
// failure (an error, the time limit, a signal) leaves no partial file and
// leaves an existing target untouched. An output that is an existing device
// or FIFO (/dev/null) is written directly: it cannot be half written or
// replaced.

#ifndef INTRINSIC_CLI_OUTPUT_FILES_H
#define INTRINSIC_CLI_OUTPUT_FILES_H

#include "temporary_files.h"
#include "time_limit.h"

#include <CGAL/Intrinsic_triangulations/exceptions.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <initializer_list>
#include <iostream>
#include <string>
#include <system_error>
#include <vector>

namespace {

namespace IT = CGAL::Intrinsic_triangulations;

// One output of a command: the option that names it and the path as given ("" if the option is absent).
struct Output_request {
  std::string flag;
  std::string path;
};

class Output_files {
public:
  // Checks the outputs against the input and against each other, and creates
  // their temporary files (which also proves their directories writable).
  // Throws Intrinsic_error (exit status 1) naming the option and the path.
  Output_files(const std::string& input, std::initializer_list<Output_request> requests) {
    try {
      check_and_create(input, requests);
    } catch (...) {
      remove_temporaries();  // of the outputs checked before the one refused
      throw;
    }
  }
  // Removes the temporary files of a command that did not commit.
  ~Output_files() { remove_temporaries(); }
  Output_files(const Output_files&) = delete;
  Output_files& operator=(const Output_files&) = delete;

private:
  void check_and_create(const std::string& input, std::initializer_list<Output_request> requests) {
    namespace fs = std::filesystem;
    for (const Output_request& r : requests) {
      if (r.path.empty()) continue;
      Output o;
      o.flag = r.flag;
      o.path = r.path;
      const std::string what = "'" + r.flag + "' output '" + r.path + "'";
      std::error_code ec;
      const fs::path target = fs::weakly_canonical(fs::absolute(r.path, ec), ec);
      if (ec) fail(what + ": " + ec.message());
      o.target = target.string();
      const fs::file_status st = fs::status(target, ec);
      if (fs::is_directory(st) || !target.has_filename()) fail(what + " is a directory; name a file in it");
      if (same_file(r.path, input))
        fail(what + " is the input file; name another file (the input is never written)");
      for (const Output& earlier : outputs_)
        if (earlier.target == o.target || same_file(earlier.path, r.path))
          fail(what + " is the same file as '" + earlier.flag + "' output '" + earlier.path + "'; name two files");
      if (fs::exists(st) && !fs::is_regular_file(st)) {
        o.write_path = o.target;  // a device or a FIFO: written in place
      } else {
        const fs::path dir = target.parent_path();
        if (!fs::is_directory(dir, ec))
          fail("the directory of " + what + " does not exist; create it or name another path");
        create_temporary(o, dir, target, st, what);
      }
      outputs_.push_back(std::move(o));
    }
  }
  void remove_temporaries() {
    for (Output& o : outputs_)
      if (o.slot >= 0) {
        ::unlink(o.write_path.c_str());
        Temporary_files::release(o.slot);
        o.slot = -1;
      }
  }

public:
  // Writes the output `path` (as given) by `writer(write_path)`; a failure
  // names the option and the path, not the temporary file.
  template <class Writer>
  void write(const std::string& path, Writer&& writer) const {
    const Output& o = find(path);
    errno = 0;
    std::string why;
    try {
      writer(o.write_path);
      return;
    } catch (const IT::Invalid_argument& ex) {
      why = ex.what();  // what the data cannot be written as (the writer's I/O errors name the temporary file)
    } catch (const std::exception&) {
    }
    if (const int e = errno; why.empty() && e != 0) why = std::strerror(e);
    throw IT::Intrinsic_error("cannot write the '" + o.flag + "' output '" + o.path + "'" +
                              (why.empty() ? std::string() : ": " + why));
  }

  // The command succeeded and `json_line` is ready: ends the time limit and
  // renames every output onto its target (with the signals that remove
  // temporary files held back meanwhile). Returns the line.
  std::string commit(std::string json_line) {
    Time_limit::disarm_active();
    sigset_t held, previous;
    sigemptyset(&held);
    for (const int sig : Temporary_files::handled_signals) sigaddset(&held, sig);
    pthread_sigmask(SIG_BLOCK, &held, &previous);
    std::string failure;
    for (Output& o : outputs_) {
      if (o.slot < 0) continue;
      if (failure.empty() && std::rename(o.write_path.c_str(), o.target.c_str()) != 0)
        failure = "cannot rename the '" + o.flag + "' output onto '" + o.path + "': " + std::strerror(errno);
      if (!failure.empty()) ::unlink(o.write_path.c_str());  // this one and the ones after it
      Temporary_files::release(o.slot);
      o.slot = -1;
    }
    pthread_sigmask(SIG_SETMASK, &previous, nullptr);
    if (!failure.empty()) throw IT::Intrinsic_error(failure);
    return json_line;
  }

private:
  struct Output {
    std::string flag, path;  // as given
    std::string target;      // absolute, symbolic links resolved
    std::string write_path;  // the temporary file, or the target itself for a device
    int slot = -1;           // its Temporary_files slot while it is a temporary
  };

  const Output& find(const std::string& path) const {
    for (const Output& o : outputs_)
      if (o.path == path) return o;
    throw IT::Intrinsic_error("internal error: '" + path + "' is not a checked output");
  }

  [[noreturn]] static void fail(const std::string& what) { throw IT::Intrinsic_error(what); }

  // Whether the paths name the same file: the same path once resolved, or (both existing) the same inode.
  static bool same_file(const std::string& a, const std::string& b) {
    namespace fs = std::filesystem;
    std::error_code ec1, ec2;
    const fs::path ca = fs::weakly_canonical(fs::absolute(a, ec1), ec1);
    const fs::path cb = fs::weakly_canonical(fs::absolute(b, ec2), ec2);
    if (!ec1 && !ec2 && ca == cb) return true;
    std::error_code ec;
    return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec);
  }

  // Creates `.STEM.tmp-PID-N.EXT` beside the target (the extension kept last: the
  // writers choose the format by it), with the mode of an existing target. It is
  // registered before it exists, so that a signal never leaves it behind.
  void create_temporary(Output& o, const std::filesystem::path& dir, const std::filesystem::path& target,
                        const std::filesystem::file_status& target_status, const std::string& what) {
    const std::string name = "." + target.stem().string() + ".tmp-" + std::to_string(::getpid()) + "-";
    const std::string ext = target.extension().string();
    for (int attempt = 0;; ++attempt) {
      o.write_path = (dir / (name + std::to_string(counter_++) + ext)).string();
      o.slot = Temporary_files::add(o.write_path, Temporary_files::Kind::file);
      const int fd = ::open(o.write_path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
      if (fd >= 0) {
        if (std::filesystem::exists(target_status))
          (void)::fchmod(fd, static_cast<mode_t>(target_status.permissions()) & 07777);
        ::close(fd);
        return;
      }
      const int e = errno;
      Temporary_files::release(o.slot);  // not ours: a file of that name exists, or none was made
      o.slot = -1;
      if (e != EEXIST || attempt > 100)
        fail("cannot write " + what + " (creating a file in its directory: " + std::strerror(e) +
             "); name a writable place");
    }
  }

  std::vector<Output> outputs_;
  int counter_ = 0;
};

// Prints the JSON line of a command on stdout; a stream that cannot take it
// (a full device) is an error of its own.
inline int print_json_line(const std::string& line) {
  errno = 0;
  std::cout << line << '\n' << std::flush;
  if (std::cout) return 0;
  const int e = errno;
  throw IT::Intrinsic_error(std::string("cannot write the JSON line to standard output: ") +
                            (e != 0 ? std::strerror(e) : "write error"));
}

} // namespace

#endif // INTRINSIC_CLI_OUTPUT_FILES_H
