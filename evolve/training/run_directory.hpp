#pragma once
// A run directory (its files: trainer.hpp) and the one place that writes it: created
// whole or not at all, locked while a process trains in it, trimmed back to its
// checkpoint when a run resumes. Only rank 0 of an MPI job has one.
#include <filesystem>
#include <memory>
#include <string>

#include "core/dir_lock.hpp"
#include "core/json_file.hpp"
#include "evolve/training/run_state.hpp"

namespace testbed::run {

class RunDirectory {
 public:
  // The directory `out` names: "runs/x/" is runs/x.
  static std::filesystem::path normalised(const std::filesystem::path& out);
  // UserError, naming how to continue it, when `dir` exists already; naming --out when
  // its name cannot be a directory here (check_name, or the file system refuses it).
  static void check_absent(const std::filesystem::path& dir);
  // UserError naming --out when the last component is too long for a run directory.
  static void check_name(const std::filesystem::path& dir);
  // Whether the run directory's summary.json says it finished (as `testbed experiment`
  // counts a run done); false without one.
  static bool finished(const std::filesystem::path& dir);
  // Makes `dir` (which must not exist: UserError naming how to continue it) holding
  // `config_toml`, and locks it.
  static RunDirectory create(const std::filesystem::path& dir, const std::string& config_toml);
  // Locks an existing run directory for resuming; FileError when `dir` is none.
  static RunDirectory open(const std::filesystem::path& dir);

  const std::filesystem::path& path() const { return dir_; }
  std::filesystem::path config_file() const { return dir_ / "config.toml"; }
  std::filesystem::path checkpoint_file() const { return dir_ / "checkpoint.json"; }
  // champions/phaseL-genGGGG.json: the champion of a reporting point.
  static std::string champion_name(int level, int generation);
  std::filesystem::path champion_file(int level, int generation) const {
    return dir_ / "champions" / champion_name(level, generation);
  }
  std::filesystem::path final_champion_file() const { return dir_ / "champion.json"; }

  // Keeps the first `keep` lines of generations.jsonl (the generations the checkpoint
  // holds; a torn last line never) and removes the temporary files a killed writer left.
  void trim_log(long keep) const;
  // Removes every champion file (a run restarting from its config).
  void clear_champions() const;
  void append_generation(const Json& line) const;
  void save_checkpoint(const RunState& s, const std::string& config_hash) const;
  void write_summary(const Json& summary) const;

 private:
  RunDirectory(std::filesystem::path dir, std::unique_ptr<DirLock> lock)
      : dir_(std::move(dir)), lock_(std::move(lock)) {}

  std::filesystem::path dir_;
  std::unique_ptr<DirLock> lock_;
};

}  // namespace testbed::run
