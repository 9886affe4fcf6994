#pragma once
// shard.json, written by `uavcover reproduce --readings SET --shard i/N` beside the shard's
// runs.csv: which slice of which sweep the folder holds and whether it ended. It says "running"
// from before the first run until the shard ends, so that a shard the scheduler killed cannot pass
// for a finished one; `reproduce --readings SET --merge DIR...` refuses shards that do not add up
// to the sweep its own flags describe.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "experiments/shard.h"

namespace uavcover {

struct ReadingsShardManifest {
  Shard shard;
  // What makes shards parts of one sweep: the whole reading set in order, runs, NN only, the
  // instance and the solver options the readings start from (readings_sweep_identity).
  nlohmann::json sweep;
  std::string status = "running";  // "running", "complete" or "interrupted"
  double wall_s = 0.0;
};

std::string readings_shard_json(const ReadingsShardManifest& manifest);
// Throws InputError naming the file when it is missing, malformed or not a readings shard's.
ReadingsShardManifest read_readings_shard(const std::filesystem::path& path);

}  // namespace uavcover
