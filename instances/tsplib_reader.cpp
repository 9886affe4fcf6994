#include "instances/tsplib_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include "instances/text_input.h"

namespace uavcover {

namespace {

using text::Line;
using text::quoted;
using text::Where;


// How EDGE_WEIGHT_SECTION lists the matrix. The column layouts of a symmetric matrix list the same
// numbers as a row layout of the other triangle, so they are read as that row layout.
enum class MatrixLayout { full, upper_row, lower_row, upper_diag_row, lower_diag_row };

struct WeightFormat {
  std::string_view name;
  MatrixLayout layout;
};
constexpr WeightFormat kWeightFormats[] = {
    {"FULL_MATRIX", MatrixLayout::full},
    {"UPPER_ROW", MatrixLayout::upper_row},
    {"LOWER_ROW", MatrixLayout::lower_row},
    {"UPPER_DIAG_ROW", MatrixLayout::upper_diag_row},
    {"LOWER_DIAG_ROW", MatrixLayout::lower_diag_row},
    {"UPPER_COL", MatrixLayout::lower_row},
    {"LOWER_COL", MatrixLayout::upper_row},
    {"UPPER_DIAG_COL", MatrixLayout::lower_diag_row},
    {"LOWER_DIAG_COL", MatrixLayout::upper_diag_row},
};

struct CoordinateType {
  std::string_view name;
  TsplibMetric metric;
};
constexpr CoordinateType kCoordinateTypes[] = {
    {"EUC_2D", TsplibMetric::euc_2d},
    {"CEIL_2D", TsplibMetric::ceil_2d},
    {"ATT", TsplibMetric::att},
    {"GEO", TsplibMetric::geo},
};

std::int64_t weight_count(MatrixLayout layout, std::int64_t n) {
  switch (layout) {
    case MatrixLayout::full: return n * n;
    case MatrixLayout::upper_row:
    case MatrixLayout::lower_row: return n * (n - 1) / 2;
    case MatrixLayout::upper_diag_row:
    case MatrixLayout::lower_diag_row: return n * (n + 1) / 2;
  }
  return 0;
}

// Fills the n x n matrix from the weights in reading order. Diagonal entries given by the DIAG
// layouts are read but not kept: a node is at distance 0 from itself.
DistanceMatrix weight_matrix(MatrixLayout layout, Eigen::Index n, const std::vector<double>& weights) {
  DistanceMatrix matrix = DistanceMatrix::Zero(n, n);
  std::size_t next = 0;
  const auto set_pair = [&](Eigen::Index i, Eigen::Index j) {
    const double w = weights[next++];
    if (i != j) matrix(i, j) = matrix(j, i) = w;
  };
  for (Eigen::Index i = 0; i < n; ++i) {
    switch (layout) {
      case MatrixLayout::full:
        for (Eigen::Index j = 0; j < n; ++j) {
          const double w = weights[next++];
          if (i != j) matrix(i, j) = w;  // as given, even if not symmetric
        }
        break;
      case MatrixLayout::upper_row:
        for (Eigen::Index j = i + 1; j < n; ++j) set_pair(i, j);
        break;
      case MatrixLayout::lower_row:
        for (Eigen::Index j = 0; j < i; ++j) set_pair(i, j);
        break;
      case MatrixLayout::upper_diag_row:
        for (Eigen::Index j = i; j < n; ++j) set_pair(i, j);
        break;
      case MatrixLayout::lower_diag_row:
        for (Eigen::Index j = 0; j <= i; ++j) set_pair(i, j);
        break;
    }
  }
  return matrix;
}

bool is_ascii_letter(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }
bool is_key_char(char c) { return is_ascii_letter(c) || (c >= '0' && c <= '9') || c == '_'; }

// A TSPLIB keyword line: "KEY: value", "KEY : value", or a bare section name / EOF.
struct Keyword {
  std::string key;  // upper-cased
  std::string_view value;
};

std::optional<Keyword> keyword_line(std::string_view line) {
  if (line.empty() || !is_ascii_letter(line.front())) return std::nullopt;
  std::size_t end = 0;
  while (end < line.size() && is_key_char(line[end])) ++end;
  Keyword keyword{text::to_upper(line.substr(0, end)), {}};
  const std::string_view rest = text::trim(line.substr(end));
  const bool bare_keyword = keyword.key == "EOF" || keyword.key.ends_with("_SECTION");
  if (rest.empty()) return bare_keyword ? std::optional<Keyword>(keyword) : std::nullopt;
  if (rest.front() != ':') return std::nullopt;
  keyword.value = text::trim(rest.substr(1));
  return keyword;
}

struct CoordinateNode {
  SourceId id = 0;
  Point where;
};

// What the file says, before it becomes an Instance.
class TsplibParser {
 public:
  TsplibParser(std::string_view content, const std::string& file)
      : file_(file), lines_(text::split_lines(content)) {}

