#pragma once
// Configs are TOML files plus `--set key=value` overrides. Keys are dotted paths
// ("acrobot.case"); every key a run uses is read through a ConfigReader, which checks its
// type and range, and whose finish() rejects every key nobody read. Errors name the
// source (file and line, or the --set argument), the key and what is allowed.
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <memory>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace testbed {

struct ConfigEntry;  // one key's value and where it came from (config.cpp)

class Config {
 public:
  Config();
  ~Config();
  Config(Config&&) noexcept;
  Config& operator=(Config&&) noexcept;

  // Parses a TOML file; a syntax error is a ConfigError with file, line and column.
  static Config load(const std::filesystem::path& file);
  // Parses TOML text; `source` names it in errors.
  static Config parse(std::string_view text, std::string_view source);

  // Applies "key=value". The value is read as a TOML value (1, 0.5, true, "text",
  // [1, 2]); anything that is not valid TOML is taken as a bare string, so
  // `--set acrobot.engine=rk4` works without quotes. Later assignments win. `source`
  // names the assignment in errors (default "--set key=value"), so a named flag such as
  // --engine can report itself.
  void set(std::string_view assignment, std::string_view source = {});

  bool has(std::string_view key) const;

 private:
  friend class ConfigReader;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// ConfigError naming source and line when TOML `text` nests keys, tables or values deeper
// than kMaxNesting (the parser recurses: 30 000 levels overflowed its stack). Config's
// parse and load call it; so must any other reader of TOML.
void check_toml_nesting(std::string_view text, std::string_view source);

// Reads typed values from a Config with defaults and ranges, and remembers what it read.
class ConfigReader {
 public:
  using Value = std::variant<std::int64_t, double, bool, std::string, std::vector<double>>;

  explicit ConfigReader(const Config& config);

  std::int64_t integer(std::string_view key, std::int64_t fallback, std::int64_t lo,
                       std::int64_t hi);
  // Finite real in [lo, hi]; TOML integers are accepted.
  double real(std::string_view key, double fallback, double lo, double hi);
  bool boolean(std::string_view key, bool fallback);
  // One of `allowed`.
  std::string choice(std::string_view key, std::string_view fallback,
                     std::initializer_list<std::string_view> allowed) {
    return choice(key, fallback,
                  std::span<const std::string_view>(allowed.begin(), allowed.size()));
  }
  std::string choice(std::string_view key, std::string_view fallback,
                     std::span<const std::string_view> allowed);
  // An array of finite reals, each in [lo, hi], with at least min_size elements.
  std::vector<double> reals(std::string_view key, const std::vector<double>& fallback, double lo,
                            double hi, std::size_t min_size);

  // True when the key was given (by file or --set); marks it known.
  bool given(std::string_view key);

  // Leaves `key` out of the resolved config while it holds `fallback`: for keys added after
  // run directories were written, whose config text (and so its hash) must stay as it was.
  void omit_when_default(std::string_view key, const Value& fallback);

  // Throws ConfigError for the first key given but never read, listing the known keys.
  void finish() const;

  // Every value read, as a TOML document (what the run actually used).
  std::string resolved_toml() const;
  const std::map<std::string, Value>& resolved() const { return resolved_; }
  const Config& config() const { return config_; }

 private:
  // Marks `key` known and returns its entry, or nullptr when it was not given.
  const ConfigEntry* lookup(std::string_view key);

  const Config& config_;
  std::set<std::string, std::less<>> known_;
  std::map<std::string, Value> resolved_;
};

}  // namespace testbed
