#include "app/args.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "core/error.hpp"

namespace testbed::cli {

ArgParser::ArgParser(std::string command, std::string summary)
    : command_(std::move(command)), summary_(std::move(summary)) {}

void ArgParser::flag(const std::string& name, const std::string& help, bool* out) {
  options_.push_back(Option{name, "", help, nullptr, out});
}

void ArgParser::option(const std::string& name, const std::string& metavar, const std::string& help,
                       std::function<void(const std::string&)> on_value) {
  options_.push_back(Option{name, metavar, help, std::move(on_value), nullptr});
}

void ArgParser::positional(const std::string& metavar, const std::string& help, std::string* out,
                           bool required) {
  positionals_.push_back(Positional{metavar, help, out, required});
}

bool ArgParser::parse(std::span<const std::string> args) {
  std::size_t next_positional = 0;
  const std::string see = " (see '" + command_ + " --help')";
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--help" || arg == "-h") {
      std::fputs(help().c_str(), stdout);
      return false;
    }
    if (arg.size() > 2 && arg.compare(0, 2, "--") == 0) {
      const auto eq = arg.find('=');
      const std::string name = arg.substr(0, eq);
      const Option* opt = nullptr;
      for (const Option& o : options_) {
        if (o.name == name) opt = &o;
      }
      if (opt == nullptr) throw UsageError(command_ + ": unknown flag '" + name + "'" + see);
      if (opt->flag != nullptr) {
        if (eq != std::string::npos)
          throw UsageError(command_ + ": flag '" + name + "' takes no value");
        *opt->flag = true;
        continue;
      }
      std::string value;
      if (eq != std::string::npos) {
        value = arg.substr(eq + 1);
      } else if (i + 1 < args.size()) {
        value = args[++i];
      } else {
        throw UsageError(command_ + ": flag '" + name + "' needs a value " + opt->metavar + see);
      }
      // No option means anything by an empty value (train --out "" wrote to the default
      // run directory, --episodes-out "" was ignored).
      if (value.empty())
        throw UsageError(command_ + ": flag '" + name + "' needs a value " + opt->metavar +
                         ", got an empty one" + see);
      opt->on_value(value);
      continue;
    }
    if (next_positional >= positionals_.size()) {
      throw UsageError(command_ + ": unexpected argument '" + arg + "'" + see);
    }
    *positionals_[next_positional++].out = arg;
  }
  for (std::size_t p = next_positional; p < positionals_.size(); ++p) {
    if (positionals_[p].required) {
      throw UsageError(command_ + ": missing argument " + positionals_[p].metavar + see);
    }
  }
  return true;
}

std::string ArgParser::help() const {
  std::ostringstream s;
  s << "usage: " << command_;
  for (const Positional& p : positionals_)
    s << (p.required ? " " : " [") << p.metavar << (p.required ? "" : "]");
  if (!options_.empty()) s << " [options]";
  s << "\n\n" << summary_ << "\n";
  if (!positionals_.empty()) {
    s << "\narguments:\n";
    for (const Positional& p : positionals_) s << "  " << p.metavar << "\n      " << p.help << "\n";
  }
  s << "\noptions:\n";
  for (const Option& o : options_) {
    s << "  " << o.name << (o.metavar.empty() ? "" : " " + o.metavar) << "\n      " << o.help
      << "\n";
  }
  s << "  --help\n      show this help and exit\n";
  return s.str();
}

int run_subcommand(const std::string& command, std::span<const Subcommand> subcommands,
                   std::span<const std::string> args, std::string_view kind) {
  const std::string what(kind);
  std::string allowed;
  for (const Subcommand& s : subcommands)
    allowed += (allowed.empty() ? "" : ", ") + std::string(s.name);
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    std::printf("usage: %s <%s> [options]\n\n%ss:\n", command.c_str(), what.c_str(), what.c_str());
    for (const Subcommand& s : subcommands)
      std::printf("  %-10s %s\n", std::string(s.name).c_str(), std::string(s.summary).c_str());
    std::printf("\nEach %s takes --help ('%s %s --help').\n", what.c_str(), command.c_str(),
                std::string(subcommands.empty() ? "NAME" : subcommands.front().name).c_str());
    return 0;
  }
  if (args.empty()) throw UsageError(command + ": missing " + what + " (allowed: " + allowed + ")");
  for (const Subcommand& s : subcommands) {
    if (args[0] == s.name) return s.run(args.subspan(1));
  }
  throw UsageError(command + ": unknown " + what + " '" + args[0] + "' (allowed: " + allowed + ")");
}

double parse_finite(const std::string& flag, const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (text.empty() || end != begin + text.size()) {
    throw UsageError(flag + ": '" + text + "' is not a number");
  }
  if (!std::isfinite(v))
    throw UsageError(flag + ": '" + text + "' is not finite (allowed: finite numbers)");
  return v;
}

std::int64_t parse_integer(const std::string& flag, const std::string& text, std::int64_t lo,
                           std::int64_t hi) {
  std::int64_t v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size() || v < lo || v > hi) {
    throw UsageError(flag + ": '" + text + "' must be an integer from " + std::to_string(lo) +
                     " to " + std::to_string(hi));
  }
  return v;
}

std::uint64_t parse_seed(const std::string& flag, const std::string& text) {
  std::uint64_t v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size() || text.empty()) {
    throw UsageError(flag + ": '" + text + "' must be an integer from 0 to 18446744073709551615");
  }
  return v;
}

}  // namespace testbed::cli
