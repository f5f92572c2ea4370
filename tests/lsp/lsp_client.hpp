#pragma once
// An in-process LSP client for the tests: drives an lsp::Server and keeps what it sent.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mdesc/lsp/server.hpp"

namespace mdesc::testing {

using nlohmann::json;

/// A small domain with one mistake that has a fix-it: '?axis' for the attribute 'axis' in
/// pick's :motion (MD0304); kLspDomainFixed is the same without it.
inline constexpr const char* kLspDomain = R"pddl((define (domain demo)
  (:requirements :strips :typing :motion-descriptors)
  (:types block - object
          surface - object)
  (:predicates (on ?b - block ?s - surface)
               (held ?b - block))
  (:attributes (axis ?b - block) - line
               (roi ?s - surface) - plane)
  (:action pick
    :parameters (?b - block ?s - surface)
    :precondition (on ?b ?s)
    :effect (and (held ?b) (not (on ?b ?s)))
    :motion (and (perpendicular-to ?b ?axis) (direction-of ?b axis)))
  (:action place
    :parameters (?b - block ?s - surface)
    :precondition (held ?b)
    :effect (and (on ?b ?s) (not (held ?b)))
    :motion (and (perpendicular-to ?s roi) (direction-of ?s roi))))
)pddl";

inline const std::string kLspDomainFixed = [] {
  std::string text = kLspDomain;
  text.erase(text.find("?axis"), 1);
  return text;
}();

class LspClient {
 public:
  explicit LspClient(lsp::ServerOptions options = {})
      : server_(options, [this](std::string body) { sent.push_back(json::parse(body)); }) {}

  /// Sends a request and returns the whole response (with "result" or "error").
  json request(const std::string& method, json params = json::object()) {
    const int id = ++next_id_;
    server_.receive(
        json{{"jsonrpc", "2.0"}, {"id", id}, {"method", method}, {"params", params}}.dump());
    for (auto it = sent.rbegin(); it != sent.rend(); ++it)
      if (it->contains("id") && (*it)["id"] == id) return *it;
    return json{{"missing", true}};
  }
  json result(const std::string& method, json params = json::object()) {
    json r = request(method, std::move(params));
    return r.contains("result") ? r["result"] : json{{"error", r}};
  }
  void notify(const std::string& method, json params = json::object()) {
    server_.receive(json{{"jsonrpc", "2.0"}, {"method", method}, {"params", params}}.dump());
  }
  void raw(const std::string& body) { server_.receive(body); }
  void initialize() {
    result("initialize",
           {{"processId", nullptr}, {"rootUri", nullptr}, {"capabilities", json::object()}});
    notify("initialized");
  }
  void open(const std::string& uri, const std::string& text, int version = 1) {
    notify("textDocument/didOpen",
           {{"textDocument",
             {{"uri", uri}, {"languageId", "pddl"}, {"version", version}, {"text", text}}}});
  }
  /// Lets the debounce run out, then returns the last diagnostics published for `uri`.
  json diagnostics(const std::string& uri) {
    server_.tick(lsp::Clock::now() + std::chrono::hours(1));
    for (auto it = sent.rbegin(); it != sent.rend(); ++it)
      if (it->value("method", "") == "textDocument/publishDiagnostics" &&
          (*it)["params"]["uri"] == uri)
        return (*it)["params"]["diagnostics"];
    return nullptr;
  }
  lsp::Server& server() { return server_; }
  std::vector<json> sent;

 private:
  lsp::Server server_;
  int next_id_ = 0;
};

inline json at(const std::string& uri, int line, int character) {
  return {{"textDocument", {{"uri", uri}}},
          {"position", {{"line", line}, {"character", character}}}};
}

}  // namespace mdesc::testing
