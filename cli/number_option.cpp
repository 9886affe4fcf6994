#include "cli/number_option.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string_view>
#include <type_traits>

namespace uavcover::cli {
namespace {

std::string shown(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

template <typename T>
std::string shown(T value) {
  if constexpr (std::is_floating_point_v<T>) {
    return shown(static_cast<double>(value));
  } else {
    return std::to_string(value);
  }
}

template <typename T>
std::string range_text(T minimum, T maximum) {
  const bool no_minimum = minimum == std::numeric_limits<T>::lowest();
  const bool no_maximum = maximum == std::numeric_limits<T>::max();
  if (no_minimum && no_maximum) return "";
  if (no_maximum) return " >= " + shown(minimum);
  if (no_minimum) return " <= " + shown(maximum);
  return " in [" + shown(minimum) + ", " + shown(maximum) + "]";
}

[[noreturn]] void refuse(const std::string& option, const std::string& text, const std::string& why) {
  throw CLI::ValidationError(option, "'" + text + "' " + why);
}

// A finite double filling the whole of `text` (a leading '+' allowed), or nothing.
std::optional<double> finite_real(const std::string& text) {
  std::string_view digits(text);
  if (digits.size() > 1 && digits.front() == '+' && digits[1] != '-' && digits[1] != '+') digits.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (digits.empty() || error != std::errc() || end != digits.data() + digits.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

}  // namespace

template <typename T>
T parse_number(const std::string& text, const std::string& option, T minimum, T maximum) {
  const std::string expected = (std::is_floating_point_v<T> ? std::string("a finite number")
                                : std::is_unsigned_v<T>     ? std::string("a whole number >= 0")
                                                            : std::string("a whole number")) +
                               range_text(minimum, maximum);
  if constexpr (std::is_floating_point_v<T>) {
    const std::optional<double> value = finite_real(text);
    if (!value) refuse(option, text, "is not " + expected);
    if (*value < minimum || *value > maximum) refuse(option, text, "is out of range: expected " + expected);
    return static_cast<T>(*value);
  } else {
    // from_chars would read "-1" into an unsigned type as an error, but say so plainly first.
    if constexpr (std::is_unsigned_v<T>) {
      if (text.starts_with('-')) refuse(option, text, "is negative: expected " + expected);
    }
    std::string_view digits(text);
    if (digits.size() > 1 && digits.front() == '+' && digits[1] != '-' && digits[1] != '+') digits.remove_prefix(1);
    T value{};
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (!digits.empty() && end == digits.data() + digits.size()) {
      if (error == std::errc::result_out_of_range) refuse(option, text, "is out of range: expected " + expected);
      if (error == std::errc() && (value < minimum || value > maximum)) {
        refuse(option, text, "is out of range: expected " + expected);
      }
      if (error == std::errc()) return value;
    }
    // "1e6": exact integers in exponent notation, as far as a double holds every integer (2^53).
    const std::optional<double> real = finite_real(text);
    if (!real || *real != std::floor(*real)) refuse(option, text, "is not " + expected);
    constexpr double kLargestExact = 9007199254740992.0;
    if (std::fabs(*real) > kLargestExact || *real < static_cast<double>(minimum) ||
        *real > static_cast<double>(maximum)) {
      refuse(option, text, "is out of range: expected " + expected);
    }
    return static_cast<T>(*real);
  }
}

std::string shown_number(double value) { return shown(value); }
std::string shown_number(long long value) { return shown(value); }

template <typename T>
CLI::Option* add_number_option_function(CLI::App& command, const std::string& name, std::function<void(T)> store,
                                        const std::string& help, T minimum, T maximum) {
  // The long name, for messages: "--seed" of "--seed" or "--uavs" of "--uavs,-m".
  const std::string option = name.substr(0, name.find(','));
  CLI::Option* added = command.add_option_function<std::string>(
      name, [store = std::move(store), option, minimum, maximum](const std::string& text) {
        store(parse_number<T>(text, option, minimum, maximum));
      },
      help);
  added->type_name(std::is_floating_point_v<T> ? "FLOAT" : std::is_unsigned_v<T> ? "UINT" : "INT");
  return added;
}

template <typename T>
CLI::Option* add_number_option(CLI::App& command, const std::string& name, T& target, const std::string& help,
                               T minimum, T maximum, bool show_default) {
  CLI::Option* added = add_number_option_function<T>(
      command, name, [&target](T value) { target = value; }, help, minimum, maximum);
  if (show_default) added->default_str(shown(target));
  return added;
}

template std::uint64_t parse_number(const std::string&, const std::string&, std::uint64_t, std::uint64_t);
template long long parse_number(const std::string&, const std::string&, long long, long long);
template int parse_number(const std::string&, const std::string&, int, int);
template double parse_number(const std::string&, const std::string&, double, double);

template CLI::Option* add_number_option_function(CLI::App&, const std::string&, std::function<void(int)>,
                                                 const std::string&, int, int);
template CLI::Option* add_number_option_function(CLI::App&, const std::string&, std::function<void(long long)>,
                                                 const std::string&, long long, long long);
template CLI::Option* add_number_option_function(CLI::App&, const std::string&, std::function<void(double)>,
                                                 const std::string&, double, double);

template CLI::Option* add_number_option(CLI::App&, const std::string&, std::uint64_t&, const std::string&,
                                        std::uint64_t, std::uint64_t, bool);
template CLI::Option* add_number_option(CLI::App&, const std::string&, long long&, const std::string&, long long,
                                        long long, bool);
template CLI::Option* add_number_option(CLI::App&, const std::string&, int&, const std::string&, int, int, bool);
template CLI::Option* add_number_option(CLI::App&, const std::string&, double&, const std::string&, double, double,
                                        bool);

}  // namespace uavcover::cli
