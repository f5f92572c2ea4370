#include "common.hpp"

namespace mdesc::cli {

bool use_color(ColorMode mode, bool is_tty, const Io& io) {
  switch (mode) {
    case ColorMode::kAlways: return true;
    case ColorMode::kNever: return false;
    case ColorMode::kAuto: return is_tty && !io.no_color_env;
  }
  return false;
}

}  // namespace mdesc::cli
