#pragma once
// Solver parameters declared once. A parameter struct keeps plain fields with their defaults and
// lists each field once in `static auto parameters()`: its JSON key, its command-line flag, its help
// and the values it accepts. JSON, validation and the command-line flags (cli/options.cpp) are all
// derived from that list, so a new parameter is one member plus one entry (docs/architecture.md).
#include <cmath>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

namespace uavcover::param {

// The text an enum value is written as, in JSON and on the command line.
template <typename Enum>
struct EnumName {
  Enum value;
  const char* name;
};

// How messages name a parameter: by its flag ("--rho must be in (0, 1), got 1.5"), or by the
// solver and JSON key with the flag after it ("mmas-ls p_best (--p-best) must be in (0, 1), got 1").
enum class Naming { flag, key };

// What a parameter struct says about itself, as `static constexpr param::SetInfo kParameterSet`.
struct SetInfo {
  const char* solver;   // the registry name: "mmas-ls"
  const char* heading;  // title of its group of command-line options
  Naming naming;
};

template <typename T>
inline constexpr bool is_number_v = std::is_arithmetic_v<T> && !std::is_same_v<T, bool>;

// One declared parameter: a member of Owner with its name, flag, help and accepted values. Built
// with declare() and the chained setters below; the default is the member's initialiser.
template <typename Owner, typename T>
struct Field {
  using Value = T;
  using Limit = std::conditional_t<is_number_v<T>, T, int>;

  const char* key;
  T Owner::*member;
  const char* flag = "";  // "" for none; a shared flag ("--ants") may be declared by several solvers
  const char* help = "";
  std::optional<Limit> minimum{};
  std::optional<Limit> maximum{};
  bool minimum_open = false;
  bool maximum_open = false;
  const char* zero_means = nullptr;            // what 0 stands for ("none", "automatic")
  std::optional<Limit> shared_cap{};           // a larger value of a shared flag is taken as this
  std::span<const EnumName<T>> names{};        // an enum's names
  std::span<const char* const> choices{};       // a string's accepted values

  constexpr Field with_flag(const char* name) const { return copy([&](Field& f) { f.flag = name; }); }
  constexpr Field with_help(const char* text) const { return copy([&](Field& f) { f.help = text; }); }
  constexpr Field at_least(Limit v) const { return copy([&](Field& f) { f.minimum = v; }); }
  constexpr Field above(Limit v) const { return copy([&](Field& f) {
      f.minimum = v;
      f.minimum_open = true;
    }); }
  constexpr Field at_most(Limit v) const { return copy([&](Field& f) { f.maximum = v; }); }
  constexpr Field below(Limit v) const { return copy([&](Field& f) {
      f.maximum = v;
      f.maximum_open = true;
    }); }
  constexpr Field capped_when_shared_at(Limit v) const { return copy([&](Field& f) { f.shared_cap = v; }); }
  constexpr Field zero_meaning(const char* text) const { return copy([&](Field& f) { f.zero_means = text; }); }
  constexpr Field named(std::span<const EnumName<T>> table) const { return copy([&](Field& f) { f.names = table; }); }
  constexpr Field one_of(std::span<const char* const> values) const {
    return copy([&](Field& f) { f.choices = values; });
  }

