#include "core/config.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/nesting.hpp"

namespace testbed {

struct ConfigEntry {
  const toml::node* node;
  std::string source;  // "file:line" or "--set key=value"
};
using Entry = ConfigEntry;

struct Config::Impl {
  // Parsed documents own the nodes that entries point to; unique_ptr keeps them in place.
  std::vector<std::unique_ptr<toml::table>> documents;
  std::map<std::string, Entry, std::less<>> entries;

  void flatten(const toml::table& table, const std::string& prefix, std::string_view file) {
    for (auto&& [k, node] : table) {
      std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
      if (const toml::table* sub = node.as_table()) {
        flatten(*sub, key, file);
      } else {
        std::string source(file);
        const auto line = node.source().begin.line;
        // append() rather than + ":" + ...: g++ 12 warns falsely (-Wrestrict) on the latter.
        if (line > 0) source.append(":").append(std::to_string(line));
        entries.insert_or_assign(std::move(key), Entry{&node, std::move(source)});
      }
    }
  }
};

Config::Config() : impl_(std::make_unique<Impl>()) {}
Config::~Config() = default;
Config::Config(Config&&) noexcept = default;
Config& Config::operator=(Config&&) noexcept = default;

void check_toml_nesting(std::string_view text, std::string_view source) {
  if (const long line = toml_too_deep(text))
    throw ConfigError(std::string(source) + ":" + std::to_string(line) +
                      ": keys, tables or values nest deeper than " + std::to_string(kMaxNesting));
}

Config Config::parse(std::string_view text, std::string_view source) {
  check_toml_nesting(text, source);
  Config c;
  try {
    auto doc = std::make_unique<toml::table>(toml::parse(text, source));
    c.impl_->flatten(*doc, "", source);
    c.impl_->documents.push_back(std::move(doc));
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << source << ":" << e.source().begin.line << ":" << e.source().begin.column
        << ": invalid TOML: " << e.description();
    throw ConfigError(msg.str());
  }
  return c;
}

Config Config::load(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw ConfigError("config file '" + file.string() + "' does not exist or is not a file");
  }
  const std::string text = read_file(file);
  check_toml_nesting(text, file.string());
  try {
    Config c;
    auto doc = std::make_unique<toml::table>(toml::parse(text, file.string()));
    c.impl_->flatten(*doc, "", file.string());
    c.impl_->documents.push_back(std::move(doc));
    return c;
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << file.string() << ":" << e.source().begin.line << ":" << e.source().begin.column
        << ": invalid TOML: " << e.description();
    throw ConfigError(msg.str());
  }
}

void Config::set(std::string_view assignment, std::string_view source_label) {
  const std::string source =
      source_label.empty() ? "--set " + std::string(assignment) : std::string(source_label);
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw ConfigError(source + ": expected key=value, e.g. --set acrobot.lc=1.0");
  }
  const std::string key(assignment.substr(0, eq));
  for (char ch : key) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                    (ch >= '0' && ch <= '9') || ch == '_' || ch == '-' || ch == '.';
    if (!ok)
      throw ConfigError(source + ": key '" + key +
                        "' may hold only letters, digits, '_', '-' and '.'");
  }
  const std::string value(assignment.substr(eq + 1));
  auto doc = std::make_unique<toml::table>();
  bool parsed = false;
  try {
    const std::string text = "v = " + value;
    *doc = toml::parse(std::string_view(text), std::string_view("--set"));
    parsed = doc->size() == 1 && doc->contains("v");
  } catch (const toml::parse_error&) {
  }
  if (!parsed) {
    doc = std::make_unique<toml::table>();
    doc->insert("v", value);
  }
  const toml::node* node = doc->get("v");
  if (node->is_table()) throw ConfigError(source + ": a value must not be a table");
  impl_->entries.insert_or_assign(key, Entry{node, source});
  impl_->documents.push_back(std::move(doc));
}

bool Config::has(std::string_view key) const {
  return impl_->entries.find(key) != impl_->entries.end();
}

