// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// `intrinsic batch MANIFEST --command "SUBCOMMAND [OPTIONS]" --out RESULTS.jsonl
//  [--jobs N] [--shard I/N] [--progress]`: runs a subcommand on every mesh of a
// list, each in a child process of this executable (a crash or a time limit
// of one mesh stops only that mesh), and appends one JSON line per mesh to the
// results: the subcommand's own line (whose `input` names the mesh), or
// {"input", "error", "exit_status"} when it failed. Meshes already in the
// results are skipped, so that a batch killed half-way goes on where it
// stopped; `--shard I/N` takes the meshes whose index in the list is I modulo
// N, for the tasks of an array job. doc/cli.md, "batch".
#ifndef INTRINSIC_CLI_COMMAND_BATCH_H
#define INTRINSIC_CLI_COMMAND_BATCH_H

#include "cli_common.h"

#include <atomic>
#include <charconv>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <set>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace {

constexpr const char* batch_usage_text =
    "usage: intrinsic batch MANIFEST --command \"SUBCOMMAND [OPTIONS]\" --out RESULTS.jsonl\n"
    "                       [--jobs N] [--shard I/N] [--progress]\n"
    "\n"
    "Runs 'intrinsic SUBCOMMAND MESH OPTIONS' on every mesh of MANIFEST (one path\n"
    "per line; empty lines and lines starting with '#' are skipped; relative paths\n"
    "are relative to the manifest's directory), each in a process of its own, and\n"
    "appends one JSON line per mesh to RESULTS.jsonl: the subcommand's own line\n"
    "(its `input` names the mesh), or {\"input\", \"error\", \"exit_status\"} when the\n"
    "subcommand failed. A failure is a record, never an abort of the batch.\n"
    "\n"
    "  --command \"...\"   the subcommand and its options, split at spaces ('...' and\n"
    "                    \"...\" quote); {stem} and {index} in an option are the mesh\n"
    "                    file's name without extension and its line index in the\n"
    "                    manifest: an option that writes a file (--out, -o,\n"
    "                    --common-subdivision, --write-input, --prolongation) needs\n"
    "                    one of them, or every mesh would write the same file\n"
    "  --out FILE        the results (JSON lines). Meshes that already have a record\n"
    "                    there are skipped (resuming a stopped batch); a last line\n"
    "                    cut short by a kill is dropped first\n"
    "  --jobs N          meshes run at the same time (default 1)\n"
    "  --shard I/N       only the meshes whose 0-based index in the manifest is I\n"
    "                    modulo N (0 <= I < N): task I of an array job of N tasks\n"
    "  --progress        one updating line on stderr: meshes done, failed, ETA\n"
    "\n"
    "Prints one JSON line: command, manifest, out, meshes (in the manifest),\n"
    "shard_meshes, skipped (already in the results), ran, succeeded, failed, jobs,\n"
    "shard, time_ms {total}.\n";

struct Batch_options {
  std::string manifest, out;
  std::vector<std::string> command;  // the subcommand and its options
  unsigned jobs = 1;
  std::size_t shard_index = 0, shard_count = 1;
  bool progress = false;
};

// Splits at blanks; '...' and "..." quote (no escapes inside single quotes, \" and \\ inside double ones).
inline std::vector<std::string> split_command_line(const std::string& s) {
  std::vector<std::string> words;
  std::string w;
  bool in_word = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == ' ' || c == '\t' || c == '\n') {
      if (in_word) words.push_back(w);
      w.clear();
      in_word = false;
    } else if (c == '\'' || c == '"') {
      const std::size_t end = s.find(c, i + 1);
      if (end == std::string::npos) throw Usage_error("--command: unterminated quote");
      for (std::size_t k = i + 1; k < end; ++k) {
        if (c == '"' && s[k] == '\\' && k + 1 < end && (s[k + 1] == '"' || s[k + 1] == '\\')) ++k;
        w += s[k];
      }
      i = end;
      in_word = true;
    } else {
      w += c;
      in_word = true;
    }
  }
  if (in_word) words.push_back(w);
  return words;
}

inline std::string replace_all(std::string s, std::string_view what, const std::string& with) {
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + with.size()))
    s.replace(at, what.size(), with);
  return s;
}

