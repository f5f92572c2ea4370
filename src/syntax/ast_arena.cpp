#include <algorithm>
#include <cstdint>
#include <cstring>

#include "mdesc/syntax/ast.hpp"

namespace mdesc::syntax {
namespace {

// Chunks start small (a kitchen-sized domain needs a few KiB) and double up to a cap, so a
// large file costs a few dozen allocations rather than one per node.
constexpr std::size_t kFirstChunk = 4 * 1024;
constexpr std::size_t kLargestChunk = 1024 * 1024;

}  // namespace

void* AstArena::allocate(std::size_t size, std::size_t align) {
  // Chunks come from operator new[] and so are aligned for any node; only the bump needs padding.
  std::size_t pad = (align - reinterpret_cast<std::uintptr_t>(next_) % align) % align;
  if (size + pad > left_) {
    const std::size_t grown =
        std::min(kLargestChunk, kFirstChunk << std::min<std::size_t>(chunks_.size(), 8));
    const std::size_t chunk = std::max(size, grown);
    chunks_.push_back(std::make_unique_for_overwrite<std::byte[]>(chunk));
    next_ = chunks_.back().get();
    left_ = chunk;
    pad = 0;
  }
  std::byte* out = next_ + pad;
  next_ = out + size;
  left_ -= size + pad;
  used_ += size;
  return out;
}

std::string_view AstArena::copy(std::string_view text) {
  if (text.empty()) return {};
  char* out = static_cast<char*>(allocate(text.size(), 1));
  std::memcpy(out, text.data(), text.size());
  return {out, text.size()};
}

namespace {
bool has_upper(std::string_view text) {
  return std::any_of(text.begin(), text.end(), [](char c) { return c >= 'A' && c <= 'Z'; });
}
}  // namespace

// A spelling with upper-case letters: [folded key][spelling] in the arena (see Name).
Name AstArena::make_folded(std::string_view text, SourceRange range) {
  char* room = static_cast<char*>(allocate(2 * text.size(), 1));
  std::transform(text.begin(), text.end(), room, fold_case);
  std::memcpy(room + text.size(), text.data(), text.size());
  Name name({room + text.size(), text.size()}, range);
  name.folded_ = 1;
  return name;
}

Name AstArena::make(std::string_view text, SourceRange range) {
  if (has_upper(text)) return make_folded(text, range);
  return Name(copy(text), range);
}

void AstArena::keep_source(std::shared_ptr<const std::string> text) {
  if (std::find(sources_.begin(), sources_.end(), text) == sources_.end())
    sources_.push_back(std::move(text));
}

Name AstArena::make_in_source(std::string_view text, SourceRange range) {
  if (has_upper(text)) return make_folded(text, range);
  return Name(text, range);
}

}  // namespace mdesc::syntax
