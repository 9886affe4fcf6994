#include "experiments/readings_shard.h"

#include <fstream>
#include <sstream>

#include "instances/input_error.h"

namespace uavcover {

namespace {
constexpr const char* kFormat = "uavcover-readings-shard/1";
}  // namespace

std::string readings_shard_json(const ReadingsShardManifest& manifest) {
  const nlohmann::json json = {
      {"format", kFormat},
      {"shard", {{"index", manifest.shard.index}, {"count", manifest.shard.count}}},
      {"sweep", manifest.sweep},
      {"status", manifest.status},
      {"wall_s", manifest.wall_s},
  };
  return json.dump(2) + "\n";
}

ReadingsShardManifest read_readings_shard(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path.string(), "cannot be read: not the folder of a `reproduce --readings --shard` run, or "
                                    "one whose run never started");
  }
  std::ostringstream text;
  text << in.rdbuf();
  ReadingsShardManifest manifest;
  try {
    const nlohmann::json json = nlohmann::json::parse(text.str());
    const std::string format = json.at("format").get<std::string>();
    if (format != kFormat) {
      throw InputError(path.string(), "format must be " + std::string(kFormat) + ", got '" + format + "'");
    }
    manifest.shard.index = json.at("shard").at("index").get<int>();
    manifest.shard.count = json.at("shard").at("count").get<int>();
    manifest.sweep = json.at("sweep");
    manifest.status = json.at("status").get<std::string>();
    manifest.wall_s = json.at("wall_s").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string(), std::string("not a valid readings shard manifest: ") + e.what());
  }
  if (manifest.shard.count < 1 || manifest.shard.index < 1 || manifest.shard.index > manifest.shard.count) {
    throw InputError(path.string(), "shard must be i/N with 1 <= i <= N, got " + std::to_string(manifest.shard.index) +
                                        "/" + std::to_string(manifest.shard.count));
  }
  if (manifest.status != "running" && manifest.status != "complete" && manifest.status != "interrupted") {
    throw InputError(path.string(), "status must be running, complete or interrupted, got '" + manifest.status + "'");
  }
  return manifest;
}

}  // namespace uavcover
