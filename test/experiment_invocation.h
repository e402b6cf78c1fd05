// Runs the `experiment` executable as a user would, for the tests of its command line.
#pragma once

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

inline const std::string kWorlds = std::string(RRT_REPLANNER_SOURCE_DIR) + "/worlds/";

struct Invocation {
  int status;
  std::string out;
  std::string err;
};

// `experiment ARGS`: its exit status, stdout and stderr.
inline Invocation experiment(const std::string& args) {
  const std::string err_file = ::testing::TempDir() + "experiment_stderr.txt";
  const std::string command = std::string(EXPERIMENT_EXECUTABLE) + " " + args + " 2>" + err_file;
  FILE* pipe = popen(command.c_str(), "r");
  Invocation run{-1, "", ""};
  char buffer[4096];
  while (pipe != nullptr && fgets(buffer, sizeof(buffer), pipe) != nullptr) run.out += buffer;
  const int status = pipe != nullptr ? pclose(pipe) : -1;
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(err_file);
  run.err.assign(std::istreambuf_iterator<char>(err), std::istreambuf_iterator<char>());
  return run;
}

inline int lines(const std::string& text) {
  int n = 0;
  for (const char c : text) n += c == '\n';
  return n;
}

// A usage error: exit status 2, nothing on stdout, one line "experiment: ..." on stderr.
inline void expectUsageError(const std::string& args) {
  SCOPED_TRACE(args);
  const Invocation run = experiment(args);
  EXPECT_EQ(run.status, 2);
  EXPECT_TRUE(run.out.empty()) << run.out;
  EXPECT_EQ(lines(run.err), 1) << run.err;
  EXPECT_EQ(run.err.rfind("experiment: ", 0), 0u) << run.err;
}
