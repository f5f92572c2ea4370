#include "mdesc/ground/print.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <ostream>

#include "mdesc/diag/suggest.hpp"

namespace mdesc::ground {
namespace {

/// RFC 4180 quoting where a field needs it.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

nlohmann::json action_json(const Task& task, ActionRef a) {
  nlohmann::json args = nlohmann::json::array();
  for (auto o : a.args) args.push_back(task.object_names[o]);
  return {{"action", task.schemas[a.schema].name}, {"arguments", std::move(args)}};
}

void print_text(const Task& task, const GroundActionList& list, const PrintOptions& o,
                std::ostream& out) {
  if (o.count) {
    out << list.size() << '\n';
    return;
  }
  for (auto a : list) {
    if (!o.bold_escaping) {
      out << spell(task, a) << '\n';
      continue;
    }
    out << "(\033[1m" << o.bold_escaping(task.schemas[a.schema].name) << "\033[0m";
    for (auto obj : a.args) out << ' ' << o.bold_escaping(task.object_names[obj]);
    out << ")\n";
  }
}

void print_csv(const Task& task, const GroundActionList& list, const PrintOptions& o,
               std::ostream& out) {
  if (o.count) {
    out << "count\n" << list.size() << '\n';
    return;
  }
  out << "action,arguments\n";
  for (auto a : list) {
    std::string args;
    for (auto obj : a.args) args += (args.empty() ? "" : " ") + task.object_names[obj];
    out << csv_field(task.schemas[a.schema].name) << ',' << csv_field(args) << '\n';
  }
}

}  // namespace

void print_actions(const Task& task, const GroundActionList& list, const PrintOptions& o,
                   std::ostream& out) {
  const char* mode = o.reachable ? "reachable" : "applicable";
  switch (o.format) {
    case PrintFormat::kText:
      print_text(task, list, o, out);
      return;
    case PrintFormat::kJson: {
      nlohmann::json doc = {{"mode", mode}, {"count", list.size()}};
      if (!o.count) {
        nlohmann::json actions = nlohmann::json::array();
        for (auto a : list) actions.push_back(action_json(task, a));
        doc["actions"] = std::move(actions);
      }
      out << doc.dump(2) << '\n';
      return;
    }
    case PrintFormat::kNdjson:
      if (o.count) {
        out << nlohmann::json{{"mode", mode}, {"count", list.size()}}.dump() << '\n';
        return;
      }
      for (auto a : list) out << action_json(task, a).dump() << '\n';
      return;
    case PrintFormat::kCsv:
      print_csv(task, list, o, out);
      return;
  }
}

GroundActionList only_schema(const GroundActionList& list, SchemaId schema) {
  GroundActionList filtered;
  for (auto a : list)
    if (a.schema == schema) filtered.push(a.schema, a.args);
  return filtered;
}

diag::Expected<SchemaId> find_schema_or_explain(const Task& task, std::string_view name) {
  if (auto id = task.find_schema(name)) return *id;
  std::vector<std::string> names;
  for (const auto& s : task.schemas) names.push_back(s.name);
  const auto near = diag::closest_match(name, names);
  return diag::failure(
      diag::DiagId::BadOptionValue,
      fmt::format("the domain has no action '{}'{}", name,
                  near ? fmt::format("; did you mean '{}'?", *near) : std::string()));
}

}  // namespace mdesc::ground
