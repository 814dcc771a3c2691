#pragma once
// Two lanes of independent work for the two cores of a SAC update (the twin critics, a layer's two gradient
// products, halves of an optimiser step).
#include <omp.h>

#include <Eigen/Core>

namespace gcp::core {

/// True when Eigen is set to two or more threads and no lane is running yet: the update's independent work
/// then runs on two threads (inside a lane, nested work runs in that lane).
inline bool twoLanes() { return Eigen::nbThreads() > 1 && !omp_in_parallel(); }

/// Runs a and b: one after the other, or on two OpenMP threads when `parallel`. Each lane's products run
/// single-threaded (Eigen does not split a product inside a parallel region) and each computes what it would
/// alone, so the results are the same bytes either way. Neither may throw.
template <class A, class B>
void inTwoLanes(bool parallel, A&& a, B&& b) {
  if (!parallel) {
    a();
    b();
    return;
  }
#pragma omp parallel sections num_threads(2)
  {
#pragma omp section
    a();
#pragma omp section
    b();
  }
}

}  // namespace gcp::core
