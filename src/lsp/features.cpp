// The answers that read one document's analysis: hover, completion, definition, references,
// rename, document symbols and semantic tokens.

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <set>

#include "analysis.hpp"
#include "mdesc/descriptor/registry.hpp"
#include "mdesc/syntax/requirements.hpp"

namespace mdesc::lsp {
namespace {

// LSP's CompletionItemKind and SymbolKind numbers that are used here.
constexpr int kCiFunction = 3, kCiVariable = 6, kCiClass = 7, kCiProperty = 10, kCiKeyword = 14;
constexpr int kCiConstant = 21, kCiOperator = 24;
constexpr int kSkModule = 2, kSkClass = 5, kSkMethod = 6, kSkProperty = 7, kSkFunction = 12;
constexpr int kSkVariable = 13, kSkConstant = 14;

/// "type", "predicate", ... in the order of SymbolKind.
const char* kind_word(SymbolKind k) {
  static constexpr const char* kWords[] = {"type",     "predicate", "function",  "attribute",
                                           "constant", "action",    "parameter", "descriptor"};
  return kWords[static_cast<int>(k)];
}

std::string_view text_of(const Analysis& a, std::uint32_t begin, std::uint32_t end) {
  return a.sm->text(source::SourceRange{a.file, begin, end});
}

/// "line, plane or frame".
std::string kinds_of(const descriptor::DescriptorInfo& d) {
  std::vector<std::string_view> names;
  for (descriptor::AttributeKind k : descriptor::all_kinds())
    if (descriptor::accepts(d, k)) names.push_back(descriptor::kind_name(k));
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += std::string(i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + std::string(names[i]);
  return out;
}

std::string descriptor_markdown(const descriptor::DescriptorInfo& d) {
  std::string md = fmt::format(
      "```pddl\n({} ?object attribute{}{})\n```\n**{}** (motion descriptor): {}.\n\nAccepts an "
      "attribute of kind {}.",
      d.name, d.takes_number ? " " : "", d.number_name, d.name, d.summary, kinds_of(d));
  if (d.is_gate) md += " A gate: true or false rather than a cost.";
  if (d.uses_angular) md += " Reads the angular command first.";
  if (d.takes_number) md += " The trailing number is in degrees.";
  return md;
}

const syntax::Action* action_at(const syntax::Domain* d, std::uint32_t offset) {
  if (!d) return nullptr;
  for (const syntax::Action& a : d->actions)
    if (a.range.begin <= offset && offset <= a.range.end) return &a;
  return nullptr;
}

json location(const Document& doc, const Occurrence& o) {
  return {{"uri", doc.uri}, {"range", to_range(doc.text, o.begin, o.end)}};
}

// ---- completion context: a scan of the text up to the cursor ---------------------------------

struct ListFrame {
  std::string head;        ///< the first atom, lower case; empty if none yet or a list
  bool head_done = false;  ///< the first element was seen
  int args = 0;            ///< elements after the head
  std::string keyword;     ///< the last ":keyword" atom in this list
  std::string previous;    ///< the last atom
};

struct Context {
  std::vector<ListFrame> stack;
  std::string prefix;  ///< the part of the word before the cursor
  bool in_comment = false;
  /// The nearest enclosing ":keyword" section (":motion", ":precondition", ...).
  std::string section() const {
    for (auto f = stack.rbegin(); f != stack.rend(); ++f)
      if (!f->keyword.empty()) return f->keyword;
    return {};
  }
};

bool delimiter(char c) {
  return std::isspace(static_cast<unsigned char>(c)) || c == '(' || c == ')' || c == ';' ||
         c == '"';
}

std::string lowered(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = syntax::fold_case(c);
  return out;
}

Context scan(std::string_view text, std::uint32_t offset) {
  Context c;
  offset = std::min<std::uint32_t>(offset, static_cast<std::uint32_t>(text.size()));
  std::size_t i = 0;
  while (i < offset) {
    const char ch = text[i];
    if (ch == ';') {
      std::size_t eol = text.find('\n', i);
      if (eol == std::string_view::npos || eol >= offset) {
        c.in_comment = true;
        return c;
      }
      i = eol + 1;
    } else if (ch == '(') {
      if (!c.stack.empty()) c.stack.back().head_done = true;
      c.stack.emplace_back();
      ++i;
    } else if (ch == ')') {
      if (!c.stack.empty()) c.stack.pop_back();
      if (!c.stack.empty()) ++c.stack.back().args;
      ++i;
    } else if (delimiter(ch)) {
      ++i;
    } else {
      std::size_t j = i;
      while (j < text.size() && !delimiter(text[j])) ++j;
      if (j >= offset) {
        c.prefix = std::string(text.substr(i, offset - i));
        return c;
      }
      const std::string atom = lowered(text.substr(i, j - i));
      if (!c.stack.empty()) {
        ListFrame& f = c.stack.back();
        if (!f.head_done)
          f.head = atom, f.head_done = true;
        else
          ++f.args;
        if (atom[0] == ':') f.keyword = atom;
        f.previous = atom;
      }
      i = j;
    }
  }
  return c;
}

// The section and clause keywords; the :requirements flags are added from syntax's list.
constexpr const char* kKeywords[] = {
    ":requirements", ":types",  ":constants",       ":predicates", ":functions",
    ":attributes",   ":action", ":durative-action", ":derived",    ":parameters",
    ":precondition", ":effect", ":motion",          ":objects",    ":init",
    ":goal",         ":metric", ":domain"};
constexpr const char* kFormulaWords[] = {"and", "not", "or", "imply", "exists", "forall", "when"};

struct Items {
  json list = json::array();
  std::set<std::string> seen;
  std::string prefix;  ///< lower case: items that do not start with it are left out
  void add(std::string label, int kind, std::string detail = {}) {
    if (lowered(label).rfind(prefix, 0) != 0 || !seen.insert(label).second) return;
    json item = {{"label", label}, {"kind", kind}};
    if (!detail.empty()) item["detail"] = std::move(detail);
    list.push_back(std::move(item));
  }
};

void add_declared(Items& items, const syntax::Domain* d, SymbolKind kind) {
  if (!d) return;
  switch (kind) {
    case SymbolKind::kPredicate:
      for (const auto& p : d->predicates)
        items.add(std::string(p.name.text()), kCiFunction, "predicate");
      break;
    case SymbolKind::kType:
      items.add("object", kCiClass, "type");
      for (const auto& t : d->types) items.add(std::string(t.name.text()), kCiClass, "type");
      break;
    case SymbolKind::kConstant:
      for (const auto& c : d->constants)
        items.add(std::string(c.name.text()), kCiConstant, "constant");
      break;
    default:
      break;
  }
}

void add_parameters(Items& items, const syntax::Domain* d, std::uint32_t offset) {
  if (const syntax::Action* a = action_at(d, offset))
    for (const syntax::TypedName& p : a->params) {
      std::string detail = "parameter of " + std::string(a->name.text());
      if (!p.types.empty()) detail = std::string(p.types[0].text()) + " — " + detail;
      items.add(std::string(p.name.text()), kCiVariable, detail);
    }
}

json world_completion(const Document& doc, std::uint32_t offset) {
  const Analysis& a = *doc.analysis;
  Items items;
  std::string_view text = doc.text.text();
  std::size_t start = std::min<std::size_t>(offset, text.size());
  while (start > 0 && !delimiter(text[start - 1]) && text[start - 1] != ',') --start;
  items.prefix = lowered(text.substr(start, offset - start));
  for (const std::string& o : a.world_objects) items.add(o, kCiConstant, "object");
  add_declared(items, a.domain(), SymbolKind::kPredicate);
  add_declared(items, a.domain(), SymbolKind::kType);
  if (const syntax::Domain* d = a.domain())
    for (const auto& at : d->attributes)
      items.add(std::string(at.name.text()), kCiProperty,
                "attribute - " + std::string(at.kind.text()));
  return items.list;
}

}  // namespace

json hover(const Document& doc, std::uint32_t offset) {
  const Analysis& a = *doc.analysis;
  const Occurrence* o = a.index.at(offset);
  if (!o) return nullptr;
  std::string md;
  if (o->kind == SymbolKind::kDescriptor) {
    const descriptor::DescriptorInfo* d = descriptor::find_descriptor(o->key);
    if (!d) return nullptr;
    md = descriptor_markdown(*d);
  } else if (const Occurrence* decl = a.index.declaration_of(*o)) {
    md = "```pddl\n" + std::string(text_of(a, decl->decl_begin, decl->decl_end)) + "\n```\n" +
         kind_word(o->kind);
    if (o->kind == SymbolKind::kParameter && decl->action != Occurrence::kNoAction)
      md += " of action " + std::string(a.parsed.domain->actions[decl->action].name.text());
    md += ", declared on line " + std::to_string(doc.text.position_of(decl->begin).line + 1);
  } else {
    md = std::string("undeclared ") + kind_word(o->kind) + " '" +
         std::string(text_of(a, o->begin, o->end)) + "'";
  }
  return {{"contents", {{"kind", "markdown"}, {"value", md}}},
          {"range", to_range(doc.text, o->begin, o->end)}};
}

json completion(const Document& doc, std::uint32_t offset) {
  if (doc.kind == DocKind::kWorld) return world_completion(doc, offset);
  const Analysis& a = *doc.analysis;
  const syntax::Domain* d = a.domain();
  Context c = scan(doc.text.text(), offset);
  if (c.in_comment) return json::array();
  Items items;
  items.prefix = lowered(c.prefix);
  const std::string section = c.section();
  const ListFrame* top = c.stack.empty() ? nullptr : &c.stack.back();
  if (!c.prefix.empty() && c.prefix[0] == ':') {
    for (const char* k : kKeywords) items.add(k, kCiKeyword);
    for (const syntax::RequirementFlag& r : syntax::kRequirementFlags)
      if (r.offered) items.add(std::string(r.name), kCiKeyword);
  } else if (!c.prefix.empty() && c.prefix[0] == '?') {
    add_parameters(items, d, offset);
  } else if (top && top->previous == "-") {
    add_declared(items, d, SymbolKind::kType);
  } else if (top && top->head.empty() && !top->head_done) {
    // The head of a list: what can be called here.
    if (section == ":motion") {
      for (const auto& info : descriptor::all_descriptors())
        items.add(std::string(info.name), kCiFunction, "descriptor: " + std::string(info.summary));
      items.add("and", kCiKeyword);
      items.add("*", kCiOperator, "(* WEIGHT (DESCRIPTOR ...)): a weighted call");
    } else {
      add_declared(items, d, SymbolKind::kPredicate);
      for (const char* w : kFormulaWords) items.add(w, kCiKeyword);
      if (d)
        for (const auto& f : d->functions)
          items.add(std::string(f.name.text()), kCiFunction, "function");
    }
  } else if (top && section == ":motion" && descriptor::find_descriptor(top->head)) {
    const descriptor::DescriptorInfo& info = *descriptor::find_descriptor(top->head);
    if (top->args == 0) {
      add_parameters(items, d, offset);
    } else if (top->args == 1 && d) {
      // Only the attributes of a kind this descriptor accepts.
      for (const auto& at : d->attributes) {
        descriptor::AttributeKind k{};
        if (descriptor::parse_kind(at.kind.key(), k) && descriptor::accepts(info, k))
          items.add(std::string(at.name.text()), kCiProperty,
                    "attribute - " + std::string(at.kind.text()));
      }
    }
  } else if (top && top->head_done && section != ":parameters" && section != ":requirements") {
    add_parameters(items, d, offset);
    add_declared(items, d, SymbolKind::kConstant);
    if (a.parsed.problem)
      for (const auto& o : a.parsed.problem->objects)
        items.add(std::string(o.name.text()), kCiConstant, "object");
  }
  return items.list;
}

json definition(const Document& doc, std::uint32_t offset) {
  const Analysis& a = *doc.analysis;
  const Occurrence* o = a.index.at(offset);
  const Occurrence* decl = o ? a.index.declaration_of(*o) : nullptr;
  if (!decl) return nullptr;
  return location(doc, *decl);
}

json references(const Document& doc, std::uint32_t offset, bool include_declaration) {
  const Analysis& a = *doc.analysis;
  const Occurrence* o = a.index.at(offset);
  if (!o) return nullptr;
  json out = json::array();
  for (const Occurrence* r : a.index.references_of(*o))
    if (include_declaration || !r->declaration) out.push_back(location(doc, *r));
  return out;
}

json prepare_rename(const Document& doc, std::uint32_t offset) {
  const Analysis& a = *doc.analysis;
  const Occurrence* o = a.index.at(offset);
  if (!o || o->kind == SymbolKind::kDescriptor || !a.index.declaration_of(*o)) return nullptr;
  return {{"range", to_range(doc.text, o->begin, o->end)},
          {"placeholder", std::string(text_of(a, o->begin, o->end))}};
}

json rename(const Document& doc, std::uint32_t offset, const std::string& new_name) {
  const Analysis& a = *doc.analysis;
  const Occurrence* o = a.index.at(offset);
  if (!o) throw RpcError{rpc::kRequestFailed, "there is no name to rename here"};
  if (o->kind == SymbolKind::kDescriptor)
    throw RpcError{rpc::kRequestFailed, "descriptors are built in: they cannot be renamed"};
  const Occurrence* decl = a.index.declaration_of(*o);
  if (!decl) throw RpcError{rpc::kRequestFailed, "this name is not declared in the file"};
  const bool bad_char = std::any_of(new_name.begin(), new_name.end(), [](char ch) {
    return delimiter(ch) || std::iscntrl(static_cast<unsigned char>(ch));
  });
  const bool variable = o->kind == SymbolKind::kParameter;
  if (new_name.empty() || bad_char || (new_name[0] == '?') != variable || new_name == "?" ||
      new_name[0] == ':' || new_name[0] == '-' ||
      std::isdigit(static_cast<unsigned char>(new_name[0])))
    throw RpcError{rpc::kInvalidParams, "'" + new_name + "' is not a PDDL " +
                                            (variable ? "variable (?name)" : std::string("name")) +
                                            " for a " + kind_word(o->kind)};
  Occurrence probe = *decl;
  probe.key = lowered(new_name);
  for (const Occurrence* other : a.index.declarations(o->kind))
    if (other != decl && same_symbol(*other, probe))
      throw RpcError{rpc::kRequestFailed,
                     std::string("a ") + kind_word(o->kind) + " '" + new_name +
                         "' is already declared on line " +
                         std::to_string(doc.text.position_of(other->begin).line + 1)};
  json edits = json::array();
  for (const Occurrence* r : a.index.references_of(*o))
    edits.push_back({{"range", to_range(doc.text, r->begin, r->end)}, {"newText", new_name}});
  return {{"changes", {{doc.uri, std::move(edits)}}}};
}

json document_symbols(const Document& doc) {
  const Analysis& a = *doc.analysis;
  json out = json::array();
  auto symbol = [&](std::string name, int kind, source::SourceRange whole,
                    source::SourceRange name_range) {
    if (!whole.valid()) whole = name_range;
    whole = source::join(whole, name_range);
    return json{{"name", name.empty() ? std::string("?") : name},
                {"kind", kind},
                {"range", to_range(doc.text, whole.begin, whole.end)},
                {"selectionRange", to_range(doc.text, name_range.begin, name_range.end)}};
  };
  auto typed = [](const syntax::TypedName& t) {
    return t.type_range.valid() ? source::join(t.name.range, t.type_range) : t.name.range;
  };
  if (const syntax::Domain* d = a.parsed.domain.get()) {
    json children = json::array();
    for (const auto& t : d->types)
      children.push_back(symbol(std::string(t.name.text()), kSkClass, typed(t), t.name.range));
    for (const auto& c : d->constants)
      children.push_back(symbol(std::string(c.name.text()), kSkConstant, typed(c), c.name.range));
    for (const auto& p : d->predicates)
      children.push_back(symbol(std::string(p.name.text()), kSkFunction, p.range, p.name.range));
    for (const auto& f : d->functions)
      children.push_back(symbol(std::string(f.name.text()), kSkFunction, f.range, f.name.range));
    for (const auto& at : d->attributes)
      children.push_back(symbol(std::string(at.name.text()), kSkProperty, at.range, at.name.range));
    for (const auto& act : d->actions) {
      json s = symbol(std::string(act.name.text()), kSkMethod, act.range, act.name.range);
      json params = json::array();
      for (const auto& p : act.params)
        params.push_back(symbol(std::string(p.name.text()), kSkVariable, typed(p), p.name.range));
      s["children"] = std::move(params);
      s["detail"] = "action";
      children.push_back(std::move(s));
    }
    json root = symbol("domain " + std::string(d->name.text()), kSkModule, d->range, d->name.range);
    root["children"] = std::move(children);
    out.push_back(std::move(root));
  } else if (const syntax::Problem* p = a.parsed.problem.get()) {
    json children = json::array();
    for (const auto& o : p->objects)
      children.push_back(symbol(std::string(o.name.text()), kSkConstant, typed(o), o.name.range));
    json root =
        symbol("problem " + std::string(p->name.text()), kSkModule, p->range, p->name.range);
    root["children"] = std::move(children);
    out.push_back(std::move(root));
  }
  return out;
}

// ---- semantic tokens ------------------------------------------------------------------------

namespace {
enum TokenType {
  kTkKeyword,
  kTkType,
  kTkFunction,
  kTkProperty,
  kTkEnumMember,
  kTkMethod,
  kTkParameter,
  kTkMacro,
  kTkComment,
  kTkNumber
};
constexpr const char* kTokenTypes[] = {"keyword", "type",      "function", "property", "enumMember",
                                       "method",  "parameter", "macro",    "comment",  "number"};

/// The token type of each SymbolKind, in its order.
int token_type(SymbolKind k) {
  static constexpr int kTypes[] = {kTkType,       kTkFunction, kTkFunction,  kTkProperty,
                                   kTkEnumMember, kTkMethod,   kTkParameter, kTkMacro};
  return kTypes[static_cast<int>(k)];
}

bool is_number(std::string_view s) {
  if (s.empty()) return false;
  std::size_t i = (s[0] == '-' || s[0] == '+') ? 1 : 0;
  bool digit = false;
  for (; i < s.size(); ++i) {
    if (std::isdigit(static_cast<unsigned char>(s[i])))
      digit = true;
    else if (s[i] != '.' && s[i] != 'e' && s[i] != 'E')
      return false;
  }
  return digit;
}
}  // namespace

json semantic_tokens_legend() {
  return {{"tokenTypes", kTokenTypes}, {"tokenModifiers", {"declaration"}}};
}

json semantic_tokens(const Document& doc) {
  json data = json::array();
  if (doc.kind != DocKind::kPddl) return {{"data", data}};
  const Analysis& a = *doc.analysis;
  std::string_view text = doc.text.text();
  Position last{0, 0};
  auto emit = [&](std::size_t begin, std::size_t end, int type, int modifiers) {
    const Position p = doc.text.position_of(static_cast<std::uint32_t>(begin));
    const std::uint32_t length = TextBuffer::utf16_length(text.substr(begin, end - begin));
    if (length == 0) return;
    data.push_back(p.line - last.line);
    data.push_back(p.line == last.line ? p.character - last.character : p.character);
    data.push_back(length);
    data.push_back(type);
    data.push_back(modifiers);
    last = p;
  };
  static const std::set<std::string> kWords = {
      "define", "domain",     "problem",    "and",     "not",  "or",       "imply",
      "exists", "forall",     "when",       "either",  "*",    "increase", "decrease",
      "assign", "scale-up",   "scale-down", "at",      "over", "start",    "end",
      "all",    "preference", "minimize",   "maximize"};
  for (std::size_t i = 0; i < text.size();) {
    const char ch = text[i];
    if (ch == ';') {
      std::size_t eol = std::min(text.find('\n', i), text.size());
      std::size_t end = eol;
      if (end > i && text[end - 1] == '\r') --end;
      emit(i, end, kTkComment, 0);
      i = eol;
    } else if (delimiter(ch)) {
      ++i;
    } else {
      std::size_t j = i;
      while (j < text.size() && !delimiter(text[j])) ++j;
      std::string_view atom = text.substr(i, j - i);
      const Occurrence* o = a.index.at(static_cast<std::uint32_t>(i));
      if (o && o->begin == i)
        emit(i, j, token_type(o->kind), o->declaration ? 1 : 0);
      else if (atom[0] == ':')
        emit(i, j, kTkKeyword, 0);
      else if (atom[0] == '?')
        emit(i, j, kTkParameter, 0);
      else if (is_number(atom))
        emit(i, j, kTkNumber, 0);
      else if (kWords.count(lowered(atom)))
        emit(i, j, kTkKeyword, 0);
      i = j;
    }
  }
  return {{"data", data}};
}

}  // namespace mdesc::lsp