 private:
  template <typename Change>
  constexpr Field copy(Change change) const {
    Field changed = *this;
    change(changed);
    return changed;
  }
};

template <typename Owner, typename T>
constexpr Field<Owner, T> declare(const char* key, T Owner::*member) {
  return Field<Owner, T>{key, member};
}

// ----- text --------------------------------------------------------------------------------------

// Shortest text that reads back as the same double ("1.5", "0.1", "nan").
std::string number_text(double value);
std::string join(const std::vector<std::string>& parts, const char* separator = ", ");

template <typename Enum>
std::vector<std::string> names_of(std::span<const EnumName<Enum>> table) {
  std::vector<std::string> names;
  for (const auto& entry : table) names.emplace_back(entry.name);
  return names;
}

// The name of `value`, or nothing for a value cast from an integer outside the table.
template <typename Enum>
std::optional<std::string> name_of(std::span<const EnumName<Enum>> table, Enum value) {
  for (const auto& entry : table) {
    if (entry.value == value) return entry.name;
  }
  return std::nullopt;
}

// Throws std::invalid_argument "<option> must be one of a, b; got 'x'".
template <typename Enum>
Enum parse_name(std::span<const EnumName<Enum>> table, std::string_view text, const std::string& option) {
  for (const auto& entry : table) {
    if (text == entry.name) return entry.value;
  }
  throw std::invalid_argument(option + " must be one of " + join(names_of(table)) + "; got '" + std::string(text) +
                              "'");
}

template <typename Owner, typename T>
std::vector<std::string> choices_of(const Field<Owner, T>& field) {
  if constexpr (std::is_enum_v<T>) {
    return names_of(field.names);
  } else {
    return {field.choices.begin(), field.choices.end()};
  }
}

// The accepted range as text: "in (0, 1]", ">= 1", "a finite number >= 0"; "" when any value goes.
template <typename Owner, typename T>
std::string range_text(const Field<Owner, T>& field) {
  if constexpr (!is_number_v<T>) {
    return "";
  } else {
    const auto text = [](T v) {
      if constexpr (std::is_floating_point_v<T>) return number_text(v);
      else return std::to_string(v);
    };
    std::string range;
    if (field.minimum && field.maximum) {
      range = std::string("in ") + (field.minimum_open ? "(" : "[") + text(*field.minimum) + ", " +
              text(*field.maximum) + (field.maximum_open ? ")" : "]");
    } else if (field.minimum) {
      range = (field.minimum_open ? "> " : ">= ") + text(*field.minimum);
    } else if (field.maximum) {
      range = (field.maximum_open ? "< " : "<= ") + text(*field.maximum);
    }
    // A real with an open side: say that infinities (and NaN) are refused too.
    if (std::is_floating_point_v<T> && !(field.minimum && field.maximum)) {
      range = "a finite number" + (range.empty() ? "" : " " + range);
    }
    return range;
  }
}

// The value as JSON writes it: an enum by its name.
template <typename Owner, typename T>
nlohmann::json json_value(const Field<Owner, T>& field, const T& value) {
  if constexpr (std::is_enum_v<T>) {
    return name_of(field.names, value).value_or("unknown");
  } else {
    return value;
  }
}

// Why `value` is not accepted, naming the parameter as `label`; "" when it is.
template <typename Owner, typename T>
std::string violation(const Field<Owner, T>& field, const T& value, const std::string& label) {
  if constexpr (is_number_v<T>) {
    bool ok = true;
    if constexpr (std::is_floating_point_v<T>) ok = std::isfinite(value);
    if (field.minimum) ok = ok && (field.minimum_open ? value > *field.minimum : value >= *field.minimum);
    if (field.maximum) ok = ok && (field.maximum_open ? value < *field.maximum : value <= *field.maximum);
    if (ok) return "";
    std::string got;
    if constexpr (std::is_floating_point_v<T>) got = number_text(value);
    else got = std::to_string(value);
    const std::string zero = field.zero_means ? std::string(" (0: ") + field.zero_means + ")" : "";
    return label + " must be " + range_text(field) + zero + ", got " + got;
  } else if constexpr (std::is_enum_v<T>) {
    if (name_of(field.names, value)) return "";
    return label + " holds a value outside its choices (" + join(names_of(field.names)) + ")";
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (field.choices.empty()) return "";
    for (const char* choice : field.choices) {
      if (value == choice) return "";
    }
    return label + " must be one of " + join(choices_of(field)) + "; got '" + value + "'";
  } else {
    return "";
  }
}

// ----- a whole parameter struct --------------------------------------------------------------------

template <typename Params, typename Visit>
void for_each_field(Visit&& visit) {
  std::apply([&](const auto&... field) { (visit(field), ...); }, Params::parameters());
}

// How messages name the field (SetInfo::naming).
template <typename Owner, typename T>
std::string label(const Field<Owner, T>& field) {
  const SetInfo& set = Owner::kParameterSet;
  const std::string flag = field.flag;
  if (set.naming == Naming::flag && !flag.empty()) return flag;
  return std::string(set.solver) + " " + field.key + (flag.empty() ? "" : " (" + flag + ")");
}

// Hands the declaration of `member` to `use`.
template <typename Params, typename T, typename Use>
void with_field(T Params::*member, Use&& use) {
  for_each_field<Params>([&](const auto& field) {
    if constexpr (std::is_same_v<typename std::decay_t<decltype(field)>::Value, T>) {
      if (field.member == member) use(field);
    }
  });
}

// An enum member's value from its name; throws std::invalid_argument naming the parameter and its
// choices ("--trails must be one of symmetric, directed; got 'both'").
template <typename Params, typename Enum>
Enum parse_choice(Enum Params::*member, std::string_view text) {
  std::optional<Enum> value;
  with_field(member, [&](const auto& field) { value = parse_name(field.names, text, label(field)); });
  if (!value) throw std::logic_error("parse_choice: the member is not declared");
  return *value;
}

// An enum member's value as its name, "unknown" outside the declared names.
template <typename Params, typename Enum>
std::string choice_name(Enum Params::*member, Enum value) {
  std::string name = "unknown";
  with_field(member, [&](const auto& field) { name = name_of(field.names, value).value_or("unknown"); });
  return name;
}

// The names an enum member accepts.
template <typename Params, typename Enum>
std::vector<std::string> choice_names(Enum Params::*member) {
  std::vector<std::string> names;
  with_field(member, [&](const auto& field) { names = names_of(field.names); });
  return names;
}

template <typename Params>
nlohmann::json to_json(const Params& params) {
  nlohmann::json json = nlohmann::json::object();
  for_each_field<Params>([&](const auto& field) { json[field.key] = json_value(field, params.*field.member); });
  return json;
}

// The inverse of to_json; throws std::invalid_argument naming a missing or unknown key or a value
// of the wrong type. The result is not validated.
template <typename Params>
Params from_json(const nlohmann::json& json) {
  Params params;
  std::size_t known = 0;
  for_each_field<Params>([&](const auto& field) {
    using T = typename std::decay_t<decltype(field)>::Value;
    const std::string where = std::string(Params::kParameterSet.solver) + " parameter " + field.key;
    if (!json.contains(field.key)) throw std::invalid_argument(where + " is missing");
    ++known;
    try {
      if constexpr (std::is_enum_v<T>) {
        params.*field.member = parse_name(field.names, json.at(field.key).template get<std::string>(), where);
      } else {
        params.*field.member = json.at(field.key).template get<T>();
      }
    } catch (const nlohmann::json::exception& error) {
      throw std::invalid_argument(where + ": " + error.what());
    }
  });
  if (!json.is_object() || json.size() != known) {
    throw std::invalid_argument(std::string(Params::kParameterSet.solver) + " parameters hold unknown keys");
  }
  return params;
}

// Throws std::invalid_argument for the first declared field outside its accepted values. Checks
// across fields stay in the struct's own validate(), after this one.
template <typename Params>
void validate_fields(const Params& params) {
  for_each_field<Params>([&](const auto& field) {
    const std::string problem = violation(field, params.*field.member, label(field));
    if (!problem.empty()) throw std::invalid_argument(problem);
  });
}

}  // namespace uavcover::param
