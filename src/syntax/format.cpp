// The canonical layout (format.hpp). The file is read into a small tree that keeps comments,
// and printed again by the kind of each section; only the whitespace between tokens is
// chosen here, never the tokens.

#include "mdesc/syntax/format.hpp"

#include <algorithm>
#include <optional>

namespace mdesc::syntax {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}
bool ends_atom(char c) { return is_space(c) || c == '(' || c == ')' || c == ';'; }

/// Where the tokens of `t` start: after a UTF-8 byte order mark.
std::size_t first_token_at(std::string_view t) { return t.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0; }

/// The comment that starts at t[i] (its ';'): the text to the end of its line without the
/// trailing blanks, and where that line ends (its '\n', or the end of `t`).
struct Comment {
  std::string_view text;
  std::size_t end;
};
Comment comment_at(std::string_view t, std::size_t i) {
  std::size_t e = t.find('\n', i);
  if (e == std::string_view::npos) e = t.size();
  std::size_t last = e;
  while (last > i && is_space(t[last - 1])) --last;
  return {t.substr(i, last - i), e};
}

/// Where the atom that starts at t[i] ends.
std::size_t atom_end(std::string_view t, std::size_t i) {
  while (i < t.size() && !ends_atom(t[i])) ++i;
  return i;
}

/// The tree the printer works on: lists, atoms and comments, in file order.
struct Item {
  enum class Kind : std::uint8_t { kList, kAtom, kComment } kind = Kind::kAtom;
  std::string_view text;      ///< atom or comment (from ';', trailing spaces dropped)
  std::vector<Item> kids;     ///< list
  bool trailing = false;      ///< comment: a token stands before it on its line
  bool blank_before = false;  ///< an empty line precedes it (kept between top-level items)
  bool has_comment = false;   ///< list: some comment inside, so it cannot go on one line
};

/// Deeper than any file the parser accepts (formulas nest at most 512 levels); deeper input
/// is returned unchanged rather than printed recursively.
constexpr std::size_t kMaxDepth = 600;

std::optional<std::vector<Item>> read_items(std::string_view t) {
  std::vector<Item> top;
  std::vector<Item> stack;  // open lists, innermost last
  bool token_on_line = false;
  int newlines = 0;  // since the last token or comment
  auto add = [&](Item item) {
    item.blank_before = newlines >= 2;
    newlines = 0;
    if (stack.empty()) {
      top.push_back(std::move(item));
    } else {
      if (item.kind == Item::Kind::kComment || item.has_comment) stack.back().has_comment = true;
      stack.back().kids.push_back(std::move(item));
    }
  };
  std::size_t i = first_token_at(t);
  while (i < t.size()) {
    const char c = t[i];
    if (is_space(c)) {
      if (c == '\n') {
        ++newlines;
        token_on_line = false;
      }
      ++i;
    } else if (c == ';') {
      const Comment comment = comment_at(t, i);
      Item item;
      item.kind = Item::Kind::kComment;
      item.text = comment.text;
      item.trailing = token_on_line;
      add(std::move(item));
      i = comment.end;
    } else if (c == '(') {
      Item item;
      item.kind = Item::Kind::kList;
      item.blank_before = newlines >= 2;
      newlines = 0;
      stack.push_back(std::move(item));
      if (stack.size() > kMaxDepth) return std::nullopt;
      token_on_line = true;
      ++i;
    } else if (c == ')') {
      if (stack.empty()) return std::nullopt;
      Item done = std::move(stack.back());
      stack.pop_back();
      const bool blank = done.blank_before;
      newlines = blank ? 2 : 0;
      add(std::move(done));
      token_on_line = true;
      ++i;
    } else {
      const std::size_t e = atom_end(t, i);
      Item item;
      item.text = t.substr(i, e - i);
      add(std::move(item));
      token_on_line = true;
      i = e;
    }
  }
  if (!stack.empty()) return std::nullopt;
  return top;
}

bool is_atom(const Item& it, std::string_view word) {
  if (it.kind != Item::Kind::kAtom || it.text.size() != word.size()) return false;
  for (std::size_t k = 0; k < word.size(); ++k)
    if ((it.text[k] | 0x20) != word[k]) return false;
  return true;
}
bool is_keyword(const Item& it) { return it.kind == Item::Kind::kAtom && it.text.front() == ':'; }