  void parse() {
    while (next_ < lines_.size()) {
      const Line& line = lines_[next_++];
      if (line.text.empty()) continue;
      const std::optional<Keyword> keyword = keyword_line(line.text);
      if (!keyword) {
        fail(line.number, "unexpected line " + quoted(line.text) + " (expected 'KEY: value' or a section name)");
      }
      if (keyword->key == "EOF") break;  // whatever follows EOF is not part of the instance
      if (keyword->key.ends_with("_SECTION")) {
        read_section(keyword->key, line.number);
      } else {
        read_header(*keyword, line.number);
      }
    }
    const int last_line = lines_.empty() ? 0 : lines_.back().number;
    if (!dimension_) fail(last_line, "missing DIMENSION header");
    if (!metric_ && !explicit_weights_) fail(last_line, "missing EDGE_WEIGHT_TYPE header");
    if (metric_ && coordinate_section_line_ == 0) {
      fail(type_line_, "EDGE_WEIGHT_TYPE: " + type_name_ + " needs a NODE_COORD_SECTION");
    }
    if (explicit_weights_ && weight_section_line_ == 0) {
      fail(type_line_, "EDGE_WEIGHT_TYPE: EXPLICIT needs an EDGE_WEIGHT_SECTION");
    }
  }

  ReadInstance build(const std::string& name, std::optional<SourceId> base, bool tsplib_distances) {
    const SourceId base_id = base.value_or(1);
    const std::string base_hint = base ? "base node " + std::to_string(base_id)
                                       : "node 1 (the default base; choose another with --base)";
    InstanceBuilder builder;
    builder.name(name).source_path(file_).format(InstanceFormat::tsplib).closed_tours(true).fleet(1, 1.0);

    if (metric_) {
      const auto found = std::find_if(coordinates_.begin(), coordinates_.end(),
                                      [&](const CoordinateNode& node) { return node.id == base_id; });
      if (found == coordinates_.end()) fail(coordinate_section_line_, base_hint + " is not in the file");
      std::vector<CoordinateNode> nodes{*found};
      for (const CoordinateNode& node : coordinates_) {
        if (node.id != base_id) nodes.push_back(node);
      }
      nodes.push_back(*found);
      for (std::size_t k = 0; k < nodes.size(); ++k) {
        const bool depot = k == 0 || k + 1 == nodes.size();
        builder.add_node(nodes[k].id, nodes[k].where, depot ? 0 : 1);
      }
      // Distinct targets have distinct ids; the only nodes sharing one are the two depots (the
      // base, listed twice), at distance 0 whatever the rule.
      builder.distance_rule(tsplib_rule(*metric_, tsplib_distances));
    } else {
      if (base_id < 1 || base_id > *dimension_) fail(weight_section_line_, base_hint + " is not in the file");
      const Eigen::Index n = *dimension_;
      const DistanceMatrix weights = weight_matrix(layout_, n, weights_);
      std::vector<double>().swap(weights_);  // freed before the final matrix is allocated
      // Matrix index k is node k + 1.
      std::vector<Eigen::Index> order{static_cast<Eigen::Index>(base_id - 1)};
      for (Eigen::Index k = 0; k < n; ++k) {
        if (k != base_id - 1) order.push_back(k);
      }
      order.push_back(base_id - 1);
      const auto nodes = static_cast<Eigen::Index>(order.size());
      DistanceMatrix distances(nodes, nodes);
      for (Eigen::Index i = 0; i < nodes; ++i) {
        for (Eigen::Index j = 0; j < nodes; ++j) {
          distances(i, j) = weights(order[static_cast<std::size_t>(i)], order[static_cast<std::size_t>(j)]);
        }
      }
      for (std::size_t k = 0; k < order.size(); ++k) {
        const bool depot = k == 0 || k + 1 == order.size();
        builder.add_node(order[k] + 1, depot ? 0 : 1);
      }
      builder.distances(std::move(distances));
    }
    Instance instance = text::build_instance(std::move(builder), file_);
    const Distance range = std::max(instance.critical_distance(), 1.0);
    return {std::move(instance).with_fleet(1, range), std::nullopt, std::nullopt};
  }

