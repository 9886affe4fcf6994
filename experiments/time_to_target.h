#pragma once
// Time-to-target curves of Chao benchmark runs (issue 16): the share of runs whose best score had
// reached the best-known score (BKS) by a given CPU time, one curve per solver or folder, drawn on
// a logarithmic time axis. Built from runs.csv's cpu_s and bks_cpu_s columns.
#include <string>
#include <vector>

#include "experiments/chao_benchmark.h"

namespace uavcover {

struct TimeToTargetCurve {
  std::string label;                // the legend: the solver, with its folder when two share a solver
  int runs = 0;                     // runs of instances with a BKS: the share's denominator
  std::vector<double> reached_cpu_s;  // per run that reached the BKS, the CPU seconds it took; sorted
  double longest_run_cpu_s = 0.0;   // the longest run's CPU seconds (where the curve is drawn to)

  // Share (0..1) of the runs at BKS by `cpu_s` seconds.
  double share_at(double cpu_s) const;
};

// The curve of one benchmark's runs. Throws std::invalid_argument naming `source` when no run has a
// BKS (no chao/bks.csv was found when the benchmark ran: nothing to reach) or when the runs carry
// no CPU times (a runs.csv written before the cpu_s and bks_cpu_s columns).
TimeToTargetCurve time_to_target_curve(const std::vector<BenchmarkRun>& runs, const std::string& label,
                                       const std::string& source);
// True when some run has a BKS, i.e. a curve can be drawn.
bool has_time_to_target(const std::vector<BenchmarkRun>& runs);

// ttt.csv: per curve one row per run that reached the BKS, in time order, with the share reached
// then (curve, cpu_s, runs_at_bks, runs, share_percent).
std::string time_to_target_csv(const std::vector<TimeToTargetCurve>& curves);
// ttt.svg: share of runs at BKS (%) against CPU seconds (log axis), one step curve per entry.
std::string time_to_target_chart(const std::vector<TimeToTargetCurve>& curves, const std::string& title);

}  // namespace uavcover
