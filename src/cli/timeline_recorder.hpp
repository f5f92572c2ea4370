#pragma once
// The --plot timeline recorder lives in the eval module (mdesc/eval/timeline_recorder.hpp);
// score and eval name it as before.

#include "mdesc/eval/timeline_recorder.hpp"

namespace mdesc::cli {

using eval::TimelineListener;
using eval::TimelineRecorder;

}  // namespace mdesc::cli
