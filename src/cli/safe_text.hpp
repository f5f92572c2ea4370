#pragma once
// The control-character filter lives in the shell module (mdesc/shell/safe_text.hpp); the
// subcommands name it as before.

#include "mdesc/shell/safe_text.hpp"

namespace mdesc::cli {

using shell::escape_unsafe;
using shell::SafeTextBuf;

}  // namespace mdesc::cli