inline Batch_options parse_batch_options(int argc, char** argv) {
  Batch_options o;
  bool have_command = false;
  for (int i = 2; i < argc; ++i) {
    const std::string_view a = argv[i];
    const auto is = [&](std::string_view name) {
      return a == name || (a.size() > name.size() && a.substr(0, name.size()) == name && a[name.size()] == '=');
    };
    if (is("--command")) {
      o.command = split_command_line(option_value(a, "--command", i, argc, argv));
      have_command = true;
    } else if (is("--out")) {
      o.out = option_value(a, "--out", i, argc, argv);
    } else if (is("--jobs")) {
      const std::string v = option_value(a, "--jobs", i, argc, argv);
      unsigned long n = 0;
      const auto r = std::from_chars(v.data(), v.data() + v.size(), n);
      if (r.ec != std::errc() || r.ptr != v.data() + v.size() || n < 1 || n > 1024)
        throw Usage_error("--jobs needs a whole number from 1 to 1024, got '" + v + "'");
      o.jobs = static_cast<unsigned>(n);
    } else if (is("--shard")) {
      const std::string v = option_value(a, "--shard", i, argc, argv);
      const std::size_t slash = v.find('/');
      std::size_t k = 0, n = 0;
      const bool ok = slash != std::string::npos &&
                      std::from_chars(v.data(), v.data() + slash, k).ptr == v.data() + slash && slash > 0 &&
                      std::from_chars(v.data() + slash + 1, v.data() + v.size(), n).ptr == v.data() + v.size() &&
                      slash + 1 < v.size() && n >= 1 && k < n;
      if (!ok) throw Usage_error("--shard needs I/N with 0 <= I < N (e.g. 0/4), got '" + v + "'");
      o.shard_index = k;
      o.shard_count = n;
    } else if (a == "--progress") {
      o.progress = true;
    } else if (!a.empty() && a[0] == '-') {
      throw Usage_error("batch: unknown option '" + std::string(a) + "' (see 'intrinsic batch --help')");
    } else if (o.manifest.empty()) {
      o.manifest = std::string(a);
    } else {
      throw Usage_error("batch: more than one manifest ('" + o.manifest + "' and '" + std::string(a) + "')");
    }
  }
  if (o.manifest.empty()) throw Usage_error("batch: missing MANIFEST (a file listing one mesh per line)");
  if (!have_command || o.command.empty())
    throw Usage_error("batch: missing --command \"SUBCOMMAND [OPTIONS]\" (e.g. --command \"refine --min-angle 30\")");
  if (o.out.empty()) throw Usage_error("batch: missing --out RESULTS.jsonl");
  const std::string& sub = o.command.front();
  if (sub == "batch" || sub == "help" || sub.empty() || sub[0] == '-')
    throw Usage_error("batch: --command must start with a subcommand (delaunay, refine, simplify, view, distance, path), "
                      "not '" + sub + "'");
  for (std::size_t k = 1; k < o.command.size(); ++k) {
    std::string name = o.command[k];
    std::string value;
    if (const std::size_t eq = name.find('='); eq != std::string::npos && name.rfind("--", 0) == 0) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
    } else if (k + 1 < o.command.size()) {
      value = o.command[k + 1];
    }
    const bool writes = name == "--out" || name == "-o" || name == "--common-subdivision" ||
                        name == "--write-input" || name == "--prolongation";
    if (writes && value.find("{stem}") == std::string::npos && value.find("{index}") == std::string::npos)
      throw Usage_error("batch: '" + name + "' in --command writes a file: put {stem} or {index} in its name "
                        "(e.g. " + name + " out/{stem}.itri), or every mesh writes the same file");
  }
  return o;
}

// The meshes of the manifest, relative paths resolved against its directory.
inline std::vector<std::string> read_manifest(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Usage_error("batch: cannot read the manifest '" + path + "'");
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  std::vector<std::string> meshes;
  std::string line;
  while (std::getline(in, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.pop_back();
    std::size_t b = 0;
    while (b < line.size() && (line[b] == ' ' || line[b] == '\t')) ++b;
    line.erase(0, b);
    if (line.empty() || line[0] == '#') continue;
    const std::filesystem::path p(line);
    meshes.push_back(p.is_absolute() || dir.empty() ? line : (dir / p).string());
  }
  return meshes;
}

// The value of the first "input" key of a JSON line written by this tool (the
// subcommands write "command" first, then "input"; error records "input" first).
inline bool input_of_record(const std::string& line, std::string& input) {
  const std::size_t k = line.find("\"input\":\"");
  if (k == std::string::npos) return false;
  input.clear();
  for (std::size_t i = k + 9; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '"') return true;
    if (c != '\\') {
      input += c;
      continue;
    }
    if (++i >= line.size()) return false;
    switch (line[i]) {
      case 'n': input += '\n'; break;
      case 't': input += '\t'; break;
      case 'r': input += '\r'; break;
      case 'b': input += '\b'; break;
      case 'f': input += '\f'; break;
      case 'u': {
        unsigned cp = 0;  // a damaged record is not a record, never an exception
        if (i + 4 >= line.size() ||
            std::from_chars(line.data() + i + 1, line.data() + i + 5, cp, 16).ptr != line.data() + i + 5)
          return false;
        input += static_cast<char>(cp);  // json_string escapes only control characters this way
        i += 4;
        break;
      }
      default: input += line[i];
    }
  }
  return false;
}

