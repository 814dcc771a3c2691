#pragma once
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iosfwd>
#include <string>

#include "gcp_core/replay/episode_buffer.h"
#include "gcp_core/sac/sac.h"
#include "gcp_core/train/evaluator.h"

namespace gcp::core {

/// train.csv: every 1000 steps, the means of the training episodes finished and of the updates made since the
/// last row, HER's replanning shares, and the wall-clock rate.
class TrainCsv {
 public:
  explicit TrainCsv(const std::filesystem::path& path);
  void episode(double ret, bool success, int length, int switches);
  void update(const SacStats& st, const SampledGoals& sg, int batch);
  /// Write the row of `step` and start the next window.
  void row(long step, double steps_per_s);

 private:
  struct Window {
    double ret = 0, success = 0, switches = 0, len = 0;
    int episodes = 0;
    double critic = 0, actor = 0, alpha = 0, entropy = 0, q = 0;
    long sampled = 0, replanned = 0, behind = 0;  ///< HER: transitions, those whose bg' was replanned, of those behind
    int updates = 0;
  };
  std::ofstream f_;
  Window w_;
};

/// eval.csv and the checkpoints: each evaluation's line, the latest checkpoint (checkpoint.bin) and the one of the
/// highest stochastic success, the latest on ties (best.bin).
class EvalLog {
 public:
  explicit EvalLog(const std::filesystem::path& out);
  /// Log the evaluation at `step` (stochastic `s`, deterministic `d`) and checkpoint `sac`; returns s's success.
  double record(long step, const EvalSummary& s, const EvalSummary& d, const Sac& sac);

 private:
  std::ofstream f_;
  std::string ckpt_, best_;
  double best_success_ = -1;
};

/// transitions.csv, every stored step with floats to round-trip precision; does nothing unless opened.
class TransitionsCsv {
 public:
  /// `path` empty: write nothing.
  explicit TransitionsCsv(const std::filesystem::path& path);
  void write(long step, long episode, int t, const Vector& obs, const Vector& ag, const Vector& bg, const Vector& fg,
             const Vector& action, const StepResult& r, const Vector& next_ag);

 private:
  std::ofstream f_;
};

/// The progress line ("[prefix] step n/N (p%) | r steps/s | ETA | success"), every `period` seconds and at the end.
class ProgressLine {
 public:
  ProgressLine(std::ostream& log, std::string prefix, double period, long steps);
  void tick(long step, double success);
  /// Seconds since construction.
  double elapsed() const;

 private:
  std::ostream& log_;
  std::string prefix_;
  double period_;
  long steps_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace gcp::core
