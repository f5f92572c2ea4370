#include "mdesc/diag/warning_flags.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <ostream>

#include "mdesc/diag/suggest.hpp"

namespace mdesc::diag {
namespace {

/// Whether `name` names any diagnostic; `only_errors` tells that all it names are errors
/// (which cannot be switched off).
bool names_something(std::string_view name, bool* only_errors) {
  bool any = false, all_errors = true;
  for (const DiagInfo& d : all_diagnostics()) {
    bool hit = name == "all" || name == d.group || find_diagnostic(name) == d.id;
    if (!hit) continue;
    any = true;
    all_errors = all_errors && d.default_severity == Severity::kError;
  }
  *only_errors = any && all_errors;
  return any;
}

}  // namespace

std::vector<std::string> warning_names() {
  std::vector<std::string> names{"all"};
  for (const DiagInfo& d : all_diagnostics()) {
    if (std::find(names.begin(), names.end(), d.group) == names.end()) names.emplace_back(d.group);
    names.push_back(flag_name(d.id));
  }
  return names;
}

bool apply_warning_flags(const std::vector<std::string>& flags, DiagOptions& out,
                         std::ostream& messages) {
  bool ok = true;
  for (const std::string& flag : flags) {
    std::string name;
    std::vector<std::string>* list = nullptr;
    if (flag == "error") {
      out.warnings_as_errors = true;
      continue;
    }
    if (flag.rfind("no-", 0) == 0) {
      name = flag.substr(3), list = &out.disabled;
    } else if (flag.rfind("error=", 0) == 0) {
      name = flag.substr(6), list = &out.errors;
    } else {
      messages << fmt::format(
          "mdesc: error: unknown -W flag '{}': write -W no-NAME, -W error=NAME or -W error\n",
          flag);
      ok = false;
      continue;
    }
    bool only_errors = false;
    if (!names_something(name, &only_errors)) {
      std::string hint;
      if (auto m = closest_match(name, warning_names()))
        hint = fmt::format("; did you mean '{}'?", *m);
      messages << fmt::format(
          "mdesc: error: -W {}: no diagnostic or group is called '{}'{} (see man mdesc-lint)\n",
          flag, name, hint);
      ok = false;
      continue;
    }
    if (only_errors && list == &out.disabled)
      messages << fmt::format(
          "mdesc: warning: -W {} has no effect: errors cannot be switched off\n", flag);
    list->push_back(name);
  }
  return ok;
}

}  // namespace mdesc::diag
