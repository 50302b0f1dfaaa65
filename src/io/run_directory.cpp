#include "io/run_directory.hpp"

#include <fcntl.h>
#include <sys/types.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <random>
#include <sstream>
#include <toml++/toml.h>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "io/hdf5_frames.hpp"

namespace fs = std::filesystem;

namespace drumdem {
namespace {

// Files and folders a run writes (runner, render); `*.chk` and `*.tmp` besides.
constexpr const char* output_names[] = {
    "run.toml",          "scenario.toml", "source.txt",    "checkpoint.bin",
    "monitors.csv",      "frames.csv",    "particles.csv", "contacts.csv",
    "wall_contacts.csv", "trajectory.h5", "particles.pvd", "contacts.pvd",
    "drum.pvd",          "frames",        "images",        "granules.csv",
    "bond_events.csv",
};

bool is_output_name(const std::string& name) {
  for (const char* n : output_names)
    if (name == n) return true;
  const auto ends = [&](const char* suffix) {
    const size_t k = std::strlen(suffix);
    return name.size() > k && name.compare(name.size() - k, k, suffix) == 0;
  };
  return ends(".chk") || ends(".chk.tmp") || ends(".bin.tmp") || ends(".pvd.tmp") || ends(".toml.tmp");
}

std::string hex64(uint64_t v) { return fmt::format("{:016x}", v); }

uint64_t parse_hex64(const std::string& s, const fs::path& file, const char* key) {
  if (s.size() != 16 || s.find_first_not_of("0123456789abcdef") != std::string::npos)
    throw Error(fmt::format("{}: key '{}' must be 16 hex digits (got '{}')", file.string(), key, s));
  return std::stoull(s, nullptr, 16);
}

}  // namespace

const char* drumdem_version() { return DRUMDEM_VERSION; }

RunTag new_run_tag(uint64_t scenario_hash, int dimension) {
  std::random_device rd;
  RunTag t;
  for (uint64_t& w : t.run_id) w = (uint64_t(rd()) << 32) ^ uint64_t(rd());
  t.scenario_hash = scenario_hash;
  t.dimension = dimension;
  return t;
}

std::string run_id_hex(const RunTag& t) { return hex64(t.run_id[0]) + hex64(t.run_id[1]); }

uint64_t file_hash(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(fmt::format("{}: cannot open: {}", file.string(), std::strerror(errno)));
  uint64_t h = fnv1a_offset;
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof buf);
    h = fnv1a(buf, static_cast<size_t>(in.gcount()), h);
  }
  if (in.bad()) throw Error(fmt::format("{}: read failed", file.string()));
  return h;
}

void write_run_identity(const fs::path& dir, const RunTag& tag, const std::string& source) {
  toml::table t{{"format", "drumdem-run"},
                {"version", run_directory_version},
                {"drumdem_version", drumdem_version()},
                {"checkpoint_version", int64_t{checkpoint_version}},
                {"frames_version", hdf5_frames_version},
                {"run_id", run_id_hex(tag)},
                {"scenario_hash", hex64(tag.scenario_hash)},
                {"dimension", int64_t{tag.dimension}},
                {"source", source}};
  std::ostringstream out;
  out << "# drumdem run directory (docs/run-directory.md); do not edit\n" << t << "\n";
  write_file_atomic(dir / "run.toml", out.str());
}

