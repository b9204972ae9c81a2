// Counts the heap bytes this executable allocates with operator new (the global operator new and
// delete are replaced in heap_counter.cpp): live bytes, their peak, and all bytes allocated.
#pragma once

#include <cstddef>

namespace hcut::testing {

class HeapPeak {
 public:
  HeapPeak();  // starts counting from the bytes live now
  ~HeapPeak();
  // Bytes allocated since construction and still live, now and at their highest.
  std::ptrdiff_t live() const;
  std::ptrdiff_t peak() const;
  // Bytes allocated since construction, freed or not.
  std::ptrdiff_t allocated() const;

 private:
  std::ptrdiff_t start_, start_allocated_;
};

}  // namespace hcut::testing
