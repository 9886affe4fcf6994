#include "experiments/readings.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "experiments/job_pool.h"
#include "experiments/output_batch.h"
#include "experiments/paper_tables.h"
#include "experiments/readings_shard.h"
#include "experiments/run.h"
#include "instances/loader.h"
#include "instances/input_error.h"
#include "reports/atomic_file.h"
#include "reports/csv.h"
#include "reports/svg_chart.h"
#include "reports/table.h"
#include "reports/text_format.h"

namespace uavcover {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double parse_alpha(const std::string& value) {
  std::size_t used = 0;
  double alpha = kNaN;
  try {
    alpha = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != value.size() || !(alpha >= 0.0 && std::isfinite(alpha))) {
    throw std::invalid_argument("reading alpha must be a finite number >= 0, got '" + value + "'");
  }
  return alpha;
}

}  // namespace

std::string PaperReading::name() const {
  if (settings.empty()) return "default";
  std::string text;
  for (const ReadingSetting& setting : settings) text += (text.empty() ? "" : "+") + setting.flag + "=" + setting.value;
  return text;
}

std::string PaperReading::command_line() const {
  std::string text;
  for (const ReadingSetting& setting : settings) text += (text.empty() ? "--" : " --") + setting.flag + " " + setting.value;
  return text.empty() ? "(defaults)" : text;
}

std::vector<std::string> reading_flags() {
  return {"pheromone-update", "tau-min-schedule", "tau-max-rule", "trails", "deposit",
          "heuristic",        "alpha",            "distances",    "nn-rule"};
}

void apply_reading(const PaperReading& reading, SolverOptions& options, DistanceConvention& distances) {
  for (const ReadingSetting& setting : reading.settings) {
    const std::string& flag = setting.flag;
    const std::string& value = setting.value;
    if (flag == "pheromone-update") {
      options.mmas.pheromone_update = parse_mmas_pheromone_update(value);
    } else if (flag == "tau-min-schedule") {
      options.mmas.tau_min_schedule = parse_mmas_tau_min_schedule(value);
    } else if (flag == "tau-max-rule") {
      options.mmas.tau_max_rule = parse_mmas_tau_max_rule(value);
    } else if (flag == "trails") {
      options.mmas.trails = parse_mmas_trails(value);
    } else if (flag == "deposit") {
      options.mmas.deposit = parse_mmas_deposit(value);
    } else if (flag == "heuristic") {
      options.mmas.heuristic = parse_mmas_heuristic(value);
    } else if (flag == "alpha") {
      options.mmas.alpha = parse_alpha(value);
    } else if (flag == "distances") {
      distances = parse_distance_convention(value);
    } else if (flag == "nn-rule") {
      options.nn.rule = parse_nn_rule(value);
    } else {
      std::string flags;
      for (const auto& known : reading_flags()) flags += (flags.empty() ? "" : ", ") + known;
      throw std::invalid_argument("a reading cannot set '" + flag + "'; it sets " + flags);
    }
  }
  options.mmas.validate();  // combinations that contradict each other
}

std::vector<std::string> paper_reading_preset_names() { return {"default", "closest"}; }

PaperReading paper_reading_preset(const std::string& name) {
  if (name == "default") return {};
  // The reading with the smallest mean absolute error against Tables 3 and 4 in the sweep of
  // docs/reproduction.md ("Which reading comes closest").
  if (name == "closest") {
    return {{{"pheromone-update", "every-ant"}, {"tau-min-schedule", "updates"}, {"distances", "floor"}}};
  }
  throw std::invalid_argument("--paper-reading must be one of default, closest; got '" + name + "'");
}

PaperReading parse_reading(const std::string& text) {
  const auto presets = paper_reading_preset_names();
  if (std::find(presets.begin(), presets.end(), text) != presets.end()) return paper_reading_preset(text);
  PaperReading reading;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t plus = std::min(text.find('+', start), text.size());
    const std::string part = text.substr(start, plus - start);
    const std::size_t equals = part.find('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 == part.size()) {
      throw std::invalid_argument("a reading is 'default', 'closest' or flag=value settings joined by '+', got '" +
                                  text + "'");
    }
    reading.settings.push_back({part.substr(0, equals), part.substr(equals + 1)});
    start = plus + 1;
  }
  // Checked now, so a typo is reported before any run.
  SolverOptions options;
  DistanceConvention distances = DistanceConvention::real;
  apply_reading(reading, options, distances);
  return reading;
}

