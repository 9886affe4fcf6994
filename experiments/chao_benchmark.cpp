#include "experiments/chao_benchmark.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <time.h>

#include "experiments/job_pool.h"
#include "experiments/run.h"
#include "instances/input_error.h"
#include "instances/loader.h"
#include "reports/csv.h"
#include "reports/svg_chart.h"
#include "reports/table.h"
#include "reports/text_format.h"
#include "solvers/registry.h"

namespace uavcover {

std::vector<ChaoEntry> select_instances(const ChaoCatalogue& catalogue, const std::vector<int>& sets,
                                        const Shard& shard) {
  std::vector<ChaoEntry> selected;
  std::size_t k = 0;
  for (const ChaoEntry& entry : catalogue.entries) {
    if (std::find(sets.begin(), sets.end(), entry.set) == sets.end()) continue;
    if (shard.holds(k)) selected.push_back(entry);
    ++k;
  }
  return selected;
}

namespace {

double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

}  // namespace

std::vector<BenchmarkRun> run_chao_benchmark(const BenchmarkOptions& options, const BenchmarkProgress& progress,
                                             std::vector<BenchmarkFailure>* failures) {
  if (options.runs < 1) throw std::invalid_argument("--runs must be at least 1");
  if (options.threads < 1) throw std::invalid_argument("--threads must be at least 1");
  if (options.first_seed > std::numeric_limits<Seed>::max() - static_cast<Seed>(options.runs - 1)) {
    throw std::invalid_argument("--seed " + std::to_string(options.first_seed) + " with --runs " +
                                std::to_string(options.runs) + " runs past the largest seed");
  }
  check_solvers({options.solver}, options.solver_options);
  const ChaoCatalogue catalogue = load_chao_catalogue(options.data_dir);
  std::map<std::string, int> order;
  for (std::size_t k = 0; k < catalogue.entries.size(); ++k) order[catalogue.entries[k].name] = static_cast<int>(k);
  const std::vector<ChaoEntry> entries = select_instances(catalogue, options.sets, options.shard);

  const std::size_t total = entries.size() * static_cast<std::size_t>(options.runs);
  std::vector<BenchmarkRun> runs(total);
  std::vector<std::optional<BenchmarkFailure>> failed(total);
  auto run_one = [&](std::size_t job, const ChaoEntry& entry, int run_number) {
    const Instance instance = load_instance(entry.file.string(), LoadOptions{});
    RunSpec spec;
    spec.solver = options.solver;
    spec.seed = options.first_seed + static_cast<Seed>(run_number - 1);
    spec.time_limit_s = options.time_limit_s;
    spec.threads = 1;
    spec.stop_flag = options.stop_flag;
    // The time to the BKS, from the solver's progress reports (each carries its best score so far);
    // the solver runs on this thread, so this thread's CPU clock is the run's.
    const double cpu_start = thread_cpu_seconds();
    std::optional<double> reached_bks;
    if (entry.bks) {
      spec.progress = [&reached_bks, cpu_start, bks = *entry.bks](const Progress& report) {
        if (!reached_bks && report.best_score >= bks) reached_bks = thread_cpu_seconds() - cpu_start;
      };
    }
    const ValidatedRun validated = run_validated(instance, options.solver_options, spec);
    const double cpu_s = thread_cpu_seconds() - cpu_start;

    BenchmarkRun& row = runs[job];
    row.order = order.at(entry.name);
    row.instance = entry.name;
    row.set = entry.set;
    row.solver = options.solver;
    row.run = run_number;
    row.seed = spec.seed;
    row.score = validated.report.score;
    row.bks = entry.bks;
    row.bks_proven = entry.bks_proven;
    row.reachable_score = entry.reachable_score;
    row.covered = validated.report.covered;
    row.distance = validated.report.total_distance;
    row.time_s = validated.wall_s;
    row.interrupted = validated.result.stats.interrupted;
    row.bound = validated.result.stats.bound;
    row.optimal = validated.result.stats.optimal;
    row.cut_short = validated.stop_requested;
    row.cpu_s = cpu_s;
    if (entry.bks && row.score >= *entry.bks) row.bks_cpu_s = reached_bks.value_or(cpu_s);
  };
  run_jobs(
      total, options.threads,
      [&](std::size_t job) {
        const ChaoEntry& entry = entries[job / static_cast<std::size_t>(options.runs)];
        const int run_number = static_cast<int>(job % static_cast<std::size_t>(options.runs)) + 1;
        if (failures == nullptr) return run_one(job, entry, run_number);
        try {
          run_one(job, entry, run_number);
        } catch (const InputError& e) {
          failed[job] = BenchmarkFailure{entry.name, run_number, e.what(), true};
        } catch (const std::exception& e) {
          failed[job] = BenchmarkFailure{entry.name, run_number, e.what(), false};
        }
        runs[job].instance = entry.name;  // for the progress line, also of a failed run
      },
      [&](std::size_t done, std::size_t count, std::size_t job) {
        if (progress) progress(done, count, runs[job]);
      });
  if (failures == nullptr) return runs;
  std::vector<BenchmarkRun> succeeded;
  for (std::size_t job = 0; job < total; ++job) {
    if (failed[job]) {
      failures->push_back(std::move(*failed[job]));
    } else {
      succeeded.push_back(std::move(runs[job]));
    }
  }
  return succeeded;
}

namespace {

const std::vector<std::string> kColumns = {
    "order", "instance", "set", "solver", "run", "seed", "score", "bks", "bks_proven", "reachable_score",
    "covered", "distance", "time_s", "interrupted", "bound", "optimal", "gap_percent",
    "cut_short", "cpu_s", "bks_cpu_s"};
// Columns that files written before them lack.
const std::set<std::string> kLaterColumns = {"cut_short", "cpu_s", "bks_cpu_s"};

// A number column that may be empty (not reached) or missing from an older file.
std::optional<double> optional_number(const CsvTable& table, std::size_t row, const std::string& column, bool present) {
  if (!present || table.at(row, column).empty()) return std::nullopt;
  return table.number_at(row, column);
}

bool flag_field(const CsvTable& table, std::size_t row, std::string_view column) {
  const std::string& text = table.at(row, column);
  if (text != "yes" && text != "no") {
    throw InputError(table.file, table.lines[row], std::string(column) + " must be yes or no: '" + text + "'");
  }
  return text == "yes";
}

}  // namespace

double gap_percent(Score score, Score bks) {
  if (bks == 0) return score > 0 ? -100.0 : 0.0;
  return 100.0 * static_cast<double>(bks - score) / static_cast<double>(bks);
}

std::string benchmark_csv(const std::vector<BenchmarkRun>& runs) {
  std::ostringstream out;
  CsvWriter writer(out, kColumns);
  for (const BenchmarkRun& r : runs) {
    writer.row({std::to_string(r.order), r.instance, std::to_string(r.set), r.solver, std::to_string(r.run),
                std::to_string(r.seed), std::to_string(r.score), r.bks ? std::to_string(*r.bks) : kNoBks, r.bks_proven ? "yes" : "no",
                std::to_string(r.reachable_score), std::to_string(r.covered), format_shortest(r.distance),
                format_fixed(r.time_s, 4), r.interrupted ? "yes" : "no", r.bound ? format_shortest(*r.bound) : "",
                r.optimal ? "yes" : "no", r.bks ? format_fixed(gap_percent(r.score, *r.bks), 6) : kNoBks,
                r.cut_short ? "yes" : "no", r.cpu_s ? format_fixed(*r.cpu_s, 6) : "",
                r.bks_cpu_s ? format_fixed(*r.bks_cpu_s, 6) : ""});
  }
  return out.str();
}

std::vector<BenchmarkRun> read_benchmark_csv(const std::filesystem::path& path) {
  const CsvTable table = read_csv_file(path);
  const auto has = [&table](const char* column) {
    return std::find(table.header.begin(), table.header.end(), column) != table.header.end();
  };
  const bool has_cut_short = has("cut_short");
  const bool has_cpu = has("cpu_s") && has("bks_cpu_s");
  for (const std::string& column : kColumns) {
    if (kLaterColumns.count(column) == 0) table.column(column);  // names a missing column
  }
  std::vector<BenchmarkRun> runs;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    BenchmarkRun run;
    run.order = static_cast<int>(table.integer_at(r, "order"));
    run.instance = table.at(r, "instance");
    run.set = static_cast<int>(table.integer_at(r, "set"));
    run.solver = table.at(r, "solver");
    run.run = static_cast<int>(table.integer_at(r, "run"));
    run.seed = static_cast<Seed>(table.integer_at(r, "seed"));
    run.score = table.integer_at(r, "score");
    if (table.at(r, "bks") != kNoBks) run.bks = table.integer_at(r, "bks");
    run.bks_proven = flag_field(table, r, "bks_proven");
    run.reachable_score = table.integer_at(r, "reachable_score");
    run.covered = static_cast<int>(table.integer_at(r, "covered"));
    run.distance = table.number_at(r, "distance");
    run.time_s = table.number_at(r, "time_s");
    run.interrupted = flag_field(table, r, "interrupted");
    if (!table.at(r, "bound").empty()) run.bound = table.number_at(r, "bound");
    run.optimal = flag_field(table, r, "optimal");
    run.cut_short = has_cut_short && flag_field(table, r, "cut_short");
    run.cpu_s = optional_number(table, r, "cpu_s", has_cpu);
    run.bks_cpu_s = optional_number(table, r, "bks_cpu_s", has_cpu);
    runs.push_back(std::move(run));
  }
  return runs;
}

