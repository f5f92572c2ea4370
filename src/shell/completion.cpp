#include "mdesc/shell/completion.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

#include "mdesc/source/ascii.hpp"

namespace mdesc::shell {
namespace {

using source::lower;

/// Upper-case type names that stand for a file format; kAnyFileType is any file.
constexpr std::string_view kFileFormats[] = {"PDDL", "JSON", "NDJSON", "CSV", "SVG", "TSV", "BAG"};

std::vector<std::string> split(std::string_view s, char sep) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    std::size_t at = s.find(sep, start);
    parts.emplace_back(
        s.substr(start, at == std::string_view::npos ? std::string_view::npos : at - start));
    if (at == std::string_view::npos) return parts;
    start = at + 1;
  }
}

// ---- quoting ------------------------------------------------------------------------

/// POSIX shell single quotes (bash, zsh).
std::string sh_quote(std::string_view s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// fish single quotes: backslash escapes only \ and '.
std::string fish_quote(std::string_view s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\\' || c == '\'') out += '\\';
    out += c;
  }
  return out + "'";
}

/// Text inside an _arguments [description] or a _describe entry.
std::string zsh_escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == '\\' || c == '[' || c == ']' || c == ':') out += '\\';
    out += c;
  }
  return out;
}

std::string join(const std::vector<std::string>& words, std::string_view sep) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) out += (i ? std::string(sep) : "") + words[i];
  return out;
}

std::vector<std::string> command_names(const CliModel& m) {
  std::vector<std::string> names;
  for (const auto& c : m.commands) names.push_back(c.name);
  return names;
}

std::vector<std::string> option_names(const std::vector<CliOption>& options) {
  std::vector<std::string> names;
  for (const auto& o : options) names.insert(names.end(), o.names.begin(), o.names.end());
  return names;
}

std::vector<const CliOption*> positionals(const CliCommand& c) {
  std::vector<const CliOption*> out;
  for (const auto& o : c.options)
    if (!o.positional.empty()) out.push_back(&o);
  return out;
}

constexpr std::string_view kGeneratedNote =
    "Generated from the CLI definition (src/cli) by `mdesc __complete {0}`; do not edit.\n"
    "# Refresh it with: MDESC_UPDATE_GOLDEN=1 build/bin/mdesc_tests --gtest_filter='Docs*'\n";

// ---- bash ---------------------------------------------------------------------------

/// What bash completes for one value: choices, subcommands, files or nothing.
std::string bash_value(const CliOption& o, const CliModel& m) {
  if (!o.choices.empty())
    return fmt::format("COMPREPLY=($(compgen -W {} -- \"$cur\"))", sh_quote(join(o.choices, " ")));
  if (o.subcommand_names)
    return fmt::format("COMPREPLY=($(compgen -W {} -- \"$cur\"))",
                       sh_quote(join(command_names(m), " ")));
  if (!o.extensions.empty()) return "_mdesc_files " + join(o.extensions, " ");
  return ":";
}

std::string bash_script(const CliModel& m) {
  std::string s = "# bash completion for mdesc.\n# " + fmt::format(kGeneratedNote, "bash") + R"(
# Directories, and files ending in one of the given extensions ("*": any file).
_mdesc_files() {
  local ext
  compopt -o filenames 2>/dev/null
  COMPREPLY=($(compgen -d -- "$cur"))
  for ext in "$@"; do
    if [[ $ext == '*' ]]; then
      COMPREPLY+=($(compgen -f -- "$cur"))
    else
      COMPREPLY+=($(compgen -f -X "!*.$ext" -- "$cur"))
    fi
  done
}

_mdesc() {
  local cur="${COMP_WORDS[COMP_CWORD]}" prev="${COMP_WORDS[COMP_CWORD-1]}"
  local cmd="" start=1 i n skip
  for ((i = 1; i < COMP_CWORD; i++)); do
    case "${COMP_WORDS[i]}" in
)";
  s += fmt::format("      {}) cmd=\"${{COMP_WORDS[i]}}\"; start=$((i + 1)); break ;;\n",
                   join(command_names(m), "|"));
  s += "    esac\n  done\n  case \"$cmd\" in\n";
  std::vector<std::string> root_words = command_names(m);
  for (const auto& n : option_names(m.root_options)) root_words.push_back(n);
  s += fmt::format("    \"\")\n      COMPREPLY=($(compgen -W {} -- \"$cur\"))\n      ;;\n",
                   sh_quote(join(root_words, " ")));
  for (const CliCommand& c : m.commands) {
    s += fmt::format("    {})\n", c.name);
    std::vector<std::string> valued;
    std::string prev_cases;
    for (const CliOption& o : c.options) {
      if (!o.positional.empty() || !o.takes_value) continue;
      valued.push_back(join(o.names, "|"));
      prev_cases +=
          fmt::format("        {}) {}; return ;;\n", join(o.names, "|"), bash_value(o, m));
    }
    if (!prev_cases.empty()) s += "      case \"$prev\" in\n" + prev_cases + "      esac\n";
    s += fmt::format(
        "      if [[ $cur == -* ]]; then\n        COMPREPLY=($(compgen -W {} -- \"$cur\"))\n"
        "        return\n      fi\n",
        sh_quote(join(option_names(c.options), " ")));
    auto pos = positionals(c);
    if (pos.empty()) {
      s += "      ;;\n";
      continue;
    }
    // Which positional is being completed: count earlier words that are neither options
    // nor the values of options.
    s += "      n=0 skip=0\n      for ((i = start; i < COMP_CWORD; i++)); do\n"
         "        if ((skip)); then skip=0; continue; fi\n        case \"${COMP_WORDS[i]}\" in\n";
    if (!valued.empty()) s += fmt::format("          {}) skip=1 ;;\n", join(valued, "|"));
    s += "          -*) ;;\n          *) ((n++)) ;;\n        esac\n      done\n      case $n in\n";
    for (std::size_t i = 0; i < pos.size(); ++i) {
      bool last = i + 1 == pos.size();
      std::string label = last && pos[i]->repeatable ? "*" : std::to_string(i);
      s += fmt::format("        {}) {} ;;\n", label, bash_value(*pos[i], m));
    }
    s += "      esac\n      ;;\n";
  }
  s += "  esac\n}\ncomplete -F _mdesc mdesc\n";
  return s;
}

