#include "mdesc/lsp/server.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <system_error>

#include "analysis.hpp"
#include "mdesc/diag/fixit.hpp"
#include "mdesc/sema/check.hpp"
#include "mdesc/syntax/format.hpp"
#include "mdesc/syntax/parser.hpp"
#include "mdesc/world/symbols.hpp"
#include "mdesc/world/world.hpp"

namespace mdesc::lsp {
namespace {

namespace fs = std::filesystem;

/// Files larger than this are not read when looking for a world's domain on disk.
constexpr std::uintmax_t kMaxDomainFileBytes = 16u << 20;

std::string dump(const json& j) {
  // Diagnostics quote the file, which may hold bytes that are not UTF-8.
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

/// The path of a file: URI (percent-decoded), or the URI itself for other schemes.
std::string path_of_uri(const std::string& uri) {
  constexpr std::string_view kFile = "file://";
  if (uri.rfind(kFile, 0) != 0) return uri;
  std::string out;
  for (std::size_t i = kFile.size(); i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && hex_value(uri[i + 1]) >= 0 &&
        hex_value(uri[i + 2]) >= 0) {
      out += static_cast<char>(hex_value(uri[i + 1]) * 16 + hex_value(uri[i + 2]));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

bool ends_with_ci(std::string_view s, std::string_view suffix) {
  if (s.size() < suffix.size()) return false;
  for (std::size_t i = 0; i < suffix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - suffix.size() + i])) != suffix[i])
      return false;
  return true;
}

const json& require(const json& params, const char* key) {
  if (!params.is_object() || !params.contains(key))
    throw RpcError{rpc::kInvalidParams, std::string("missing parameter '") + key + "'"};
  return params[key];
}

Position position_param(const json& params) {
  const json& p = require(params, "position");
  const auto line = p.at("line").get<std::int64_t>();
  const auto character = p.at("character").get<std::int64_t>();
  if (line < 0 || character < 0)
    throw RpcError{rpc::kInvalidParams, "a position has a negative line or character"};
  auto clamp = [](std::int64_t v) {
    return static_cast<std::uint32_t>(std::min<std::int64_t>(v, 0x7fffffff));
  };
  return {clamp(line), clamp(character)};
}

Range range_param(const json& r) {
  json start = {{"position", r.at("start")}}, end = {{"position", r.at("end")}};
  return {position_param(start), position_param(end)};
}

int lsp_severity(diag::Severity s) {
  switch (s) {
    case diag::Severity::kError:
      return 1;
    case diag::Severity::kWarning:
      return 2;
    case diag::Severity::kNote:
      return 3;
  }
  return 1;
}

std::string quoted_snippet(std::string_view s) {
  std::string out(s.substr(0, 40));
  if (s.size() > 40) out += "...";
  return "'" + out + "'";
}

/// "Insert ')'", "Remove 'x'", "Replace 'a' with 'b'", or for several edits the message.
std::string fix_title(const source::SourceManager& sm, const diag::Diagnostic& d) {
  if (d.fixits.size() != 1) return "Fix: " + d.message;
  const diag::FixIt& f = d.fixits.front();
  std::string_view old = sm.text(f.range);
  if (old.empty()) return "Insert " + quoted_snippet(f.replacement);
  if (f.replacement.empty()) return "Remove " + quoted_snippet(old);
  return "Replace " + quoted_snippet(old) + " with " + quoted_snippet(f.replacement);
}

}  // namespace

json to_range(const TextBuffer& text, std::uint32_t begin, std::uint32_t end) {
  const Range r = text.range_of(begin, end);
  return {{"start", {{"line", r.start.line}, {"character", r.start.character}}},
          {"end", {{"line", r.end.line}, {"character", r.end.character}}}};
}

enum class State { kUninitialized, kRunning, kShutdown, kExited };

struct Server::Impl {
  ServerOptions options;
  Sink sink;
  State state = State::kUninitialized;
  bool shutdown_received = false;
  std::map<std::string, Document> docs;
  /// Domain files found on disk for worlds and problems: path -> (write time, domain name).
  std::map<std::string, std::pair<fs::file_time_type, std::string>> disk_domains;

