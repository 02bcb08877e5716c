#pragma once
// Helpers for the reliability tests: run the grainflow binary as a child process (and SIGKILL
// it), and compare two run files dataset by dataset, byte for byte.
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "engine/h5_file.h"

namespace grainflow::reliability {

/// A private scratch directory per test process (ctest runs test cases as parallel processes).
inline std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("grainflow_reliability_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Where children's stderr goes (appended); /dev/null when empty.
inline std::string& child_log() {
  static std::string path;
  return path;
}

inline std::string read_text(const std::filesystem::path& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return "";
  std::string text;
  char buffer[4096];
  for (std::size_t got; (got = std::fread(buffer, 1, sizeof buffer, f)) > 0;) text.append(buffer, got);
  std::fclose(f);
  return text;
}

#ifdef GRAINFLOW_BINARY
/// Starts `grainflow args...` with stdout sent to /dev/null and stderr to child_log(); returns its pid.
inline pid_t spawn(const std::vector<std::string>& args) {
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    std::vector<char*> argv;
    static const std::string binary = GRAINFLOW_BINARY;
    argv.push_back(const_cast<char*>(binary.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (FILE* null = std::fopen("/dev/null", "w")) ::dup2(fileno(null), 1);
    if (FILE* log = std::fopen(child_log().empty() ? "/dev/null" : child_log().c_str(), "a")) ::dup2(fileno(log), 2);
    ::execv(binary.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

/// Waits for the child; returns its exit code, or −signal if a signal ended it.
inline int wait_for(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

inline int run_to_end(const std::vector<std::string>& args) { return wait_for(spawn(args)); }

/// Polls until `path` exists or the child has exited; true if the file appeared with the child alive.
inline bool wait_for_file(pid_t pid, const std::filesystem::path& path, double timeout_seconds = 60.0) {
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < timeout_seconds) {
    if (std::filesystem::exists(path)) return true;
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) throw std::runtime_error("the run ended before " + path.string());
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  return false;
}

#endif  // GRAINFLOW_BINARY

/// Every dataset of a file (absolute path → raw bytes in the file's own type).
inline std::map<std::string, std::vector<unsigned char>> all_datasets(const std::string& path) {
  std::map<std::string, std::vector<unsigned char>> out;
  h5::Handle file = h5::open_file_read(path);
  struct Visit {
    static herr_t op(hid_t root, const char* name, const H5O_info_t* info, void* data) {
      if (info->type != H5O_TYPE_DATASET) return 0;
      auto& out = *static_cast<std::map<std::string, std::vector<unsigned char>>*>(data);
      h5::Handle set(H5Dopen2(root, name, H5P_DEFAULT), H5Dclose, std::string("open ") + name);
      h5::Handle type(H5Dget_type(set.id()), H5Tclose, "get type");
      h5::Handle space(H5Dget_space(set.id()), H5Sclose, "get space");
      const hssize_t points = H5Sget_simple_extent_npoints(space.id());
      std::vector<unsigned char> bytes(static_cast<std::size_t>(points) * H5Tget_size(type.id()));
      if (!bytes.empty() && H5Dread(set.id(), type.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()) < 0) return -1;
      out[std::string("/") + name] = std::move(bytes);
      return 0;
    }
  };
  if (H5Ovisit2(file.id(), H5_INDEX_NAME, H5_ITER_INC, &Visit::op, &out, H5O_INFO_BASIC) < 0)
    throw std::runtime_error("cannot visit " + path);
  return out;
}

/// Names of the datasets that differ (or exist in only one file); empty when identical.
inline std::vector<std::string> differing_datasets(const std::string& a, const std::string& b) {
  const auto da = all_datasets(a), db = all_datasets(b);
  std::vector<std::string> diff;
  for (const auto& [name, bytes] : da) {
    const auto it = db.find(name);
    if (it == db.end() || it->second != bytes) diff.push_back(name);
  }
  for (const auto& [name, bytes] : db)
    if (!da.count(name)) diff.push_back(name + " (only in " + b + ")");
  return diff;
}

}  // namespace grainflow::reliability
