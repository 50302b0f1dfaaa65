#include "state/pair_list.hpp"

#include <algorithm>
#include <cmath>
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

ContactHistory& PairList::open_contact(size_t slot, const ContactHistory& h) {
  if (history.empty()) history.assign(1, StoreEntry{});
  const size_t k = history.size();
  resize_with_margin(history, k + 1);
  static_cast<ContactHistory&>(history[k]) = h;
  contact[slot] = static_cast<uint32_t>(k);
  return history[k];
}

void PairList::clear_holes() {
  holes.clear();
  for (auto& t : closed) t.clear();
  holes_known = true;
}

void PairList::close_all() {
  std::fill(contact.begin(), contact.end(), 0u);
  history.assign(1, StoreEntry{});
  std::fill(between_output.begin(), between_output.end(), PairForce{});
  std::fill(between_rolling.begin(), between_rolling.end(), Vec3{});
  clear_holes();
}

namespace {
// The holes of a store whose slots are `contact` (entries 1.. that no slot
// names), ascending.
void derive_holes(const std::vector<uint32_t>& contact, size_t entries, std::vector<uint32_t>& holes) {
  std::vector<uint8_t> named(entries, 0);
  for (uint32_t c : contact) named[c] = 1;
  holes.clear();
  for (size_t k = 1; k < entries; ++k)
    if (!named[k]) holes.push_back(static_cast<uint32_t>(k));
}

// Where slot sl's contact belongs in a store kept in slot order: the entry
// of the nearest open slot before it (0 if none within a few slots).
uint32_t entry_near(const std::vector<uint32_t>& contact, size_t sl) {
  for (size_t back = 0; back < 32 && sl > back; ++back)
    if (contact[sl - back - 1] != 0) return contact[sl - back - 1];
  return 0;
}
}  // namespace

void PairList::open_pending(int threads) {
  if (history.empty()) close_all();
  if (!holes_known) {  // a restored list: the slots say which entries are holes, this step's closed ones too
    clear_holes();
    derive_holes(contact, history.size(), holes);
  }
  // This step's holes join the list (each thread's in its own order: sorted here).
  const auto old_holes = static_cast<std::ptrdiff_t>(holes.size());
  for (auto& t : closed) {
    holes.insert(holes.end(), t.begin(), t.end());
    t.clear();
  }
  if (static_cast<std::ptrdiff_t>(holes.size()) > old_holes) {
    std::sort(holes.begin() + old_holes, holes.end());
    std::inplace_merge(holes.begin(), holes.begin() + old_holes, holes.end());
  }
  size_t opening = 0;
  for (int t = 0; t < threads; ++t) opening += pending[t].size();
  if (opening == 0) return;
  // Each contact, in slot order, takes the first hole at or after the entry
  // of the open slot before it, so a thread's contacts stay in its own part
  // of the store (the lowest holes first cost the turning slice 12 % on two
  // threads: one thread's contacts in the other's part); past the last
  // hole, the highest one left below; with none left, a new entry at the
  // end. One forward pass: holes[0, kept) are those passed over,
  // holes[next, count) those not reached yet.
  size_t kept = 0, next = 0, k = history.size();
  const size_t count = holes.size();
  resize_with_margin(history, k + (opening > count ? opening - count : 0));
  for (int t = 0; t < threads; ++t)
    for (const Pending& e : pending[t]) {
      const uint32_t near = entry_near(contact, e.slot);
      while (next < count && holes[next] < near) holes[kept++] = holes[next++];
      uint32_t entry;
      if (next < count)
        entry = holes[next++];
      else if (kept > 0)
        entry = holes[--kept];
      else
        entry = static_cast<uint32_t>(k++);
      history[entry] = StoreEntry{};
      contact[e.slot] = entry;
    }
  while (next < count) holes[kept++] = holes[next++];
  holes.resize(kept);
}

void PairList::set_reference_error() {
  double largest = 0.0;
  for (size_t i = 0; i < x0.size(); ++i)
    largest = std::max(largest, std::sqrt(double(x0[i]) * x0[i] + double(y0[i]) * y0[i] + double(z0[i]) * z0[i]));
  reference_error = std::ldexp(largest, -24) + 1e-40;
}

size_t PairList::bytes() const {
  size_t total = 0;
  each_array([&](const char*, size_t b) { total += b; });
  return total;
}

}  // namespace drumdem
