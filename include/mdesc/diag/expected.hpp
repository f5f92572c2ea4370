#pragma once
// The one way a library function reports that it failed. Problems at a place in an input
// (a domain, a world, a trace line) go into a DiagnosticEngine; a failure that ends the call
// (a file that cannot be opened, an option value that cannot be read, a device that does not
// answer) comes back as the function's result: an Expected<T> holding either the value or one
// Diagnostic. Both kinds are rendered by the same renderers (render.hpp), so every subcommand's
// errors carry a code from the table and look alike. A failure without a place in a file has
// an invalid range, and the text renderer prints it as `error: MESSAGE [MD09nn]`.
//
// Example:
// ```
// diag::Expected<ArmSpec> parse_arm_spec(std::string_view text) {
//   if (text.empty()) return diag::failure(diag::DiagId::BadOptionValue, "--arm is empty");
//   ...
//   return spec;
// }
//
// auto arm = parse_arm_spec(value);
// if (!arm) return report(arm.error());
// use(*arm);
// ```

#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>

#include "mdesc/diag/diagnostic.hpp"

namespace mdesc::diag {

/// A diagnostic of kind `id` at its default severity, with no place in a file (or at `range`).
Diagnostic failure(DiagId id, std::string message, source::SourceRange range = {});

/// A value, or the diagnostic that says why there is none.
template <class T>
class [[nodiscard]] Expected {
  static_assert(!std::is_same_v<std::decay_t<T>, Diagnostic>, "Expected<Diagnostic> is ambiguous");

 public:
  Expected(T value) : state_(std::in_place_index<0>, std::move(value)) {}  // NOLINT: implicit
  Expected(Diagnostic error) : state_(std::in_place_index<1>, std::move(error)) {}  // NOLINT

  bool has_value() const { return state_.index() == 0; }
  explicit operator bool() const { return has_value(); }

  T& value() & { return std::get<0>(state_); }
  const T& value() const& { return std::get<0>(state_); }
  T&& value() && { return std::get<0>(std::move(state_)); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T&& operator*() && { return std::move(*this).value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

  /// The failure; only when !has_value().
  const Diagnostic& error() const& { return std::get<1>(state_); }
  Diagnostic&& error() && { return std::get<1>(std::move(state_)); }

 private:
  std::variant<T, Diagnostic> state_;
};

/// Success, or the diagnostic that says what failed: Expected for a call with no value.
class [[nodiscard]] Status {
 public:
  Status() = default;                                     ///< success
  Status(Diagnostic error) : error_(std::move(error)) {}  // NOLINT: implicit, like Expected
  static Status ok() { return {}; }

  bool has_value() const { return !error_.has_value(); }
  explicit operator bool() const { return has_value(); }
  /// The failure; only when !has_value().
  const Diagnostic& error() const& { return *error_; }
  Diagnostic&& error() && { return std::move(*error_); }

 private:
  std::optional<Diagnostic> error_;
};

}  // namespace mdesc::diag