std::vector<PaperReading> reading_set(const std::string& spec) {
  if (spec == "ofat") {
    // tau-min-schedule=updates alone is left out: with one update per iteration the update count
    // is the iteration number, the same as tau-min-schedule=current.
    return {{},
            {{{"pheromone-update", "every-ant"}}},
            {{{"tau-min-schedule", "current"}}},
            {{{"pheromone-update", "every-ant"}, {"tau-min-schedule", "updates"}}},
            {{{"tau-max-rule", "best"}}},
            {{{"trails", "directed"}}},
            {{{"deposit", "own-route"}}},
            {{{"deposit", "own-route"}, {"tau-min-schedule", "updates"}}},
            {{{"deposit", "all-ants"}}},
            {{{"alpha", "0"}}},
            {{{"distances", "nint"}}},
            {{{"distances", "floor"}}},
            {{{"distances", "ceil"}}},
            {{{"nn-rule", "nearest-then-home"}}}};
  }
  if (spec == "combinations") {
    std::vector<PaperReading> readings;
    for (const bool every_ant : {false, true}) {
      for (const bool updates : {false, true}) {
        for (const bool own_route : {false, true}) {
          for (const char* distances : {"real", "floor"}) {
            PaperReading reading;
            if (every_ant) reading.settings.push_back({"pheromone-update", "every-ant"});
            if (updates) reading.settings.push_back({"tau-min-schedule", "updates"});
            if (own_route) reading.settings.push_back({"deposit", "own-route"});
            if (std::string(distances) != "real") reading.settings.push_back({"distances", distances});
            readings.push_back(reading);
          }
        }
      }
    }
    return readings;
  }
  std::vector<PaperReading> readings;
  std::size_t start = 0;
  while (start <= spec.size()) {
    const std::size_t comma = std::min(spec.find(',', start), spec.size());
    if (comma > start) readings.push_back(parse_reading(spec.substr(start, comma - start)));
    start = comma + 1;
  }
  if (readings.empty()) throw std::invalid_argument("--readings must be ofat, combinations or a list of readings");
  return readings;
}

