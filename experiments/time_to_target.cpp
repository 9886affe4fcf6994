#include "experiments/time_to_target.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "reports/csv.h"
#include "reports/svg_chart.h"
#include "reports/text_format.h"

namespace uavcover {
namespace {

// CPU clocks tick far finer, but below a tenth of a millisecond a log axis only stretches noise.
constexpr double kShortestDrawnSeconds = 1e-4;

}  // namespace

double TimeToTargetCurve::share_at(double cpu_s) const {
  if (runs == 0) return 0.0;
  const auto reached = std::upper_bound(reached_cpu_s.begin(), reached_cpu_s.end(), cpu_s) - reached_cpu_s.begin();
  return static_cast<double>(reached) / static_cast<double>(runs);
}

bool has_time_to_target(const std::vector<BenchmarkRun>& runs) {
  return std::any_of(runs.begin(), runs.end(), [](const BenchmarkRun& run) { return run.bks.has_value(); });
}

TimeToTargetCurve time_to_target_curve(const std::vector<BenchmarkRun>& runs, const std::string& label,
                                       const std::string& source) {
  if (!has_time_to_target(runs)) {
    throw std::invalid_argument(source + ": no run has a best-known score (no chao/bks.csv on the data search path "
                                         "when the benchmark ran), so there is no time to target to draw");
  }
  TimeToTargetCurve curve;
  curve.label = label;
  for (const BenchmarkRun& run : runs) {
    if (!run.bks) continue;
    if (!run.cpu_s) {
      throw std::invalid_argument(source + ": run " + std::to_string(run.run) + " of " + run.instance +
                                  " has no CPU time (a runs.csv from before the cpu_s and bks_cpu_s columns): "
                                  "run the benchmark again");
    }
    ++curve.runs;
    curve.longest_run_cpu_s = std::max(curve.longest_run_cpu_s, *run.cpu_s);
    if (run.bks_cpu_s) curve.reached_cpu_s.push_back(*run.bks_cpu_s);
  }
  std::sort(curve.reached_cpu_s.begin(), curve.reached_cpu_s.end());
  return curve;
}

std::string time_to_target_csv(const std::vector<TimeToTargetCurve>& curves) {
  std::ostringstream out;
  CsvWriter writer(out, {"curve", "cpu_s", "runs_at_bks", "runs", "share_percent"});
  for (const TimeToTargetCurve& curve : curves) {
    for (std::size_t k = 0; k < curve.reached_cpu_s.size(); ++k) {
      writer.row({curve.label, format_fixed(curve.reached_cpu_s[k], 6), std::to_string(k + 1),
                  std::to_string(curve.runs),
                  format_fixed(100.0 * static_cast<double>(k + 1) / static_cast<double>(curve.runs), 4)});
    }
  }
  return out.str();
}

std::string time_to_target_chart(const std::vector<TimeToTargetCurve>& curves, const std::string& title) {
  // One x axis for every curve: each time at which some curve steps, twice (the share just before
  // and at it, so that the lines rise as steps), from the first step to the longest run.
  std::vector<double> steps;
  double end = kShortestDrawnSeconds;
  for (const TimeToTargetCurve& curve : curves) {
    for (const double t : curve.reached_cpu_s) steps.push_back(std::max(t, kShortestDrawnSeconds));
    end = std::max(end, curve.longest_run_cpu_s);
  }
  std::sort(steps.begin(), steps.end());
  steps.erase(std::unique(steps.begin(), steps.end()), steps.end());
  const double start = steps.empty() ? kShortestDrawnSeconds : std::max(steps.front() / 1.5, kShortestDrawnSeconds);
  end = std::max(end, start * 10.0);

  LineChart chart;
  chart.title = title;
  chart.x_label = "CPU seconds per run (log)";
  chart.y_label = "runs at the best-known score (%)";
  chart.log_x = true;
  chart.y_min = 0.0;
  chart.y_max = 100.0;
  chart.x.push_back(start);
  for (const double t : steps) {
    chart.x.push_back(t);
    chart.x.push_back(t);
  }
  chart.x.push_back(end);
  for (const TimeToTargetCurve& curve : curves) {
    LineSeries series;
    series.name = curve.label + ": " + std::to_string(curve.reached_cpu_s.size()) + "/" + std::to_string(curve.runs);
    // The share strictly before t (the curve's own times are clamped as the axis is).
    const auto share_before = [&curve](double t) {
      const auto below = std::count_if(curve.reached_cpu_s.begin(), curve.reached_cpu_s.end(),
                                       [t](double s) { return std::max(s, kShortestDrawnSeconds) < t; });
      return curve.runs == 0 ? 0.0 : static_cast<double>(below) / static_cast<double>(curve.runs);
    };
    const auto share_by = [&curve](double t) {
      const auto by = std::count_if(curve.reached_cpu_s.begin(), curve.reached_cpu_s.end(),
                                    [t](double s) { return std::max(s, kShortestDrawnSeconds) <= t; });
      return curve.runs == 0 ? 0.0 : static_cast<double>(by) / static_cast<double>(curve.runs);
    };
    series.y.push_back(100.0 * share_before(start));  // 0: no step lies below the axis' start
    for (const double t : steps) {
      series.y.push_back(100.0 * share_before(t));
      series.y.push_back(100.0 * share_by(t));
    }
    series.y.push_back(100.0 * share_by(end));
    chart.series.push_back(std::move(series));
  }
  return svg_line_chart(chart);
}

}  // namespace uavcover
