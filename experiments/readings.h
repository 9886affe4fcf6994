#pragma once
// `uavcover reproduce --readings`: the paper's MMAS and NN under every reading of the gaps its text
// leaves open (docs/mmas.md), run on the paper's rows and ranked by the mean absolute error against
// the published figures (docs/reproduction.md, "Which reading comes closest").
#include <atomic>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "experiments/shard.h"
#include "instances/distance_convention.h"
#include "models/types.h"
#include "solvers/options.h"

namespace uavcover {

// One flag of a reading, as the command line spells it without the dashes: {"deposit", "own-route"}.
struct ReadingSetting {
  std::string flag;
  std::string value;
};

struct PaperReading {
  std::vector<ReadingSetting> settings;  // none: today's defaults
  // "default", or the settings as flag=value joined by '+' ("deposit=own-route+distances=floor").
  std::string name() const;
  std::string command_line() const;  // "--deposit own-route --distances floor"
};

// The flags a reading may set: pheromone-update, tau-min-schedule, tau-max-rule, trails, deposit,
// heuristic, alpha, distances, nn-rule.
std::vector<std::string> reading_flags();

// Applies every setting (validated by the options' own parsers); throws std::invalid_argument
// naming a flag a reading cannot set or a bad value.
void apply_reading(const PaperReading& reading, SolverOptions& options, DistanceConvention& distances);

// "default", a named preset ("closest"), or flag=value settings joined by '+'. Throws
// std::invalid_argument.
PaperReading parse_reading(const std::string& text);

// A named preset: "default" (no settings) or "closest" (the reading the sweep found closest to
// the paper's Tables 3 and 4). Throws std::invalid_argument naming the presets.
PaperReading paper_reading_preset(const std::string& name);
std::vector<std::string> paper_reading_preset_names();

// "ofat": the defaults and every other value of every flag, one at a time; "combinations": the
// products of the flags that moved the result most; otherwise a comma-separated list of readings
// (parse_reading). Throws std::invalid_argument.
std::vector<PaperReading> reading_set(const std::string& spec);

struct ReadingsOptions {
  std::vector<PaperReading> readings;
  int runs = 10;  // MMAS seeds 1..runs per row
  int threads = 1;
  std::string instance = "ch150";
  std::string data_dir;
  SolverOptions solver_options;  // the readings change these
  bool band = true;  // also trace one run of the defaults and of the closest reading
  bool nn_only = false;  // NN alone (milliseconds per row): the readings ranked by NN's error
  // A cluster's slice: only the readings at 1-based positions k of the set with
  // (k - 1) mod N + 1 == i, each with all its runs, and no band (merge_readings traces it).
  std::optional<Shard> shard;
  const std::atomic<bool>* stop_flag = nullptr;
};

using ReadingsProgress = std::function<void(std::size_t done, std::size_t total)>;

// Runs NN and MMAS for every reading on the rows of Tables 3 and 4 and the FR = 2CD row the text
// reports; MMAS runs that several readings share (readings that only change NN) run once. Writes
// DIR/readings.md (the ranking), DIR/readings.svg (its chart), DIR/readings_rows.csv (every row of
// every reading beside the paper's figure), DIR/runs.csv (every run) and, with `band`,
// DIR/pheromone1.svg and pheromone2.svg: tau_min, tau_max and the trails' spread per iteration of
// one run (seed 1, FR = CD, 5 UAVs) under the defaults and under the closest reading. Returns the
// Markdown. With `shard`, the same files for the shard's readings alone, and DIR/shard.json
// (experiments/readings_shard.h). Throws std::invalid_argument for a shard that holds no reading.
std::string sweep_readings(const ReadingsOptions& options, const std::string& out_dir,
                           const ReadingsProgress& progress = {});

// The shards' folders of one sweep put together: the same readings.md, readings.svg,
// readings_rows.csv, runs.csv and pheromone figures as `sweep_readings(options)` unsharded would
// write, apart from run times (the band's two runs are run here). Before anything is created,
// throws std::invalid_argument (one line naming every problem) when a shard is missing, given
// twice, did not finish, belongs to another sweep than `options` describe, or lacks runs, and
// InputError for a folder without shard.json or with a malformed runs.csv.
std::string merge_readings(const ReadingsOptions& options, const std::vector<std::string>& shard_dirs,
                           const std::string& out_dir);

// What shards of one sweep share (the reading set, runs, NN only, instance, solver options), as
// recorded in each shard's shard.json.
nlohmann::json readings_sweep_identity(const ReadingsOptions& options);

}  // namespace uavcover