namespace {

// A row the sweep runs: every row of Tables 3 and 4, and the rows of Table 5 with a figure.
struct SweepRow {
  int table;
  int uavs;
  double range_factor;
  std::string range_spec;
  double paper_nn;
  double paper_mmas;
};

std::vector<SweepRow> sweep_rows() {
  std::vector<SweepRow> rows;
  for (const PaperTable& table : paper_tables()) {
    for (const PaperRow& row : table.rows) {
      if (table.number == 5 && std::isnan(row.mmas_percent) && std::isnan(row.nn_percent)) continue;
      rows.push_back({table.number, row.uavs, table.range_factor, table.range_spec, row.nn_percent, row.mmas_percent});
    }
  }
  return rows;
}

// What one reading runs: the solver options and distances it sets, and the keys under which runs
// are shared with other readings that set the same.
struct ReadingConfig {
  SolverOptions options;
  DistanceConvention distances = DistanceConvention::real;
  std::string nn_key, mmas_key;
};

struct SweepJob {
  std::string key;   // nn_key or mmas_key
  std::string solver;
  std::size_t config;  // index of a reading with this key
  std::size_t row;
  Seed seed;
};

struct SweepRun {
  int covered = 0;
  int targets = 0;
  double distance = 0.0;
  double time_s = 0.0;
  bool interrupted = false;
};

double percent_of(const SweepRun& run) { return 100.0 * run.covered / std::max(1, run.targets); }

std::string cell(double value, int decimals) { return std::isnan(value) ? "n/a" : format_fixed(value, decimals); }

struct ReadingSummary {
  std::size_t reading;
  std::vector<double> nn, mmas;  // per sweep row
  double mae3 = kNaN, mae4 = kNaN, mae34 = kNaN, nn_mae34 = kNaN;
  double text_mmas = kNaN, text_nn = kNaN;  // FR = 2CD, 4 UAVs
  double mean_time = kNaN;
};

// One traced MMAS run: tau_min, tau_max and the trails' spread per iteration, as shares of the
// final tau_max (so that settings with different costs share an axis).
std::string pheromone_band_svg(const std::vector<TraceRow>& trace, const std::string& title) {
  LineChart chart;
  chart.title = title;
  chart.x_label = "iteration";
  chart.y_label = "trail / tau_max";
  chart.y_min = 0.0;
  chart.y_max = 1.05;
  const double scale = trace.empty() ? 1.0 : trace.back().tau_max;
  LineSeries tau_max{"tau_max", {}, {}, {}, Marker::none, false};
  LineSeries tau_min{"tau_min", {}, {}, {}, Marker::none, true};
  LineSeries median{"median trail (band: min-max)", {}, {}, {}, Marker::none, false};
  LineSeries p90{"90th percentile trail", {}, {}, {}, Marker::none, true};
  for (const TraceRow& row : trace) {
    chart.x.push_back(static_cast<double>(row.iteration));
    tau_max.y.push_back(row.tau_max / scale);
    tau_min.y.push_back(row.tau_min / scale);
    median.y.push_back(row.trail_median / scale);
    median.band_low.push_back(row.trail_min / scale);
    median.band_high.push_back(row.trail_max / scale);
    p90.y.push_back(row.trail_p90 / scale);
  }
  chart.series = {tau_max, tau_min, median, p90};
  return svg_line_chart(chart);
}

// What a sweep runs: its rows, one configuration per reading, the instance under each distance
// convention, and every distinct (key, row, seed) once, in the order runs.csv lists them.
struct SweepPlan {
  std::vector<SweepRow> rows;
  std::vector<ReadingConfig> configs;
  std::map<DistanceConvention, Instance> bases;
  std::vector<SweepJob> jobs;
};

Instance load_base(const ReadingsOptions& options, DistanceConvention distances) {
  LoadOptions load;
  load.data_dir = options.data_dir;
  load.uavs = 1;
  load.range = "CD";
  load.distances = distances;
  return load_instance(options.instance, load);
}

SweepPlan plan_sweep(const ReadingsOptions& options) {
  if (options.runs < 1) throw std::invalid_argument("--runs must be at least 1");
  if (options.threads < 1) throw std::invalid_argument("--threads must be at least 1");
  if (options.readings.empty()) throw std::invalid_argument("no readings to sweep");
  SweepPlan plan;
  plan.rows = sweep_rows();
  for (const PaperReading& reading : options.readings) {
    ReadingConfig config;
    config.options = options.solver_options;
    apply_reading(reading, config.options, config.distances);
    const std::string distances = to_string(config.distances);
    config.nn_key = distances + "|" + config.options.nn.to_json().dump();
    config.mmas_key = distances + "|" + config.options.mmas.to_json().dump();
    if (!plan.bases.contains(config.distances)) plan.bases.emplace(config.distances, load_base(options, config.distances));
    plan.configs.push_back(config);
  }
  // Every distinct (key, row, seed) runs once.
  std::map<std::string, bool> planned;
  for (std::size_t c = 0; c < plan.configs.size(); ++c) {
    for (const auto& [solver, key, seeds] : {std::tuple{std::string("nn"), plan.configs[c].nn_key, 1},
                                             std::tuple{std::string("mmas"), plan.configs[c].mmas_key, options.runs}}) {
      if (planned[solver + key] || (options.nn_only && solver == "mmas")) continue;
      planned[solver + key] = true;
      for (std::size_t r = 0; r < plan.rows.size(); ++r) {
        for (int seed = 1; seed <= seeds; ++seed) plan.jobs.push_back({key, solver, c, r, static_cast<Seed>(seed)});
      }
    }
  }
  return plan;
}

std::vector<SweepRun> run_sweep(const ReadingsOptions& options, const SweepPlan& plan,
                                const ReadingsProgress& progress) {
  std::vector<SweepRun> results(plan.jobs.size());
  run_jobs(
      plan.jobs.size(), options.threads,
      [&](std::size_t k) {
        const SweepJob& job = plan.jobs[k];
        const ReadingConfig& config = plan.configs[job.config];
        const Instance& base = plan.bases.at(config.distances);
        const SweepRow& row = plan.rows[job.row];
        const Instance instance = base.with_fleet(row.uavs, row.range_factor * base.critical_distance());
        RunSpec spec;
        spec.solver = job.solver;
        spec.seed = job.seed;
        spec.stop_flag = options.stop_flag;
        const ValidatedRun run = run_validated(instance, config.options, spec);
        results[k] = {run.report.covered, instance.num_targets(), run.report.total_distance, run.wall_s,
                      run.result.stats.interrupted};
      },
      [&](std::size_t done, std::size_t total, std::size_t) {
        if (progress) progress(done, total);
      });
  return results;
}

// Ranks the readings from their runs and adds every output file to `outputs` (which the caller
// writes); `wall_time` ends the summary's sentence ("12.3 s"). Returns the Markdown.
std::string report_sweep(const ReadingsOptions& options, SweepPlan& plan, const std::vector<SweepRun>& results,
                         const std::string& wall_time, const std::string& out_dir, OutputBatch& outputs) {
  const std::vector<SweepRow>& rows = plan.rows;
  std::vector<ReadingConfig>& configs = plan.configs;
  std::map<DistanceConvention, Instance>& bases = plan.bases;
  const std::vector<SweepJob>& jobs = plan.jobs;

  // Per (solver + key, row): the runs.
  std::map<std::pair<std::string, std::size_t>, std::vector<const SweepRun*>> groups;
  bool any_interrupted = false;
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    groups[{jobs[k].solver + jobs[k].key, jobs[k].row}].push_back(&results[k]);
    any_interrupted = any_interrupted || results[k].interrupted;
  }
  const auto mean_percent = [&](const std::string& group, std::size_t row, double* time_sum, int* time_count) {
    const auto& runs = groups[{group, row}];
    if (runs.empty()) return kNaN;
    double sum = 0.0;
    for (const SweepRun* run : runs) {
      sum += percent_of(*run);
      if (time_sum != nullptr) *time_sum += run->time_s;
      if (time_count != nullptr) ++*time_count;
    }
    return sum / static_cast<double>(runs.size());
  };

