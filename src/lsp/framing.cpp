#include "mdesc/lsp/framing.hpp"

#include <algorithm>
#include <cctype>

namespace mdesc::lsp {
namespace {

/// A header block longer than this without its blank line is not a header.
constexpr std::size_t kMaxHeaderBytes = 8192;
constexpr std::string_view kLengthField = "content-length:";

bool iequals_prefix(std::string_view text, std::string_view lower_prefix) {
  if (text.size() < lower_prefix.size()) return false;
  for (std::size_t i = 0; i < lower_prefix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(text[i])) != lower_prefix[i]) return false;
  return true;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

/// Case-insensitive search for "content-length:" in `text` from `from`.
std::size_t find_length_field(std::string_view text, std::size_t from) {
  for (std::size_t at = from; at + kLengthField.size() <= text.size(); ++at)
    if (iequals_prefix(text.substr(at), kLengthField)) return at;
  return std::string_view::npos;
}

diag::Diagnostic header_failure(std::string message) {
  return diag::failure(diag::DiagId::BadDataFile, std::move(message));
}

}  // namespace

std::optional<Frame> Framer::resync(std::string message) {
  // Skip past the broken header to the next Content-Length field. Without one, drop all but
  // a tail that may be the start of one ("Conte"): that tail holds no blank line, so the
  // next call waits for more bytes instead of finding the same broken header again.
  std::size_t next = find_length_field(buffer_, start_ + 1);
  if (next == std::string_view::npos) {
    next = buffer_.size();
    for (std::size_t k = std::min(kLengthField.size() - 1, buffer_.size() - start_); k > 0; --k)
      if (iequals_prefix(std::string_view(buffer_).substr(buffer_.size() - k),
                         kLengthField.substr(0, k))) {
        next = buffer_.size() - k;
        break;
      }
  }
  start_ = next;
  return Frame{header_failure(std::move(message))};
}

std::optional<Frame> Framer::next() {
  if (start_ > 0 && start_ * 2 > buffer_.size()) {  // drop what was read, now and then
    buffer_.erase(0, start_);
    start_ = 0;
  }
  std::string_view rest = std::string_view(buffer_).substr(start_);
  // Blank lines between messages are tolerated.
  while (!rest.empty() && (rest.front() == '\r' || rest.front() == '\n')) {
    rest.remove_prefix(1);
    ++start_;
  }
  if (rest.empty()) return std::nullopt;
  std::size_t header_end = rest.find("\r\n\r\n");
  std::size_t separator = 4;
  if (std::size_t lf = rest.find("\n\n"); lf != std::string_view::npos && lf < header_end)
    header_end = lf, separator = 2;  // bare "\n" line ends, as some hand-written clients send
  if (header_end == std::string_view::npos) {
    if (rest.size() > kMaxHeaderBytes) return resync("a header block longer than 8 KiB");
    return std::nullopt;
  }
  std::string_view header = rest.substr(0, header_end);
  std::optional<std::size_t> length;
  std::string problem;
  while (!header.empty()) {
    std::size_t eol = header.find('\n');
    std::string_view line = trim(header.substr(0, eol));
    header = eol == std::string_view::npos ? std::string_view{} : header.substr(eol + 1);
    if (line.empty()) continue;
    if (iequals_prefix(line, kLengthField)) {
      std::string_view value = trim(line.substr(kLengthField.size()));
      std::size_t n = 0;
      bool digits =
          !value.empty() && value.size() <= 12 &&
          std::all_of(value.begin(), value.end(), [](char c) { return c >= '0' && c <= '9'; });
      for (char c : value) n = digits ? n * 10 + static_cast<std::size_t>(c - '0') : 0;
      if (!digits) {
        problem = "Content-Length is not a number: '" + std::string(value.substr(0, 40)) + "'";
        break;
      }
      if (n > max_)
        return Frame{header_failure("Content-Length " + std::to_string(n) +
                                    " is above the limit of " + std::to_string(max_) + " bytes"),
                     /*fatal=*/true};
      length = n;
    } else if (line.find(':') == std::string_view::npos) {
      problem = "a header line without ':'";
      break;
    }
  }
  if (problem.empty() && !length) problem = "a message without a Content-Length header";
  if (!problem.empty()) return resync(std::move(problem));
  const std::size_t body_at = header_end + separator;
  if (rest.size() < body_at + *length) return std::nullopt;  // the body is still coming
  Frame f{std::string(rest.substr(body_at, *length))};
  start_ += body_at + *length;
  return f;
}

std::string frame_message(std::string_view body) {
  std::string out = "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n";
  out.append(body);
  return out;
}

}  // namespace mdesc::lsp