// Marks a trailing comment in the output, so that one pass at the end can align the trailing
// comments of neighbouring lines (it is a control byte: never in a PDDL file that lints).
constexpr char kTrailingMark = '\x1F';

class Printer {
 public:
  explicit Printer(const FormatOptions& o) : width_(o.width) {}

  std::string finish() { return align_trailing_comments(out_); }

  void top(const std::vector<Item>& items) {
    bool first = true;
    for (const Item& it : items) {
      if (it.kind == Item::Kind::kComment && it.trailing) {
        trailing(it);
        continue;
      }
      if (!first) newline(0);
      if (!first && it.blank_before) newline(0);
      first = false;
      if (it.kind == Item::Kind::kList && !it.kids.empty() && is_atom(it.kids[0], "define"))
        define(it);
      else
        item(it);
    }
    newline(0);
  }

 private:
  // ---- output ---------------------------------------------------------------
  void put(std::string_view s) {
    out_ += s;
    col_ += s.size();
  }
  void newline(std::size_t indent) {
    while (!out_.empty() && out_.back() == ' ') out_.pop_back();
    out_ += '\n';
    out_.append(indent, ' ');
    col_ = indent;
    after_comment_ = false;
  }
  void trailing(const Item& c) {
    out_ += kTrailingMark;
    out_ += c.text;
    col_ += 1 + c.text.size();
    after_comment_ = true;
  }
  /// Goes to a new line at `indent` unless this is the first thing after `(` (then a space,
  /// or nothing, as `first` says).
  void next(std::size_t indent) {
    if (after_comment_ || col_ != indent) newline(indent);
  }
  void close() {
    if (after_comment_) newline(close_indent_.back());
    put(")");
  }

  /// The one-line form of `it` if it has no comment and is at most `budget` long.
  static std::optional<std::string> flat(const Item& it, std::size_t budget) {
    std::string s;
    if (!flat_into(it, budget, s)) return std::nullopt;
    return s;
  }
  static bool flat_into(const Item& it, std::size_t budget, std::string& s) {
    if (it.kind == Item::Kind::kComment) return false;
    if (it.kind == Item::Kind::kAtom) {
      s += it.text;
      return s.size() <= budget;
    }
    if (it.has_comment) return false;
    s += '(';
    for (std::size_t k = 0; k < it.kids.size(); ++k) {
      if (k) s += ' ';
      if (!flat_into(it.kids[k], budget, s)) return false;
    }
    s += ')';
    return s.size() <= budget;
  }
  std::size_t room() const { return width_ > col_ ? width_ - col_ : 0; }

  // ---- layouts ----------------------------------------------------------------
  /// Any element: on one line if it fits, else a list's elements one per line, aligned
  /// after its head: `(and (a)` / `     (b))`.
  void item(const Item& it) {
    if (it.kind == Item::Kind::kComment) {
      if (it.trailing)
        trailing(it);
      else
        put(it.text), after_comment_ = true;
      return;
    }
    if (it.kind == Item::Kind::kAtom) {
      put(it.text);
      return;
    }
    if (auto f = flat(it, room())) {
      put(*f);
      return;
    }
    const std::size_t col = col_;
    put("(");
    close_indent_.push_back(col);
    std::size_t from = 0, align = col + 1;
    if (!it.kids.empty() && it.kids[0].kind == Item::Kind::kAtom) {
      put(it.kids[0].text);
      from = 1;
      align = col_ + 1;
      if (it.kids.size() > 1 && !(it.kids[1].kind == Item::Kind::kComment)) put(" ");
    }
    for (std::size_t k = from; k < it.kids.size(); ++k) {
      const Item& kid = it.kids[k];
      if (kid.kind == Item::Kind::kComment && kid.trailing) {
        trailing(kid);
        continue;
      }
      next(align);
      item(kid);
    }
    close();
    close_indent_.pop_back();
  }