// The inputs already recorded in `out`; a last line without its newline (a kill
// while writing) is cut off the file first.
inline std::set<std::string> recorded_inputs(const std::string& out) {
  std::set<std::string> done;
  std::error_code ec;
  if (!std::filesystem::exists(out, ec)) return done;
  std::string bytes;
  {
    std::ifstream in(out, std::ios::binary);
    if (!in) throw Usage_error("batch: cannot read the results '" + out + "'");
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  if (!bytes.empty() && bytes.back() != '\n') {
    const std::size_t keep = bytes.rfind('\n') == std::string::npos ? 0 : bytes.rfind('\n') + 1;
    std::filesystem::resize_file(out, keep, ec);
    if (ec) throw Usage_error("batch: cannot cut the unfinished last line of '" + out + "': " + ec.message());
    bytes.resize(keep);
  }
  std::size_t start = 0;
  while (start < bytes.size()) {
    std::size_t end = bytes.find('\n', start);
    if (end == std::string::npos) end = bytes.size();
    std::string input;
    if (input_of_record(bytes.substr(start, end - start), input)) done.insert(input);
    start = end + 1;
  }
  return done;
}

struct Child_result {
  int exit_status = 127;  // 128 + the signal when killed; 127 when it could not start
  std::string out, err;
};

// Runs this executable with `args`, collecting both output streams.
inline Child_result run_child(const std::string& self, const std::vector<std::string>& args) {
  int out_pipe[2], err_pipe[2];
  if (pipe(out_pipe) != 0) throw std::runtime_error(std::string("batch: pipe: ") + std::strerror(errno));
  if (pipe(err_pipe) != 0) {
    close(out_pipe[0]);
    close(out_pipe[1]);
    throw std::runtime_error(std::string("batch: pipe: ") + std::strerror(errno));
  }
  for (int fd : {out_pipe[0], err_pipe[0]}) fcntl(fd, F_SETFD, FD_CLOEXEC);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out_pipe[1], 1);
  posix_spawn_file_actions_adddup2(&actions, err_pipe[1], 2);
  posix_spawn_file_actions_addclose(&actions, out_pipe[1]);
  posix_spawn_file_actions_addclose(&actions, err_pipe[1]);
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(self.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, self.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(out_pipe[1]);
  close(err_pipe[1]);
  Child_result r;
  if (rc != 0) {
    close(out_pipe[0]);
    close(err_pipe[0]);
    r.exit_status = 127;
    r.err = std::string("cannot start '") + self + "': " + std::strerror(rc);
    return r;
  }
  pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
  std::string* sinks[2] = {&r.out, &r.err};
  int open_fds = 2;
  char buf[65536];
  while (open_fds > 0) {
    if (poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int k = 0; k < 2; ++k) {
      if (fds[k].fd < 0 || !(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t n = read(fds[k].fd, buf, sizeof buf);
      if (n > 0) {
        sinks[k]->append(buf, static_cast<std::size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        close(fds[k].fd);
        fds[k].fd = -1;
        --open_fds;
      }
    }
  }
  for (const pollfd& p : fds)
    if (p.fd >= 0) close(p.fd);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
  r.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  if (WIFSIGNALED(status))
    r.err = "terminated by signal " + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
  return r;
}

// The record of one mesh: the subcommand's line, or an error record.
inline std::string batch_record(const std::string& mesh, const Child_result& r) {
  std::string out = r.out;
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  if (r.exit_status == 0 && !out.empty() && out.front() == '{' && out.back() == '}' &&
      out.find('\n') == std::string::npos)
    return out;
  std::string err = r.err;
  if (const std::size_t last = err.find_last_not_of("\r\n"); last != std::string::npos) err.resize(last + 1);
  if (const std::size_t nl = err.rfind('\n'); nl != std::string::npos) err = err.substr(nl + 1);  // the error line
  if (const std::size_t cr = err.rfind('\r'); cr != std::string::npos) err = err.substr(cr + 1);  // after --progress
  static const std::string prefix = "intrinsic: error: ";
  if (err.rfind(prefix, 0) == 0) err.erase(0, prefix.size());
  if (err.empty()) err = r.exit_status == 0 ? "no JSON line on standard output" : "failed without a message";
  Json_object j;
  j.str("input", mesh).str("error", err).num("exit_status", static_cast<std::size_t>(r.exit_status));
  return j.text();
}

inline std::string self_executable(const char* argv0) {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(argv0) : p.string();
}

inline int command_batch(int argc, char** argv) {
  for (int i = 2; i < argc; ++i)
    if (is_help(argv[i])) {
      std::cout << batch_usage_text;
      return 0;
    }
  const Clock::time_point t0 = Clock::now();
  const Batch_options o = parse_batch_options(argc, argv);
  const std::vector<std::string> meshes = read_manifest(o.manifest);
  const std::set<std::string> done = recorded_inputs(o.out);

  std::vector<std::size_t> todo;  // indices into `meshes`
  std::size_t in_shard = 0, skipped = 0;
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    if (k % o.shard_count != o.shard_index) continue;
    ++in_shard;
    if (done.count(meshes[k])) ++skipped;
    else todo.push_back(k);
  }
  std::ofstream results(o.out, std::ios::app | std::ios::binary);
  if (!results) throw Usage_error("batch: cannot write the results '" + o.out + "'");

  const std::string self = self_executable(argv[0]);
  std::mutex m;
  std::atomic<std::size_t> next{0};
  std::size_t finished = 0, failed = 0;
  bool write_failed = false;
  const auto draw = [&](bool last) {  // under m
    if (!o.progress) return;
    const double s = ms_since(t0) / 1000;
    char line[200];
    const double eta = finished == 0 ? 0 : s / double(finished) * double(todo.size() - finished);
    std::snprintf(line, sizeof line, "\rintrinsic: batch: %zu of %zu meshes done, %zu failed, %.1f s", finished,
                  todo.size(), failed, s);
    std::string text = line;
    if (!last && finished > 0) {
      std::snprintf(line, sizeof line, ", eta %.0f s", eta);
      text += line;
    }
    std::cerr << text << "          " << (last ? "\n" : "") << std::flush;
  };
  const auto worker = [&] {
    for (;;) {
      const std::size_t t = next++;
      if (t >= todo.size()) return;
      const std::size_t k = todo[t];
      const std::string stem = std::filesystem::path(meshes[k]).stem().string();
      std::vector<std::string> args{o.command.front(), meshes[k]};
      for (std::size_t a = 1; a < o.command.size(); ++a)
        args.push_back(replace_all(replace_all(o.command[a], "{stem}", stem), "{index}", std::to_string(k)));
      const Child_result r = run_child(self, args);
      const std::string record = batch_record(meshes[k], r);
      const std::lock_guard<std::mutex> lock(m);
      results << record << '\n' << std::flush;  // a whole line per mesh, at once: resumable after a kill
      if (!results) write_failed = true;
      ++finished;
      if (record.rfind("{\"input\":", 0) == 0 && record.find("\"error\":") != std::string::npos) ++failed;
      draw(false);
    }
  };
  {
    std::vector<std::thread> threads;
    const unsigned n = std::min<std::size_t>(o.jobs, std::max<std::size_t>(todo.size(), 1));
    for (unsigned i = 0; i < n; ++i) threads.emplace_back(worker);
    for (std::thread& th : threads) th.join();
  }
  {
    const std::lock_guard<std::mutex> lock(m);
    draw(true);
  }
  if (write_failed) throw std::runtime_error("batch: writing the results '" + o.out + "' failed");
  Json_object time;
  time.real("total", ms_since(t0), 3);
  Json_object j;
  j.str("command", "batch")
      .str("manifest", o.manifest)
      .str("out", o.out)
      .num("meshes", meshes.size())
      .num("shard_meshes", in_shard)
      .num("skipped", skipped)
      .num("ran", finished)
      .num("succeeded", finished - failed)
      .num("failed", failed)
      .num("jobs", o.jobs)
      .str("shard", std::to_string(o.shard_index) + "/" + std::to_string(o.shard_count))
      .object("time_ms", time);
  return print_json_line(j.text());
}

}  // namespace

#endif  // INTRINSIC_CLI_COMMAND_BATCH_H
