#include "gcp_core/train/run_meta.h"

#include <ctime>
#include <fstream>

#include "gcp_core/util/yaml_util.h"

#ifndef GCP_GIT_DESCRIBE  // a build that does not set them (src/fuzz)
#define GCP_GIT_DESCRIBE "unknown"
#define GCP_BUILD_TYPE "unknown"
#define GCP_CXX_FLAGS "unknown"
#endif

namespace gcp::core {

std::string utcNow() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos) return line.substr(line.find(':') + 2);
  return "";
}

RunMeta::RunMeta(const std::filesystem::path& dir, const std::string& command, int threads, bool resumed) : file_(dir / "meta.yaml") {
  if (resumed && std::filesystem::exists(file_)) {
    try {
      doc_ = loadYamlFile(file_.string());
    } catch (const std::exception&) {
      doc_ = YAML::Node();  // a damaged meta.yaml is written anew; it is a record, not an input
    }
  }
  if (!doc_.IsMap()) doc_ = YAML::Node(YAML::NodeType::Map);
  doc_["git"] = GCP_GIT_DESCRIBE;  // the source the tools were built from (scripts/setup configures each time)
  doc_["build"]["type"] = GCP_BUILD_TYPE;
  doc_["build"]["flags"] = GCP_CXX_FLAGS;
  doc_["cpu"] = cpuModel();
  doc_["threads"] = threads;
  YAML::Node session(YAML::NodeType::Map);
  session["command"] = command;
  session["start"] = utcNow();
  session["end"] = "";
  doc_["sessions"].push_back(session);
  write();
}

void RunMeta::finish() {
  doc_["sessions"][doc_["sessions"].size() - 1]["end"] = utcNow();
  write();
}

void RunMeta::write() const {
  const std::filesystem::path tmp = file_.string() + ".tmp";
  std::ofstream(tmp) << doc_ << "\n";
  std::filesystem::rename(tmp, file_);
}

}  // namespace gcp::core
