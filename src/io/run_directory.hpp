// A run directory's identity and lock (docs/run-directory.md).
//
// `run.toml` says which run a directory holds: format and version, the
// drumdem version and the checkpoint and frame formats that wrote it, a
// random run id and the hash of the run's scenario.toml. Every checkpoint of
// the run carries the same id and hash (State::run), so `resume` refuses a
// checkpoint of another run and a scenario.toml edited since the start.
// `run.lock` is held (flock) by the one process writing the directory; the
// kernel drops it when that process dies, SIGKILL included.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "state/state.hpp"

namespace drumdem {

inline constexpr int64_t run_directory_version = 1;

struct RunIdentity {
  int64_t version = run_directory_version;  // of the run directory layout
  std::string drumdem_version;              // the build that started the run
  int64_t checkpoint_version = 0;           // io/checkpoint.hpp
  int64_t frames_version = 0;               // io/hdf5_frames.hpp
  RunTag tag;                               // run id, scenario hash, dimension
  std::string source;                       // absolute path of the scenario file run
};

// The version of this build (CMake's project version).
const char* drumdem_version();

// A fresh tag: a random 128-bit run id (std::random_device), the hash, the dimension.
RunTag new_run_tag(uint64_t scenario_hash, int dimension);
// 32 hex digits of the run id.
std::string run_id_hex(const RunTag& tag);
// FNV-1a 64 of a file's bytes. Throws Error naming the file.
uint64_t file_hash(const std::filesystem::path& file);

// run.toml of this build for `tag` and `source`, written atomically into dir.
void write_run_identity(const std::filesystem::path& dir, const RunTag& tag, const std::string& source);
// What a reader of a run directory reads: only its frames (analyze, render,
// which read nothing else of another checkpoint format), or its checkpoint
// too (resume).
// pictures: render, which checks the formats of the frames and the
// checkpoint itself and draws what it can read of them.
enum class RunUse { frames, resume, pictures };
// Read and check dir/run.toml: a one-line Error if the directory holds no
// drumdem run, or one of another directory or frames version, or (to
// resume) of another checkpoint version.
RunIdentity read_run_identity(const std::filesystem::path& dir, RunUse use = RunUse::resume);

// The names of drumdem outputs present in dir (run.toml, checkpoint.bin,
// *.chk, frames/, monitors.csv, ...): empty when dir holds no run.
std::vector<std::string> run_outputs_in(const std::filesystem::path& dir);
// Remove those outputs (and only those). Throws Error naming what could not go.
void remove_run_outputs(const std::filesystem::path& dir);

// An exclusive lock on dir/run.lock for the object's life. Throws Error if
// another process holds it ("DIR: another drumdem process (pid P) is writing
// this run directory").
class RunLock {
 public:
  explicit RunLock(const std::filesystem::path& dir);
  ~RunLock();
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace drumdem
