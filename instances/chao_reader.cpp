#include "instances/chao_reader.h"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <vector>

#include "instances/text_input.h"

namespace uavcover {

namespace {

using text::Line;
using text::quoted;
using text::Where;


struct Header {
  std::optional<std::int64_t> rows;
  std::optional<std::int64_t> vehicles;
  std::optional<double> tmax;
  int rows_line = 0;
  int vehicles_line = 0;
  int tmax_line = 0;
  bool complete() const { return rows && vehicles && tmax; }
};

void read_header_line(const Line& line, const std::string& file, Header& header) {
  const std::vector<std::string_view> fields = text::split_fields(line.text);
  if (fields.size() != 2) {
    throw InputError(file, line.number,
                     "expected a header line 'n <nodes>', 'm <vehicles>' or 'tmax <limit>', got " +
                         quoted(line.text));
  }
  const std::string key = text::to_upper(fields[0]);
  const Where where{file, line.number};
  const auto once = [&](int& seen_at) {
    if (seen_at != 0) {
      throw InputError(file, line.number,
                       "header '" + std::string(fields[0]) + "' given twice (first at line " +
                           std::to_string(seen_at) + ")");
    }
    seen_at = line.number;
  };
  if (key == "N") {
    once(header.rows_line);
    const std::int64_t rows = text::parse_integer(fields[1], where, "node count n");
    if (rows < 2) {
      throw InputError(file, line.number, "node count n must be at least 2 (both depots), got " + std::to_string(rows));
    }
    if (const std::string problem = instance_size_problem(rows, false); !problem.empty()) {
      throw InputError(file, line.number, "node count n " + std::to_string(rows) + ": " + problem);
    }
    header.rows = rows;
  } else if (key == "M") {
    once(header.vehicles_line);
    const std::int64_t vehicles = text::parse_integer(fields[1], where, "vehicle count m");
    if (vehicles < 1 || vehicles > 1000000) {
      throw InputError(file, line.number, "vehicle count m must be in [1, 1000000], got " + std::to_string(vehicles));
    }
    header.vehicles = vehicles;
  } else if (key == "TMAX") {
    once(header.tmax_line);
    const double tmax = text::parse_real(fields[1], where, "tmax");
    if (tmax <= 0.0) throw InputError(file, line.number, "tmax must be positive, got " + quoted(fields[1]));
    header.tmax = tmax;
  } else {
    throw InputError(file, line.number,
                     "unknown header " + quoted(fields[0]) + " (a Chao file starts with n, m and tmax lines)");
  }
}

struct Row {
  Point where;
  Score score = 0;
  int line = 0;
};

}  // namespace

bool looks_like_chao(std::string_view content) {
  const std::vector<std::string_view> fields = text::split_fields(text::first_nonblank_line(content));
  return !fields.empty() && fields.front() == "n";
}

ReadInstance read_chao(std::string_view content, const std::string& file, const std::string& name) {
  const std::vector<Line> lines = text::split_lines(content);
  std::size_t next = 0;
  Header header;
  while (!header.complete()) {
    if (next >= lines.size()) {
      const std::string missing = !header.rows ? "n" : !header.vehicles ? "m" : "tmax";
      throw InputError(file, lines.empty() ? 0 : lines.back().number,
                       "missing header '" + missing + "' when the file ends");
    }
    const Line& line = lines[next++];
    if (line.text.empty()) continue;
    if (text::split_fields(line.text).size() == 3) {
      // A node row already: name the header that is missing rather than complain about the row.
      const std::string missing = !header.rows ? "n" : !header.vehicles ? "m" : "tmax";
      throw InputError(file, line.number, "missing header '" + missing + "' before the node rows");
    }
    read_header_line(line, file, header);
  }

  const std::int64_t expected = *header.rows;
  std::vector<Row> rows;
  for (; next < lines.size(); ++next) {
    const Line& line = lines[next];
    if (line.text.empty()) continue;
    if (static_cast<std::int64_t>(rows.size()) == expected) {
      throw InputError(file, line.number,
                       "more than n = " + std::to_string(expected) + " node rows (n at line " +
                           std::to_string(header.rows_line) + ")");
    }
    const std::vector<std::string_view> fields = text::split_fields(line.text);
    if (fields.size() != 3) {
      throw InputError(file, line.number,
                       "expected a node row 'x y score', got " + std::to_string(fields.size()) + " fields");
    }
    const Where where{file, line.number};
    Row row;
    row.where.x = text::parse_bounded_real(fields[0], where, "x coordinate");
    row.where.y = text::parse_bounded_real(fields[1], where, "y coordinate");
    row.score = text::parse_integral_real(fields[2], where, "score");
    row.line = line.number;
    if (row.score < 0) throw InputError(file, line.number, "negative score " + quoted(fields[2]));
    rows.push_back(row);
  }
  if (static_cast<std::int64_t>(rows.size()) < expected) {
    throw InputError(file, lines.back().number,
                     "truncated: the file ends after " + std::to_string(rows.size()) + " of n = " +
                         std::to_string(expected) + " node rows");
  }
  for (const Row* depot : {&rows.front(), &rows.back()}) {
    if (depot->score != 0) {
      throw InputError(file, depot->line, "a depot row must have score 0, got " + std::to_string(depot->score));
    }
  }

  InstanceBuilder builder;
  builder.name(name).source_path(file).format(InstanceFormat::chao).fleet(1, 1.0);  // replaced below, once CD is known
  for (std::size_t k = 0; k < rows.size(); ++k) {
    builder.add_node(static_cast<SourceId>(k), rows[k].where, rows[k].score);
  }
  const Point start = rows.front().where;
  const Point end = rows.back().where;
  builder.closed_tours(start.x == end.x && start.y == end.y);
  Instance instance = text::build_instance(std::move(builder), file);
  const Distance range = std::max(instance.critical_distance(), 1.0);
  return {std::move(instance).with_fleet(1, range), static_cast<int>(*header.vehicles), *header.tmax};
}

}  // namespace uavcover