 private:
  [[noreturn]] void fail(int line, const std::string& message) const { throw InputError(file_, line, message); }

  void read_header(const Keyword& keyword, int line) {
    const std::string value = text::to_upper(keyword.value);
    const auto once = [&](int& seen_at) {
      if (seen_at != 0) {
        fail(line, keyword.key + " given twice (first at line " + std::to_string(seen_at) + ")");
      }
      seen_at = line;
    };
    if (keyword.key == "DIMENSION") {
      once(dimension_line_);
      const std::int64_t dimension = text::parse_integer(keyword.value, Where{file_, line}, "DIMENSION");
      if (dimension < 1) fail(line, "DIMENSION must be at least 1, got " + std::to_string(dimension));
      dimension_ = dimension;
      check_size(line);
    } else if (keyword.key == "EDGE_WEIGHT_TYPE") {
      once(type_line_);
      type_name_ = value;
      if (value == "EXPLICIT") {
        explicit_weights_ = true;
        check_size(line);
        return;
      }
      for (const CoordinateType& type : kCoordinateTypes) {
        if (value == type.name) {
          metric_ = type.metric;
          return;
        }
      }
      fail(line, "unsupported EDGE_WEIGHT_TYPE " + quoted(keyword.value) +
                     " (supported: EUC_2D, CEIL_2D, ATT, GEO, EXPLICIT)");
    } else if (keyword.key == "EDGE_WEIGHT_FORMAT") {
      once(format_line_);
      format_name_ = value;
      if (value == "FUNCTION") return;  // the weights come from the coordinates
      for (const WeightFormat& format : kWeightFormats) {
        if (value == format.name) {
          layout_ = format.layout;
          has_layout_ = true;
          return;
        }
      }
      fail(line, "unknown EDGE_WEIGHT_FORMAT " + quoted(keyword.value) +
                     " (supported: FULL_MATRIX, UPPER_ROW, LOWER_ROW, UPPER_DIAG_ROW, LOWER_DIAG_ROW, "
                     "UPPER_COL, LOWER_COL, UPPER_DIAG_COL, LOWER_DIAG_COL, FUNCTION)");
    } else if (keyword.key == "TYPE") {
      once(problem_type_line_);
      if (value != "TSP" && value != "ATSP") {
        fail(line, "unsupported TYPE " + quoted(keyword.value) + " (this reader takes TSP instance files)");
      }
    }
    // NAME, COMMENT, DISPLAY_DATA_TYPE, NODE_COORD_TYPE, CAPACITY, ... carry nothing we use.
  }

  // Refuses a DIMENSION beyond the memory limit before anything is read; an explicit matrix is
  // judged once both DIMENSION and EDGE_WEIGHT_TYPE: EXPLICIT are known, at the later one's line.
  void check_size(int line) const {
    if (!dimension_) return;
    // The base is listed twice (start and end depot), so the instance has one node more; the
    // largest DIMENSION an int64 holds stays as it is (the fuzzer found + 1 overflowing there).
    const std::int64_t nodes =
        *dimension_ < std::numeric_limits<std::int64_t>::max() ? *dimension_ + 1 : *dimension_;
    if (const std::string problem = instance_size_problem(nodes, explicit_weights_); !problem.empty()) {
      fail(line, "DIMENSION " + std::to_string(*dimension_) + ": " + problem);
    }
  }

