#pragma once
// One cycle of the live loop as the JSON object `live --format ndjson` prints, and the bag
// recording (--record-bag) that carries the same text as each cycle's intention message.

#include <fmt/format.h>

#include <string>

#include "mdesc/live/bag.hpp"
#include "mdesc/live/loop.hpp"
#include "mdesc/live/recognizer_engine.hpp"

namespace mdesc::live {

/// One cycle as the JSON object of `--format ndjson` (no newline), appended to `buf`: t, the
/// intention and its p, the command, the faults, the operator events with what each
/// committed, and the explicit commits of the cycle.
void format_cycle_json(const CycleRecord& c, const RecognizerEngine& engine,
                       fmt::memory_buffer& buf);

/// Records each cycle's messages into a bag, with the ndjson line as the intention.
class BagCycleSink final : public CycleSink {
 public:
  /// `path` names the bag in error messages.
  BagCycleSink(BagRecorder& bag, const RecognizerEngine& engine, std::string path);
  bool on_cycle(const CycleRecord& c) override;
  std::string error() const override;

 private:
  BagRecorder& bag_;
  const RecognizerEngine& engine_;
  std::string path_;
  fmt::memory_buffer buf_;
  diag::Status written_;  ///< what the last record() said
};

}  // namespace mdesc::live
