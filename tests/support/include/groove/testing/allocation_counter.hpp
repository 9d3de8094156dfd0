#pragma once
// Counts heap allocations made by the calling thread between construction and count(), so a test
// can prove that a per-tick function never allocates. Link `groove::test_support`: it replaces
// malloc/calloc/realloc/free (and so operator new, Eigen's allocator and std containers) for the
// whole test program.

#include <cstddef>

namespace groove::testing {

class AllocationCounter {
 public:
  AllocationCounter();
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;

  // Allocations (malloc, calloc, realloc, operator new) made by this thread since construction.
  std::size_t count() const;

 private:
  std::size_t start_;
};

}  // namespace groove::testing