// ---- zsh ----------------------------------------------------------------------------

std::string zsh_action(const CliOption& o, const CliModel& m) {
  // fmt::format, not "(" + ...: GCC 12 warns falsely (-Wrestrict) of a literal + std::string&&.
  if (!o.choices.empty()) return fmt::format("({})", join(o.choices, " "));
  if (o.subcommand_names) return fmt::format("({})", join(command_names(m), " "));
  if (o.extensions == std::vector<std::string>{"*"}) return "_files";
  if (o.extensions.size() == 1) return fmt::format("_files -g \"*.{}(-.)\"", o.extensions[0]);
  if (!o.extensions.empty())
    return fmt::format("_files -g \"*.({})(-.)\"", join(o.extensions, "|"));
  return " ";
}

std::string zsh_specs(const std::vector<CliOption>& options, const CliModel& m) {
  std::string s;
  std::size_t position = 0;
  for (const CliOption& o : options) {
    std::string spec;
    if (!o.positional.empty()) {
      ++position;
      std::string where = o.repeatable ? "*" : std::to_string(position);
      spec = sh_quote(fmt::format("{}:{}:{}", where, lower(o.positional), zsh_action(o, m)));
    } else {
      const bool help = std::find(o.names.begin(), o.names.end(), "--help") != o.names.end() ||
                        std::find(o.names.begin(), o.names.end(), "--version") != o.names.end();
      std::string prefix = o.repeatable ? "*" : "";
      if (help) {
        prefix += "(- *)";
      } else if (o.names.size() > 1 && !o.repeatable) {
        prefix += fmt::format("({})", join(o.names, " "));
      }
      // A value follows "-W" in the same word or the next ("+"), a long option after "=" or
      // in the next word ("=").
      std::string suffix = !o.takes_value                                  ? ""
                           : o.names.size() == 1 && o.names[0].size() == 2 ? "+"
                                                                           : "=";
      std::string label = o.names.back().substr(o.names.back().find_first_not_of('-'));
      std::string rest =
          fmt::format("[{}]", zsh_escape(o.description)) +
          (o.takes_value ? fmt::format(":{}:{}", lower(label), zsh_action(o, m)) : "");
      if (o.names.size() == 1) {
        spec = sh_quote(prefix + o.names[0] + suffix + rest);
      } else {
        // Brace expansion needs the names outside the quotes.
        std::vector<std::string> with_suffix;
        for (const auto& n : o.names) with_suffix.push_back(n + suffix);
        spec = sh_quote(prefix) + "{" + join(with_suffix, ",") + "}" + sh_quote(rest);
      }
    }
    s += " \\\n    " + spec;
  }
  return s;
}

std::string function_name(const std::string& command) {
  std::string out = "_mdesc_";
  for (char c : command) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return out;
}