RunIdentity read_run_identity(const fs::path& dir, RunUse use) {
  const fs::path file = dir / "run.toml";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw Error(fmt::format("{}: not a directory", dir.string()));
  if (!fs::exists(file, ec))
    throw Error(fmt::format("{}: not a drumdem run directory (no run.toml){}", dir.string(),
                            fs::exists(dir / "source.txt", ec) ? "; it was written by an older drumdem" : ""));
  toml::table t;
  try {
    t = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    throw Error(fmt::format("{}:{}: not a drumdem run identity: {}", file.string(), e.source().begin.line,
                            e.description()));
  }
  const auto str = [&](const char* key) {
    const auto v = t[key].value<std::string>();
    if (!v) throw Error(fmt::format("{}: key '{}' is missing or not a string", file.string(), key));
    return *v;
  };
  const auto num = [&](const char* key) {
    const auto v = t[key].value<int64_t>();
    if (!v) throw Error(fmt::format("{}: key '{}' is missing or not an integer", file.string(), key));
    return *v;
  };
  if (str("format") != "drumdem-run") throw Error(fmt::format("{}: not a drumdem run identity", file.string()));
  RunIdentity id;
  id.version = num("version");
  id.drumdem_version = str("drumdem_version");
  if (id.version != run_directory_version)
    throw Error(fmt::format("{}: run directory version {} (drumdem {}); this drumdem {} reads version {}",
                            dir.string(), id.version, id.drumdem_version, drumdem_version(),
                            run_directory_version));
  id.checkpoint_version = num("checkpoint_version");
  id.frames_version = num("frames_version");
  if (use == RunUse::frames && id.frames_version != hdf5_frames_version)
    throw Error(fmt::format("{}: a run of drumdem {} (frames format {}); this drumdem {} reads frames format {}",
                            dir.string(), id.drumdem_version, id.frames_version, drumdem_version(),
                            hdf5_frames_version));
  if (use == RunUse::resume &&
      (id.checkpoint_version != checkpoint_version || id.frames_version != hdf5_frames_version))
    throw Error(fmt::format("{}: a run of drumdem {} (checkpoint format {}, frames format {}); this drumdem {} "
                            "reads checkpoint format {}, frames format {}",
                            dir.string(), id.drumdem_version, id.checkpoint_version, id.frames_version,
                            drumdem_version(), checkpoint_version, hdf5_frames_version));
  const std::string run_id = str("run_id");
  if (run_id.size() != 32) throw Error(fmt::format("{}: key 'run_id' must be 32 hex digits", file.string()));
  id.tag.run_id[0] = parse_hex64(run_id.substr(0, 16), file, "run_id");
  id.tag.run_id[1] = parse_hex64(run_id.substr(16), file, "run_id");
  id.tag.scenario_hash = parse_hex64(str("scenario_hash"), file, "scenario_hash");
  id.tag.dimension = static_cast<int32_t>(num("dimension"));
  id.source = str("source");
  return id;
}

std::vector<std::string> run_outputs_in(const fs::path& dir) {
  std::vector<std::string> found;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (is_output_name(name)) found.push_back(name);
  }
  std::sort(found.begin(), found.end());
  return found;
}

void remove_run_outputs(const fs::path& dir) {
  for (const std::string& name : run_outputs_in(dir)) {
    std::error_code ec;
    fs::remove_all(dir / name, ec);
    if (ec) throw Error(fmt::format("{}: cannot remove the old run's output: {}", (dir / name).string(), ec.message()));
  }
}

RunLock::RunLock(const fs::path& dir) {
  const fs::path file = dir / "run.lock";
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw Error(fmt::format("{}: cannot create the run lock: {}", file.string(), io_failure_reason(errno)));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int e = errno;
    char pid[32] = {};
    const ssize_t n = ::pread(fd_, pid, sizeof pid - 1, 0);
    ::close(fd_);
    fd_ = -1;
    if (e == EWOULDBLOCK) {
      std::string who = n > 0 ? std::string(pid, static_cast<size_t>(n)) : "";
      while (!who.empty() && (who.back() == '\n' || who.back() == ' ')) who.pop_back();
      throw Error(fmt::format("{}: another drumdem process{} is writing this run directory; wait for it or stop it",
                              dir.string(), who.empty() ? "" : fmt::format(" (pid {})", who)));
    }
    throw Error(fmt::format("{}: cannot lock: {}", file.string(), std::strerror(e)));
  }
  const std::string me = fmt::format("{}\n", ::getpid());
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, me.data(), me.size(), 0) < 0) {
    // The lock holds without the pid; only the message of a second process loses it.
  }
}

RunLock::~RunLock() {
  if (fd_ >= 0) ::close(fd_);  // closing drops the flock
}

}  // namespace drumdem
