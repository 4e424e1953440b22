#pragma once
// Reading the batch files that are TOML documents of tables rather than flat config keys
// (experiment specs, claims files): parse with line and column, and fields whose errors
// name the file, the key's path and what is allowed.
#include <toml++/toml.h>

#include <initializer_list>
#include <string>
#include <string_view>

namespace testbed::run {

[[noreturn]] void toml_fail(const std::string& source, const std::string& key,
                            const std::string& what);

// The document, or a ConfigError "SOURCE:LINE:COLUMN: what".
toml::table parse_toml_document(const std::string& text, const std::string& source);

// t[key] as a string; empty when absent and not required. `where` prefixes the key
// ("config[2].").
std::string toml_text(const toml::table& t, const char* key, const std::string& source,
                      const std::string& where, bool required);

// A key of t outside `known` is an error listing the allowed ones.
void toml_reject_unknown(const toml::table& t, std::initializer_list<std::string_view> known,
                         const std::string& source, const std::string& where);

}  // namespace testbed::run