  std::vector<ReadingSummary> summaries;
  for (std::size_t c = 0; c < configs.size(); ++c) {
    ReadingSummary summary;
    summary.reading = c;
    double time_sum = 0.0;
    int time_count = 0;
    std::vector<double> paper3, paper4, ours3, ours4, paper_nn, ours_nn;
    for (std::size_t r = 0; r < rows.size(); ++r) {
      summary.nn.push_back(mean_percent("nn" + configs[c].nn_key, r, nullptr, nullptr));
      summary.mmas.push_back(mean_percent("mmas" + configs[c].mmas_key, r, &time_sum, &time_count));
      if (rows[r].table == 3 || rows[r].table == 4) {
        (rows[r].table == 3 ? paper3 : paper4).push_back(rows[r].paper_mmas);
        (rows[r].table == 3 ? ours3 : ours4).push_back(summary.mmas.back());
        paper_nn.push_back(rows[r].paper_nn);
        ours_nn.push_back(summary.nn.back());
      } else if (rows[r].table == 5 && rows[r].uavs == 4) {
        summary.text_mmas = summary.mmas.back();
        summary.text_nn = summary.nn.back();
      }
    }
    summary.mae3 = mean_absolute_error(ours3, paper3);
    summary.mae4 = mean_absolute_error(ours4, paper4);
    std::vector<double> ours34 = ours3, paper34 = paper3;
    ours34.insert(ours34.end(), ours4.begin(), ours4.end());
    paper34.insert(paper34.end(), paper4.begin(), paper4.end());
    summary.mae34 = mean_absolute_error(ours34, paper34);
    summary.nn_mae34 = mean_absolute_error(ours_nn, paper_nn);
    summary.mean_time = time_count > 0 ? time_sum / time_count : kNaN;
    summaries.push_back(std::move(summary));
  }
  std::stable_sort(summaries.begin(), summaries.end(), [&](const ReadingSummary& a, const ReadingSummary& b) {
    return options.nn_only ? a.nn_mae34 < b.nn_mae34 : a.mae34 < b.mae34;
  });

