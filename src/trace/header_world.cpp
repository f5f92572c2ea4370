#include "mdesc/trace/header_world.hpp"

#include <filesystem>

#include "mdesc/trace/reader.hpp"

namespace mdesc::trace {

std::optional<std::string> header_world(const std::string& trace_path) {
  OpenedTrace opened = open_trace(trace_path, {});
  if (!opened.reader) return std::nullopt;
  TraceRecord r;
  opened.reader->next(r);  // the header comes with the first record
  const auto& header = opened.reader->header();
  if (!header || !header->world || header->world->empty()) return std::nullopt;
  const std::filesystem::path w(*header->world);
  const std::filesystem::path resolved =
      w.is_absolute() ? w : std::filesystem::path(trace_path).parent_path() / w;
  return resolved.lexically_normal().string();
}

bool named_like_trace(std::string_view path) {
  return path.ends_with(".ndjson") || path.ends_with(".jsonl") || path.ends_with(".csv");
}

}  // namespace mdesc::trace
