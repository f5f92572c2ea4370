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

// The key of `text`: `text` itself when it has no upper-case letter, else a folded copy.
std::string_view AstArena::folded_key(std::string_view text) {
  std::size_t first_upper = 0;
  while (first_upper < text.size() && !(text[first_upper] >= 'A' && text[first_upper] <= 'Z'))
    ++first_upper;
  if (first_upper == text.size()) return text;
  char* key = static_cast<char*>(allocate(text.size(), 1));
  std::transform(text.begin(), text.end(), key, fold_case);
  return {key, text.size()};
}

Name AstArena::make(std::string_view text, SourceRange range) {
  Name name;
  name.range = range;
  name.text = copy(text);
  name.key = folded_key(name.text);
  return name;
}

void AstArena::keep_source(std::shared_ptr<const std::string> text) {
  if (std::find(sources_.begin(), sources_.end(), text) == sources_.end())
    sources_.push_back(std::move(text));
}

Name AstArena::make_in_source(std::string_view text, SourceRange range) {
  Name name;
  name.range = range;
  name.text = text;
  name.key = folded_key(text);
  return name;
}

}  // namespace mdesc::syntax
