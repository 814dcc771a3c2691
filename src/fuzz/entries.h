// The three inputs gcp reads from files, as fuzz entry points (issue 12, item 5): each takes arbitrary bytes and
// must either accept them or throw gcp::core::UsageError; any other exception, a crash, a leak or undefined
// behaviour is a bug. Used by the libFuzzer targets (src/fuzz/fuzz_*.cpp, built with clang by scripts/fuzz) and by
// the regression test that replays every input kept under src/fuzz/regressions/ (gcp_core_tests, FuzzRegressions).
#pragma once
#include <cstddef>
#include <cstdint>

namespace gcp::fuzz {

/// An environment YAML: the first byte picks the environment (dubins_hallway, snake_maze5, gc_cartpole) and
/// whether the rest is merged into its shipped YAML as env_config overrides or read as the whole environment YAML;
/// then the environment and its graph planner are built.
void envYaml(const std::uint8_t* data, std::size_t size);
/// A case file (CSV with columns start and goal) read against dubins_hallway.
void caseFile(const std::uint8_t* data, std::size_t size);
/// A policy checkpoint loaded into a small Dubins GCP-2 learner: the first byte picks raw bytes as the file, or the
/// bytes as the payload of a well-formed header with a correct checksum (which reaches the payload's parser).
void checkpoint(const std::uint8_t* data, std::size_t size);

}  // namespace gcp::fuzz
