#include "experiments/reproduce.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "experiments/job_pool.h"
#include "experiments/output_batch.h"
#include "experiments/run.h"
#include "instances/loader.h"
#include "reports/csv.h"
#include "reports/html_page.h"
#include "reports/svg_chart.h"
#include "reports/svg_map.h"
#include "reports/table.h"
#include "reports/text_format.h"

namespace uavcover {

namespace fs = std::filesystem;

std::vector<int> parse_table_list(const std::string& text) {
  if (text == "all") return {3, 4, 5};
  if (text == "3" || text == "4" || text == "5") return {text[0] - '0'};
  throw std::invalid_argument("--table must be 3, 4, 5 or all, got '" + text + "'");
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Job {
  int table;
  std::size_t row;
  std::string solver;
  Seed seed;
  double time_limit_s;
};

// The runs of one solver on one row, summarised.
struct Aggregate {
  int count = 0;
  double mean = kNaN, min = kNaN, max = kNaN;  // coverage in percent
  double mean_distance = kNaN, mean_time = kNaN;
  std::optional<double> bound;
  bool optimal = false;
  bool cut_short = false;  // some run of the group was cut short by the stop flag
};

Aggregate aggregate(const std::vector<const ReproduceRun*>& runs) {
  Aggregate a;
  if (runs.empty()) return a;
  double sum = 0, distance = 0, time = 0;
  a.min = std::numeric_limits<double>::infinity();
  a.max = -a.min;
  for (const ReproduceRun* run : runs) {
    const double percent = 100.0 * run->covered / std::max(1, run->targets);
    sum += percent;
    a.min = std::min(a.min, percent);
    a.max = std::max(a.max, percent);
    distance += run->distance;
    time += run->time_s;
    if (run->bound) a.bound = run->bound;
    a.optimal = a.optimal || run->optimal;
    a.cut_short = a.cut_short || run->cut_short;
  }
  a.count = static_cast<int>(runs.size());
  a.mean = sum / a.count;
  a.mean_distance = distance / a.count;
  a.mean_time = time / a.count;
  return a;
}

std::string percent_cell(double value, int decimals = 1) {
  return std::isnan(value) ? "n/a" : format_fixed(value, decimals);
}

// A cell of our own figures, marked when a run behind it was cut short.
std::string result_cell(const Aggregate& group, std::string text) {
  return group.cut_short ? text + " [cut short]" : text;
}

// Ours minus the paper's, in points, signed ("+1.3", "-5.2"); n/a where either is missing.
std::string difference_cell(double ours, double published) {
  if (std::isnan(ours) || std::isnan(published)) return "n/a";
  const double difference = ours - published;
  return (difference >= 0.0 ? "+" : "") + format_fixed(difference, 1);
}

std::string error_text(const std::string& solver, const std::vector<double>& ours, const std::vector<double>& published) {
  int rows = 0;
  const double error = mean_absolute_error(ours, published, &rows);
  if (rows == 0) return solver + " n/a (no published figure)";
  return solver + " " + format_fixed(error, 2) + " points over " + std::to_string(rows) + (rows == 1 ? " row" : " rows");
}

}  // namespace

std::string reproduce_paper(const ReproduceOptions& options, const std::string& out_dir,
                            const ReproduceProgress& progress) {
  if (options.runs < 1) throw std::invalid_argument("--runs must be at least 1");
  if (options.threads < 1) throw std::invalid_argument("--threads must be at least 1");
  const int runs = options.quick ? std::min(options.runs, 2) : options.runs;
  SolverOptions solver_options = options.solver_options;
  if (options.quick) solver_options.mmas.iterations = std::min(solver_options.mmas.iterations, 20);

  LoadOptions load;
  load.data_dir = options.data_dir;
  load.uavs = 1;
  load.range = "CD";
  load.distances = options.distances;
  const Instance base = load_instance(options.instance, load);
  const Distance cd = base.critical_distance();

  std::vector<std::string> solvers = {"nn", "mmas"};
  for (const auto& extra : options.extra_solvers) {
    if (std::find(solvers.begin(), solvers.end(), extra) == solvers.end()) solvers.push_back(extra);
  }
  check_solvers(solvers, solver_options);
  std::vector<Job> jobs;
  for (int number : options.tables) {
    const PaperTable& table = paper_table(number);
    for (std::size_t row = 0; row < table.rows.size(); ++row) {
      for (const std::string& solver : solvers) {
        const int seeds = solver == "nn" ? 1 : runs;  // NN is deterministic
        const double limit = (solver == "nn" || solver == "mmas") ? 0.0
                             : options.quick ? 1.0 : options.extra_time_limit_s;
        for (int seed = 1; seed <= seeds; ++seed) jobs.push_back({number, row, solver, static_cast<Seed>(seed), limit});
      }
      if (options.bounds) {
        jobs.push_back({number, row, "mip", 1, options.quick ? 2.0 : options.bound_time_limit_s});
      }
    }
  }

  fs::create_directories(out_dir);
  std::vector<ReproduceRun> results(jobs.size());
  const auto start = Deadline();
  run_jobs(
      jobs.size(), options.threads,
      [&](std::size_t k) {
        const Job& job = jobs[k];
        const PaperTable& table = paper_table(job.table);
        const Instance instance = base.with_fleet(table.rows[job.row].uavs, table.range_factor * cd);
        RunSpec spec;
        spec.solver = job.solver;
        spec.seed = job.seed;
        spec.time_limit_s = job.time_limit_s;
        spec.stop_flag = options.stop_flag;
        const ValidatedRun run = run_validated(instance, solver_options, spec);
        ReproduceRun& out = results[k];
        out.table = job.table;
        out.uavs = instance.uavs();
        out.solver = job.solver;
        out.seed = job.seed;
        out.covered = run.report.covered;
        out.targets = instance.num_targets();
        out.distance = run.report.total_distance;
        out.time_s = run.wall_s;
        out.bound = run.result.stats.bound;
        out.optimal = run.result.stats.optimal;
        out.cut_short = run.stop_requested;
        out.solution = run.result.solution;
      },
      [&](std::size_t done, std::size_t total, std::size_t) {
        if (progress) progress(done, total);
      });
  const double wall_s = start.elapsed_s();

  // Group runs by (table, row, solver).
  std::map<std::tuple<int, int, std::string>, std::vector<const ReproduceRun*>> groups;
  for (const ReproduceRun& run : results) groups[{run.table, run.uavs, run.solver}].push_back(&run);

  OutputBatch outputs;
  std::ostringstream csv_text;
  CsvWriter csv(csv_text, {"table", "range", "uavs", "solver", "seed", "covered", "targets", "coverage_percent",
                           "distance", "time_s", "bound", "optimal", "cut_short"});
  for (const ReproduceRun& run : results) {
    csv.row({std::to_string(run.table), paper_table(run.table).range_spec, std::to_string(run.uavs), run.solver,
             std::to_string(run.seed), std::to_string(run.covered), std::to_string(run.targets),
             format_fixed(100.0 * run.covered / std::max(1, run.targets), 4), format_shortest(run.distance),
             format_fixed(run.time_s, 4), run.bound ? format_shortest(*run.bound) : "", run.optimal ? "yes" : "no",
             run.cut_short ? "yes" : "no"});
  }
  const auto cut_short_runs = std::count_if(results.begin(), results.end(),
                                            [](const ReproduceRun& run) { return run.cut_short; });
  const std::string banner =
      cut_short_runs == 0 ? std::string()
                          : std::string(kCutShortBanner) + " " + std::to_string(cut_short_runs) + " of " +
                                std::to_string(results.size()) + " runs.";
  outputs.add((fs::path(out_dir) / "runs.csv").string(), csv_text.str());

  HtmlPage page("Reproduction of Karakaya (2014) on " + base.name());
  if (!banner.empty()) page.paragraph(banner);
  std::ostringstream intro;
  intro << base.name() << ": " << base.num_targets() << " targets, CD = " << format_fixed(cd, 3)
        << " (round trip to the farthest target). NN runs once per row (deterministic); every other solver runs with seeds 1.."
        << runs << ". MMAS: " << solver_options.mmas.ants << " ants, " << solver_options.mmas.iterations
        << " iterations, rho = " << format_shortest(solver_options.mmas.rho) << ", beta = "
        << format_shortest(solver_options.mmas.beta) << (options.quick ? " (quick smoke-test settings)" : "")
        << (options.distances == DistanceConvention::real ? "" : ". Distances: " + to_string(options.distances))
        << (options.reading.empty() ? "" : ". Reading of the paper: " + options.reading)
        << ". Every solution was checked by the independent validator. Total wall time "
        << format_fixed(wall_s, 1) << " s.";
  page.paragraph(intro.str());

  std::string printed;
  for (int number : options.tables) {
    const PaperTable& table = paper_table(number);
    std::vector<std::string> header = {"UAVs",        "reachable %", "paper NN %",    "NN %",
                                       "NN diff",     "paper MMAS %", "MMAS mean %", "MMAS diff",
                                       "MMAS min %",  "MMAS max %",   "MMAS distance", "MMAS time s"};
    for (std::size_t s = 2; s < solvers.size(); ++s) {
      header.push_back(solvers[s] + " mean %");
      header.push_back(solvers[s] + " max %");
    }
    if (options.bounds) header.push_back("MIP bound %");
    MarkdownTable markdown(header, std::vector<Align>(header.size(), Align::right));

    LineChart chart;
    chart.title = "Table " + std::to_string(number) + ": FR = " + table.range_spec +
                  (banner.empty() ? "" : " - INTERRUPTED, partial");
    chart.x_label = "UAVs";
    chart.y_label = "targets covered (%)";
    chart.y_min = 0.0;
    chart.y_max = 100.0;
    LineSeries paper_nn{"paper NN", {}, {}, {}, Marker::square, true};
    LineSeries paper_mmas{"paper MMAS", {}, {}, {}, Marker::triangle, true};
    LineSeries our_nn{"our NN", {}, {}, {}, Marker::circle, false};
    LineSeries our_mmas{"our MMAS (mean, min-max band)", {}, {}, {}, Marker::diamond, false};
    LineSeries reachable{"reachable (trivial bound)", {}, {}, {}, Marker::none, true};
    LineSeries mip_bound{"MIP bound", {}, {}, {}, Marker::none, true};
    std::vector<LineSeries> extra_series;
    for (std::size_t s = 2; s < solvers.size(); ++s) {
      extra_series.push_back({"our " + solvers[s] + " (mean, min-max band)", {}, {}, {}, Marker::circle, false});
    }

    std::vector<std::pair<std::string, std::string>> maps;  // caption, svg
    for (const PaperRow& row : table.rows) {
      const Instance instance = base.with_fleet(row.uavs, table.range_factor * cd);
      const double reachable_percent = 100.0 * static_cast<double>(instance.reachable_targets().size()) /
                                       std::max(1, instance.num_targets());
      const Aggregate nn = aggregate(groups[{number, row.uavs, "nn"}]);
      const Aggregate mmas = aggregate(groups[{number, row.uavs, "mmas"}]);
      std::vector<std::string> cells = {std::to_string(row.uavs), format_fixed(reachable_percent, 1),
                                        percent_cell(row.nn_percent), result_cell(nn, percent_cell(nn.mean)),
                                        difference_cell(nn.mean, row.nn_percent), percent_cell(row.mmas_percent),
                                        result_cell(mmas, percent_cell(mmas.mean, 2)),
                                        difference_cell(mmas.mean, row.mmas_percent),
                                        result_cell(mmas, percent_cell(mmas.min)),
                                        result_cell(mmas, percent_cell(mmas.max)),
                                        result_cell(mmas, format_fixed(mmas.mean_distance, 1)),
                                        result_cell(mmas, format_fixed(mmas.mean_time, 3))};
      chart.x.push_back(row.uavs);
      paper_nn.y.push_back(row.nn_percent);
      paper_mmas.y.push_back(row.mmas_percent);
      our_nn.y.push_back(nn.mean);
      our_mmas.y.push_back(mmas.mean);
      our_mmas.band_low.push_back(mmas.min);
      our_mmas.band_high.push_back(mmas.max);
      reachable.y.push_back(reachable_percent);
      for (std::size_t s = 2; s < solvers.size(); ++s) {
        const Aggregate extra = aggregate(groups[{number, row.uavs, solvers[s]}]);
        cells.push_back(result_cell(extra, percent_cell(extra.mean, 2)));
        cells.push_back(result_cell(extra, percent_cell(extra.max)));
        extra_series[s - 2].y.push_back(extra.mean);
        extra_series[s - 2].band_low.push_back(extra.min);
        extra_series[s - 2].band_high.push_back(extra.max);
      }
      if (options.bounds) {
        const Aggregate mip = aggregate(groups[{number, row.uavs, "mip"}]);
        const double bound_percent = mip.bound ? 100.0 * *mip.bound / std::max(1, instance.num_targets()) : kNaN;
        cells.push_back(result_cell(mip, percent_cell(bound_percent) + (mip.optimal ? " (opt)" : "")));
        mip_bound.y.push_back(bound_percent);
      }
      markdown.add_row(cells);

      // The best solution of the row over every solver, for the map.
      const ReproduceRun* best = nullptr;
      for (const ReproduceRun& run : results) {
        if (run.table != number || run.uavs != row.uavs) continue;
        if (best == nullptr || is_better({run.covered, run.distance}, {best->covered, best->distance})) best = &run;
      }
      if (best != nullptr && instance.has_coordinates()) {
        RouteMapOptions map;
        map.solver = best->solver + " seed " + std::to_string(best->seed);
        map.title = base.name() + ", " + std::to_string(row.uavs) + " UAVs, FR = " + table.range_spec;
        map.canvas_px = 520;
        maps.emplace_back(map.title + " (best: " + map.solver + ")", svg_route_map(instance, best->solution, map));
      }
    }
    chart.series = {paper_nn, paper_mmas, our_nn, our_mmas};
    for (auto& series : extra_series) chart.series.push_back(std::move(series));
    chart.series.push_back(reachable);
    if (options.bounds) chart.series.push_back(mip_bound);
    const std::string chart_svg = svg_line_chart(chart);

    const std::string title = "Table " + std::to_string(number) + " (FR = " + table.range_spec + " = " +
                              format_fixed(table.range_factor * cd, 3) + ")";
    const std::string note = "Published figures: " + table.provenance +
                             " (experiments/data/karakaya2014_figures.csv); n/a where the paper gives none. "
                             "diff = ours - paper, in points. Mean absolute error: " +
                             error_text("NN", our_nn.y, paper_nn.y) + "; " + error_text("MMAS", our_mmas.y, paper_mmas.y) +
                             "." + (options.reading.empty() ? "" : " Reading of the paper: " + options.reading + ".");
    const std::string table_text = "## " + title + "\n\n" + (banner.empty() ? "" : banner + "\n\n") +
                                   markdown.to_markdown() + "\n" + note + "\n";
    printed += table_text + "\n";
    outputs.add((fs::path(out_dir) / ("table" + std::to_string(number) + ".md")).string(), table_text);
    outputs.add((fs::path(out_dir) / ("table" + std::to_string(number) + ".svg")).string(), chart_svg);
    page.heading(title);
    page.table(markdown);
    page.paragraph(note);
    page.svg(chart_svg, "Coverage against the number of UAVs");
    page.heading("Best solution of each row", 3);
    for (const auto& [caption, svg] : maps) page.svg(svg, caption);
  }
  outputs.add((fs::path(out_dir) / "index.html").string(), page.str());
  outputs.write_all();
  return printed + "Total wall time " + format_fixed(wall_s, 1) + " s.\n" + (banner.empty() ? "" : banner + "\n");
}

}  // namespace uavcover
