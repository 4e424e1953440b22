#include "evolve/training/run_directory.hpp"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace testbed::run {

namespace fs = std::filesystem;

namespace {

// The temporary twins `prefix`PID of runs killed before their rename: a twin is removed
// when no process PID is alive (a live one may be building its directory right now).
void remove_dead_twins(const fs::path& parent, const std::string& prefix) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(parent, ec)) {
    const std::string name = entry.path().filename().string();
    if (!name.starts_with(prefix)) continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.empty() || digits.size() > 9 ||
        digits.find_first_not_of("0123456789") != std::string::npos)
      continue;
    if (::kill(static_cast<pid_t>(std::stol(digits)), 0) != 0 && errno == ESRCH)
      fs::remove_all(entry.path(), ec);
  }
}

}  // namespace

// Its temporary twin must sit beside it, not in it.
fs::path RunDirectory::normalised(const fs::path& out) {
  fs::path dir = out.lexically_normal();
  if (!dir.has_filename() && dir.has_parent_path()) dir = dir.parent_path();
  return dir;
}

namespace {
UserError taken(const fs::path& dir) {
  return UserError("run directory " + dir.string() +
                   " already exists; choose another --out, or continue it with: testbed "
                   "train --resume " +
                   dir.string());
}
}  // namespace

void RunDirectory::check_absent(const fs::path& dir) {
  check_name(dir);
  std::error_code ec;
  const bool there = fs::exists(dir, ec);
  if (ec)
    throw UserError("--out " + dir.string() + ": not a usable run directory (" + ec.message() +
                    "); choose another --out");
  if (there) throw taken(dir);
}

bool RunDirectory::finished(const fs::path& dir) {
  return fs::exists(dir / "summary.json") &&
         read_json_file(dir / "summary.json").value("status", "") == "finished";
}

void RunDirectory::check_name(const fs::path& dir) {
  // The directory is built under its name plus ".tmp-PID" (create()), which must fit the
  // file system's NAME_MAX of 255 bytes too.
  constexpr std::size_t kLongest = 255 - std::char_traits<char>::length(".tmp-4294967295");
  const std::string name = dir.filename().string();
  if (name.size() > kLongest)
    throw UserError("--out: the name '" + name.substr(0, 40) + "...' is " +
                    std::to_string(name.size()) + " bytes; at most " + std::to_string(kLongest) +
                    " (the file system's 255, less the room for the temporary name a run "
                    "directory is built under)");
}

RunDirectory RunDirectory::create(const fs::path& out, const std::string& config_toml) {
  const fs::path dir = normalised(out);
  check_absent(dir);
  // The directory is built under a temporary name beside it and renamed into place
  // without replacing anything: it appears whole, config and lock included, or not at
  // all, and of two runs started together one gets it (the lock follows the rename).
  const fs::path parent = dir.has_parent_path() ? dir.parent_path() : fs::path(".");
  remove_dead_twins(parent, dir.filename().string() + ".tmp-");
  const fs::path tmp = parent / (dir.filename().string() + ".tmp-" + std::to_string(::getpid()));
  std::error_code ec;
  fs::create_directories(tmp / "champions", ec);
  if (ec) throw FileError(dir.string() + ": cannot create the run directory: " + ec.message());
  write_file_atomic(tmp / "config.toml", config_toml);
  auto lock = std::make_unique<DirLock>(tmp);
  int renamed = ::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, dir.c_str(), RENAME_NOREPLACE);
  if (renamed != 0 && (errno == EINVAL || errno == ENOSYS)) {
    // A file system without RENAME_NOREPLACE: a plain rename, which still refuses a
    // non-empty target.
    renamed = fs::exists(dir) ? (errno = EEXIST, -1) : ::rename(tmp.c_str(), dir.c_str());
  }
  if (renamed != 0) {
    const int err = errno;
    fs::remove_all(tmp, ec);
    if (err == EEXIST || err == ENOTEMPTY) throw taken(dir);
    throw FileError(dir.string() + ": cannot create the run directory: " + std::strerror(err));
  }
  return RunDirectory(dir, std::move(lock));
}

RunDirectory RunDirectory::open(const fs::path& dir) {
  const fs::path config_file = dir / "config.toml";
  if (!fs::exists(config_file))
    throw FileError(config_file.string() + ": not found; is " + dir.string() + " a run directory?");
  return RunDirectory(dir, std::make_unique<DirLock>(dir));
}

std::string RunDirectory::champion_name(int level, int generation) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "phase%d-gen%04d.json", level + 1, generation);
  return buf;
}

// A crash between a log line and its checkpoint would otherwise repeat lines on resume.
void RunDirectory::trim_log(long keep) const {
  std::error_code ec;
  for (const auto& entry : fs::recursive_directory_iterator(dir_, ec))
    if (entry.is_regular_file(ec) &&
        entry.path().filename().string().find(".tmp-") != std::string::npos)
      fs::remove(entry.path(), ec);
  const fs::path file = dir_ / "generations.jsonl";
  if (!fs::exists(file)) return;
  const std::string text = read_file(file);
  std::string kept;
  std::size_t start = 0;
  for (long n = 0; n < keep; ++n) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) break;  // the rest is a torn line
    kept.append(text, start, end - start + 1);
    start = end + 1;
  }
  write_file_atomic(file, kept);
}

void RunDirectory::clear_champions() const {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir_ / "champions", ec))
    fs::remove(entry.path(), ec);
}

void RunDirectory::append_generation(const Json& line) const {
  std::ofstream out(dir_ / "generations.jsonl", std::ios::app);
  out << line.dump() << "\n";
  if (!out) throw FileError((dir_ / "generations.jsonl").string() + ": cannot append");
}

void RunDirectory::save_checkpoint(const RunState& s, const std::string& config_hash) const {
  run::save_checkpoint(checkpoint_file(), s, config_hash);
}

void RunDirectory::write_summary(const Json& summary) const {
  write_json_file(dir_ / "summary.json", summary);
}

}  // namespace testbed::run
