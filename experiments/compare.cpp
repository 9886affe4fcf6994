#include "experiments/compare.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "experiments/job_pool.h"
#include "experiments/run.h"
#include "instances/input_error.h"
#include "reports/csv.h"
#include "reports/svg_chart.h"
#include "reports/table.h"
#include "reports/text_format.h"

namespace uavcover {

namespace {

// Bounds are on the score, which is integral in every benchmark: round down, with slack for the
// LP's float noise.
double integral_bound(double bound) { return std::floor(bound + 1e-6); }

}  // namespace

CompareReport run_compare(const CompareOptions& options, const CompareProgress& progress) {
  if (options.samples < 1) throw std::invalid_argument("--samples must be at least 1");
  if (options.solvers.empty()) throw std::invalid_argument("--solvers names no solver");
  check_solvers(options.solvers, options.solver_options);
  if (!options.load.subsample) throw std::invalid_argument("compare needs --subsample K");

  std::vector<Seed> seeds;  // of this shard
  for (int s = 1; s <= options.samples; ++s) {
    if (options.shard.holds(static_cast<std::size_t>(s - 1))) seeds.push_back(static_cast<Seed>(s));
  }
  CompareReport report;
  report.samples.resize(seeds.size());
  const std::size_t solver_count = options.solvers.size();
  for (auto& sample : report.samples) sample.cells.resize(solver_count);

  // Load every sample first, so a bad option fails before any solver runs.
  std::vector<Instance> instances;
  for (Seed seed : seeds) {
    LoadOptions load = options.load;
    load.subsample_seed = seed;
    instances.push_back(load_instance(options.instance, load));
  }

  run_jobs(
      instances.size() * solver_count, options.threads,
      [&](std::size_t job) {
        const std::size_t s = job / solver_count;
        const std::size_t k = job % solver_count;
        RunSpec spec;
        spec.solver = options.solvers[k];
        spec.seed = options.seed;
        spec.time_limit_s = options.time_limit_s;
        spec.stop_flag = options.stop_flag;
        const ValidatedRun run = run_validated(instances[s], options.solver_options, spec);
        CompareCell& cell = report.samples[s].cells[k];
        cell.solver = spec.solver;
        cell.score = run.report.score;
        cell.covered = run.report.covered;
        cell.distance = run.report.total_distance;
        cell.time_s = run.wall_s;
        cell.bound = run.result.stats.bound;
        cell.optimal = run.result.stats.optimal;
        cell.cut_short = run.stop_requested;
      },
      [&](std::size_t done, std::size_t total, std::size_t) {
        if (progress) progress(done, total);
      });

  for (std::size_t s = 0; s < instances.size(); ++s) {
    CompareSample& sample = report.samples[s];
    const Instance& instance = instances[s];
    sample.subsample_seed = seeds[s];
    sample.instance = instance.name();
    sample.targets = instance.num_targets();
    for (NodeIndex node : instance.reachable_targets()) sample.reachable_score += instance.score(node);
    sample.bound = static_cast<double>(sample.reachable_score);
    for (const CompareCell& cell : sample.cells) {
      report.cut_short_runs += cell.cut_short ? 1 : 0;
      if (cell.bound) sample.bound = std::min(*sample.bound, integral_bound(*cell.bound));
      if (cell.optimal) sample.optimum = cell.score;
    }
  }
  summarise_compare(report);
  return report;
}

void summarise_compare(CompareReport& report) {
  report.violations.clear();
  report.summaries.clear();
  for (const CompareSample& sample : report.samples) {
    for (const CompareCell& cell : sample.cells) {
      const bool above_bound = sample.bound && static_cast<double>(cell.score) > *sample.bound + 1e-9;
      if (above_bound || (sample.optimum && cell.score > *sample.optimum)) {
        const double limit = sample.bound ? *sample.bound : static_cast<double>(*sample.optimum);
        report.violations.push_back("sample " + std::to_string(sample.subsample_seed) + " (" + sample.instance +
                                    "): " + cell.solver + " scores " + std::to_string(cell.score) +
                                    " above the bound " + format_shortest(limit));
      }
    }
  }
  const std::size_t solver_count = report.samples.empty() ? 0 : report.samples.front().cells.size();
  for (std::size_t k = 0; k < solver_count; ++k) {
    SolverSummary summary;
    summary.solver = report.samples.front().cells[k].solver;
    double gap_sum = 0.0, time_sum = 0.0;
    for (const CompareSample& sample : report.samples) {
      const CompareCell& cell = sample.cells[k];
      ++summary.samples;
      time_sum += cell.time_s;
      if (sample.bound && static_cast<double>(cell.score) > *sample.bound + 1e-9) ++summary.violations;
      if (!sample.optimum) continue;
      ++summary.with_optimum;
      const double gap = static_cast<double>(*sample.optimum - cell.score);
      if (gap <= 0) ++summary.reached_optimum;
      gap_sum += gap;
      summary.worst_gap = std::max(summary.worst_gap, gap);
    }
    if (summary.with_optimum > 0) summary.mean_gap = gap_sum / summary.with_optimum;
    summary.mean_time_s = time_sum / std::max(1, summary.samples);
    report.summaries.push_back(summary);
  }
}

std::vector<CompareSample> read_compare_csv(const std::filesystem::path& path) {
  const CsvTable table = read_csv_file(path);
  std::vector<CompareSample> samples;
  auto optional_number = [&](std::size_t row, std::string_view column) -> std::optional<double> {
    if (table.at(row, column).empty()) return std::nullopt;
    return table.number_at(row, column);
  };
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const Seed seed = static_cast<Seed>(table.integer_at(r, "sample"));
    if (samples.empty() || samples.back().subsample_seed != seed) {
      CompareSample sample;
      sample.subsample_seed = seed;
      sample.instance = table.at(r, "instance");
      sample.targets = static_cast<int>(table.integer_at(r, "targets"));
      sample.bound = optional_number(r, "sample_bound");
      if (!table.at(r, "optimum").empty()) sample.optimum = table.integer_at(r, "optimum");
      samples.push_back(std::move(sample));
    }
    CompareCell cell;
    cell.solver = table.at(r, "solver");
    cell.score = table.integer_at(r, "score");
    cell.covered = static_cast<int>(table.integer_at(r, "covered"));
    cell.distance = table.number_at(r, "distance");
    cell.time_s = table.number_at(r, "time_s");
    cell.bound = optional_number(r, "solver_bound");
    const std::string& optimal = table.at(r, "optimal");
    if (optimal != "yes" && optimal != "no") {
      throw InputError(table.file, table.lines[r], "optimal must be yes or no: '" + optimal + "'");
    }
    cell.optimal = optimal == "yes";
    samples.back().cells.push_back(std::move(cell));
  }
  return samples;
}