  // Every run.
  std::ostringstream runs_text;
  CsvWriter runs_csv(runs_text, {"readings", "solver", "table", "range", "uavs", "seed", "covered", "targets",
                                 "coverage_percent", "distance", "time_s", "interrupted"});
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const SweepJob& job = jobs[k];
    std::string sharing;  // every reading that uses this run
    for (std::size_t c = 0; c < configs.size(); ++c) {
      const std::string& key = job.solver == "nn" ? configs[c].nn_key : configs[c].mmas_key;
      if (key == job.key) sharing += (sharing.empty() ? "" : " ") + options.readings[c].name();
    }
    const SweepRow& row = rows[job.row];
    const SweepRun& run = results[k];
    runs_csv.row({sharing, job.solver, std::to_string(row.table), row.range_spec, std::to_string(row.uavs),
                  std::to_string(job.seed), std::to_string(run.covered), std::to_string(run.targets),
                  format_fixed(percent_of(run), 4), format_shortest(run.distance), format_fixed(run.time_s, 4),
                  run.interrupted ? "yes" : "no"});
  }
  outputs.add((fs::path(out_dir) / "runs.csv").string(), runs_text.str());

  // Every row of every reading beside the paper's figure.
  std::ostringstream rows_text;
  CsvWriter rows_csv(rows_text, {"reading", "table", "range", "uavs", "paper_nn_percent", "nn_percent",
                                 "paper_mmas_percent", "mmas_mean_percent", "mmas_diff"});
  for (const ReadingSummary& summary : summaries) {
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const double diff = summary.mmas[r] - rows[r].paper_mmas;
      rows_csv.row({options.readings[summary.reading].name(), std::to_string(rows[r].table), rows[r].range_spec,
                    std::to_string(rows[r].uavs), cell(rows[r].paper_nn, 0), cell(summary.nn[r], 2),
                    cell(rows[r].paper_mmas, 0), cell(summary.mmas[r], 2), cell(diff, 2)});
    }
  }
  outputs.add((fs::path(out_dir) / "readings_rows.csv").string(), rows_text.str());

  // The ranking.
  MarkdownTable ranking({"rank", "reading (flags)", "MMAS MAE T3", "MMAS MAE T4", "MMAS MAE T3+T4",
                         "2CD m=4 MMAS % (paper 100)", "NN MAE T3+T4", "2CD m=4 NN % (paper 96)", "MMAS time s"},
                        {Align::right, Align::left, Align::right, Align::right, Align::right, Align::right,
                         Align::right, Align::right, Align::right});
  BarChart chart;
  chart.title = "MMAS mean absolute error against the paper, by reading (rank as in readings.md)";
  chart.x_label = "reading (rank)";
  chart.y_label = "mean absolute error (points)";
  chart.series = {"Table 3 (FR = CD)", "Table 4 (FR = CD/2)", "Tables 3 and 4"};
  chart.values.assign(3, {});
  for (std::size_t rank = 0; rank < summaries.size(); ++rank) {
    const ReadingSummary& s = summaries[rank];
    ranking.add_row({std::to_string(rank + 1), options.readings[s.reading].command_line(), cell(s.mae3, 2),
                     cell(s.mae4, 2), cell(s.mae34, 2), cell(s.text_mmas, 1), cell(s.nn_mae34, 2),
                     cell(s.text_nn, 1), cell(s.mean_time, 2)});
    chart.categories.push_back(std::to_string(rank + 1));
    chart.values[0].push_back(s.mae3);
    chart.values[1].push_back(s.mae4);
    chart.values[2].push_back(s.mae34);
  }
  chart.width = std::max(720.0, 60.0 * static_cast<double>(summaries.size()));
  outputs.add((fs::path(out_dir) / "readings.svg").string(), svg_bar_chart(chart));

  // The pheromone band of one run (seed 1, FR = CD, 5 UAVs) under the defaults and under the
  // closest reading, to show whether the trails steer the ants at all.
  std::string band_note;
  if (options.band && !options.nn_only) {
    // The defaults are traced even when the sweep does not rank them.
    std::vector<std::size_t> shown = {summaries.front().reading};
    std::size_t defaults = configs.size();
    for (std::size_t c = 0; c < configs.size(); ++c) {
      if (options.readings[c].settings.empty()) defaults = c;
    }
    std::vector<PaperReading> names = options.readings;
    if (defaults == configs.size()) {
      ReadingConfig config;
      config.options = options.solver_options;
      configs.push_back(config);
      names.push_back({});
      if (!bases.contains(DistanceConvention::real)) {
        bases.emplace(DistanceConvention::real, load_base(options, DistanceConvention::real));
      }
    }
    if (defaults != shown.front()) shown.insert(shown.begin(), defaults);
    for (std::size_t k = 0; k < shown.size(); ++k) {
      const ReadingConfig& config = configs[shown[k]];
      const Instance& base = bases.at(config.distances);
      const Instance instance = base.with_fleet(5, base.critical_distance());
      std::vector<TraceRow> trace;
      RunSpec spec;
      spec.solver = "mmas";
      spec.seed = 1;
      spec.stop_flag = options.stop_flag;
      spec.trace = &trace;
      const ValidatedRun run = run_validated(instance, config.options, spec);
      const std::string file = "pheromone" + std::to_string(k + 1) + ".svg";
      const std::string name = names[shown[k]].name();
      outputs.add((fs::path(out_dir) / file).string(),
                  pheromone_band_svg(trace, "Trails over the run, FR = CD, 5 UAVs, seed 1: " + name));
      band_note += "\n" + file + ": " + name + " (" + std::to_string(run.report.covered) + " targets; final tau_min/tau_max " +
                   format_fixed(trace.empty() ? kNaN : trace.back().tau_min / trace.back().tau_max, 6) + ")";
    }
    band_note = "\nPheromone band (trace of one run):" + band_note + "\n";
  }

  std::ostringstream text;
  text << "## Readings ranked by " << (options.nn_only ? "NN's" : "MMAS's")
       << " mean absolute error against Tables 3 and 4\n\n"
       << ranking.to_markdown() << "\n"
       << "MAE: mean over the rows of |our mean - the paper's figure|, in points of coverage; "
       << (options.nn_only ? std::string("NN only, ") : "MMAS with seeds 1.." + std::to_string(options.runs) + " per row, ")
       << "NN once (deterministic). " << rows.size() << " rows: Tables 3 and 4 and FR = 2CD "
       << "with 4 UAVs (the paper's text). Every solution was checked by the independent validator. "
       << results.size() << " runs, wall time " << wall_time << "."
       << (any_interrupted ? " Some runs were interrupted; their figures are the best found until then." : "")
       << "\n" << band_note;
  outputs.add((fs::path(out_dir) / "readings.md").string(), text.str());
  return text.str();
}

}  // namespace

