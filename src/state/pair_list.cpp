#include "state/pair_list.hpp"

#include <algorithm>
#include <utility>

namespace drumdem {

int64_t PairList::find(int32_t i, int32_t j) const {
  if (i > j) std::swap(i, j);
  if (static_cast<size_t>(i) + 1 >= start.size()) return -1;
  const auto first = partner.begin() + start[i], last = partner.begin() + start[i + 1];
  const auto it = std::lower_bound(first, last, j);
  return (it != last && *it == j) ? it - partner.begin() : -1;
}

size_t PairList::open_contacts() const {
  return static_cast<size_t>(std::count_if(contact.begin(), contact.end(), [](uint32_t c) { return c != 0; }));
}

namespace {
// Room for n store entries: exact the first time, then 1/8 beyond (the
// store grows by the contacts that open between rebuilds).
template <class T>
void grow_store(std::vector<T>& v, size_t n) {
  if (v.capacity() < n) v.reserve(v.size() <= 1 ? n : n + n / 8);
  v.resize(n);
}
}  // namespace

ContactHistory& PairList::open_contact(size_t slot, const ContactHistory& h) {
  if (history.empty()) history.assign(1, ContactHistory{});
  const size_t k = history.size();
  grow_store(history, k + 1);
  history[k] = h;
  contact[slot] = static_cast<uint32_t>(k);
  return history[k];
}

void PairList::close_all() {
  std::fill(contact.begin(), contact.end(), 0u);
  history.assign(1, ContactHistory{});
  std::fill(between_output.begin(), between_output.end(), PairOutput{});
}

void PairList::open_pending(int threads) {
  if (history.empty()) close_all();
  size_t total = history.size();
  for (int t = 0; t < threads; ++t) total += pending[t].size();
  if (total == history.size()) return;
  size_t k = history.size();
  grow_store(history, total);
  for (int t = 0; t < threads; ++t)
    for (const Pending& e : pending[t]) {
      history[k] = ContactHistory{};
      contact[e.slot] = static_cast<uint32_t>(k++);
    }
}

size_t PairList::bytes() const {
  size_t total = 0;
  each_array([&](const char*, size_t b) { total += b; });
  return total;
}

}  // namespace drumdem
