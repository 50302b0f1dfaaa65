#include "state/page_vector.hpp"

#include <sys/mman.h>
#include <unistd.h>

namespace drumdem::pages {
namespace {
size_t page_size() {
  static const size_t size = static_cast<size_t>(sysconf(_SC_PAGESIZE));
  return size;
}
}  // namespace

size_t round_up(size_t bytes) {
  const size_t page = page_size();
  return (bytes + page - 1) / page * page;
}

void* map(size_t bytes) {
  void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  return p;
}

// Linux moves the page tables, not the pages: a store of any size grows
// or shrinks in about the same time.
void* remap(void* p, size_t old_bytes, size_t new_bytes) {
  void* q = mremap(p, old_bytes, new_bytes, MREMAP_MAYMOVE);
  if (q == MAP_FAILED) throw std::bad_alloc();
  return q;
}

void unmap(void* p, size_t bytes) { munmap(p, bytes); }

}  // namespace drumdem::pages