nlohmann::json readings_sweep_identity(const ReadingsOptions& options) {
  nlohmann::json readings = nlohmann::json::array();
  for (const PaperReading& reading : options.readings) readings.push_back(reading.name());
  return {{"readings", readings},
          {"runs", options.runs},
          {"nn_only", options.nn_only},
          {"instance", options.instance},
          {"mmas", options.solver_options.mmas.to_json()},
          {"nn", options.solver_options.nn.to_json()}};
}

std::string sweep_readings(const ReadingsOptions& options, const std::string& out_dir,
                           const ReadingsProgress& progress) {
  if (!options.shard) {
    SweepPlan plan = plan_sweep(options);
    fs::create_directories(out_dir);
    const Deadline clock;
    const std::vector<SweepRun> results = run_sweep(options, plan, progress);
    OutputBatch outputs;
    const std::string text =
        report_sweep(options, plan, results, format_fixed(clock.elapsed_s(), 1) + " s", out_dir, outputs);
    outputs.write_all();
    return text;
  }
  const Shard shard = *options.shard;
  ReadingsOptions part = options;
  part.shard.reset();
  part.band = false;  // the merge traces the closest reading of the whole sweep
  part.readings.clear();
  for (std::size_t k = 0; k < options.readings.size(); ++k) {
    if (shard.holds(k)) part.readings.push_back(options.readings[k]);
  }
  if (part.readings.empty()) {
    throw std::invalid_argument("--shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count) +
                                " holds no reading: the set has " + std::to_string(options.readings.size()) +
                                ", so use at most that many shards");
  }
  SweepPlan plan = plan_sweep(part);
  ReadingsShardManifest manifest;
  manifest.shard = shard;
  manifest.sweep = readings_sweep_identity(options);
  fs::create_directories(out_dir);
  write_file_atomically(fs::path(out_dir) / "shard.json", readings_shard_json(manifest));
  const Deadline clock;
  const std::vector<SweepRun> results = run_sweep(part, plan, progress);
  manifest.wall_s = clock.elapsed_s();
  OutputBatch outputs;
  const std::string text = report_sweep(part, plan, results, format_fixed(manifest.wall_s, 1) + " s", out_dir, outputs);
  const bool stopped = (options.stop_flag != nullptr && options.stop_flag->load()) ||
                       std::any_of(results.begin(), results.end(), [](const SweepRun& run) { return run.interrupted; });
  manifest.status = stopped ? "interrupted" : "complete";
  outputs.add((fs::path(out_dir) / "shard.json").string(), readings_shard_json(manifest));  // last: the runs are in
  outputs.write_all();
  return text;
}