  /// `(define (domain NAME)` and each section on its own lines, a blank line between two
  /// sections; the comments before a section stay right above it.
  void define(const Item& it) {
    put("(");
    close_indent_.push_back(0);
    put(it.kids[0].text);
    std::size_t k = 1;
    bool head = false;
    if (k < it.kids.size() && it.kids[k].kind != Item::Kind::kComment) {
      put(" ");
      item(it.kids[k++]);
      head = true;
    }
    bool first_section = !head;
    bool gap = false;  // a blank line is due before the next section or its comments
    for (; k < it.kids.size(); ++k) {
      const Item& kid = it.kids[k];
      if (kid.kind == Item::Kind::kComment) {
        if (kid.trailing) {
          trailing(kid);
          continue;
        }
        if (gap) newline(0), gap = false;
        newline(2);
        put(kid.text);
        after_comment_ = true;
        continue;
      }
      if (gap) newline(0);
      gap = false;
      (void)first_section;
      newline(2);
      section(kid);
      gap = true;
      first_section = false;
    }
    close();
    close_indent_.pop_back();
  }

  void section(const Item& it) {
    if (it.kind != Item::Kind::kList || it.kids.empty() || !is_keyword(it.kids[0])) return item(it);
    const Item& kw = it.kids[0];
    if (is_atom(kw, ":types") || is_atom(kw, ":constants") || is_atom(kw, ":objects"))
      return typed_list(it);
    if (is_atom(kw, ":predicates") || is_atom(kw, ":functions") || is_atom(kw, ":attributes") ||
        is_atom(kw, ":init"))
      return entries(it, !is_atom(kw, ":init"));
    if (is_atom(kw, ":action") || is_atom(kw, ":durative-action")) return action(it);
    item(it);
  }

  /// Writes `(:head ` of a section whose entries follow on aligned lines; returns the column
  /// they align to. Its closing parenthesis comes back to the column the section opened at.
  std::size_t open_section(const Item& it) {
    close_indent_.push_back(col_);
    put("(");
    put(it.kids[0].text);
    put(" ");
    return col_;
  }

  /// `(:types a b - t` / `        c - u)`: one line per `- TYPE` group, filled to the width.
  void typed_list(const Item& it) {
    std::size_t groups = 0;
    for (std::size_t k = 1; k < it.kids.size(); ++k) groups += is_atom(it.kids[k], "-");
    if (groups <= 1)
      if (auto f = flat(it, room())) return put(*f);
    const std::size_t align = open_section(it);
    bool line_start = true;
    for (std::size_t k = 1; k < it.kids.size(); ++k) {
      const Item& kid = it.kids[k];
      if (kid.kind == Item::Kind::kComment) {
        if (kid.trailing) {
          trailing(kid);
        } else {
          next(align);
          put(kid.text);
          after_comment_ = true;
        }
        continue;
      }
      std::string word = flat(kid, static_cast<std::size_t>(-1)).value_or(std::string(kid.text));
      if (after_comment_) {
        newline(align);
      } else if (!line_start) {
        if (col_ + 1 + word.size() > width_)
          newline(align);
        else
          put(" ");
      }
      if (kid.kind == Item::Kind::kList && word.size() > room())
        item(kid);
      else
        put(word);
      line_start = false;
      // A `- TYPE` ends its group: the next name starts a line.
      if (k >= 2 && is_atom(it.kids[k - 1], "-") && k + 1 < it.kids.size() &&
          it.kids[k + 1].kind != Item::Kind::kComment) {
        newline(align);
        line_start = true;
      }
    }
    close();
    close_indent_.pop_back();
  }

  /// `(:predicates (a ?x)` / `             (b ?y))`: one entry per line; with `typed`, an
  /// entry's `- TYPE` (function type, attribute kind) stays on its line.
  void entries(const Item& it, bool typed) {
    std::size_t count = 0;
    for (std::size_t k = 1; k < it.kids.size(); ++k) count += it.kids[k].kind == Item::Kind::kList;
    if (count <= 1)
      if (auto f = flat(it, room())) return put(*f);
    const std::size_t align = open_section(it);
    for (std::size_t k = 1; k < it.kids.size(); ++k) {
      const Item& kid = it.kids[k];
      if (kid.kind == Item::Kind::kComment && kid.trailing) {
        trailing(kid);
        continue;
      }
      const bool joins = typed && !after_comment_ && k >= 1 &&
                         (is_atom(kid, "-") || (k >= 2 && is_atom(it.kids[k - 1], "-")));
      if (joins) {
        put(" ");
      } else {
        next(align);
      }
      item(kid);
    }
    close();
    close_indent_.pop_back();
  }

