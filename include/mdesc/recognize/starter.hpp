#pragma once
// The files `mdesc init` writes: a starter domain, world and trace that lint clean, ground and
// score, for an author to change rather than to write from nothing.

#include <string>
#include <vector>

namespace mdesc::recognize {

struct StarterFile {
  std::string name;  ///< the file name, without a folder: "starter.pddl"
  std::string text;
};

/// starter.pddl, starter.world.json and starter.trace.ndjson, in that order. The trace's
/// header names the world by its bare name, so the three belong in one folder.
std::vector<StarterFile> starter_files();

}  // namespace mdesc::recognize