  void send(const json& message) { sink(dump(message)); }
  void respond(const json& id, json result) {
    send({{"jsonrpc", "2.0"}, {"id", id}, {"result", std::move(result)}});
  }
  void respond_error(const json& id, int code, const std::string& message) {
    send({{"jsonrpc", "2.0"}, {"id", id}, {"error", {{"code", code}, {"message", message}}}});
  }
  void notify(const std::string& method, json params) {
    send({{"jsonrpc", "2.0"}, {"method", method}, {"params", std::move(params)}});
  }
  void log(int type, const std::string& message) {
    notify("window/logMessage", {{"type", type}, {"message", message}});
  }

  void receive(std::string_view body, Clock::time_point now);
  json handle_request(const std::string& method, const json& params, Clock::time_point now);
  void handle_notification(const std::string& method, const json& params, Clock::time_point now);

  Document& doc_of(const json& params) {
    const std::string uri = require(params, "textDocument").at("uri").get<std::string>();
    auto it = docs.find(uri);
    if (it == docs.end())
      throw RpcError{rpc::kInvalidParams, "the document '" + uri + "' is not open"};
    return it->second;
  }
  /// Lints `doc` now if its analysis is older than its text.
  Document& current(Document& doc) {
    if (doc.analyzed != doc.generation && !busy.count(&doc)) {
      // A problem's analysis looks at the other documents for its domain: `busy` keeps two
      // problems from each looking at the other for ever.
      busy.insert(&doc);
      try {
        doc.analysis = std::make_unique<Analysis>(analyze(doc));
      } catch (...) {
        busy.erase(&doc);
        throw;
      }
      busy.erase(&doc);
      doc.analyzed = doc.generation;
    }
    if (!doc.analysis) doc.analysis = std::make_unique<Analysis>();
    return doc;
  }
  std::set<const Document*> busy;
  Analysis analyze(const Document& doc);
  bool find_domain(const Document& doc, std::string_view name, std::string& path,
                   std::string& text);
  void publish(Document& doc);
  void changed(Document& doc, Clock::time_point now);

