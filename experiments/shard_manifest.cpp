#include "experiments/shard_manifest.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "instances/input_error.h"
#include "reports/text_format.h"
#include "solvers/registry.h"

namespace uavcover {

namespace fs = std::filesystem;

namespace {

constexpr const char* kFormat = "uavcover-shard/1";

std::string shard_text(const Shard& shard) { return std::to_string(shard.index) + "/" + std::to_string(shard.count); }

std::string describe(const ShardFolder& shard) {
  return "shard " + shard_text(shard.manifest.shard) + " (" + shard.folder + ")";
}

// "a, b, c and 4 more": enough names to find the shard's instances without flooding the message.
std::string some_names(const std::vector<std::string>& names) {
  constexpr std::size_t kShown = 5;
  std::string text;
  for (std::size_t k = 0; k < std::min(kShown, names.size()); ++k) text += (k == 0 ? "" : ", ") + names[k];
  if (names.size() > kShown) text += " and " + std::to_string(names.size() - kShown) + " more";
  return text;
}

// The first parameter two shards set differently: "stall_iterations 300, not 0".
std::string parameter_difference(const nlohmann::json& mine, const nlohmann::json& first) {
  if (mine.is_object() && first.is_object()) {
    for (const auto& [key, value] : mine.items()) {
      const auto other = first.find(key);
      if (other == first.end()) return key + " " + value.dump() + ", not set";
      if (*other != value) return key + " " + value.dump() + ", not " + other->dump();
    }
    for (const auto& [key, value] : first.items()) {
      if (!mine.contains(key)) return key + " not set, not " + value.dump();
    }
  }
  return mine.dump() + ", not " + first.dump();
}

std::string set_text(const std::vector<int>& sets) {
  std::string text;
  for (int set : sets) text += (text.empty() ? "" : ",") + std::to_string(set);
  return text;
}

}  // namespace

ShardManifest start_manifest(const BenchmarkOptions& options, const std::vector<ChaoEntry>& instances) {
  ShardManifest manifest;
  manifest.shard = options.shard;
  manifest.sets = options.sets;
  manifest.solver = options.solver;
  manifest.runs = options.runs;
  manifest.first_seed = options.first_seed;
  manifest.parameters = make_solver(options.solver, options.solver_options)->parameters();
  manifest.time_limit_s = options.time_limit_s;
  for (const ChaoEntry& entry : instances) manifest.instances.push_back(entry.name);
  return manifest;
}

void finish_manifest(ShardManifest& manifest, const std::vector<BenchmarkRun>& runs,
                     const std::vector<BenchmarkFailure>& failures, bool stopped) {
  std::map<std::string, int> done_runs;
  for (const BenchmarkRun& run : runs) ++done_runs[run.instance];
  manifest.finished.clear();
  for (const std::string& name : manifest.instances) {
    if (done_runs[name] == manifest.runs) manifest.finished.push_back(name);
  }
  manifest.failures = failures;
  manifest.status = !failures.empty() ? "failed" : stopped ? "interrupted" : "complete";
}

std::string shard_manifest_json(const ShardManifest& manifest) {
  nlohmann::json failures = nlohmann::json::array();
  for (const BenchmarkFailure& failure : manifest.failures) {
    failures.push_back({{"instance", failure.instance}, {"run", failure.run}, {"error", failure.error}});
  }
  const nlohmann::json json = {
      {"format", kFormat},
      {"shard", {{"index", manifest.shard.index}, {"count", manifest.shard.count}}},
      {"sets", manifest.sets},
      {"solver", manifest.solver},
      {"runs", manifest.runs},
      {"first_seed", manifest.first_seed},
      {"time_limit_s", manifest.time_limit_s},
      {"parameters", manifest.parameters},
      {"status", manifest.status},
      {"instances", manifest.instances},
      {"finished", manifest.finished},
      {"failures", failures},
  };
  return json.dump(2) + "\n";
}

ShardManifest read_shard_manifest(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  ShardManifest manifest;
  try {
    const nlohmann::json json = nlohmann::json::parse(text.str());
    if (json.at("format").get<std::string>() != kFormat) {
      throw InputError(path.string(), "format must be " + std::string(kFormat) + ", got '" +
                                          json.at("format").get<std::string>() + "'");
    }
    manifest.shard.index = json.at("shard").at("index").get<int>();
    manifest.shard.count = json.at("shard").at("count").get<int>();
    manifest.sets = json.at("sets").get<std::vector<int>>();
    manifest.solver = json.at("solver").get<std::string>();
    manifest.runs = json.at("runs").get<int>();
    // Manifests from before --seed reached the benchmark ran seeds 1..runs.
    manifest.first_seed = json.value("first_seed", Seed{1});
    manifest.time_limit_s = json.at("time_limit_s").get<double>();
    if (json.contains("parameters")) manifest.parameters = json.at("parameters");
    manifest.status = json.at("status").get<std::string>();
    manifest.instances = json.at("instances").get<std::vector<std::string>>();
    manifest.finished = json.at("finished").get<std::vector<std::string>>();
    for (const nlohmann::json& failure : json.at("failures")) {
      manifest.failures.push_back({failure.at("instance").get<std::string>(), failure.at("run").get<int>(),
                                   failure.at("error").get<std::string>()});
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string(), std::string("not a valid shard manifest: ") + e.what());
  }
  if (manifest.shard.count < 1 || manifest.shard.index < 1 || manifest.shard.index > manifest.shard.count) {
    throw InputError(path.string(), "shard must be i/N with 1 <= i <= N, got " + shard_text(manifest.shard));
  }
  if (manifest.runs < 1) throw InputError(path.string(), "runs must be at least 1");
  if (manifest.status != "running" && manifest.status != "complete" && manifest.status != "failed" &&
      manifest.status != "interrupted") {
    throw InputError(path.string(),
                     "status must be running, complete, failed or interrupted, got '" + manifest.status + "'");
  }
  return manifest;
}

ShardFolder read_shard_folder(const std::string& folder) {
  ShardFolder shard;
  shard.folder = folder;
  const fs::path manifest_path = fs::path(folder) / "shard.json";
  if (!fs::exists(manifest_path)) {
    throw InputError(manifest_path.string(),
                     "missing: not a benchmark output folder, or one whose run never started, so whether it "
                     "is complete cannot be told");
  }
  shard.manifest = read_shard_manifest(manifest_path);
  if (shard.manifest.status != "running") shard.runs = read_benchmark_csv(fs::path(folder) / "runs.csv");
  return shard;
}

std::vector<std::string> shard_completeness_problems(const std::vector<ShardFolder>& shards) {
  std::vector<std::string> problems;
  if (shards.empty()) return {"no shard folders given"};

  // Shards of one benchmark: the first one sets what the others must match.
  const ShardFolder& first = shards.front();
  for (const ShardFolder& shard : shards) {
    const ShardManifest& m = shard.manifest;
    std::string difference;
    if (m.solver != first.manifest.solver) difference = "solver " + m.solver + ", not " + first.manifest.solver;
    else if (m.sets != first.manifest.sets) {
      difference = "sets " + set_text(m.sets) + ", not " + set_text(first.manifest.sets);
    } else if (m.runs != first.manifest.runs) {
      difference = std::to_string(m.runs) + " run(s) per instance, not " + std::to_string(first.manifest.runs);
    } else if (m.first_seed != first.manifest.first_seed) {
      difference = "first seed " + std::to_string(m.first_seed) + ", not " + std::to_string(first.manifest.first_seed);
    } else if (m.time_limit_s != first.manifest.time_limit_s) {
      difference = "time limit " + format_shortest(m.time_limit_s) + " s, not " +
                   format_shortest(first.manifest.time_limit_s) + " s";
    } else if (!m.parameters.is_null() && !first.manifest.parameters.is_null() &&
               m.parameters != first.manifest.parameters) {
      difference = "solver parameters " + parameter_difference(m.parameters, first.manifest.parameters);
    } else if (m.shard.count != first.manifest.shard.count) {
      difference = std::to_string(m.shard.count) + " shards, not " + std::to_string(first.manifest.shard.count);
    }
    if (!difference.empty()) {
      problems.push_back(describe(shard) + " belongs to a different benchmark than " + describe(first) + ": " +
                         difference);
    }
  }
  if (!problems.empty()) return problems;  // the checks below assume one benchmark

  std::map<int, std::vector<const ShardFolder*>> by_index;
  for (const ShardFolder& shard : shards) by_index[shard.manifest.shard.index].push_back(&shard);
  const int count = first.manifest.shard.count;
  for (int index = 1; index <= count; ++index) {
    const auto found = by_index.find(index);
    if (found == by_index.end()) {
      problems.push_back("shard " + std::to_string(index) + "/" + std::to_string(count) +
                         " is missing: no folder given holds it");
    } else if (found->second.size() > 1) {
      problems.push_back("shard " + std::to_string(index) + "/" + std::to_string(count) + " is given twice: " +
                         found->second[0]->folder + " and " + found->second[1]->folder);
    }
  }

  for (const ShardFolder& shard : shards) {
    const ShardManifest& m = shard.manifest;
    if (m.status == "running") {
      problems.push_back(describe(shard) + " did not finish (shard.json still says running: killed, out of time " +
                         "or still running); none of its " + std::to_string(m.instances.size()) +
                         " instance(s) has a result: " + some_names(m.instances));
      continue;
    }
    if (m.status == "interrupted") {
      problems.push_back(describe(shard) + " was interrupted (Ctrl-C): its runs were cut short; run it again");
    }
    for (const BenchmarkFailure& failure : m.failures) {
      problems.push_back(describe(shard) + ": " + failure.instance + " run " + std::to_string(failure.run) +
                         " failed: " + failure.error);
    }
    // runs.csv must hold every run of every instance given and finished, and nothing else.
    const std::set<std::string> given(m.instances.begin(), m.instances.end());
    std::set<std::string> failed;
    for (const BenchmarkFailure& failure : m.failures) failed.insert(failure.instance);
    std::set<std::pair<std::string, int>> present;
    for (const BenchmarkRun& run : shard.runs) {
      present.insert({run.instance, run.run});
      if (given.count(run.instance) == 0) {
        problems.push_back(describe(shard) + ": runs.csv holds " + run.instance + ", which shard.json does not list");
      } else if (run.solver != m.solver) {
        problems.push_back(describe(shard) + ": runs.csv has a run of " + run.instance + " by " + run.solver +
                           ", but shard.json says " + m.solver);
      }
    }
    for (const std::string& name : m.instances) {
      if (failed.count(name) > 0) continue;
      for (int run = 1; run <= m.runs; ++run) {
        if (present.count({name, run}) == 0) {
          problems.push_back(describe(shard) + ": runs.csv has no run " + std::to_string(run) + " of " + name);
        }
      }
    }
  }
  return problems;
}

}  // namespace uavcover