  /// `(:action NAME` / `  :parameters (...)` / `  :precondition ...`: each keyword on its own
  /// line two columns in, its value after it.
  void action(const Item& it) {
    const std::size_t col = col_;
    put("(");
    close_indent_.push_back(col);
    put(it.kids[0].text);
    std::size_t k = 1;
    if (k < it.kids.size() && it.kids[k].kind == Item::Kind::kAtom && !is_keyword(it.kids[k])) {
      put(" ");
      put(it.kids[k++].text);
    }
    for (; k < it.kids.size(); ++k) {
      const Item& kid = it.kids[k];
      if (kid.kind == Item::Kind::kComment) {
        if (kid.trailing) {
          trailing(kid);
        } else {
          newline(col + 2);
          put(kid.text);
          after_comment_ = true;
        }
        continue;
      }
      if (is_keyword(kid) || after_comment_)
        newline(col + 2);
      else
        put(" ");
      item(kid);
    }
    close();
    close_indent_.pop_back();
  }

  /// Aligns the trailing comments of neighbouring lines two columns after the longest code.
  static std::string align_trailing_comments(const std::string& text) {
    std::vector<std::string_view> lines;
    for (std::size_t b = 0; b < text.size();) {
      std::size_t e = text.find('\n', b);
      if (e == std::string::npos) e = text.size();
      lines.push_back(std::string_view(text).substr(b, e - b));
      b = e + 1;
    }
    std::string out;
    out.reserve(text.size() + 64);
    for (std::size_t k = 0; k < lines.size();) {
      if (lines[k].find(kTrailingMark) == std::string_view::npos) {
        out += lines[k];
        out += '\n';
        ++k;
        continue;
      }
      std::size_t end = k, code = 0;
      while (end < lines.size() && lines[end].find(kTrailingMark) != std::string_view::npos) {
        code = std::max(code, lines[end].find(kTrailingMark));
        ++end;
      }
      for (; k < end; ++k) {
        const std::size_t at = lines[k].find(kTrailingMark);
        std::string_view before = lines[k].substr(0, at);
        out += before;
        // A line that is nothing but its comment's mark keeps it at the code's column.
        out.append(code + 2 - before.size(), ' ');
        out += lines[k].substr(at + 1);
        out += '\n';
      }
    }
    if (!text.empty() && text.back() != '\n' && !out.empty()) out.pop_back();
    return out;
  }

  std::size_t width_;
  std::string out_;
  std::size_t col_ = 0;
  bool after_comment_ = false;             ///< a comment ends the current line
  std::vector<std::size_t> close_indent_;  ///< where a ')' after a comment goes, per open list
};

}  // namespace

std::string format_pddl(std::string_view text, const FormatOptions& options) {
  auto items = read_items(text);
  if (!items) return std::string(text);
  Printer p(options);
  p.top(*items);
  std::string out = p.finish();
  while (out.size() >= 2 && out[out.size() - 1] == '\n' && out[out.size() - 2] == '\n')
    out.pop_back();
  if (out == "\n") out.clear();
  return out;
}

std::vector<std::string_view> pddl_tokens(std::string_view t, bool comments) {
  std::vector<std::string_view> out;
  std::size_t i = first_token_at(t);
  while (i < t.size()) {
    const char c = t[i];
    if (is_space(c)) {
      ++i;
    } else if (c == ';') {
      const Comment comment = comment_at(t, i);
      if (comments) out.push_back(comment.text);
      i = comment.end;
    } else if (c == '(' || c == ')') {
      out.push_back(t.substr(i, 1));
      ++i;
    } else {
      const std::size_t e = atom_end(t, i);
      out.push_back(t.substr(i, e - i));
      i = e;
    }
  }
  return out;
}

}  // namespace mdesc::syntax
