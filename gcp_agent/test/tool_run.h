#pragma once
// Running a tool as a user does, for the tool tests: its exit code and everything it printed.
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace gcp::test {

struct Result {
  int code;         ///< exit status; -1 when killed by a signal
  std::string out;  ///< stdout and stderr together
};

inline Result run(const std::string& cmd) {
  Result r{0, ""};
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  char buf[512];
  while (std::fgets(buf, sizeof buf, p) != nullptr) r.out += buf;
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace gcp::test
