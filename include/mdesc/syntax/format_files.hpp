#pragma once
// `mdesc fmt`'s work on a set of files: read them all, parse each, and lay out every one only
// when all read cleanly, so that one file with a syntax error leaves all of them as they were.

#include <string>
#include <vector>

#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/source/source.hpp"

namespace mdesc::syntax {

struct FormattedFile {
  std::string path;
  std::string text;      ///< the canonical layout (format_pddl)
  bool changes = false;  ///< `text` differs from the file
};

struct FormatFilesResult {
  /// "cannot read 'PATH': WHY" for the first file that cannot be read; nothing else is done.
  std::string unreadable;
  std::vector<std::string> broken;       ///< the files with syntax errors, in the order given
  std::vector<diag::Diagnostic> errors;  ///< their errors, located in the caller's manager
  std::vector<FormattedFile> files;      ///< every file, when none is unreadable or broken
};

/// Reads `paths` ("-": standard input, once) into `sm` and formats them. Only the syntax is
/// needed to lay a file out: a problem is not checked against its domain, and a domain with
/// semantic errors is laid out all the same.
FormatFilesResult format_files(const std::vector<std::string>& paths, source::SourceManager& sm);

}  // namespace mdesc::syntax
