#pragma once
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace gcp::agent {

/// Minimal --flag value parser: every flag takes one value; unknown flags are errors naming the valid ones.
class Args {
 public:
  /// flags: name -> one-line help; parse throws core::UsageError on unknown or valueless flags.
  Args(int argc, char** argv, const std::map<std::string, std::string>& flags, const std::string& usage);
  bool has(const std::string& f) const { return values_.count(f) > 0; }
  std::string get(const std::string& f, const std::string& fallback = "") const;
  /// Integer value, or UsageError "--flag expects an integer".
  long getLong(const std::string& f, long fallback) const;
  bool help() const { return help_; }
  /// Usage text with one line per flag.
  std::string usage() const;

 private:
  std::map<std::string, std::string> flags_, values_;
  std::string usage_;
  bool help_ = false;
};

/// Run a tool body, mapping UsageError to a one-line "<tool>: error: ..." and exit code 2,
/// and other exceptions to exit code 1.
int runTool(const std::string& tool, const std::function<int()>& body);

}  // namespace gcp::agent
