#include "evolve/training/toml_fields.hpp"

#include <algorithm>

#include "core/config.hpp"
#include "core/error.hpp"

namespace testbed::run {

void toml_fail(const std::string& source, const std::string& key, const std::string& what) {
  throw ConfigError(source + ": " + key + ": " + what);
}

toml::table parse_toml_document(const std::string& text, const std::string& source) {
  check_toml_nesting(text, source);
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw ConfigError(source + ":" + std::to_string(e.source().begin.line) + ":" +
                      std::to_string(e.source().begin.column) + ": " +
                      std::string(e.description()));
  }
}

std::string toml_text(const toml::table& t, const char* key, const std::string& source,
                      const std::string& where, bool required) {
  const toml::node* n = t.get(key);
  if (n == nullptr) {
    if (required) toml_fail(source, where + key, "missing (a string is required)");
    return {};
  }
  if (!n->is_string()) toml_fail(source, where + key, "must be a string");
  return n->as_string()->get();
}

void toml_reject_unknown(const toml::table& t, std::initializer_list<std::string_view> known,
                         const std::string& source, const std::string& where) {
  for (const auto& [key, node] : t) {
    if (std::find(known.begin(), known.end(), key.str()) != known.end()) continue;
    std::string allowed;
    for (std::string_view k : known) allowed += (allowed.empty() ? "" : ", ") + std::string(k);
    toml_fail(source, where + std::string(key.str()), "unknown key (allowed: " + allowed + ")");
  }
}

}  // namespace testbed::run
