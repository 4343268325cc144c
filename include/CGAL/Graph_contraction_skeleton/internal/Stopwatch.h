// Copyright (c) 2026 The Graph_contraction_skeleton authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Wall-time accounting for the report's time breakdown.

#ifndef CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_STOPWATCH_H
#define CGAL_GRAPH_CONTRACTION_SKELETON_INTERNAL_STOPWATCH_H

#include <chrono>

namespace CGAL {
namespace Graph_contraction_skeleton {
namespace internal {

/// Adds the wall time of its own lifetime, in seconds, to a counter.
class Scoped_stopwatch
{
public:
  explicit Scoped_stopwatch(double& total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  Scoped_stopwatch(const Scoped_stopwatch&) = delete;
  Scoped_stopwatch& operator=(const Scoped_stopwatch&) = delete;
  ~Scoped_stopwatch()
  {
    total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

private:
  double& total_;
  std::chrono::steady_clock::time_point start_;
};

} // namespace internal
} // namespace Graph_contraction_skeleton
} // namespace CGAL

#endif
