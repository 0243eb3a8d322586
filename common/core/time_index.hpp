#pragma once
// Items (map frames, network nodes) found by drive and time: built once in O(n log n),
// each query O(log n). The mapper files every GPS fix on the item of its drive nearest
// in time; a search over all items per fix would be O(fixes x items) (a 100 km drive
// with a fix every second: about 10^8 steps).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <optional>
#include <tuple>
#include <vector>

namespace umbra {

class TimeIndex {
 public:
  /// Files item `index` of `drive` at time `t_s` (any order).
  void add(int drive, double t_s, std::size_t index) { entries_.push_back({drive, t_s, index}); sorted_ = false; }

  /// The item of `drive` nearest to `t_s`; of equally near ones the smallest index.
  /// None when the drive has no item.
  std::optional<std::size_t> nearest(int drive, double t_s) {
    sort();
    const auto key = [](const Entry& e) { return std::make_tuple(e.drive, e.t_s, e.index); };
    const auto first = std::lower_bound(entries_.begin(), entries_.end(), Entry{drive, t_s, 0},
                                        [&](const Entry& a, const Entry& b) { return key(a) < key(b); });
    std::optional<std::size_t> best;
    double best_dt = 0.0;
    const auto consider = [&](const Entry& e) {
      const double dt = std::abs(e.t_s - t_s);
      if (!best || dt < best_dt || (dt == best_dt && e.index < *best)) best = e.index, best_dt = dt;
    };
    // At or after t_s: the first entry and every other at its time.
    for (auto it = first; it != entries_.end() && it->drive == drive && it->t_s == first->t_s; ++it) consider(*it);
    // Before t_s: the last time, every entry at it.
    if (first != entries_.begin() && std::prev(first)->drive == drive) {
      const double before = std::prev(first)->t_s;
      for (auto it = std::prev(first);; --it) {
        if (it->drive != drive || it->t_s != before) break;
        consider(*it);
        if (it == entries_.begin()) break;
      }
    }
    return best;
  }

 private:
  struct Entry {
    int drive;
    double t_s;
    std::size_t index;
  };
  void sort() {
    if (sorted_) return;
    std::sort(entries_.begin(), entries_.end(), [](const Entry& a, const Entry& b) {
      return std::tie(a.drive, a.t_s, a.index) < std::tie(b.drive, b.t_s, b.index);
    });
    sorted_ = true;
  }
  std::vector<Entry> entries_;
  bool sorted_ = true;
};

}  // namespace umbra
