// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The ways the package runs work in parallel:
//  - a loop over indices whose iterations are independent (each writes only
//    what belongs to its index). With TBB (CGAL_LINKED_WITH_TBB) and
//    `parallel` set, the range is split among TBB's threads; otherwise it
//    runs in order;
//  - a parallel sort of elements that have no distinct equivalent ones;
//  - a loop whose iterations append to a sorted set, in fixed chunks
//    (parallel_collect_set);
//  - one task that reads nothing the caller writes meanwhile, run on
//    another thread while the caller goes on (Concurrent_task).
// Each computes the same thing whatever the threads, so the result does not
// depend on their number.

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_PARALLEL_FOR_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_PARALLEL_FOR_H

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>
#endif

#include <functional>
#include <memory>
#include <vector>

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
    // Isolated: a thread waiting for this loop's pieces takes no other
    // work, so the caller never picks up a Concurrent_task here.
    tbb::this_task_arena::isolate([&f, n, grain]() {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain), [&f](const tbb::blocked_range<std::size_t>& r) {
        for(std::size_t i = r.begin(); i != r.end(); ++i) f(i);
      });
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
    tbb::this_task_arena::isolate([&]() { tbb::parallel_sort(begin, end); });  // as in parallel_for
    return;
  }
#else
  (void)parallel;
#endif
  std::sort(begin, end);
}

/// Sorts `v` and removes its duplicates. Pairs of 32-bit indices are
/// sorted as 64-bit keys (the same order as the pairs', lexicographic),
/// which compares faster.
template <class T>
void sort_unique(std::vector<T>& v)
{
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

template <class I, typename std::enable_if<sizeof(I) == 4 && std::is_unsigned<I>::value, int>::type = 0>
void sort_unique(std::vector<std::array<I, 2> >& v)
{
  std::vector<std::uint64_t> keys(v.size());
  for(std::size_t i = 0; i < v.size(); ++i) keys[i] = (std::uint64_t(v[i][0]) << 32) | std::uint64_t(v[i][1]);
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  v.resize(keys.size());
  for(std::size_t i = 0; i < keys.size(); ++i) v[i] = {I(keys[i] >> 32), I(keys[i] & 0xffffffffu)};
}

/// The sorted set of what `f(i, out)` appends to `out` for every i in
/// [0, n). The range is cut into a fixed number of chunks, each with its
/// own vector, sorted and rid of duplicates on its thread; the chunks are
/// then merged and sorted again, so that the last sort sees each element
/// about once per chunk instead of once per occurrence (a pair of clusters
/// shares many mesh edges). The result does not depend on the threads.
/// `T` must be a type for sort() (equal exactly when equivalent).
template <class T, class F>
std::vector<T> parallel_collect_set(std::size_t n, bool parallel, const F& f)
{
  const std::size_t chunks = 64;
  std::vector<std::vector<T> > parts(chunks);
  parallel_for(chunks, parallel, 1, [&](std::size_t c) {
    std::vector<T>& part = parts[c];
    for(std::size_t i = c * n / chunks, end = (c + 1) * n / chunks; i < end; ++i) f(i, part);
    sort_unique(part);
  });
  std::size_t total = 0;
  for(const auto& p : parts) total += p.size();
  std::vector<T> out;
  out.reserve(total);
  for(const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  sort(out.begin(), out.end(), parallel);
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

/// Starts `task` on another thread when `concurrent` is set and TBB is
/// there, and waits for it in wait() or, at the latest, in the destructor
/// (so that it never outlives what it reads). A TBB worker takes it when
/// free; the caller's own parallel loops are isolated (parallel_for, sort),
/// so the caller runs it only in wait(), when no worker has started it.
/// Without `concurrent` or TBB the task does not run at all: the caller
/// does the work itself where it needs it. The task must read nothing that
/// the caller writes before wait().
class Concurrent_task
{
public:
  Concurrent_task(bool concurrent, std::function<void()> task)
  {
#ifdef CGAL_LINKED_WITH_TBB
    if(concurrent)
    {
      group_ = std::make_unique<tbb::task_group>();
      group_->run(std::move(task));
    }
#else
    (void)concurrent;
    (void)task;
#endif
  }
  Concurrent_task(const Concurrent_task&) = delete;
  Concurrent_task& operator=(const Concurrent_task&) = delete;

  /// Waits for the task; rethrows what it threw.
  void wait()
  {
#ifdef CGAL_LINKED_WITH_TBB
    if(group_)
    {
      std::unique_ptr<tbb::task_group> g = std::move(group_);
      g->wait();
    }
#endif
  }

  ~Concurrent_task()
  {
    try { wait(); } catch(...) {}  // unwinding already: the first exception wins
  }

private:
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::task_group> group_;
#endif
};

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
