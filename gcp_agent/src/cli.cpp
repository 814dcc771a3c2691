#include "cli.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>
#include <stdexcept>

#include "gcp_core/util/types.h"

namespace gcp::agent {
namespace {
/// The flag an error of CLI11 is about ("--steps: 1 required TEXT missing" -> "steps").
std::string flagOf(const std::string& what) {
  if (what.rfind("--", 0) != 0) return "";
  const auto end = what.find_first_of(": =");
  return what.substr(2, end == std::string::npos ? std::string::npos : end - 2);
}
}  // namespace

Args::Args(int argc, char** argv, const std::map<std::string, std::string>& flags, const std::string& usage,
           const std::map<std::string, std::string>& switches, const std::string& settable)
    : flags_(flags), switches_(switches), usage_(usage), settable_(settable) {
  // "--switch false" as "--switch=false": the tools take no positional arguments, so a word after a boolean flag is
  // its value (checked below: true or false)
  std::vector<std::string> tokens;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool boolean = a.rfind("--", 0) == 0 && switches_.count(a.substr(2)) > 0;
    if (boolean && i + 1 < argc && std::string(argv[i + 1]).rfind("--", 0) != 0)
      tokens.push_back(a + "=" + argv[++i]);
    else
      tokens.push_back(a);
  }
  CLI::App app(usage_);
  app.set_help_flag();    // -h/--help prints our usage with the tool's own extras
  app.allow_extras(true);  // unknown flags are refused below, listing the valid ones
  app.add_flag("-h,--help", help_, "this text");
  std::map<std::string, std::string> text;
  std::map<std::string, CLI::Option*> options;
  for (const auto& [name, doc] : flags_) options[name] = app.add_option("--" + name, text[name], doc);
  for (const auto& [name, doc] : switches_) options[name] = app.add_flag("--" + name, text[name], doc);
  if (!settable_.empty()) app.add_option("--set", sets_, settable_)->allow_extra_args(false);
  std::reverse(tokens.begin(), tokens.end());  // CLI11 takes a vector last argument first
  try {
    app.parse(tokens);
  } catch (const CLI::ArgumentMismatch& e) {
    throw core::UsageError("--" + flagOf(e.what()) + " needs a value");
  } catch (const CLI::ParseError& e) {
    throw core::UsageError(std::string(e.what()) + " (see --help)");
  }
  const std::vector<std::string> extra = app.remaining();
  if (!extra.empty()) {
    const std::string& a = extra.front();
    if (a.rfind("--", 0) != 0) throw core::UsageError("unexpected argument '" + a + "' (flags start with --; see --help)");
    const std::string name = a.substr(2, a.find('=') == std::string::npos ? std::string::npos : a.find('=') - 2);
    std::string list;
    for (const auto& kv : flags_) list += " --" + kv.first;
    for (const auto& kv : switches_) list += " --" + kv.first;
    if (!settable_.empty()) list += " --set";
    throw core::UsageError("unknown flag --" + name + "; valid flags:" + list);
  }
  for (const auto& [name, option] : options) {
    if (option->count() == 0) continue;
    const std::string& v = text[name];
    if (switches_.count(name) && v != "true" && v != "false")
      throw core::UsageError("--" + name + " expects true or false (--" + name + " alone: true), got '" + v + "'");
    values_[name] = v;
  }
}

bool Args::on(const std::string& s) const { return get(s, "false") == "true"; }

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
  for (const auto& kv : flags_) s += "  --" + kv.first + std::string(kv.first.size() < 16 ? 16 - kv.first.size() : 1, ' ') + kv.second + "\n";
  for (const auto& kv : switches_)  // boolean flags: --name alone is true
    s += "  --" + kv.first + "[=false]" + std::string(kv.first.size() < 8 ? 8 - kv.first.size() : 1, ' ') + kv.second + "\n";
  if (!settable_.empty()) s += "  --set KEY=VALUE  " + settable_ + "\n";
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
