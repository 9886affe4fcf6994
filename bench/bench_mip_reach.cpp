// How far the exact MIP reaches on subsampled ch150 (docs/mip.md), and what each cut family is
// worth. Not a Google Benchmark: each "measurement" is a proof under a time limit.
//
//   bench_mip_reach                 quick look: m=2, FR=CD/2, seed 1, K = 10, 15, 20; 10 s limit
//   bench_mip_reach --full          m in {2,3}, FR in {CD/2, CD}, seeds 1..5, K = 10, 15, 20, ...
//                                   until the score phase is not proven within the limit (60 s)
//   bench_mip_reach --ablation      cut families on/off on a fixed set of instances (arc model alone)
//   options: --limit S, --step K, --kmax K, --seeds N, --m M, --range R (one fleet / range only),
//            --score-only (no distance phase: a run ends as soon as the score is proven),
//            --until-distance-fails (stop a series at the first K whose distance phase is not proven)
// Output: one CSV line per run on stdout, a summary at the end. Run it alone: it takes the CPU.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "instances/loader.h"
#include "solvers/mip/mip_solver.h"
#include "solvers/registry.h"

namespace {

using namespace uavcover;

struct Run {
  bool score_proven = false;
  bool distance_proven = false;
  double time_s = 0.0;
  double score_time_s = 0.0;
  long long nodes = 0;
  Score score = 0;
  double bound = 0.0;
  double root_lp = 0.0;
  double root_after_cuts = 0.0;
  long long connectivity = 0;
  long long incompatibility = 0;
};

double number(const nlohmann::json& value) { return value.is_number() ? value.get<double>() : -1.0; }

Run solve(const Instance& instance, const MipParams& params, double limit_s) {
  SolveContext context;
  context.deadline = Deadline(limit_s);
  const SolveResult result = make_mip_solver(params, mip_warm_start(params))->solve(instance, context);
  const nlohmann::json& d = result.stats.details;
  Run run;
  run.score_proven = result.stats.optimal;
  run.distance_proven = d["phase"]["distance"].value("proven", false);
  run.time_s = result.stats.time_s;
  run.score_time_s = number(d["phase"]["score"].value("time_s", nlohmann::json()));
  run.nodes = result.stats.iterations;
  run.score = objective(instance, result.solution).score;
  run.bound = result.stats.bound.value_or(-1.0);
  run.root_lp = number(d.value("root_lp_bound", nlohmann::json()));
  run.root_after_cuts = number(d["phase"]["score"].value("root_after_cuts", nlohmann::json()));
  run.connectivity = d["cuts"].value("connectivity", 0LL);
  run.incompatibility = d["cuts"].value("incompatibility", 0LL);
  return run;
}

Instance ch150(int targets, int uavs, const std::string& range, Seed seed) {
  LoadOptions load;
  load.uavs = uavs;
  load.range = range;
  load.subsample = targets;
  load.subsample_seed = seed;
  return load_instance("ch150", load);
}

void print_header() {
  std::printf("variant,K,m,FR,seed,score_proven,distance_proven,score,bound,time_s,score_time_s,nodes,"
              "root_lp,root_after_cuts,connectivity_cuts,incompatibility_cuts\n");
}

void print_run(const char* variant, int k, int m, const std::string& range, Seed seed, const Run& r) {
  std::printf("%s,%d,%d,%s,%llu,%d,%d,%lld,%.1f,%.2f,%.2f,%lld,%.3f,%.3f,%lld,%lld\n", variant, k, m,
              range.c_str(), static_cast<unsigned long long>(seed), r.score_proven ? 1 : 0,
              r.distance_proven ? 1 : 0, static_cast<long long>(r.score), r.bound, r.time_s,
              r.score_time_s, r.nodes, r.root_lp, r.root_after_cuts, r.connectivity, r.incompatibility);
  std::fflush(stdout);
}

int reach(bool full, double limit_s, int step, int k_max, int seeds, int only_m, const std::string& only_range,
          bool score_only, bool until_distance_fails) {
  std::vector<int> fleet = full ? std::vector<int>{2, 3} : std::vector<int>{2};
  std::vector<std::string> ranges = full ? std::vector<std::string>{"CD/2", "CD"} : std::vector<std::string>{"CD/2"};
  if (only_m > 0) fleet = {only_m};
  if (!only_range.empty()) ranges = {only_range};
  print_header();
  std::vector<std::string> summary;
  for (int m : fleet) {
    for (const std::string& range : ranges) {
      for (Seed seed = 1; seed <= static_cast<Seed>(seeds); ++seed) {
        int score_reach = 0;
        int distance_reach = 0;
        for (int k = 10; k <= k_max; k += step) {
          MipParams params;
          params.distance_phase = !score_only;
          const Run run = solve(ch150(k, m, range, seed), params, limit_s);
          print_run("default", k, m, range, seed, run);
          if (!run.score_proven) break;
          score_reach = k;
          if (run.distance_proven) distance_reach = k;
          if (until_distance_fails && !run.distance_proven) break;
        }
        summary.push_back("m=" + std::to_string(m) + " FR=" + range + " seed=" + std::to_string(seed) +
                          ": score proven up to K=" + std::to_string(score_reach) +
                          ", distance proven up to K=" + std::to_string(distance_reach));
      }
    }
  }
  std::printf("# reach (time limit %.0f s per run, K step %d)\n", limit_s, step);
  for (const std::string& line : summary) std::printf("# %s\n", line.c_str());
  return 0;
}

int ablation(double limit_s) {
  struct Variant {
    const char* name;
    MipParams params;
  };
  std::vector<Variant> variants;
  MipParams base;
  base.distance_phase = false;  // the cuts are judged on the score proof
  // ... of the arc model alone: the cuts live there, and the route bound would close these cases
  // before branch-and-cut starts.
  base.route_bound = false;
  base.route_enumeration = false;
  variants.push_back({"default", base});
  MipParams with_cbc = base;
  with_cbc.cbc_cuts = true;
  variants.push_back({"with-cbc-cuts", with_cbc});
  MipParams no_connectivity = base;
  no_connectivity.connectivity_cuts = false;
  variants.push_back({"no-connectivity", no_connectivity});
  MipParams no_incompatibility = base;
  no_incompatibility.incompatibility_cuts = false;
  variants.push_back({"no-incompatibility", no_incompatibility});
  MipParams none = base;
  none.connectivity_cuts = false;
  none.incompatibility_cuts = false;
  none.cbc_cuts = false;
  variants.push_back({"no-cuts", none});

  struct Case {
    int k;
    int m;
    const char* range;
    Seed seed;
  };
  const std::vector<Case> cases = {{25, 2, "CD/2", 1}, {25, 3, "CD/2", 2}, {25, 2, "CD", 3},
                                   {30, 2, "CD/2", 4}, {30, 3, "CD", 5},   {35, 2, "CD/2", 6}};
  print_header();
  std::map<std::string, std::pair<double, int>> totals;
  for (const Case& c : cases) {
    const Instance instance = ch150(c.k, c.m, c.range, c.seed);
    for (const Variant& v : variants) {
      const Run run = solve(instance, v.params, limit_s);
      print_run(v.name, c.k, c.m, c.range, c.seed, run);
      totals[v.name].first += run.time_s;
      totals[v.name].second += run.score_proven ? 1 : 0;
    }
  }
  for (const auto& [name, total] : totals) {
    std::printf("# %s: total time %.1f s, proven %d of %zu\n", name.c_str(), total.first, total.second,
                cases.size());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  bool full = std::getenv("UAVCOVER_MIP_REACH_FULL") != nullptr;
  bool run_ablation = false;
  double limit_s = -1.0;
  int step = 5;
  int k_max = -1;
  int seeds = -1;
  int only_m = -1;
  std::string only_range;
  bool score_only = false;
  bool until_distance_fails = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() { return i + 1 < argc ? std::atof(argv[++i]) : 0.0; };
    if (arg == "--full") full = true;
    else if (arg == "--ablation") run_ablation = true;
    else if (arg == "--limit") limit_s = value();
    else if (arg == "--step") step = static_cast<int>(value());
    else if (arg == "--kmax") k_max = static_cast<int>(value());
    else if (arg == "--seeds") seeds = static_cast<int>(value());
    else if (arg == "--m") only_m = static_cast<int>(value());
    else if (arg == "--range" && i + 1 < argc) only_range = argv[++i];
    else if (arg == "--score-only") score_only = true;
    else if (arg == "--until-distance-fails") until_distance_fails = true;
    else {
      std::fprintf(stderr, "usage: %s [--full | --ablation] [--limit S] [--step K] [--kmax K] [--seeds N] [--m M] [--range R] [--score-only] [--until-distance-fails]\n", argv[0]);
      return 2;
    }
  }
  try {
    if (run_ablation) return ablation(limit_s > 0 ? limit_s : 60.0);
    if (limit_s <= 0) limit_s = full ? 60.0 : 10.0;
    if (k_max <= 0) k_max = full ? 150 : 20;
    if (seeds <= 0) seeds = full ? 5 : 1;
    if (step <= 0) step = 5;
    return reach(full, limit_s, step, k_max, seeds, only_m, only_range, score_only, until_distance_fails);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "error: %s\n", error.what());
    return 2;
  }
}