std::vector<BenchmarkRun> merge_benchmark_runs(std::vector<std::vector<BenchmarkRun>> shards) {
  std::vector<BenchmarkRun> merged;
  for (auto& shard : shards) {
    for (auto& run : shard) merged.push_back(std::move(run));
  }
  std::sort(merged.begin(), merged.end(), [](const BenchmarkRun& a, const BenchmarkRun& b) {
    return a.order != b.order ? a.order < b.order : a.run < b.run;
  });
  for (std::size_t k = 1; k < merged.size(); ++k) {
    if (merged[k].order == merged[k - 1].order && merged[k].run == merged[k - 1].run) {
      throw std::invalid_argument("run " + std::to_string(merged[k].run) + " of " + merged[k].instance +
                                  " appears in more than one shard");
    }
    if (merged[k].solver != merged[0].solver) {
      throw std::invalid_argument("shards ran different solvers: " + merged[0].solver + " and " + merged[k].solver);
    }
  }
  return merged;
}

BenchmarkReport summarise_benchmark(const std::vector<BenchmarkRun>& runs) {
  BenchmarkReport report;
  // Best run per instance, for "reached" and the lists.
  std::map<int, const BenchmarkRun*> best;
  for (const BenchmarkRun& run : runs) {
    if (run.cut_short) report.cut_short.push_back(run.instance + " run " + std::to_string(run.run));
    auto& slot = best[run.order];
    if (slot == nullptr || run.score > slot->score) slot = &run;
    const bool above_proven = run.bks && run.bks_proven && run.score > *run.bks;
    if (above_proven || run.score > run.reachable_score) {
      report.violations.push_back(run.instance + " run " + std::to_string(run.run) + ": score " +
                                  std::to_string(run.score) + " above the " +
                                  (run.score > run.reachable_score ? "trivial bound " + std::to_string(run.reachable_score)
                                                                   : "proven optimum " + std::to_string(*run.bks)));
    }
    // The BKS is a known solution's score, so no valid bound or optimum lies below it.
    if (run.bks && run.bound && *run.bound < static_cast<double>(*run.bks) - 1e-6) {
      report.violations.push_back(run.instance + " run " + std::to_string(run.run) + ": bound " +
                                  format_shortest(*run.bound) + " below the BKS " + std::to_string(*run.bks));
    } else if (run.bks && run.optimal && run.score < *run.bks) {
      report.violations.push_back(run.instance + " run " + std::to_string(run.run) + ": proven optimum " +
                                  std::to_string(run.score) + " below the BKS " + std::to_string(*run.bks));
    }
  }
  std::set<int> sets;
  for (const BenchmarkRun& run : runs) sets.insert(run.set);
  auto summarise = [&](const std::string& label, auto&& member) {
    SetSummary summary;
    summary.label = label;
    const bool any_cut_short =
        std::any_of(runs.begin(), runs.end(), [&](const BenchmarkRun& run) { return run.cut_short && member(run); });
    if (any_cut_short) summary.label += " [cut short]";
    double gap_sum = 0.0, time_sum = 0.0;
    int runs_with_bks = 0;
    for (const BenchmarkRun& run : runs) {
      if (!member(run)) continue;
      ++summary.runs;
      if (run.bks) {
        const double gap = gap_percent(run.score, *run.bks);
        gap_sum += gap;
        ++runs_with_bks;
        summary.worst_gap_percent = std::max(summary.worst_gap_percent, gap);
      }
      time_sum += run.time_s;
      summary.max_time_s = std::max(summary.max_time_s, run.time_s);
    }
    for (const auto& [order, run] : best) {
      if (!member(*run)) continue;
      ++summary.instances;
      if (!run->bks) continue;
      ++summary.instances_with_bks;
      if (run->score >= *run->bks) ++summary.reached_bks;
      if (run->score > *run->bks && !run->bks_proven) ++summary.above_bks;
    }
    std::set<int> proven_instances;
    for (const BenchmarkRun& run : runs) {
      if (!member(run) || !run.optimal || !proven_instances.insert(run.order).second) continue;
      ++summary.proven;
      if (run.bks && run.bks_proven && run.score == *run.bks) ++summary.proven_equal_bks;
    }
    if (summary.runs > 0) summary.mean_time_s = time_sum / summary.runs;
    if (runs_with_bks > 0) summary.mean_gap_percent = gap_sum / runs_with_bks;
    return summary;
  };
  for (int set : sets) {
    report.sets.push_back(summarise(std::to_string(set), [set](const BenchmarkRun& run) { return run.set == set; }));
  }
  report.sets.push_back(summarise("all", [](const BenchmarkRun&) { return true; }));
  for (const auto& [order, run] : best) {
    if (!run->bks) continue;
    const Score bks = *run->bks;
    if (run->score < bks) {
      report.misses.push_back(run->instance + " " + std::to_string(run->score) + "/" + std::to_string(bks) +
                              " (gap " + format_fixed(gap_percent(run->score, bks), 2) + "%)");
    } else if (run->score > bks && !run->bks_proven) {
      report.improvements.push_back(run->instance + " " + std::to_string(run->score) + " > BKS " + std::to_string(bks));
    }
  }
  std::map<Seed, std::pair<int, int>> seed_counts;  // seed -> (runs at BKS, runs with a BKS)
  for (const BenchmarkRun& run : runs) {
    if (!run.bks) continue;
    auto& [at_bks, with_bks] = seed_counts[run.seed];
    ++with_bks;
    if (run.score >= *run.bks) ++at_bks;
  }
  if (seed_counts.size() > 1) {
    for (const auto& [seed, counts] : seed_counts) {
      report.per_seed.push_back("seed " + std::to_string(seed) + ": " + std::to_string(counts.first) + " of " +
                                std::to_string(counts.second));
    }
  }
  // Per instance, the proof (any proven run) or else the tightest bound over its runs.
  std::map<int, const BenchmarkRun*> proof, tightest;
  for (const BenchmarkRun& run : runs) {
    if (run.optimal) {
      proof.emplace(run.order, &run);
    } else if (run.bound) {
      auto& slot = tightest[run.order];
      if (slot == nullptr || *run.bound < *slot->bound) slot = &run;
    }
  }
  const auto bks_text = [](const BenchmarkRun& run) {
    return run.bks ? std::to_string(*run.bks) : std::string(kNoBks);
  };
  for (const auto& [order, run] : proof) {
    if (run->bks_proven) continue;
    report.newly_proven.push_back(run->instance + " " + std::to_string(run->score) + " (BKS " + bks_text(*run) + ")");
  }
  for (const auto& [order, run] : tightest) {
    if (proof.count(order) > 0) continue;
    report.open_bounds.push_back(run->instance + " " + std::to_string(best.at(order)->score) + " <= " +
                                 format_shortest(*run->bound) + " (BKS " + bks_text(*run) + ")");
  }
  return report;
}

