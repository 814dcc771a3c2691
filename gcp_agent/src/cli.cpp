#include "cli.h"

#include <fstream>
#include <iostream>
#include <stdexcept>

#include "gcp_core/util/types.h"

namespace gcp::agent {

Args::Args(int argc, char** argv, const std::map<std::string, std::string>& flags, const std::string& usage,
           const std::map<std::string, std::string>& switches)
    : flags_(flags), switches_(switches), usage_(usage) {
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      help_ = true;
      continue;
    }
    if (a.rfind("--", 0) != 0) throw core::UsageError("unexpected argument '" + a + "' (flags start with --; see --help)");
    std::string name = a.substr(2), value;
    if (switches_.count(name)) {
      values_[name] = "1";
      continue;
    }
    const auto eq = name.find('=');
    if (eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      if (switches_.count(name)) throw core::UsageError("--" + name + " is a switch and takes no value");
    } else {
      if (i + 1 >= argc) throw core::UsageError("--" + name + " needs a value");
      value = argv[++i];
    }
    if (!flags_.count(name)) {
      std::string list;
      for (const auto& kv : flags_) list += " --" + kv.first;
      for (const auto& kv : switches_) list += " --" + kv.first;
      throw core::UsageError("unknown flag --" + name + "; valid flags:" + list);
    }
    values_[name] = value;
  }
}

std::string Args::get(const std::string& f, const std::string& fallback) const {
  const auto it = values_.find(f);
  return it == values_.end() ? fallback : it->second;
}

long Args::getLong(const std::string& f, long fallback) const {
  if (!has(f)) return fallback;
  const std::string v = get(f);
  std::size_t used = 0;
  long out = 0;
  try {
    out = std::stol(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != v.size() || v.empty()) throw core::UsageError("--" + f + " expects an integer, got '" + v + "'");
  return out;
}

std::string Args::usage() const {
  std::string s = usage_ + "\n";
  for (const auto* m : {&flags_, &switches_})
    for (const auto& kv : *m) s += "  --" + kv.first + std::string(kv.first.size() < 16 ? 16 - kv.first.size() : 1, ' ') + kv.second + "\n";
  return s;
}

int runTool(const std::string& tool, const std::function<int()>& body) {
  try {
    return body();
  } catch (const core::UsageError& e) {
    std::cerr << tool << ": error: " << e.what() << std::endl;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << tool << ": failed: " << e.what() << std::endl;
    return 1;
  }
}

}  // namespace gcp::agent
