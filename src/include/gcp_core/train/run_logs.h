#pragma once
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iosfwd>
#include <string>

#include "gcp_core/replay/episode_buffer.h"
#include "gcp_core/sac/sac.h"
#include "gcp_core/train/evaluator.h"
#include "gcp_core/util/state_file.h"

namespace gcp::core {

/// One append-only CSV of a run folder, which a resumed run continues where its resume state was taken.
class RunCsv {
 public:
  /// Create `path` (truncating it) with its header line.
  void create(const std::filesystem::path& path, const std::string& header);
  /// Cut `path` back to the size recorded by save() and append from there; throws StateFileError if the file is
  /// missing or shorter than that.
  void resume(const std::filesystem::path& path, StateReader& r);
  /// Flush and record the file's size.
  void save(StateWriter& w);
  std::ofstream& out() { return f_; }
  bool isOpen() const { return f_.is_open(); }

 private:
  std::filesystem::path path_;
  std::ofstream f_;
};

/// train.csv: every 1000 steps, the means of the training episodes finished and of the updates made since the
/// last row, HER's replanning shares, and the wall-clock rate.
class TrainCsv {
 public:
  /// `resume`: continue the file and the window a resume state recorded; nullptr: create it.
  TrainCsv(const std::filesystem::path& path, StateReader* resume);
  void episode(double ret, bool success, int length, int switches);
  void update(const SacStats& st, const SampledGoals& sg, int batch);
  /// A planner refusal met while acting or at an episode's start (HER's come with update()).
  void refusal() { ++w_.refusals; }
  /// Write the row of `step` and start the next window.
  void row(long step, double steps_per_s);
  /// The file's size and the open window.
  void save(StateWriter& w);

 private:
  struct Window {
    double ret = 0, success = 0, switches = 0, len = 0;
    int episodes = 0;
    double critic = 0, actor = 0, alpha = 0, entropy = 0, q = 0;
    long sampled = 0, replanned = 0, behind = 0;  ///< HER: transitions, those whose bg' was replanned, of those behind
    long refusals = 0;                            ///< planner refusals: HER samples dropped, episodes ended or redrawn
    int updates = 0;
  };
  RunCsv f_;
  Window w_;
};

/// eval.csv and the checkpoints: each evaluation's line, the latest checkpoint (checkpoint.bin) and the one of the
/// highest stochastic success, the latest on ties (best.bin).
class EvalLog {
 public:
  /// `env`, `agent`: the run's, written into its checkpoints. `resume`: continue as a resume state recorded.
  /// `keep`: also write each evaluation's checkpoint to checkpoints/STEP.bin.
  EvalLog(const std::filesystem::path& out, std::string env, std::string agent, StateReader* resume, bool keep = false);
  /// Log the evaluation at `step` (stochastic `s`, deterministic `d`) and checkpoint `sac`; returns s's success.
  /// value.csv gets d's episodes: the critic's V(s_0) beside the discounted return the episode gave (the value
  /// check of the paper's Figure 4(b) and 12).
  double record(long step, const EvalSummary& s, const EvalSummary& d, const Sac& sac);
  /// The files' sizes and the best success so far.
  void save(StateWriter& w);

 private:
  RunCsv f_, values_;
  std::string ckpt_, best_, env_, agent_;
  std::filesystem::path kept_;  ///< the folder of every evaluation's checkpoint; empty: none kept
  double best_success_ = -1;
};

/// transitions.csv, every stored step with floats to round-trip precision; does nothing unless opened.
class TransitionsCsv {
 public:
  /// `path` empty: write nothing. `resume`: continue the file if the resume state says the run wrote it.
  TransitionsCsv(const std::filesystem::path& path, StateReader* resume);
  void write(long step, long episode, int t, const Vector& obs, const Vector& ag, const Vector& bg, const Vector& fg,
             const Vector& action, const StepResult& r, const Vector& next_ag);
  void save(StateWriter& w);

 private:
  RunCsv f_;
};

/// The progress line ("[prefix] step n/N (p%) | r steps/s | ETA | success"), every `period` seconds and at the end.
class ProgressLine {
 public:
  /// `first`: the step the run starts (or resumes) at, so that rates count only this process's steps.
  /// `unit`: what is counted ("step", or "episode" for gcp_eval's long case files).
  ProgressLine(std::ostream& log, std::string prefix, double period, long steps, long first = 0, std::string unit = "step");
  void tick(long step, double success);
  /// Seconds since construction.
  double elapsed() const;
  /// Steps per second of wall clock since construction, at `step`.
  double rate(long step) const { return (step - first_) / elapsed(); }

 private:
  std::ostream& log_;
  std::string prefix_, unit_;
  double period_;
  long steps_, first_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace gcp::core
