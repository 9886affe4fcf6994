#pragma once
// Numeric command-line options, parsed strictly by one helper: the whole value must be a number of
// the option's type within its range. CLI11's own conversion lets "-1" wrap to 2^64 - 1 for an
// unsigned seed, reads "1e23" into an integer and takes "nan" as a time limit; here each of those is
// an error (exit 2) that names the option, the value and the accepted range.
#include <cstdint>
#include <functional>
#include <limits>
#include <string>

#include <CLI/CLI.hpp>

namespace uavcover::cli {

// `text` as a T in [minimum, maximum]. Integers may be written plainly ("42", "+7") or, when exact,
// in exponent notation ("1e6"); reals must be finite. Throws CLI::ValidationError naming `option`.
template <typename T>
T parse_number(const std::string& text, const std::string& option, T minimum, T maximum);

extern template std::uint64_t parse_number(const std::string&, const std::string&, std::uint64_t, std::uint64_t);
extern template long long parse_number(const std::string&, const std::string&, long long, long long);
extern template int parse_number(const std::string&, const std::string&, int, int);
extern template double parse_number(const std::string&, const std::string&, double, double);

// An option of `command` (or of an option group) that hands parse_number(value) to `store`, which
// may still refuse it by throwing CLI::ValidationError.
template <typename T>
CLI::Option* add_number_option_function(CLI::App& command, const std::string& name, std::function<void(T)> store,
                                        const std::string& help, T minimum = std::numeric_limits<T>::lowest(),
                                        T maximum = std::numeric_limits<T>::max());

extern template CLI::Option* add_number_option_function(CLI::App&, const std::string&, std::function<void(int)>,
                                                        const std::string&, int, int);
extern template CLI::Option* add_number_option_function(CLI::App&, const std::string&,
                                                        std::function<void(long long)>, const std::string&, long long,
                                                        long long);
extern template CLI::Option* add_number_option_function(CLI::App&, const std::string&, std::function<void(double)>,
                                                        const std::string&, double, double);

// A number as --help shows defaults ("0.05", "151").
std::string shown_number(double value);
std::string shown_number(long long value);

// An option of `command` (or of an option group) that stores parse_number(value) in `target`. With
// `show_default` the help shows the value `target` holds now.
template <typename T>
CLI::Option* add_number_option(CLI::App& command, const std::string& name, T& target, const std::string& help,
                               T minimum = std::numeric_limits<T>::lowest(), T maximum = std::numeric_limits<T>::max(),
                               bool show_default = false);

extern template CLI::Option* add_number_option(CLI::App&, const std::string&, std::uint64_t&, const std::string&,
                                               std::uint64_t, std::uint64_t, bool);
extern template CLI::Option* add_number_option(CLI::App&, const std::string&, long long&, const std::string&,
                                               long long, long long, bool);
extern template CLI::Option* add_number_option(CLI::App&, const std::string&, int&, const std::string&, int, int,
                                               bool);
extern template CLI::Option* add_number_option(CLI::App&, const std::string&, double&, const std::string&, double,
                                               double, bool);

// The longest time limit accepted (about 31 years): larger values would overflow the clock.
inline constexpr double kMaxTimeLimitSeconds = 1e9;

}  // namespace uavcover::cli