namespace {

[[noreturn]] void bad(const Entry& e, std::string_view key, const std::string& what) {
  throw ConfigError(e.source + ": key '" + std::string(key) + "': " + what);
}

std::string describe(const toml::node& n) {
  std::ostringstream s;
  n.visit([&](auto&& v) { s << v; });
  return s.str();
}

template <typename T>
std::string num(T v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

ConfigReader::ConfigReader(const Config& config) : config_(config) {}

const ConfigEntry* ConfigReader::lookup(std::string_view key) {
  known_.emplace(key);
  const auto it = config_.impl_->entries.find(key);
  return it == config_.impl_->entries.end() ? nullptr : &it->second;
}

bool ConfigReader::given(std::string_view key) { return lookup(key) != nullptr; }

std::int64_t ConfigReader::integer(std::string_view key, std::int64_t fallback, std::int64_t lo,
                                   std::int64_t hi) {
  std::int64_t v = fallback;
  if (const Entry* found = lookup(key)) {
    const Entry& e = *found;
    const std::string range = "an integer from " + num(lo) + " to " + num(hi);
    if (!e.node->is_integer()) bad(e, key, "must be " + range + " (got " + describe(*e.node) + ")");
    v = *e.node->value<std::int64_t>();
    if (v < lo || v > hi) bad(e, key, "must be " + range + " (got " + num(v) + ")");
  }
  resolved_.insert_or_assign(std::string(key), v);
  return v;
}

double ConfigReader::real(std::string_view key, double fallback, double lo, double hi) {
  double v = fallback;
  if (const Entry* found = lookup(key)) {
    const Entry& e = *found;
    const std::string range = "a finite number from " + num(lo) + " to " + num(hi);
    if (!e.node->is_number()) bad(e, key, "must be " + range + " (got " + describe(*e.node) + ")");
    v = *e.node->value<double>();
    if (!std::isfinite(v) || v < lo || v > hi)
      bad(e, key, "must be " + range + " (got " + num(v) + ")");
  }
  resolved_.insert_or_assign(std::string(key), v);
  return v;
}

bool ConfigReader::boolean(std::string_view key, bool fallback) {
  bool v = fallback;
  if (const Entry* found = lookup(key)) {
    const Entry& e = *found;
    if (!e.node->is_boolean()) bad(e, key, "must be true or false (got " + describe(*e.node) + ")");
    v = *e.node->value<bool>();
  }
  resolved_.insert_or_assign(std::string(key), v);
  return v;
}

std::string ConfigReader::choice(std::string_view key, std::string_view fallback,
                                 std::span<const std::string_view> allowed) {
  std::string v(fallback);
  if (const Entry* found = lookup(key)) {
    const Entry& e = *found;
    std::string list;
    for (auto a : allowed)
      list += (list.empty() ? "" : ", ") + std::string("\"") + std::string(a) + "\"";
    if (!e.node->is_string())
      bad(e, key, "must be one of " + list + " (got " + describe(*e.node) + ")");
    v = *e.node->value<std::string>();
    bool ok = false;
    for (auto a : allowed) ok = ok || a == v;
    if (!ok) bad(e, key, "must be one of " + list + " (got \"" + v + "\")");
  }
  resolved_.insert_or_assign(std::string(key), v);
  return v;
}

std::vector<double> ConfigReader::reals(std::string_view key, const std::vector<double>& fallback,
                                        double lo, double hi, std::size_t min_size) {
  std::vector<double> v = fallback;
  if (const Entry* found = lookup(key)) {
    const Entry& e = *found;
    const std::string what = "must be an array of at least " + num(min_size) +
                             " finite numbers from " + num(lo) + " to " + num(hi);
    const toml::array* arr = e.node->as_array();
    if (arr == nullptr || arr->size() < min_size)
      bad(e, key, what + " (got " + describe(*e.node) + ")");
    v.clear();
    for (const toml::node& item : *arr) {
      if (!item.is_number()) bad(e, key, what + " (got " + describe(*e.node) + ")");
      const double x = *item.value<double>();
      if (!std::isfinite(x) || x < lo || x > hi) bad(e, key, what + " (got " + num(x) + ")");
      v.push_back(x);
    }
  }
  resolved_.insert_or_assign(std::string(key), v);
  return v;
}

void ConfigReader::omit_when_default(std::string_view key, const Value& fallback) {
  const auto it = resolved_.find(std::string(key));
  if (it != resolved_.end() && it->second == fallback) resolved_.erase(it);
}

void ConfigReader::finish() const {
  for (const auto& [key, entry] : config_.impl_->entries) {
    if (known_.count(key) != 0) continue;
    std::string list;
    for (const auto& k : known_) list += (list.empty() ? "" : ", ") + k;
    throw ConfigError(entry.source + ": unknown key '" + key + "' (known keys: " + list + ")");
  }
}

std::string ConfigReader::resolved_toml() const {
  toml::table root;
  for (const auto& [key, value] : resolved_) {
    toml::table* t = &root;
    std::string_view rest = key;
    for (auto dot = rest.find('.'); dot != std::string_view::npos; dot = rest.find('.')) {
      const std::string part(rest.substr(0, dot));
      if (!t->contains(part)) t->insert(part, toml::table{});
      t = t->get(part)->as_table();
      rest.remove_prefix(dot + 1);
    }
    const std::string leaf(rest);
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, std::vector<double>>) {
            toml::array a;
            for (double x : v) a.push_back(x);
            t->insert_or_assign(leaf, std::move(a));
          } else {
            t->insert_or_assign(leaf, v);
          }
        },
        value);
  }
  std::ostringstream s;
  s << root << "\n";
  return s.str();
}

}  // namespace testbed
