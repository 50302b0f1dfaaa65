// How the list's and the store's vectors grow and shrink: by a sixteenth,
// not by std::vector's doubling. The per-slot arrays and the store of open
// contacts are most of the memory (docs/performance.md), and a need that
// rises a little must not double them; a bed that loosens (a drum starting
// to turn keeps about 60 % of its settled contacts) gives its memory back.
#pragma once
#include <algorithm>
#include <cstddef>
#include <vector>

#include "state/page_vector.hpp"

namespace drumdem {

// Bytes a vector holds (its capacity): what State::each_array reports.
template <class V>
size_t capacity_bytes(const V& v) {
  return v.capacity() * sizeof(typename V::value_type);
}

// The policy's two numbers: a vector grows to its need plus 1/16, and one
// holding more than 1/8 beyond its need gives the rest back.
inline size_t with_margin(size_t need) { return need + need / 16; }
inline bool beyond_margin(size_t capacity, size_t need) { return capacity > need + need / 8 + 64; }

// resize(n), growing a vector past its capacity to n plus 1/16 (exactly n
// the first time: a first build or restore knows its size).
template <class V>  // a std::vector or a PageVector
void resize_with_margin(V& v, size_t n) {
  if (v.capacity() < n) v.reserve(v.size() <= 1 ? n : with_margin(n));
  v.resize(n);
}

// A vector holding more than 1/8 beyond `need` (at least its size) is
// copied into need plus 1/16: a need that holds within 1/16 never
// reallocates, one that falls by more than 1/16 does once.
template <class T>
void trim_capacity(std::vector<T>& v, size_t need) {
  need = std::max(need, v.size());
  if (!beyond_margin(v.capacity(), need)) return;
  std::vector<T> kept;
  kept.reserve(with_margin(need));
  kept.assign(v.begin(), v.end());
  v.swap(kept);
}

// The store (a PageVector) gives its pages back in place.
template <class T>
void trim_capacity(PageVector<T>& v, size_t need) {
  need = std::max(need, v.size());
  if (beyond_margin(v.capacity(), need)) v.shrink_to(with_margin(need));
}

// resize(n) of a PageVector whose elements are all written afterwards:
// past its capacity it grows to n plus 1/16 (by remapping: the pages it
// holds kept), more than 1/8 within it it shrinks to n plus 1/16 in place.
// The margin applies from the first time: a count that drifts from build
// to build (the slots between force blocks) would otherwise grow it again
// at the next build (at 10^6 particles, tens of MB of fresh pages: 0.19 s
// of a 0.5 s rebuild).
template <class T>
void resize_for_rewrite(PageVector<T>& v, size_t n) {
  if (v.size() > n) v.resize(n);
  if (v.capacity() < n)
    v.reserve(with_margin(n));
  else if (beyond_margin(v.capacity(), n))
    v.shrink_to(with_margin(n));
  v.resize(n);
}

}  // namespace drumdem
