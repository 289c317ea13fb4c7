// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// CORE, the number library of the exact kernel, appends its warnings to a
// file `Core_Diagnostics` in the working directory (a name fixed in its
// headers, CORE_DIAGFILE), and ends the process when it cannot open that
// file: an output nobody asked for, or an exit in a read-only directory. So
// the exact kernel runs with the working directory in a private temporary
// directory, removed afterwards with whatever CORE wrote there (and by
// temporary_files.h if the process ends early). Every path a command uses
// meanwhile is absolute: the input is read before, and Output_files resolves
// the outputs when it checks them.

#ifndef INTRINSIC_CLI_CORE_DIAGNOSTICS_H
#define INTRINSIC_CLI_CORE_DIAGNOSTICS_H

#include "temporary_files.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace {

class Core_diagnostics_directory {
public:
  // Without a temporary directory to go to, the working directory stays (CORE writes there then).
  Core_diagnostics_directory() {
    std::error_code ec;
    const std::filesystem::path base = std::filesystem::temp_directory_path(ec);
    if (ec) return;
    const std::string pattern = (base / "intrinsic-core-XXXXXX").string();
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    if (::mkdtemp(name.data()) == nullptr) return;
    dir_ = name.data();
    dir_slot_ = Temporary_files::add(dir_, Temporary_files::Kind::directory);
    file_slot_ = Temporary_files::add(dir_ + "/Core_Diagnostics", Temporary_files::Kind::file);
    previous_ = ::open(".", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (previous_ < 0 || ::chdir(dir_.c_str()) != 0) remove();
  }
  ~Core_diagnostics_directory() {
    if (previous_ >= 0 && !dir_.empty()) (void)::fchdir(previous_);
    remove();
  }
  Core_diagnostics_directory(const Core_diagnostics_directory&) = delete;
  Core_diagnostics_directory& operator=(const Core_diagnostics_directory&) = delete;

private:
  void remove() {
    if (previous_ >= 0) ::close(previous_);
    previous_ = -1;
    if (dir_.empty()) return;
    ::unlink((dir_ + "/Core_Diagnostics").c_str());
    ::rmdir(dir_.c_str());
    Temporary_files::release(file_slot_);
    Temporary_files::release(dir_slot_);
    dir_.clear();
  }

  std::string dir_;
  int dir_slot_ = -1, file_slot_ = -1;
  int previous_ = -1;  // the working directory to go back to
};

} // namespace

#endif // INTRINSIC_CLI_CORE_DIAGNOSTICS_H
