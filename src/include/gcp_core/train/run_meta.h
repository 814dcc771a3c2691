// meta.yaml of a run folder: what made the run (git describe, build type and flags, CPU, threads) and one session
// per process that trained it (its command line, start and end time, UTC); a resumed run adds a session.
#pragma once
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

namespace gcp::core {

class RunMeta {
 public:
  /// Writes DIR/meta.yaml now (the session's end still empty); `resumed`: keep the sessions already there.
  RunMeta(const std::filesystem::path& dir, const std::string& command, int threads, bool resumed);
  /// The session's end time; `stopped`, when given, says why it ended early (session's `stopped:`).
  void finish(const std::string& stopped = "");

 private:
  void write() const;
  std::filesystem::path file_;
  YAML::Node doc_;
};

/// "2026-12-15T12:00:00Z": now, UTC.
std::string utcNow();
/// The CPU model as /proc/cpuinfo names it ("" where it does not).
std::string cpuModel();

}  // namespace gcp::core