  void read_section(const std::string& key, int line) {
    int* seen_at = nullptr;
    if (key == "NODE_COORD_SECTION") seen_at = &coordinate_section_line_;
    if (key == "EDGE_WEIGHT_SECTION") seen_at = &weight_section_line_;
    if (key == "DISPLAY_DATA_SECTION") seen_at = &display_section_line_;
    if (seen_at == nullptr) {
      fail(line, "unsupported section " + key + " (this reader takes NODE_COORD_SECTION, EDGE_WEIGHT_SECTION "
                                              "and DISPLAY_DATA_SECTION)");
    }
    if (*seen_at != 0) fail(line, key + " given twice (first at line " + std::to_string(*seen_at) + ")");
    *seen_at = line;
    if (!dimension_) fail(line, "missing DIMENSION header before " + key);
    if (!metric_ && !explicit_weights_) fail(line, "missing EDGE_WEIGHT_TYPE header before " + key);

    if (key == "EDGE_WEIGHT_SECTION") {
      read_weights(line);
    } else if (key == "NODE_COORD_SECTION") {
      coordinates_ = read_nodes(key);
    } else {
      read_nodes(key);  // display positions are checked but not used
    }
  }

  // DIMENSION lines "id x y" with distinct integer ids.
  std::vector<CoordinateNode> read_nodes(const std::string& section) {
    const std::int64_t expected = *dimension_;
    std::vector<CoordinateNode> nodes;
    std::unordered_map<SourceId, int> line_of_id;
    while (static_cast<std::int64_t>(nodes.size()) < expected) {
      const auto truncated = [&] {
        return section + " is truncated: " + std::to_string(nodes.size()) + " of " + std::to_string(expected) +
               " nodes (DIMENSION: " + std::to_string(expected) + ")";
      };
      if (next_ >= lines_.size()) fail(lines_.back().number, truncated() + " when the file ends");
      const Line& line = lines_[next_];
      if (line.text.empty()) {
        ++next_;
        continue;
      }
      if (keyword_line(line.text)) fail(line.number, truncated() + " before " + quoted(line.text));
      ++next_;
      const Where where{file_, line.number};
      const std::vector<std::string_view> fields = text::split_fields(line.text);
      if (fields.size() != 3) {
        fail(line.number, "expected 'id x y' in " + section + ", got " + std::to_string(fields.size()) + " fields");
      }
      CoordinateNode node;
      node.id = text::parse_integer(fields[0], where, "node id");
      node.where.x = text::parse_bounded_real(fields[1], where, "x coordinate");
      node.where.y = text::parse_bounded_real(fields[2], where, "y coordinate");
      const auto [previous, inserted] = line_of_id.emplace(node.id, line.number);
      if (!inserted) {
        fail(line.number, "duplicate node id " + std::to_string(node.id) + " (first at line " +
                              std::to_string(previous->second) + ")");
      }
      nodes.push_back(node);
    }
    expect_section_end(section, std::to_string(expected) + " nodes (DIMENSION: " + std::to_string(expected) + ")");
    return nodes;
  }

  void read_weights(int section_line) {
    if (!explicit_weights_) {
      fail(section_line, "EDGE_WEIGHT_SECTION needs EDGE_WEIGHT_TYPE: EXPLICIT, the file says " + type_name_);
    }
    if (!has_layout_) {
      fail(section_line, format_line_ == 0 ? std::string("missing EDGE_WEIGHT_FORMAT header before EDGE_WEIGHT_SECTION")
                                           : "EDGE_WEIGHT_FORMAT: " + format_name_ + " has no EDGE_WEIGHT_SECTION");
    }
    const std::int64_t expected = weight_count(layout_, *dimension_);
    const std::string shape = std::to_string(expected) + " weights (EDGE_WEIGHT_FORMAT: " + format_name_ +
                              ", DIMENSION: " + std::to_string(*dimension_) + ")";
    // TSPLIB lets the numbers wrap across lines freely, so they are read as one stream.
    while (static_cast<std::int64_t>(weights_.size()) < expected) {
      const auto truncated = [&] {
        return "EDGE_WEIGHT_SECTION is truncated: " + std::to_string(weights_.size()) + " of " + shape;
      };
      if (next_ >= lines_.size()) fail(lines_.back().number, truncated() + " when the file ends");
      const Line& line = lines_[next_];
      if (line.text.empty()) {
        ++next_;
        continue;
      }
      if (keyword_line(line.text)) fail(line.number, truncated() + " before " + quoted(line.text));
      ++next_;
      const Where where{file_, line.number};
      for (const std::string_view field : text::split_fields(line.text)) {
        if (static_cast<std::int64_t>(weights_.size()) == expected) {
          fail(line.number, "EDGE_WEIGHT_SECTION has more than " + shape);
        }
        const double weight = text::parse_bounded_real(field, where, "edge weight");
        if (weight < 0.0) fail(line.number, "negative edge weight " + quoted(field));
        weights_.push_back(weight);
      }
    }
    expect_section_end("EDGE_WEIGHT_SECTION", shape);
  }

