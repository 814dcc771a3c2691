#pragma once
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace gcp::agent {

/// The tools' command line, parsed by CLI11: a flag takes one value (--steps 10 or --steps=10); a switch is a boolean
/// flag (--force alone is true; --force=false, --force false); unknown flags are errors naming the valid ones.
class Args {
 public:
  /// flags: name -> one-line help; switches: name -> one-line help; settable (non-empty): the help of a repeatable
  /// --set KEY=VALUE. Throws core::UsageError on unknown or valueless flags and on a switch given anything but
  /// true or false.
  Args(int argc, char** argv, const std::map<std::string, std::string>& flags, const std::string& usage,
       const std::map<std::string, std::string>& switches = {}, const std::string& settable = "");
  /// Given on the command line (a switch: with either value).
  bool has(const std::string& f) const { return values_.count(f) > 0; }
  /// A switch given as true (--force, --force=true).
  bool on(const std::string& s) const;
  /// The flags and switches given, by name.
  std::vector<std::string> given() const {
    std::vector<std::string> v;
    for (const auto& kv : values_) v.push_back(kv.first);
    return v;
  }
  std::string get(const std::string& f, const std::string& fallback = "") const;
  /// Integer value, or UsageError "--flag expects an integer".
  long getLong(const std::string& f, long fallback) const;
  bool help() const { return help_; }
  /// The values of --set KEY=VALUE, in order (with `settable`; --set may be given many times).
  const std::vector<std::string>& sets() const { return sets_; }
  /// Usage text with one line per flag.
  std::string usage() const;

 private:
  std::map<std::string, std::string> flags_, switches_, values_;
  std::string usage_, settable_;
  std::vector<std::string> sets_;
  bool help_ = false;
};

/// Run a tool body, mapping UsageError to a one-line "<tool>: error: ..." and exit code 2,
/// and other exceptions to exit code 1.
int runTool(const std::string& tool, const std::function<int()>& body);

}  // namespace gcp::agent
