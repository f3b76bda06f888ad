#pragma once
// Running the real auvtune executable from tests: exit code and output, temporary files.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "test_dir.hpp"

namespace {

struct Result {
  int code;
  std::string out;  // stdout and stderr together
};

// runs a shell command line; stdout and stderr together
inline Result RunShell(const std::string& command) {
  const std::string cmd = "(" + command + ") 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (std::size_t n = fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

// runs auvtune with `args` (and `env` assignments before it); stdout and stderr together
inline Result RunAuvtune(const std::string& args, const std::string& env = "") {
  return RunShell(env + " " + std::string(AUVTUNE_EXE) + " " + args);
}

// writes `text` to `name` in the test's own folder (auv::test::TestDir) and returns the path
inline std::string Write(const std::string& name, const std::string& text) {
  const std::string path = auv::test::TestPath(name);
  std::ofstream(path) << text;
  return path;
}

inline std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// `mpiexec` as the MPI tests run it, up to "-np ": as root (OpenMPI needs both variables), more
// ranks than cores allowed, its session files in the test's own folder (OpenMPI puts them under
// TMPDIR). OpenMPI unloads its plugins in MPI_Finalize and leaves allocations behind that
// LeakSanitizer can neither attribute nor suppress: under the sanitizer build, leaks are checked in
// every run without mpirun and not in the ranks (the other checks stay on).
// the lines of a text
inline std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

inline std::string MpirunPrefix(const std::string& mpiexec) {
  const std::string session = auv::test::TestPath("ompi_session");
  std::filesystem::create_directories(session);
  return "env TMPDIR=" + session +
         " OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ASAN_OPTIONS=\"$ASAN_OPTIONS:detect_leaks=0\" " +
         mpiexec + " --oversubscribe -np ";
}

}  // namespace
