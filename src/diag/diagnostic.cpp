#include "mdesc/diag/diagnostic.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <stdexcept>

#include "mdesc/diag/expected.hpp"
#include "mdesc/source/enum_names.hpp"
#include "mdesc/source/utf8.hpp"

namespace mdesc::diag {

bool has_control_character(std::string_view name) {
  for (std::size_t i = 0; i < name.size();) {
    const source::CodePoint cp = source::decode_utf8(name, i);
    if (cp.length != 0 && source::is_control(cp.value)) return true;
    i += std::max<std::uint32_t>(cp.length, 1);  // a byte that is not UTF-8 is no control
  }
  return false;
}

std::string escape_name(std::string_view name) {
  std::string out;
  for (std::size_t i = 0; i < name.size();) {
    const source::CodePoint cp = source::decode_utf8(name, i);
    if (cp.length == 0 || cp.value < 0x20 || cp.value == 0x7F) {  // C0, DEL, not UTF-8: \xNN
      out += fmt::format("\\x{:02x}", static_cast<unsigned char>(name[i]));
      ++i;
      continue;
    }
    if (source::is_control(cp.value)) {  // C1
      out += fmt::format("\\u{:04x}", static_cast<std::uint32_t>(cp.value));
    } else {
      out.append(name.substr(i, cp.length));
    }
    i += cp.length;
  }
  return out;
}

namespace {

constexpr DiagInfo kTable[] = {
#define MDESC_DIAG(num, name, sev, group, summary) \
  {DiagId::name, #name, Severity::k##sev, #group, summary},
#include "mdesc/diag/diagnostics.def"
#undef MDESC_DIAG
};

// "UnbalancedOpen" -> "unbalanced-open"
std::string kebab(std::string_view camel) {
  std::string out;
  for (char c : camel) {
    if (std::isupper(static_cast<unsigned char>(c))) {
      if (!out.empty()) out += '-';
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else {
      out += c;
    }
  }
  return out;
}

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

// In the order of Severity.
constexpr auto kSeverityNames = source::enum_names<Severity>({"note", "warning", "error"}, "error");

}  // namespace

std::span<const DiagInfo> all_diagnostics() { return kTable; }

std::string_view severity_name(Severity severity) { return kSeverityNames.name_of(severity); }

const DiagInfo& info(DiagId id) {
  for (const auto& d : kTable)
    if (d.id == id) return d;
  throw std::logic_error("mdesc: diagnostic id missing from diagnostics.def");
}

std::string code_string(DiagId id) { return fmt::format("MD{:04d}", static_cast<int>(id)); }

std::string flag_name(DiagId id) { return kebab(info(id).name); }

std::optional<DiagId> find_diagnostic(std::string_view s) {
  for (const auto& d : kTable)
    if (iequals(s, code_string(d.id)) || iequals(s, d.name) || iequals(s, kebab(d.name)))
      return d.id;
  return std::nullopt;
}

DiagnosticEngine::DiagnosticEngine(DiagOptions options) : options_(std::move(options)) {}

bool DiagnosticEngine::matches(const std::vector<std::string>& list, DiagId id) const {
  const DiagInfo& d = info(id);
  for (const auto& s : list) {
    if (iequals(s, "all") || iequals(s, d.group)) return true;
    if (auto f = find_diagnostic(s); f && *f == id) return true;
  }
  return false;
}

Diagnostic failure(DiagId id, std::string message, source::SourceRange range) {
  return Diagnostic{id, info(id).default_severity, range, std::move(message), {}, {}, {}};
}

Diagnostic& DiagnosticEngine::report(DiagId id, source::SourceRange range, std::string message) {
  const DiagInfo& d = info(id);
  Severity sev = d.default_severity;
  if (sev == Severity::kWarning && matches(options_.disabled, id)) {
    scratch_ = Diagnostic{id, sev, range, std::move(message), {}, {}, {}};
    return scratch_;
  }
  if (sev == Severity::kWarning && (options_.warnings_as_errors || matches(options_.errors, id)))
    sev = Severity::kError;
  if (Diagnostic* kept = keep(Diagnostic{id, sev, range, std::move(message), {}, {}, {}}))
    return *kept;
  return scratch_;
}

Diagnostic* DiagnosticEngine::keep(Diagnostic&& d) {
  for (const std::string& g : quiet_groups_) {
    if (info(d.id).group == g) {
      scratch_ = std::move(d);
      return nullptr;
    }
  }
  for (const source::SourceRange& q : quiet_) {
    if (d.range.file == q.file && d.range.begin >= q.begin && d.range.begin < q.end) {
      scratch_ = std::move(d);
      return nullptr;
    }
  }
  if (d.severity == Severity::kError && options_.error_limit && errors_ >= options_.error_limit) {
    ++dropped_;
    scratch_ = std::move(d);
    return nullptr;
  }
  if (d.severity == Severity::kError) ++errors_;
  if (d.severity == Severity::kWarning) ++warnings_;
  kept_.push_back(std::move(d));
  return &kept_.back();
}

void DiagnosticEngine::absorb(DiagnosticEngine&& other) {
  kept_.reserve(kept_.size() + other.kept_.size());
  for (Diagnostic& d : other.kept_) keep(std::move(d));
  dropped_ += other.dropped_;
  other.kept_.clear();
  other.errors_ = other.warnings_ = other.dropped_ = 0;
}

std::size_t DiagnosticEngine::discard_from(std::size_t index) {
  if (index >= kept_.size()) return 0;
  const std::size_t removed = kept_.size() - index;
  for (std::size_t k = index; k < kept_.size(); ++k) {
    if (kept_[k].severity == Severity::kError) --errors_;
    if (kept_[k].severity == Severity::kWarning) --warnings_;
  }
  kept_.resize(index);
  return removed;
}

void DiagnosticEngine::quiet(source::SourceRange range) { quiet_.push_back(range); }

void DiagnosticEngine::quiet_group(std::string_view group) { quiet_groups_.emplace_back(group); }

bool DiagnosticEngine::should_stop() const {
  return options_.error_limit && errors_ >= options_.error_limit;
}

void DiagnosticEngine::sort_by_location() {
  std::stable_sort(kept_.begin(), kept_.end(), [](const Diagnostic& a, const Diagnostic& b) {
    if (a.range.file != b.range.file) return a.range.file < b.range.file;
    return a.range.begin < b.range.begin;
  });
}

}  // namespace mdesc::diag
