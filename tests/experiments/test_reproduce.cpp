#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "experiments/paper_tables.h"
#include "experiments/readings.h"
#include "experiments/reproduce.h"
#include "instances/input_error.h"
#include "reports/csv.h"
#include "tests/benchmark_data.h"

namespace uavcover {
namespace {

namespace fs = std::filesystem;

TEST(PaperTables, RowsAreThePapersAndTable5FollowsTheText) {
  EXPECT_EQ(paper_table(3).rows.size(), 8U);
  EXPECT_EQ(paper_table(4).rows.back().uavs, 14);
  EXPECT_DOUBLE_EQ(paper_table(4).range_factor, 0.5);
  const PaperTable& table5 = paper_table(5);
  EXPECT_DOUBLE_EQ(table5.range_factor, 2.0);
  EXPECT_EQ(table5.rows.size(), 6U);
  EXPECT_THROW(paper_table(6), std::invalid_argument);
  EXPECT_EQ(parse_table_list("all"), (std::vector<int>{3, 4, 5}));
  EXPECT_THROW(parse_table_list("7"), std::invalid_argument);
}

TEST(PaperTables, TheCompiledInFiguresAreTheTranscribedFile) {
  // Spot checks against the paper's Tables 3 and 4 and its Sec. 5.3 text.
  const PaperRow& t3_9 = paper_table(3).rows[5];
  EXPECT_EQ(t3_9.uavs, 9);
  EXPECT_EQ(t3_9.nn_percent, 92.0);
  EXPECT_EQ(t3_9.mmas_percent, 100.0);
  EXPECT_EQ(t3_9.source, "table 3");
  EXPECT_EQ(paper_table(3).rows[0].mmas_percent, 28.0);
  EXPECT_EQ(paper_table(4).rows.back().nn_percent, 41.0);
  EXPECT_EQ(paper_table(4).rows[1].mmas_percent, 29.0);
  const PaperTable& t5 = paper_table(5);
  for (const PaperRow& row : t5.rows) {
    EXPECT_EQ(std::isnan(row.mmas_percent), row.uavs != 4) << row.uavs;
    if (row.uavs == 4) {
      EXPECT_EQ(row.nn_percent, 96.0);
      EXPECT_EQ(row.source, "text");
    }
  }
  // The binary's copy is the file in the tree, cell by cell.
  std::ifstream file(fs::path(UAVCOVER_SOURCE_DIR) / "experiments/data/karakaya2014_figures.csv");
  std::stringstream text;
  text << file.rdbuf();
  const std::vector<PaperTable> from_file = paper_tables_from_csv(text.str(), "karakaya2014_figures.csv");
  ASSERT_EQ(from_file.size(), paper_tables().size());
  int figures = 0;
  for (std::size_t t = 0; t < from_file.size(); ++t) {
    ASSERT_EQ(from_file[t].rows.size(), paper_tables()[t].rows.size());
    for (std::size_t r = 0; r < from_file[t].rows.size(); ++r) {
      const PaperRow& a = from_file[t].rows[r];
      const PaperRow& b = paper_tables()[t].rows[r];
      EXPECT_EQ(std::isnan(a.mmas_percent), std::isnan(b.mmas_percent));
      if (!std::isnan(a.mmas_percent)) {
        EXPECT_EQ(a.mmas_percent, b.mmas_percent);
        EXPECT_EQ(a.nn_percent, b.nn_percent);
        ++figures;
      }
    }
  }
  EXPECT_EQ(figures, 17);  // 8 + 8 table rows and the FR = 2CD text
}

std::string figures_error(const std::string& rows) {
  try {
    paper_tables_from_csv("# a comment\ntable,range,uavs,nn_percent,mmas_percent,source\n" + rows, "f.csv");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(PaperTables, MalformedFiguresAreRejectedNamingTheLine) {
  EXPECT_EQ(figures_error("3,CD,9,92,100,table 3\n"), "");
  EXPECT_NE(figures_error("6,CD,9,92,100,x\n").find("f.csv:3"), std::string::npos) << figures_error("6,CD,9,92,100,x\n");
  EXPECT_NE(figures_error("3,CD/2,9,92,100,x\n").find("range"), std::string::npos);
  EXPECT_NE(figures_error("3,CD,8,92,100,x\n").find("no row for 8"), std::string::npos);
  EXPECT_NE(figures_error("3,CD,9,92,120,x\n").find("[0, 100]"), std::string::npos);
  EXPECT_NE(figures_error("3,CD,9,nan,100,x\n"), "");
  EXPECT_NE(figures_error("3,CD,9,92\n"), "");
}

TEST(PaperTables, MeanAbsoluteErrorSkipsMissingFigures) {
  const double nan = std::nan("");
  int rows = 0;
  EXPECT_DOUBLE_EQ(mean_absolute_error({80.0, 50.0, 10.0}, {85.0, nan, 12.0}, &rows), 3.5);
  EXPECT_EQ(rows, 2);
  EXPECT_TRUE(std::isnan(mean_absolute_error({1.0}, {nan}, &rows)));
  EXPECT_EQ(rows, 0);
}

TEST(Readings, NamesParseBackAndBadReadingsAreRejected) {
  const std::vector<PaperReading> ofat = reading_set("ofat");
  ASSERT_FALSE(ofat.empty());
  EXPECT_EQ(ofat.front().name(), "default");
  std::set<std::string> names;
  for (const PaperReading& reading : ofat) {
    EXPECT_TRUE(names.insert(reading.name()).second) << reading.name();
    EXPECT_EQ(parse_reading(reading.name()).name(), reading.name());
  }
  EXPECT_EQ(reading_set("combinations").size(), 16U);
  const PaperReading reading = parse_reading("deposit=own-route+distances=floor+alpha=0+nn-rule=nearest-then-home");
  EXPECT_EQ(reading.command_line(), "--deposit own-route --distances floor --alpha 0 --nn-rule nearest-then-home");
  SolverOptions options;
  DistanceConvention distances = DistanceConvention::real;
  apply_reading(reading, options, distances);
  EXPECT_EQ(options.mmas.deposit, MmasDeposit::own_route);
  EXPECT_EQ(options.mmas.alpha, 0.0);
  EXPECT_EQ(options.nn.rule, NnRule::nearest_then_home);
  EXPECT_EQ(distances, DistanceConvention::floor);
  EXPECT_THROW(parse_reading("rho=0.5"), std::invalid_argument);  // not a reading of the text
  EXPECT_THROW(parse_reading("deposit"), std::invalid_argument);
  EXPECT_THROW(parse_reading("deposit=some"), std::invalid_argument);
  EXPECT_THROW(parse_reading("alpha=-1"), std::invalid_argument);
  EXPECT_THROW(parse_reading("deposit=all-ants+pheromone-update=every-ant"), std::invalid_argument);
  EXPECT_THROW(reading_set(""), std::invalid_argument);
  EXPECT_THROW(paper_reading_preset("best"), std::invalid_argument);
  EXPECT_EQ(paper_reading_preset("default").name(), "default");
  EXPECT_NO_THROW(parse_reading(paper_reading_preset("closest").name()));
}

TEST(Readings, TinySweepRanksEveryReadingAndSharesUnchangedMmasRuns) {
  UAVCOVER_NEED_INSTANCE("ch150");
  const fs::path out = fs::temp_directory_path() / "uavcover-readings-test";
  fs::remove_all(out);
  ReadingsOptions options;
  options.readings = reading_set("default,nn-rule=nearest-then-home,distances=floor");
  options.runs = 2;
  options.threads = 2;
  options.solver_options.mmas.ants = 3;  // a smoke test: the readings keep these
  options.solver_options.mmas.iterations = 2;
  const std::string text = sweep_readings(options, out.string());
  for (const char* name : {"readings.md", "readings.svg", "readings_rows.csv", "runs.csv", "pheromone1.svg"}) {
    EXPECT_TRUE(fs::exists(out / name)) << name;
  }
  EXPECT_NE(text.find("--nn-rule nearest-then-home"), std::string::npos) << text;
  const CsvTable runs = read_csv_file(out / "runs.csv");
  // 17 rows (Tables 3 and 4, FR = 2CD with 4 UAVs). NN: 3 configurations once each; MMAS: the
  // nn-rule reading shares the defaults' runs, so 2 configurations x 2 seeds.
  EXPECT_EQ(runs.rows.size(), 17U * (3 + 2 * 2));
  const CsvTable rows = read_csv_file(out / "readings_rows.csv");
  EXPECT_EQ(rows.rows.size(), 17U * 3);
  fs::remove_all(out);
}

std::string file_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// readings.md without what differs between runs: the wall time and the "MMAS time s" column.
std::string without_times(const std::string& markdown) {
  std::string text = std::regex_replace(markdown, std::regex("wall time [0-9.]+ s[^.]*"), "wall time ?");
  return std::regex_replace(text, std::regex("\\| *[0-9.na/]+ \\|\n"), "| ? |\n");
}

// runs.csv without its time_s column.
std::vector<std::vector<std::string>> runs_without_times(const fs::path& path) {
  CsvTable table = read_csv_file(path);
  const std::size_t time = table.column("time_s");
  table.rows.insert(table.rows.begin(), table.header);
  for (auto& row : table.rows) row.erase(row.begin() + static_cast<std::ptrdiff_t>(time));
  return table.rows;
}

TEST(Readings, TwoShardsMergedAreTheUnshardedSweepAndMissingOrDuplicateShardsAreRefused) {
  UAVCOVER_NEED_INSTANCE("ch150");
  const fs::path root = fs::temp_directory_path() / "uavcover-readings-shard-test";
  fs::remove_all(root);
  ReadingsOptions options;
  // Shard 1 holds readings 1 and 3, shard 2 reading 2, which shares reading 1's MMAS runs: the
  // merge must list them once, under both readings, as the unsharded sweep does.
  options.readings = reading_set("default,nn-rule=nearest-then-home,distances=floor");
  options.runs = 1;
  options.threads = 2;
  options.solver_options.mmas.ants = 3;
  options.solver_options.mmas.iterations = 3;
  sweep_readings(options, (root / "whole").string());
  for (int index : {1, 2}) {
    ReadingsOptions shard = options;
    shard.shard = Shard{index, 2};
    sweep_readings(shard, (root / ("shard" + std::to_string(index))).string());
    EXPECT_TRUE(fs::exists(root / ("shard" + std::to_string(index)) / "shard.json"));
  }
  EXPECT_EQ(read_csv_file(root / "shard2" / "readings_rows.csv").rows.size(), 17U);  // one reading

  const std::string shard1 = (root / "shard1").string(), shard2 = (root / "shard2").string();
  merge_readings(options, {shard2, shard1}, (root / "merged").string());
  for (const char* name : {"readings_rows.csv", "readings.svg", "pheromone1.svg", "pheromone2.svg"}) {
    EXPECT_EQ(file_text(root / "merged" / name), file_text(root / "whole" / name)) << name;
  }
  EXPECT_EQ(without_times(file_text(root / "merged" / "readings.md")),
            without_times(file_text(root / "whole" / "readings.md")));
  EXPECT_EQ(runs_without_times(root / "merged" / "runs.csv"), runs_without_times(root / "whole" / "runs.csv"));

  // Refusals name the problem on one line and create no folder.
  const auto refusal = [&](const std::vector<std::string>& shards, const ReadingsOptions& merge_options) {
    const fs::path out = root / "refused";
    std::string message;
    try {
      merge_readings(merge_options, shards, out.string());
    } catch (const std::invalid_argument& e) {
      message = e.what();
    }
    EXPECT_FALSE(fs::exists(out));
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    return message;
  };
  EXPECT_NE(refusal({shard1}, options).find("shard 2/2 is missing"), std::string::npos);
  fs::copy(root / "shard1", root / "shard1-copy");
  EXPECT_NE(refusal({shard1, (root / "shard1-copy").string(), shard2}, options).find("shard 1/2 is given twice"),
            std::string::npos);
  ReadingsOptions other_runs = options;
  other_runs.runs = 2;
  EXPECT_NE(refusal({shard1, shard2}, other_runs).find("belongs to another sweep: its runs differ"),
            std::string::npos);
  // A runs.csv that lost its last run (an edit, a partial copy).
  const std::string runs = file_text(root / "shard1" / "runs.csv");
  std::ofstream(root / "shard1-copy" / "runs.csv", std::ios::binary)
      << runs.substr(0, runs.rfind('\n', runs.size() - 2) + 1);
  EXPECT_NE(refusal({(root / "shard1-copy").string(), shard2}, options).find("lack 1 run(s) of the sweep"),
            std::string::npos);
  // A shard the scheduler killed still says running.
  const std::string manifest = file_text(root / "shard2" / "shard.json");
  std::ofstream(root / "shard2" / "shard.json", std::ios::binary)
      << std::regex_replace(manifest, std::regex("\"complete\""), "\"running\"");
  EXPECT_NE(refusal({shard1, shard2}, options).find("did not finish"), std::string::npos);
  fs::remove_all(root);
}

TEST(Reproduce, QuickTable3WritesEveryOutputAndMmasNeverTrailsNn) {
  UAVCOVER_NEED_INSTANCE("ch150");
  const fs::path out = fs::temp_directory_path() / "uavcover-reproduce-test";
  fs::remove_all(out);
  ReproduceOptions options;
  options.tables = {3};
  options.quick = true;
  options.threads = 2;
  const std::string text = reproduce_paper(options, out.string());
  EXPECT_NE(text.find("Table 3"), std::string::npos);
  for (const char* name : {"table3.md", "table3.svg", "runs.csv", "index.html"}) {
    EXPECT_TRUE(fs::exists(out / name)) << name;
  }
  const CsvTable runs = read_csv_file(out / "runs.csv");
  EXPECT_EQ(runs.rows.size(), 8U * (1 + 2));  // 8 rows: NN once, MMAS with 2 seeds (quick)
  std::map<std::string, int> nn_covered;
  for (std::size_t r = 0; r < runs.rows.size(); ++r) {
    if (runs.at(r, "solver") == "nn") nn_covered[runs.at(r, "uavs")] = std::stoi(runs.at(r, "covered"));
  }
  for (std::size_t r = 0; r < runs.rows.size(); ++r) {
    if (runs.at(r, "solver") != "mmas") continue;
    EXPECT_GE(std::stoi(runs.at(r, "covered")), nn_covered.at(runs.at(r, "uavs"))) << "row " << r;
  }
  fs::remove_all(out);
}

}  // namespace
}  // namespace uavcover