namespace {

std::string shard_name(const Shard& shard, const std::string& folder) {
  return "shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count) + " (" + folder + ")";
}

// Every run in a shard's runs.csv, under each reading it lists: (solver, reading, row, seed).
using FoundRuns = std::map<std::tuple<std::string, std::string, std::size_t, Seed>, SweepRun>;

void read_shard_runs(const fs::path& file, const std::vector<SweepRow>& rows, FoundRuns& found) {
  const CsvTable table = read_csv_file(file);
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const long long number = table.integer_at(r, "table");
    const long long uavs = table.integer_at(r, "uavs");
    const std::string& range = table.at(r, "range");
    std::size_t row = rows.size();
    for (std::size_t k = 0; k < rows.size(); ++k) {
      if (rows[k].table == number && rows[k].uavs == uavs && rows[k].range_spec == range) row = k;
    }
    if (row == rows.size()) {
      throw InputError(file.string(), table.lines[r],
                       "no row of the sweep is table " + std::to_string(number) + ", FR = " + range + ", " +
                           std::to_string(uavs) + " UAVs");
    }
    const std::string& interrupted = table.at(r, "interrupted");
    if (interrupted != "yes" && interrupted != "no") {
      throw InputError(file.string(), table.lines[r], "interrupted must be yes or no: '" + interrupted + "'");
    }
    const SweepRun run{static_cast<int>(table.integer_at(r, "covered")), static_cast<int>(table.integer_at(r, "targets")),
                       table.number_at(r, "distance"), table.number_at(r, "time_s"), interrupted == "yes"};
    const Seed seed = static_cast<Seed>(table.integer_at(r, "seed"));
    std::istringstream names(table.at(r, "readings"));
    for (std::string name; names >> name;) found[{table.at(r, "solver"), name, row, seed}] = run;
  }
}

}  // namespace