  json initialize(const json& params);
  json code_actions(Document& doc, const json& params);
  json formatting(Document& doc);
  json diagnostic_json(const Document& doc, const diag::Diagnostic& d) const;
};

// ---- linting --------------------------------------------------------------------------------

bool Server::Impl::find_domain(const Document& doc, std::string_view name, std::string& path,
                               std::string& text) {
  // The open domain of that name; else, when the document names none or no open domain has
  // its name, the only open domain; else a file of that name near the document on disk.
  const Document* only = nullptr;
  int open_domains = 0;
  for (auto& [uri, other] : docs) {
    if (&other == &doc || other.kind != DocKind::kPddl || busy.count(&other)) continue;
    const Analysis* a = current(other).analysis.get();
    if (!a || !a->parsed.domain) continue;
    ++open_domains, only = &other;
    if (!name.empty() && a->parsed.domain->name.key() == name) {
      path = other.path, text = other.text.text();
      return true;
    }
  }
  auto use_only = [&] {
    if (open_domains != 1) return false;
    path = only->path, text = only->text.text();
    return true;
  };
  if (name.empty()) return use_only();
  std::error_code ec;
  fs::path dir = fs::path(doc.path).parent_path();
  for (int up = 0; up < 4 && !dir.empty(); ++up, dir = dir.parent_path()) {
    for (const fs::path& d : {dir, dir / "domains"}) {
      for (fs::directory_iterator it(d, ec), end; !ec && it != end; it.increment(ec)) {
        const fs::path p = it->path();
        if (!ends_with_ci(p.string(), ".pddl") || !it->is_regular_file(ec)) continue;
        if (it->file_size(ec) > kMaxDomainFileBytes) continue;
        const auto stamp = it->last_write_time(ec);
        auto cached = disk_domains.find(p.string());
        std::string file_text;
        if (cached == disk_domains.end() || cached->second.first != stamp) {
          std::ifstream in(p, std::ios::binary);
          std::ostringstream os;
          os << in.rdbuf();
          file_text = os.str();
          source::SourceManager sm;
          diag::DiagnosticEngine scratch;
          syntax::ParsedFile parsed =
              syntax::parse_file(sm, sm.add_buffer(p.string(), file_text), scratch);
          std::string found =
              parsed.domain ? std::string(parsed.domain->name.key()) : std::string();
          cached = disk_domains.insert_or_assign(p.string(), std::make_pair(stamp, found)).first;
        }
        if (cached->second.second != name) continue;
        if (file_text.empty()) {
          std::ifstream in(p, std::ios::binary);
          std::ostringstream os;
          os << in.rdbuf();
          file_text = os.str();
        }
        path = p.string(), text = std::move(file_text);
        return true;
      }
      ec.clear();
    }
  }
  return use_only();
}

Analysis Server::Impl::analyze(const Document& doc) {
  Analysis a;
  diag::DiagnosticEngine engine;
  source::SourceManager& sm = *a.sm;
  a.file = sm.add_buffer(doc.path, doc.text.text());
  // The domain a problem or world is checked against, checked first as `mdesc lint` does;
  // its own findings are the domain document's business.
  bool domain_ok = false;
  auto load_domain = [&](std::string_view name) {
    std::string path, text;
    if (!find_domain(doc, name, path, text)) return;
    diag::DiagnosticEngine scratch;
    a.other_domain = sema::parse_and_check(sm, sm.add_buffer(path, std::move(text)), scratch);
    domain_ok = a.other_domain.domain && !scratch.has_errors();
  };
  auto missing_domain = [&](std::string_view name, std::string_view what) {
    std::string why = a.other_domain.domain
                          ? "the domain '" + std::string(name) +
                                "' has errors: " + std::string(what) +
                                " is checked against it once they are fixed"
                          : "no domain '" + std::string(name) +
                                "' is open or beside this file: only its form is checked";
    diag::Diagnostic d;
    d.severity = diag::Severity::kNote;
    d.range = {a.file, 0, 0};
    d.message = why;
    return d;
  };
  std::vector<diag::Diagnostic> extra;
  if (doc.kind == DocKind::kWorld) {
    std::vector<world::WorldIssue> issues;
    std::optional<world::World> w = world::read_world_json(sm, a.file, issues);
    if (w) {
      for (const world::WorldObject& o : w->objects) a.world_objects.push_back(o.name);
      load_domain(world::lower(w->domain));
      if (domain_ok)
        world::validate_world(world::DomainSymbols(*a.other_domain.domain), *w, issues);
      else
        extra.push_back(missing_domain(w->domain, "the world"));
    }
    world::report_issues(sm, issues, engine);
  } else {
    a.parsed = sema::parse_and_check(sm, a.file, engine);
    if (a.parsed.problem) {
      const std::string name(a.parsed.problem->domain_name.key());
      load_domain(name);
      if (domain_ok)
        sema::check_problem(sm, *a.other_domain.domain, *a.parsed.problem, engine);
      else
        extra.push_back(missing_domain(name, "the problem"));
    }
    if (a.parsed.domain) a.index = SymbolIndex(*a.parsed.domain);
  }
  engine.sort_by_location();
  for (const diag::Diagnostic& d : engine.diagnostics())
    if (d.range.file == a.file || !d.range.valid()) a.diagnostics.push_back(d);
  for (diag::Diagnostic& d : extra) a.diagnostics.push_back(std::move(d));
  return a;
}

json Server::Impl::diagnostic_json(const Document& doc, const diag::Diagnostic& d) const {
  const bool here = d.range.file == doc.analysis->file;
  std::string message = d.message;
  json related = json::array();
  auto relate = [&](const source::SourceRange& r, const std::string& text) {
    if (r.valid() && r.file == doc.analysis->file)
      related.push_back(
          {{"location", {{"uri", doc.uri}, {"range", to_range(doc.text, r.begin, r.end)}}},
           {"message", text}});
    else
      message += "\n" + text;
  };
  for (const diag::Label& l : d.labels) relate(l.range, l.message);
  for (const diag::Note& n : d.notes) relate(n.range, "note: " + n.message);
  json out = {
      {"range", here ? to_range(doc.text, d.range.begin, d.range.end) : to_range(doc.text, 0, 0)},
      {"severity", lsp_severity(d.severity)},
      {"source", "mdesc"},
      {"message", message}};
  if (d.id != diag::DiagId{}) out["code"] = diag::code_string(d.id);
  if (!related.empty()) out["relatedInformation"] = std::move(related);
  return out;
}

void Server::Impl::publish(Document& doc) {
  current(doc);
  json list = json::array();
  for (const diag::Diagnostic& d : doc.analysis->diagnostics)
    list.push_back(diagnostic_json(doc, d));
  notify("textDocument/publishDiagnostics",
         {{"uri", doc.uri}, {"version", doc.version}, {"diagnostics", std::move(list)}});
  doc.published = doc.generation;
}

void Server::Impl::changed(Document& doc, Clock::time_point now) {
  ++doc.generation;
  doc.due = now + options.debounce;
  // A domain's worlds and problems are checked against it: they are due again too.
  if (doc.kind == DocKind::kPddl)
    for (auto& [uri, other] : docs)
      if (&other != &doc &&
          (other.kind == DocKind::kWorld || (other.analysis && other.analysis->parsed.problem))) {
        ++other.generation;
        other.due = doc.due;
      }
}

// ---- requests -------------------------------------------------------------------------------

json Server::Impl::initialize(const json&) {
  state = State::kRunning;
  return {{"capabilities",
           {{"positionEncoding", "utf-16"},
            {"textDocumentSync",
             {{"openClose", true}, {"change", 2}, {"save", {{"includeText", false}}}}},
            {"hoverProvider", true},
            {"completionProvider", {{"triggerCharacters", {"(", ":", "?", "-", " ", "\""}}}},
            {"definitionProvider", true},
            {"referencesProvider", true},
            {"renameProvider", {{"prepareProvider", true}}},
            {"documentSymbolProvider", true},
            {"documentFormattingProvider", true},
            {"codeActionProvider", {{"codeActionKinds", {"quickfix", "source.fixAll.mdesc"}}}},
            {"semanticTokensProvider", {{"legend", semantic_tokens_legend()}, {"full", true}}}}},
          {"serverInfo", {{"name", "mdesc"}, {"version", MDESC_LSP_VERSION}}}};
}

json Server::Impl::code_actions(Document& doc, const json& params) {
  current(doc);
  const Analysis& a = *doc.analysis;
  const Range r = range_param(require(params, "range"));
  const std::uint32_t begin = doc.text.offset_of(r.start), end = doc.text.offset_of(r.end);
  std::vector<std::string> only;
  if (params.contains("context") && params["context"].contains("only"))
    only = params["context"]["only"].get<std::vector<std::string>>();
  auto wanted = [&](const std::string& kind) {
    if (only.empty()) return true;
    return std::any_of(only.begin(), only.end(), [&](const std::string& o) {
      return kind == o || kind.rfind(o + ".", 0) == 0;
    });
  };
  auto edit_of = [&](source::SourceRange range, const std::string& text) {
    return json{{"range", to_range(doc.text, range.begin, range.end)}, {"newText", text}};
  };
  json actions = json::array();
  bool any_fix = false;
  for (const diag::Diagnostic& d : a.diagnostics) {
    if (d.fixits.empty()) continue;
    const bool all_here = std::all_of(d.fixits.begin(), d.fixits.end(),
                                      [&](const diag::FixIt& f) { return f.range.file == a.file; });
    if (!all_here) continue;
    any_fix = true;
    if (d.range.end < begin || d.range.begin > end || !wanted("quickfix")) continue;
    json edits = json::array();
    for (const diag::FixIt& f : d.fixits) edits.push_back(edit_of(f.range, f.replacement));
    actions.push_back({{"title", fix_title(*a.sm, d)},
                       {"kind", "quickfix"},
                       {"isPreferred", true},
                       {"diagnostics", json::array({diagnostic_json(doc, d)})},
                       {"edit", {{"changes", {{doc.uri, std::move(edits)}}}}}});
  }
  if (any_fix && wanted("source.fixAll.mdesc")) {
    // What `mdesc lint --fix` would do in one pass: every fix-it that does not overlap another.
    diag::FixResult fixed = diag::apply_fixits(*a.sm, a.file, a.diagnostics);
    json edits = json::array();
    for (const diag::AppliedFix& f : fixed.applied) edits.push_back(edit_of(f.range, f.inserted));
    if (!edits.empty())
      actions.push_back({{"title", "Apply every certain fix (mdesc lint --fix)"},
                         {"kind", "source.fixAll.mdesc"},
                         {"edit", {{"changes", {{doc.uri, std::move(edits)}}}}}});
  }
  return actions;
}

json Server::Impl::formatting(Document& doc) {
  if (doc.kind != DocKind::kPddl) return json::array();  // fmt lays out PDDL only
  // Exactly what `mdesc fmt` refuses: a file the parser reports an error in.
  source::SourceManager sm;
  diag::DiagnosticEngine parse_errors;
  (void)syntax::parse_file(sm, sm.add_buffer(doc.path, doc.text.text()), parse_errors);
  if (parse_errors.has_errors())
    throw RpcError{rpc::kRequestFailed,
                   "the file has syntax errors; fmt lays out only files that read cleanly "
                   "(the quick fixes may repair them)"};
  const std::string& before = doc.text.text();
  std::string after = syntax::format_pddl(before);
  if (after == before) return json::array();
  return json::array({{{"range", to_range(doc.text, 0, static_cast<std::uint32_t>(before.size()))},
                       {"newText", std::move(after)}}});
}

json Server::Impl::handle_request(const std::string& method, const json& params,
                                  Clock::time_point now) {
  (void)now;
  if (method == "initialize") {
    if (state != State::kUninitialized)
      throw RpcError{rpc::kInvalidRequest, "initialize was already received"};
    return initialize(params);
  }
  if (state == State::kUninitialized)
    throw RpcError{rpc::kServerNotInitialized, "the server is not initialized yet"};
  if (state == State::kShutdown)
    throw RpcError{rpc::kInvalidRequest, "the server is shutting down: only exit is accepted"};
  if (method == "shutdown") {
    state = State::kShutdown;
    shutdown_received = true;
    return nullptr;
  }
  if (method == "textDocument/codeAction") return code_actions(doc_of(params), params);
  if (method == "textDocument/formatting") return formatting(doc_of(params));
  // The rest read one position of a current analysis.
  using Feature = json (*)(const Document&, std::uint32_t);
  static const std::map<std::string, Feature> kAtPosition = {
      {"textDocument/hover", &hover},
      {"textDocument/completion", &completion},
      {"textDocument/definition", &definition},
      {"textDocument/prepareRename", &prepare_rename},
  };
  if (method == "textDocument/documentSymbol") return document_symbols(current(doc_of(params)));
  if (method == "textDocument/semanticTokens/full") return semantic_tokens(current(doc_of(params)));
  const bool positional = kAtPosition.count(method) || method == "textDocument/references" ||
                          method == "textDocument/rename";
  if (!positional) throw RpcError{rpc::kMethodNotFound, "unknown method '" + method + "'"};
  Document& doc = current(doc_of(params));
  const std::uint32_t offset = doc.text.offset_of(position_param(params));
  if (method == "textDocument/references") {
    bool include = true;
    if (params.contains("context") && params["context"].contains("includeDeclaration"))
      include = params["context"]["includeDeclaration"].get<bool>();
    return references(doc, offset, include);
  }
  if (method == "textDocument/rename")
    return rename(doc, offset, require(params, "newName").get<std::string>());
  return kAtPosition.at(method)(doc, offset);
}

void Server::Impl::handle_notification(const std::string& method, const json& params,
                                       Clock::time_point now) {
  if (method == "exit") {
    state = State::kExited;
    return;
  }
  if (state != State::kRunning) return;  // before initialize, and after shutdown: dropped
  if (method == "textDocument/didOpen") {
    const json& td = require(params, "textDocument");
    const std::string uri = td.at("uri").get<std::string>();
    Document& doc = docs[uri];
    doc.uri = uri;
    doc.path = path_of_uri(uri);
    doc.kind = ends_with_ci(uri, ".json") ? DocKind::kWorld : DocKind::kPddl;
    doc.version = td.value("version", 0);
    doc.text.set_text(td.at("text").get<std::string>());
    changed(doc, now);
    doc.due = now;  // a newly opened file shows its diagnostics at once
  } else if (method == "textDocument/didChange") {
    Document& doc = doc_of(params);
    for (const json& change : require(params, "contentChanges")) {
      if (change.contains("range")) {
        const Range r = range_param(change["range"]);
        doc.text.replace(doc.text.offset_of(r.start), doc.text.offset_of(r.end),
                         change.at("text").get<std::string>());
      } else {
        doc.text.set_text(change.at("text").get<std::string>());
      }
    }
    doc.version = params["textDocument"].value("version", doc.version);
    changed(doc, now);
  } else if (method == "textDocument/didClose") {
    auto it = docs.find(require(params, "textDocument").at("uri").get<std::string>());
    if (it == docs.end()) return;
    notify("textDocument/publishDiagnostics", {{"uri", it->first}, {"diagnostics", json::array()}});
    docs.erase(it);
  }
  // initialized, didSave, $/cancelRequest, $/setTrace and unknown notifications: nothing to do.
}

void Server::Impl::receive(std::string_view body, Clock::time_point now) {
  json message = json::parse(body, nullptr, false);
  if (message.is_discarded()) {
    respond_error(nullptr, rpc::kParseError, "the message is not JSON");
    return;
  }
  const bool has_id = message.is_object() && message.contains("id") &&
                      (message["id"].is_number_integer() || message["id"].is_string());
  const json id = has_id ? message["id"] : json(nullptr);
  if (!message.is_object() || !message.contains("method") || !message["method"].is_string()) {
    // A response to a request of ours (we send none) is dropped; anything else is invalid.
    if (message.is_object() && (message.contains("result") || message.contains("error"))) return;
    respond_error(id, rpc::kInvalidRequest, "not a JSON-RPC request or notification");
    return;
  }
  if (message.contains("id") && !has_id) {
    respond_error(nullptr, rpc::kInvalidRequest, "a request id must be an integer or a string");
    return;
  }
  const std::string method = message["method"].get<std::string>();
  const json params = message.contains("params") ? message["params"] : json::object();
  try {
    if (has_id) {
      if (state == State::kExited) return;
      respond(id, handle_request(method, params, now));
    } else {
      handle_notification(method, params, now);
    }
  } catch (const RpcError& e) {
    if (has_id)
      respond_error(id, e.code, e.message);
    else
      log(1, method + ": " + e.message);
  } catch (const json::exception& e) {
    if (has_id)
      respond_error(id, rpc::kInvalidParams, std::string("invalid parameters: ") + e.what());
    else
      log(1, method + ": invalid parameters: " + e.what());
  } catch (const std::exception& e) {
    if (has_id)
      respond_error(id, rpc::kInternalError, std::string("internal error: ") + e.what());
    else
      log(1, method + ": internal error: " + e.what());
  }
}

Server::Server(ServerOptions options, Sink sink) : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  impl_->sink = std::move(sink);
}