std::string benchmark_markdown(const BenchmarkReport& report, const std::string& solver) {
  MarkdownTable table({"set", "instances", "runs", "reach BKS", "above BKS", "proven optimal",
                       "mean gap %", "worst gap %", "mean time s", "max time s"},
                      {Align::left, Align::right, Align::right, Align::right, Align::right, Align::right,
                       Align::right, Align::right, Align::right, Align::right});
  int without_bks = 0;
  for (const SetSummary& s : report.sets) {
    const bool has_bks = s.instances_with_bks > 0;
    auto with_bks = [has_bks](const std::string& figure) { return has_bks ? figure : std::string(kNoBks); };
    if (s.label == "all") without_bks = s.instances - s.instances_with_bks;
    table.add_row({s.label, std::to_string(s.instances), std::to_string(s.runs),
                   with_bks(std::to_string(s.reached_bks) + " (" +
                            format_fixed(has_bks ? 100.0 * s.reached_bks / s.instances_with_bks : 0.0, 2) + "%)"),
                   with_bks(std::to_string(s.above_bks)),
                   std::to_string(s.proven) + " (" + std::to_string(s.proven_equal_bks) + " = proven BKS)",
                   with_bks(format_fixed(s.mean_gap_percent, 4)), with_bks(format_fixed(s.worst_gap_percent, 2)),
                   format_fixed(s.mean_time_s, 3), format_fixed(s.max_time_s, 2)});
  }
  std::string text = report.cut_short.empty() ? std::string() : std::string(kCutShortBanner) + "\n\n";
  text += "Chao benchmark, solver " + solver + "\n\n" + table.to_markdown();
  if (without_bks > 0) {
    text += "\nNote: " + std::to_string(without_bks) +
            " instances have no best-known score (no chao/bks.csv on the data search path, or no row for them): "
            "their BKS figures are n/a and the BKS columns cover the others only. Scores are still checked against "
            "the trivial bound, and exact solvers' bounds and optima are reported.\n";
  }
  auto list = [&text](const std::string& title, const std::vector<std::string>& items) {
    text += "\n" + title + " (" + std::to_string(items.size()) + ")";
    for (std::size_t k = 0; k < items.size(); ++k) text += (k == 0 ? ": " : ", ") + items[k];
    text += "\n";
  };
  if (!report.per_seed.empty()) list("Runs at the BKS, per seed", report.per_seed);
  list("Below the BKS", report.misses);
  list("Above an unproven BKS", report.improvements);
  list("Violations (above a proven optimum or the trivial bound; a bound or proven optimum below the BKS)",
       report.violations);
  // A heuristic's bound is the trivial one (every reachable target): listing it per instance says nothing.
  if (is_exact_solver(solver)) {
    if (!report.newly_proven.empty()) {
      list("Proven optimal here, not marked proven in the BKS file", report.newly_proven);
    }
    if (!report.open_bounds.empty()) list("Not proven: best score <= tightest bound", report.open_bounds);
  }
  if (!report.cut_short.empty()) list("Cut short by SIGINT (not results)", report.cut_short);
  return text;
}

std::string benchmark_gap_chart(const BenchmarkReport& report, const std::string& solver) {
  BarChart chart;
  chart.title = "Chao benchmark: gap to the best-known score per set (" + solver + ")" +
                (report.cut_short.empty() ? "" : " - INTERRUPTED, partial");
  chart.x_label = "set";
  chart.y_label = "gap to BKS (%)";
  chart.series = {"mean gap", "worst gap"};
  chart.values.assign(2, {});
  for (const SetSummary& s : report.sets) {
    chart.categories.push_back(s.label);
    chart.values[0].push_back(s.mean_gap_percent);
    chart.values[1].push_back(s.worst_gap_percent);
  }
  return svg_bar_chart(chart);
}

}  // namespace uavcover