std::string merge_readings(const ReadingsOptions& options, const std::vector<std::string>& shard_dirs,
                           const std::string& out_dir) {
  ReadingsOptions whole = options;
  whole.shard.reset();
  SweepPlan plan = plan_sweep(whole);
  const nlohmann::json identity = readings_sweep_identity(whole);
  const auto refuse = [](const std::vector<std::string>& problems) {
    std::string text = "refusing to merge the readings shards: ";
    for (std::size_t p = 0; p < problems.size(); ++p) text += (p == 0 ? "" : "; ") + problems[p];
    throw std::invalid_argument(text + "; nothing written");
  };
  if (shard_dirs.empty()) refuse({"no shard folders given"});

  std::vector<ReadingsShardManifest> manifests;
  for (const std::string& dir : shard_dirs) manifests.push_back(read_readings_shard(fs::path(dir) / "shard.json"));
  std::vector<std::string> problems;
  const int count = manifests.front().shard.count;
  std::map<int, std::vector<std::size_t>> by_index;
  for (std::size_t s = 0; s < manifests.size(); ++s) {
    const ReadingsShardManifest& m = manifests[s];
    const std::string name = shard_name(m.shard, shard_dirs[s]);
    by_index[m.shard.index].push_back(s);
    if (m.shard.count != count) {
      problems.push_back(name + " is one of " + std::to_string(m.shard.count) + " shards, not " + std::to_string(count));
    }
    for (const auto& [key, value] : identity.items()) {
      if (!m.sweep.contains(key) || m.sweep.at(key) != value) {
        const std::string theirs = m.sweep.contains(key) ? m.sweep.at(key).dump() : "none";
        problems.push_back(name + " belongs to another sweep: its " + key + " differ from this merge's" +
                           (theirs.size() + value.dump().size() < 80 ? " (" + theirs + ", not " + value.dump() + ")"
                                                                      : std::string()));
      }
    }
    if (m.status == "running") {
      problems.push_back(name + " did not finish (shard.json still says running: killed, out of time or still running)");
    } else if (m.status == "interrupted") {
      problems.push_back(name + " was interrupted: its runs were cut short; run it again");
    }
    std::error_code error;
    if (fs::exists(out_dir) && fs::equivalent(out_dir, shard_dirs[s], error)) {
      problems.push_back("--out " + out_dir + " is " + name + "; merge into another folder");
    }
  }
  for (int index = 1; index <= count; ++index) {
    const auto held = by_index.find(index);
    const std::string shard = "shard " + std::to_string(index) + "/" + std::to_string(count);
    if (held == by_index.end()) {
      problems.push_back(shard + " is missing: no folder given holds it");
    } else if (held->second.size() > 1) {
      problems.push_back(shard + " is given twice: " + shard_dirs[held->second[0]] + " and " +
                         shard_dirs[held->second[1]]);
    }
  }
  if (!problems.empty()) refuse(problems);

  // Every run of the whole sweep, from the shard that holds a reading sharing it.
  FoundRuns found;
  double wall_s = 0.0;
  for (std::size_t s = 0; s < shard_dirs.size(); ++s) {
    read_shard_runs(fs::path(shard_dirs[s]) / "runs.csv", plan.rows, found);
    wall_s += manifests[s].wall_s;
  }
  std::vector<SweepRun> results(plan.jobs.size());
  std::size_t missing = 0, interrupted = 0;
  std::string first_missing;
  for (std::size_t k = 0; k < plan.jobs.size(); ++k) {
    const SweepJob& job = plan.jobs[k];
    bool have = false;
    for (std::size_t c = 0; c < plan.configs.size() && !have; ++c) {
      const std::string& key = job.solver == "nn" ? plan.configs[c].nn_key : plan.configs[c].mmas_key;
      const auto run = found.find({job.solver, whole.readings[c].name(), job.row, job.seed});
      if (key != job.key || run == found.end()) continue;
      results[k] = run->second;
      have = true;
    }
    if (!have && missing++ == 0) {
      const SweepRow& row = plan.rows[job.row];
      first_missing = job.solver + " seed " + std::to_string(job.seed) + " on table " + std::to_string(row.table) +
                      ", " + std::to_string(row.uavs) + " UAVs for " + whole.readings[job.config].name();
    }
    if (have && results[k].interrupted) ++interrupted;
  }
  if (missing > 0) {
    problems.push_back("the shards' runs.csv files lack " + std::to_string(missing) + " run(s) of the sweep, first: " +
                       first_missing);
  }
  if (interrupted > 0) {
    problems.push_back(std::to_string(interrupted) + " run(s) in the shards' runs.csv were interrupted: run their shards again");
  }
  if (!problems.empty()) refuse(problems);

  fs::create_directories(out_dir);
  OutputBatch outputs;
  const std::string text =
      report_sweep(whole, plan, results,
                   format_fixed(wall_s, 1) + " s summed over " + std::to_string(count) + " shards", out_dir, outputs);
  outputs.write_all();
  return text;
}

}  // namespace uavcover
