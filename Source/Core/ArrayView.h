// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ArrayView.h
 * @brief A read-only view of contiguous values owned elsewhere (a vector, or the bytes of a
 * memory-mapped index file): C++17 lacks std::span.
 */
#ifndef mocap_ArrayView_h
#define mocap_ArrayView_h

#include <cstddef>
#include <vector>

namespace mocap
{

template <typename T>
class ArrayView
{
public:
  ArrayView() = default;
  ArrayView(const T* data, std::size_t size)
    : Values(data)
    , Count(size)
  {
  }
  ArrayView(const std::vector<T>& values) // NOLINT: a vector is viewed where a view is taken
    : Values(values.data())
    , Count(values.size())
  {
  }

  const T* data() const { return this->Values; }
  std::size_t size() const { return this->Count; }
  bool empty() const { return this->Count == 0; }
  const T* begin() const { return this->Values; }
  const T* end() const { return this->Values + this->Count; }
  const T& operator[](std::size_t i) const { return this->Values[i]; }
  const T& front() const { return this->Values[0]; }
  const T& back() const { return this->Values[this->Count - 1]; }
  std::vector<T> Copy() const { return std::vector<T>(this->begin(), this->end()); }

private:
  const T* Values = nullptr;
  std::size_t Count = 0;
};

} // namespace mocap

#endif