  // After a complete section, the next non-blank line must start something else: more data means
  // DIMENSION is wrong.
  void expect_section_end(const std::string& section, const std::string& shape) const {
    for (std::size_t k = next_; k < lines_.size(); ++k) {
      const Line& line = lines_[k];
      if (line.text.empty()) continue;
      if (!keyword_line(line.text)) fail(line.number, section + " has more than " + shape);
      return;
    }
  }

  const std::string& file_;
  std::vector<Line> lines_;
  std::size_t next_ = 0;

  std::optional<std::int64_t> dimension_;
  int dimension_line_ = 0;
  std::optional<TsplibMetric> metric_;
  bool explicit_weights_ = false;
  std::string type_name_;
  int type_line_ = 0;
  MatrixLayout layout_ = MatrixLayout::full;
  bool has_layout_ = false;
  std::string format_name_;
  int format_line_ = 0;
  int problem_type_line_ = 0;

  std::vector<CoordinateNode> coordinates_;
  int coordinate_section_line_ = 0;
  std::vector<double> weights_;
  int weight_section_line_ = 0;
  int display_section_line_ = 0;
};

}  // namespace

DistanceRule tsplib_rule(TsplibMetric metric, bool rounded) {
  DistanceRule rule;
  rule.zero_between_depots = true;
  switch (metric) {
    case TsplibMetric::euc_2d:
      rule.rounding = rounded ? DistanceRounding::nint : DistanceRounding::none;
      break;
    case TsplibMetric::ceil_2d:
      rule.rounding = rounded ? DistanceRounding::ceil : DistanceRounding::none;
      break;
    case TsplibMetric::att:
      rule.metric = CoordinateMetric::att;
      rule.rounding = rounded ? DistanceRounding::att_up : DistanceRounding::none;
      break;
    case TsplibMetric::geo:
      rule.metric = CoordinateMetric::geo;
      rule.rounding = rounded ? DistanceRounding::geo_truncate : DistanceRounding::none;
      break;
  }
  return rule;
}

Distance tsplib_distance(TsplibMetric metric, Point a, Point b, bool rounded) {
  return tsplib_rule(metric, rounded).between(a, b);
}

bool looks_like_tsplib(std::string_view content) {
  // Keys that open a TSPLIB file; an arbitrary "KEY: value" line is not enough.
  static constexpr std::string_view kOpeningKeys[] = {
      "NAME", "TYPE", "COMMENT", "DIMENSION", "CAPACITY", "EDGE_WEIGHT_TYPE", "EDGE_WEIGHT_FORMAT",
      "EDGE_DATA_FORMAT", "NODE_COORD_TYPE", "DISPLAY_DATA_TYPE", "NODE_COORD_SECTION", "EDGE_WEIGHT_SECTION"};
  const std::optional<Keyword> keyword = keyword_line(text::first_nonblank_line(content));
  return keyword && std::find(std::begin(kOpeningKeys), std::end(kOpeningKeys), keyword->key) != std::end(kOpeningKeys);
}

ReadInstance read_tsplib(std::string_view content, const std::string& file, const std::string& name,
                         std::optional<SourceId> base, bool tsplib_distances) {
  TsplibParser parser(content, file);
  parser.parse();
  return parser.build(name, base, tsplib_distances);
}

}  // namespace uavcover