Server::~Server() = default;

void Server::receive(std::string_view body, Clock::time_point now) {
  try {
    impl_->receive(body, now);
  } catch (...) {
    // The sink failed or memory ran out: nothing can be answered, and nothing is thrown.
  }
}

void Server::framing_error(std::string_view message) {
  try {
    impl_->respond_error(nullptr, rpc::kParseError, "bad message header: " + std::string(message));
  } catch (...) {
  }
}

void Server::tick(Clock::time_point now) {
  for (auto& [uri, doc] : impl_->docs) {
    if (doc.published == doc.generation || doc.due > now) continue;
    try {
      impl_->publish(doc);
    } catch (const std::exception& e) {
      doc.published = doc.generation;  // not again and again
      try {
        impl_->log(1, "linting " + uri + " failed: " + e.what());
      } catch (...) {
      }
    }
  }
}

std::optional<Clock::time_point> Server::next_deadline() const {
  std::optional<Clock::time_point> next;
  if (impl_->state == State::kExited) return next;
  for (const auto& [uri, doc] : impl_->docs)
    if (doc.published != doc.generation && (!next || doc.due < *next)) next = doc.due;
  return next;
}

bool Server::exit_requested() const { return impl_->state == State::kExited; }

int Server::exit_code() const { return impl_->shutdown_received ? 0 : 1; }

}  // namespace mdesc::lsp