CompareReport merge_compare_samples(std::vector<std::vector<CompareSample>> shards, int samples) {
  CompareReport report;
  for (auto& shard : shards) {
    for (auto& sample : shard) report.samples.push_back(std::move(sample));
  }
  std::sort(report.samples.begin(), report.samples.end(),
            [](const CompareSample& a, const CompareSample& b) { return a.subsample_seed < b.subsample_seed; });
  std::vector<std::string> problems;
  auto solvers_of = [](const CompareSample& sample) {
    std::vector<std::string> names;
    for (const CompareCell& cell : sample.cells) names.push_back(cell.solver);
    return names;
  };
  std::size_t k = 0;
  for (int seed = 1; seed <= samples; ++seed) {
    if (k < report.samples.size() && report.samples[k].subsample_seed == static_cast<Seed>(seed)) {
      ++k;
      if (k < report.samples.size() && report.samples[k].subsample_seed == static_cast<Seed>(seed)) {
        problems.push_back("sample " + std::to_string(seed) + " is held by more than one shard");
        while (k < report.samples.size() && report.samples[k].subsample_seed == static_cast<Seed>(seed)) ++k;
      }
    } else {
      problems.push_back("sample " + std::to_string(seed) + " is missing: no shard holds it");
    }
  }
  for (const CompareSample& sample : report.samples) {
    if (sample.subsample_seed < 1 || sample.subsample_seed > static_cast<Seed>(samples)) {
      problems.push_back("sample " + std::to_string(sample.subsample_seed) + " is outside 1.." +
                         std::to_string(samples));
    } else if (solvers_of(sample) != solvers_of(report.samples.front())) {
      problems.push_back("sample " + std::to_string(sample.subsample_seed) + " ran other solvers than sample " +
                         std::to_string(report.samples.front().subsample_seed));
    }
  }
  if (!problems.empty()) {
    std::string text = "refusing to merge: ";
    for (std::size_t p = 0; p < problems.size(); ++p) text += (p == 0 ? "" : "; ") + problems[p];
    throw std::invalid_argument(text);
  }
  summarise_compare(report);
  return report;
}

