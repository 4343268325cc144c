// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Results of a costly pure function of a point (and of one more number),
// remembered by the exact bits of its arguments. The level-set slicing asks
// the same depth, insideness and climb of the same nodes again after every
// join of pieces (most pieces are untouched by a join): on armadillo.off,
// 400 climbs start from 119 distinct points and 1796 depth queries ask
// about 359. A remembered result is the one the function gave, so using
// the memo changes nothing but the time.

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_POINT_MEMO_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_POINT_MEMO_H

#include <array>
#include <cstdint>
#include <cstring>
#include <unordered_map>

namespace CGAL {
namespace Graph_contraction_skeleton {
namespace internal {

/// `Value` per (point, parameter), compared bit for bit. Not thread-safe:
/// one owner asks it at a time.
template <class Value>
class Point_memo
{
public:
  /// The value remembered for (p, parameter), made by `compute()` the
  /// first time.
  template <class Compute>
  const Value& get(const double p[3], double parameter, const Compute& compute)
  {
    const Key key = key_of(p, parameter);
    auto it = values_.find(key);
    if(it == values_.end()) it = values_.emplace(key, compute()).first;
    return it->second;
  }

private:
  using Key = std::array<std::uint64_t, 4>;

  static Key key_of(const double p[3], double parameter)
  {
    Key key;
    std::memcpy(&key[0], p, 3 * sizeof(double));
    std::memcpy(&key[3], &parameter, sizeof(double));
    return key;
  }

  struct Hash
  {
    std::size_t operator()(const Key& k) const
    {
      std::uint64_t h = 0x9e3779b97f4a7c15ull;
      for(std::uint64_t w : k) h = (h ^ w) * 0x100000001b3ull + (h >> 29);
      return std::size_t(h);
    }
  };

  std::unordered_map<Key, Value, Hash> values_;
};

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