std::string zsh_script(const CliModel& m) {
  std::string s =
      "#compdef mdesc\n# zsh completion for mdesc.\n# " + fmt::format(kGeneratedNote, "zsh") + "\n";
  for (const CliCommand& c : m.commands)
    s += fmt::format("{}() {{\n  _arguments -s -S{}\n}}\n\n", function_name(c.name),
                     zsh_specs(c.options, m));
  s += "_mdesc() {\n  local curcontext=\"$curcontext\" state line ret=1\n  typeset -A opt_args\n";
  s += "  _arguments -C" + zsh_specs(m.root_options, m) +
       " \\\n    '1: :->command' \\\n    '*:: :->args' && ret=0\n";
  s += "  case $state in\n    command)\n      local -a commands=(\n";
  for (const CliCommand& c : m.commands)
    s += "        " + sh_quote(zsh_escape(c.name) + ":" + c.description) + "\n";
  s += "      )\n      _describe -t commands 'mdesc subcommand' commands && ret=0\n      ;;\n";
  s += "    args)\n      case $line[1] in\n";
  for (const CliCommand& c : m.commands)
    s += fmt::format("        {}) {} && ret=0 ;;\n", c.name, function_name(c.name));
  s += "      esac\n      ;;\n  esac\n  return ret\n}\n\n_mdesc \"$@\"\n";
  return s;
}

// ---- fish ---------------------------------------------------------------------------

std::string fish_option(const CliOption& o, const std::string& condition, const CliModel& m) {
  std::string s = "complete -c mdesc -n " + fish_quote(condition);
  for (const auto& n : o.names)
    s += (n.size() == 2 ? " -s " : " -l ") + n.substr(n.size() == 2 ? 1 : 2);
  if (!o.choices.empty()) {
    s += " -x -a " + fish_quote(join(o.choices, " "));
  } else if (o.subcommand_names) {
    s += " -x -a " + fish_quote(join(command_names(m), " "));
  } else if (!o.extensions.empty()) {
    s += " -x -a " + fish_quote("(__mdesc_files " + join(o.extensions, " ") + ")");
  } else if (o.takes_value) {
    s += " -x";
  }
  if (!o.description.empty()) s += " -d " + fish_quote(o.description);
  return s + "\n";
}

std::string fish_script(const CliModel& m) {
  std::string s = "# fish completion for mdesc.\n# " + fmt::format(kGeneratedNote, "fish") + R"(
# Directories, and files ending in one of the given extensions ("*": any file).
function __mdesc_files
    set -l token (commandline -ct)
    for f in $token*
        if test -d $f
            printf '%s/\n' $f
        else if contains -- '*' $argv
            printf '%s\n' $f
        else
            for ext in $argv
                if string match -q -- "*.$ext" $f
                    printf '%s\n' $f
                end
            end
        end
    end
end

complete -c mdesc -f
)";
  const std::string top = "__fish_use_subcommand";
  for (const CliOption& o : m.root_options) s += fish_option(o, top, m);
  for (const CliCommand& c : m.commands)
    s += "complete -c mdesc -n " + fish_quote(top) + " -a " + c.name + " -d " +
         fish_quote(c.description) + "\n";
  for (const CliCommand& c : m.commands) {
    std::string condition = "__fish_seen_subcommand_from " + c.name;
    // fish cannot tell positionals apart: offer what any of them takes, once, with no
    // description (it would be shown beside every file name).
    CliOption any_positional;
    for (const CliOption& o : c.options) {
      if (o.positional.empty()) {
        s += fish_option(o, condition, m);
        continue;
      }
      for (const auto& v : o.choices) any_positional.choices.push_back(v);
      for (const auto& e : o.extensions)
        if (std::find(any_positional.extensions.begin(), any_positional.extensions.end(), e) ==
            any_positional.extensions.end())
          any_positional.extensions.push_back(e);
      any_positional.subcommand_names = any_positional.subcommand_names || o.subcommand_names;
      any_positional.takes_value = true;
    }
    if (any_positional.takes_value) s += fish_option(any_positional, condition, m);
  }
  return s;
}

}  // namespace

void read_type_name(std::string_view type_name, CliOption& option) {
  std::vector<std::string> parts = split(type_name, ':');
  for (std::size_t i = 1; i < parts.size(); ++i) {
    const std::string& p = parts[i];
    if (p.size() >= 2 && p.front() == '{' && p.back() == '}')
      for (auto& v : split(std::string_view(p).substr(1, p.size() - 2), ','))
        option.choices.push_back(v);
  }
  if (parts[0] == "SUBCOMMAND") option.subcommand_names = true;
  if (parts[0] == kAnyFileType) option.extensions = {"*"};
  std::vector<std::string> kinds = split(parts[0], '|');
  if (std::all_of(kinds.begin(), kinds.end(), [](const std::string& k) {
        return std::find(std::begin(kFileFormats), std::end(kFileFormats), k) !=
               std::end(kFileFormats);
      }))
    for (const auto& k : kinds) option.extensions.push_back(lower(k));
}

std::string completion_script(const CliModel& model, Shell shell) {
  switch (shell) {
    case Shell::kBash:
      return bash_script(model);
    case Shell::kZsh:
      return zsh_script(model);
    case Shell::kFish:
      return fish_script(model);
  }
  return {};
}

}  // namespace mdesc::shell
