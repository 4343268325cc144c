// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The one way the package runs work in parallel: a loop over indices whose
// iterations are independent (each writes only what belongs to its index).
// With TBB (CGAL_LINKED_WITH_TBB) and `parallel` set, the range is split
// among TBB's threads; otherwise it runs in order. Either way every
// iteration computes the same thing, so the result does not depend on the
// number of threads.

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_PARALLEL_FOR_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_PARALLEL_FOR_H

#include <algorithm>
#include <cstddef>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>
#endif

namespace CGAL {
namespace Graph_contraction_skeleton {
namespace internal {

/// Calls `f(i)` for every i in [0, n), in parallel when asked and possible;
/// ranges shorter than `grain` run in order.
template <class F>
void parallel_for(std::size_t n, bool parallel, std::size_t grain, const F& f)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(parallel && n > grain)
  {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain), [&f](const tbb::blocked_range<std::size_t>& r) {
      for(std::size_t i = r.begin(); i != r.end(); ++i) f(i);
    });
    return;
  }
#else
  (void)parallel;
  (void)grain;
#endif
  for(std::size_t i = 0; i < n; ++i) f(i);
}

/// Sorts [begin, end) by `<`, in parallel when asked and possible. Only for
/// elements that are equal exactly when they compare equivalent (indices,
/// arrays of indices): then the sorted sequence is the same either way.
template <class RandomAccessIterator>
void sort(RandomAccessIterator begin, RandomAccessIterator end, bool parallel)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(parallel && end - begin > 10000)
  {
    tbb::parallel_sort(begin, end);
    return;
  }
#else
  (void)parallel;
#endif
  std::sort(begin, end);
}

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
