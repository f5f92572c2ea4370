#include "common.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace mdesc::cli {

bool use_color(ColorMode mode, bool is_tty, const Io& io) {
  switch (mode) {
    case ColorMode::kAlways:
      return true;
    case ColorMode::kNever:
      return false;
    case ColorMode::kAuto:
      return is_tty && !io.no_color_env;
  }
  return false;
}

void draw_progress(const Io& io, std::size_t done, std::size_t total, std::string_view text) {
  if (!io.err_is_tty) return;
  constexpr std::size_t kWidth = 30;
  const std::size_t filled = total ? done * kWidth / total : kWidth;
  // A progress bar is mdesc's own terminal control: unfiltered (numbers and fixed words only).
  io.err_raw() << fmt::format("\r[{}{}] {}", std::string(filled, '#'),
                              std::string(kWidth - filled, '.'), text)
               << (done == total ? "\r\033[K" : "") << std::flush;
}

CLI::Option* add_color_option(CLI::App* sub, ColorMode& color) {
  return add_choice<ColorMode>(
      sub, "--color", color,
      {{"auto", ColorMode::kAuto}, {"always", ColorMode::kAlways}, {"never", ColorMode::kNever}},
      "Colour: auto (on a terminal, without NO_COLOR), always or never");
}

CLI::Option* add_geometry_option(CLI::App* sub, std::string& path) {
  return sub
      ->add_option("--geometry", path,
                   "Geometry JSON (objects[].attributes, manipulator, reachability) for a PDDL "
                   "problem world")
      ->type_name("JSON");
}

namespace {

/// A finite number in [lo, hi], or (lo, hi] when `open_low`; `description` is the help text.
CLI::Validator finite_number(double lo, double hi, bool open_low, std::string description) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(text, v)) return "'" + text + "' is not a number";
        if (!std::isfinite(v)) return "'" + text + "' is not a finite number";
        if (v < lo || (open_low && v == lo) || v > hi) {
          std::ostringstream why;
          if (hi < std::numeric_limits<double>::max())
            why << text << " is not in [" << lo << ", " << hi << "]";
          else
            why << text << " is not " << (open_low ? "> " : ">= ") << lo;
          return why.str();
        }
        return {};
      },
      std::move(description));
}

}  // namespace

CLI::Validator count_check() { return CLI::Validator(CLI::NonNegativeNumber).description(""); }

CLI::Validator finite_positive() {
  return finite_number(0.0, std::numeric_limits<double>::max(), true, "POSITIVE");
}

CLI::Validator finite_nonnegative() {
  return finite_number(0.0, std::numeric_limits<double>::max(), false, "NONNEGATIVE");
}

CLI::Validator finite_range(double lo, double hi) {
  std::ostringstream description;  // as CLI::Range(lo, hi) describes itself
  description << "FLOAT in [" << lo << " - " << hi << "]";
  return finite_number(lo, hi, false, description.str());
}

}  // namespace mdesc::cli
