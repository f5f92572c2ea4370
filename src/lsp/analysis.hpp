#pragma once
// What the server knows of one open document: its text and, once linted, the parse, the
// diagnostics of `mdesc lint` and the symbol index. Internal to src/lsp.

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "index.hpp"
#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/lsp/document.hpp"
#include "mdesc/lsp/server.hpp"
#include "mdesc/source/source.hpp"
#include "mdesc/syntax/ast.hpp"

namespace mdesc::lsp {

using json = nlohmann::json;

/// A JSON-RPC error to answer with; handlers throw it.
struct RpcError {
  int code;
  std::string message;
};

namespace rpc {
inline constexpr int kParseError = -32700;
inline constexpr int kInvalidRequest = -32600;
inline constexpr int kMethodNotFound = -32601;
inline constexpr int kInvalidParams = -32602;
inline constexpr int kInternalError = -32603;
inline constexpr int kServerNotInitialized = -32002;
inline constexpr int kRequestFailed = -32803;
}  // namespace rpc

/// One lint of a document: everything points into `sm`, which holds the document (as
/// `file`) and, for a problem or world, the domain it was checked against.
struct Analysis {
  std::unique_ptr<source::SourceManager> sm = std::make_unique<source::SourceManager>();
  source::FileId file = source::kNoFile;
  syntax::ParsedFile parsed;                  ///< the document's own tree (PDDL only)
  syntax::ParsedFile other_domain;            ///< the domain a problem or world was checked against
  std::vector<diag::Diagnostic> diagnostics;  ///< those in `file`, sorted
  SymbolIndex index;                          ///< of parsed.domain, if any
  std::vector<std::string> world_objects;     ///< object names of a JSON world
  /// The domain that names resolve against: the document's own, or other_domain's.
  const syntax::Domain* domain() const {
    return parsed.domain ? parsed.domain.get() : other_domain.domain.get();
  }
};

enum class DocKind { kPddl, kWorld };

struct Document {
  std::string uri;
  std::string path;  ///< the file path of a file: URI, else the URI itself
  DocKind kind = DocKind::kPddl;
  std::int64_t version = 0;
  TextBuffer text;
  std::uint64_t generation = 0;     ///< bumped by every change
  std::uint64_t analyzed = ~0ull;   ///< generation of `analysis`
  std::uint64_t published = ~0ull;  ///< generation whose diagnostics were sent
  Clock::time_point due{};          ///< when its diagnostics are due (if unpublished)
  std::unique_ptr<Analysis> analysis;
};

// ---- features.cpp: answers computed from a current analysis --------------------------------

json to_range(const TextBuffer& text, std::uint32_t begin, std::uint32_t end);
json hover(const Document& doc, std::uint32_t offset);
json completion(const Document& doc, std::uint32_t offset);
json document_symbols(const Document& doc);
json semantic_tokens(const Document& doc);
/// The token types and modifiers semantic_tokens uses, for the server's capabilities.
json semantic_tokens_legend();
json prepare_rename(const Document& doc, std::uint32_t offset);
json rename(const Document& doc, std::uint32_t offset, const std::string& new_name);
json definition(const Document& doc, std::uint32_t offset);
json references(const Document& doc, std::uint32_t offset, bool include_declaration);

}  // namespace mdesc::lsp
