// How long drumdem's OpenMP threads spin before they sleep while waiting (at
// a step's barrier, between steps). libgomp spins 300,000 times by default:
// on a machine shared with other jobs the spinning threads take cores from
// them and from each other. A few thousand spins cover the short waits of a
// step (measured: docs/performance.md, "Threads that wait") and then the
// thread sleeps.
//
// libgomp reads GOMP_SPINCOUNT and OMP_WAIT_POLICY once, in its own
// initialiser, before main() runs: main() cannot set them, nor can the
// executable's .preinit_array (libc's initialiser resets the environment
// after it). This initialiser runs in its own shared library, linked after
// libgomp so that the loader runs it before libgomp's (each library's
// initialiser runs after those of the libraries it needs, and among the
// others in reverse order of DT_NEEDED). cli.wait_policy checks that it
// takes effect. A user's OMP_WAIT_POLICY or GOMP_SPINCOUNT is kept.
#include "cli/wait_policy.hpp"

#include <cstdlib>
#include <string>

namespace {

constexpr const char* kSpinCount = "10000";

bool set_by_drumdem = false;

[[gnu::constructor]] void drumdem_default_spin_count() {
  if (std::getenv("OMP_WAIT_POLICY") == nullptr && std::getenv("GOMP_SPINCOUNT") == nullptr)
    set_by_drumdem = setenv("GOMP_SPINCOUNT", kSpinCount, 0) == 0;
}

}  // namespace

namespace drumdem {

std::string omp_wait_description() {
  if (set_by_drumdem)
    return std::string("spin ") + kSpinCount + " times, then sleep (drumdem's default GOMP_SPINCOUNT)";
  const char* policy = std::getenv("OMP_WAIT_POLICY");
  const char* spin = std::getenv("GOMP_SPINCOUNT");
  std::string d = "as the environment sets:";
  if (policy) d += std::string(" OMP_WAIT_POLICY=") + policy;
  if (spin) d += std::string(" GOMP_SPINCOUNT=") + spin;
  return d;
}

}  // namespace drumdem
