// Helpers shared by the tests that drive the real `afcis` binary: a fresh
// temporary directory, a whole file as text, and a run of the CLI with its
// exit status and output.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace afcis::cli_test {

namespace fs = std::filesystem;

inline std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// An empty directory under the system temp dir, unique to this process.
inline fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("afcis_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

struct CliRun {
  int status;          // exit status, -1 if killed by a signal
  std::string output;  // stdout and stderr
};

// Runs a shell command line, capturing stdout and stderr.
inline CliRun RunShell(const std::string& command) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (std::fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

// `afcis ARGS`.
inline CliRun Afcis(const std::string& args) { return RunShell(std::string(AFCIS_BINARY) + " " + args); }

}  // namespace afcis::cli_test
