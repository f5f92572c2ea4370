#pragma once
// A base for classes whose object stands for one thing of the process that a copy would
// duplicate (the signal dispositions SignalStop saves and restores): deriving from it deletes
// the copy operations, and so the implicit moves, once rather than in each such class.

namespace mdesc::source {

class NonCopyable {
 public:
  NonCopyable(const NonCopyable&) = delete;
  NonCopyable& operator=(const NonCopyable&) = delete;

 protected:
  NonCopyable() = default;
  ~NonCopyable() = default;
};

}  // namespace mdesc::source
