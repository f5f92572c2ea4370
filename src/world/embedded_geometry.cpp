#include "mdesc/world/embedded_geometry.hpp"

#include <string>

namespace mdesc::world {
namespace {

/// Where line `text[begin, end)` has its first character that is not a space or a tab.
std::size_t skip_blanks(std::string_view text, std::size_t at, std::size_t end) {
  while (at < end && (text[at] == ' ' || text[at] == '\t')) ++at;
  return at;
}

/// True when the line is the block's opening comment: `; geometry:` (any number of ';',
/// blanks around, the word in any case).
bool opens_block(std::string_view line) {
  std::size_t at = skip_blanks(line, 0, line.size());
  if (at == line.size() || line[at] != ';') return false;
  while (at < line.size() && line[at] == ';') ++at;
  at = skip_blanks(line, at, line.size());
  static constexpr std::string_view kWord = "geometry:";
  if (line.size() - at < kWord.size()) return false;
  for (std::size_t k = 0; k < kWord.size(); ++k) {
    char c = line[at + k];
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    if (c != kWord[k]) return false;
  }
  return skip_blanks(line, at + kWord.size(), line.size()) == line.size();
}

}  // namespace

std::vector<GeometryBlock> find_geometry_blocks(std::string_view text) {
  std::vector<GeometryBlock> blocks;
  GeometryBlock* open = nullptr;
  std::uint32_t line_number = 0;
  for (std::size_t begin = 0; begin < text.size();) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    ++line_number;
    std::string_view line = text.substr(begin, end - begin);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::size_t lead = skip_blanks(line, 0, line.size());
    const bool comment = lead < line.size() && line[lead] == ';';
    if (open && comment && !opens_block(line)) {
      // The comment's semicolons become spaces: the JSON keeps the file's columns.
      std::string json(line);
      for (std::size_t k = lead; k < json.size() && json[k] == ';'; ++k) json[k] = ' ';
      open->json += json;
      open->json += '\n';
      ++open->line_count;
    } else if (opens_block(line)) {
      blocks.push_back({line_number,
                        static_cast<std::uint32_t>(begin),
                        static_cast<std::uint32_t>(begin + line.size()),
                        line_number + 1,
                        0,
                        {}});
      open = &blocks.back();
    } else {
      open = nullptr;  // the block ends at the first line that is not a comment
    }
    begin = end + 1;
  }
  return blocks;
}

}  // namespace mdesc::world