std::string compare_markdown(const CompareReport& report) {
  std::vector<std::string> header = {"sample", "instance", "targets"};
  for (const SolverSummary& s : report.summaries) {
    header.push_back(s.solver);
    header.push_back(s.solver + " s");
  }
  header.push_back("bound");
  header.push_back("optimum");
  MarkdownTable samples(header, std::vector<Align>(header.size(), Align::right));
  for (const CompareSample& sample : report.samples) {
    std::vector<std::string> row = {std::to_string(sample.subsample_seed), sample.instance,
                                    std::to_string(sample.targets)};
    for (const CompareCell& cell : sample.cells) {
      row.push_back(std::to_string(cell.score) + (cell.optimal ? "*" : "") + (cell.cut_short ? " [cut short]" : ""));
      row.push_back(format_fixed(cell.time_s, 3));
    }
    row.push_back(sample.bound ? format_shortest(*sample.bound) : "");
    row.push_back(sample.optimum ? std::to_string(*sample.optimum) : "unknown");
    samples.add_row(row);
  }
  MarkdownTable summary({"solver", "reached optimum", "mean gap", "worst gap", "mean time s", "above bound"},
                        {Align::left, Align::right, Align::right, Align::right, Align::right, Align::right});
  for (std::size_t k = 0; k < report.summaries.size(); ++k) {
    const SolverSummary& s = report.summaries[k];
    const bool cut_short = std::any_of(report.samples.begin(), report.samples.end(),
                                       [k](const CompareSample& sample) { return sample.cells[k].cut_short; });
    summary.add_row({s.solver + (cut_short ? " [cut short]" : ""),
                     std::to_string(s.reached_optimum) + "/" + std::to_string(s.with_optimum),
                     format_fixed(s.mean_gap, 3), format_fixed(s.worst_gap, 0), format_fixed(s.mean_time_s, 3),
                     std::to_string(s.violations)});
  }
  std::string text = report.cut_short_runs == 0 ? std::string() : std::string(kCutShortBanner) + "\n\n";
  text += samples.to_markdown() + "\n(* proven optimal; gaps in score = targets for unit scores)\n\n" +
          summary.to_markdown();
  for (const std::string& violation : report.violations) text += "VIOLATION " + violation + "\n";
  return text;
}

std::string compare_csv(const CompareReport& report) {
  std::ostringstream out;
  CsvWriter csv(out, {"sample", "instance", "targets", "solver", "score", "covered", "distance", "time_s",
                      "solver_bound", "optimal", "sample_bound", "optimum", "gap", "cut_short"});
  for (const CompareSample& sample : report.samples) {
    for (const CompareCell& cell : sample.cells) {
      csv.row({std::to_string(sample.subsample_seed), sample.instance, std::to_string(sample.targets), cell.solver,
               std::to_string(cell.score), std::to_string(cell.covered), format_shortest(cell.distance),
               format_fixed(cell.time_s, 4), cell.bound ? format_shortest(*cell.bound) : "",
               cell.optimal ? "yes" : "no", sample.bound ? format_shortest(*sample.bound) : "",
               sample.optimum ? std::to_string(*sample.optimum) : "",
               sample.optimum ? std::to_string(*sample.optimum - cell.score) : "", cell.cut_short ? "yes" : "no"});
    }
  }
  return out.str();
}

std::string compare_gap_chart(const CompareReport& report) {
  BarChart chart;
  chart.title = std::string("Gap to the optimum per sample") +
                (report.cut_short_runs == 0 ? "" : " - INTERRUPTED, partial");
  chart.x_label = "subsample seed";
  chart.y_label = "optimum - score";
  for (const CompareSample& sample : report.samples) chart.categories.push_back(std::to_string(sample.subsample_seed));
  for (std::size_t k = 0; k < report.summaries.size(); ++k) {
    chart.series.push_back(report.summaries[k].solver);
    std::vector<double> gaps;
    for (const CompareSample& sample : report.samples) {
      gaps.push_back(sample.optimum ? static_cast<double>(*sample.optimum - sample.cells[k].score)
                                    : std::nan(""));
    }
    chart.values.push_back(gaps);
  }
  return svg_bar_chart(chart);
}

}  // namespace uavcover
