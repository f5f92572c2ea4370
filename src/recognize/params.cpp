#include "mdesc/recognize/params.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

namespace mdesc::recognize {
namespace {

constexpr std::uint8_t kArgmax = recognizer_bit(RecognizerKind::kArgmax);
constexpr std::uint8_t kBayes = recognizer_bit(RecognizerKind::kBayes);
constexpr std::uint8_t kMaxent = recognizer_bit(RecognizerKind::kMaxent);
constexpr std::uint8_t kFused = recognizer_bit(RecognizerKind::kFused);

#define MDESC_REF(expr) [](EngineOptions& o) -> double& { return o.expr; }

// Where `mdesc fit` moves a parameter: log(v + offset). Most are scales far from 0; the
// seconds of look-ahead and switching are useful from near 0; fused-floor is a small share.
constexpr double kFitScale = 1e-3;
constexpr double kFitSeconds = 0.05;
constexpr double kFitShare = 1e-4;

const ParamSpec kSpecs[] = {
    {.name = "beta",
     .help = "argmax/bayes: evidence weight per unit cost, per sample",
     .ref = MDESC_REF(params.beta),
     .used_by = kArgmax | kBayes,
     .fit_offset = kFitScale},
    {.name = "tau",
     .help = "bayes: belief decay time constant, in moving time (s)",
     .ref = MDESC_REF(params.tau),
     .strictly_positive = true,
     .used_by = kBayes,
     .fit_offset = kFitScale},
    {.name = "maxent-beta",
     .help = "maxent: rationality per metre of detour (1/m)",
     .ref = MDESC_REF(params.maxent_beta),
     .used_by = kMaxent,
     .fit_offset = kFitScale},
    {.name = "maxent-tau",
     .help = "maxent: decay time constant in moving time (s), 0 = none",
     .ref = MDESC_REF(params.maxent_tau),
     .used_by = kMaxent},
    {.name = "horizon",
     .help = "maxent: look-ahead (s) the command is projected over, 0 = one sample",
     .ref = MDESC_REF(params.horizon),
     .used_by = kMaxent,
     .fit_offset = kFitSeconds},
    {.name = "fused-beta",
     .help = "fused: evidence per unit descriptor cost, per 10 ms of motion",
     .ref = MDESC_REF(params.fused_beta),
     .used_by = kFused,
     .fit_offset = kFitScale},
    {.name = "fused-beta-g",
     .help = "fused: rationality per metre of detour of the projected step (1/m)",
     .ref = MDESC_REF(params.fused_beta_g),
     .used_by = kFused,
     .fit_offset = kFitScale},
    {.name = "fused-horizon",
     .help = "fused: look-ahead (s) of its path term, 0 = one sample",
     .ref = MDESC_REF(params.fused_horizon),
     .used_by = kFused,
     .fit_offset = kFitSeconds},
    {.name = "switch-time",
     .help = "fused: mean moving time between changes of intention (s), 0 = never",
     .ref = MDESC_REF(params.switch_time),
     .used_by = kFused,
     .fit_offset = kFitSeconds},
    {.name = "fused-floor",
     .help = "fused: share of probability spread evenly over the actions it reports, in [0, 1)",
     .ref = MDESC_REF(params.fused_floor),
     .max = 0.5,
     .used_by = kFused,
     .fit_offset = kFitShare},
    {.name = "fused-lambda",
     .help =
         "fused: weight of its proximity term fused-lambda*d/(d+d0), d the distance to the goal",
     .ref = MDESC_REF(params.fused_lambda),
     .used_by = kFused,
     .fit_offset = kFitScale},
    {.name = "threshold",
     .help = "Probability an action needs to be the intention (else 'uncertain')",
     .ref = MDESC_REF(params.threshold),
     .max = 1.0,
     .used_by = kBayes | kMaxent | kFused},
    {.name = "lambda",
     .help = "Weight of the proximity term lambda*d/(d+d0)",
     .ref = MDESC_REF(params.lambda)},
    {.name = "d0",
     .help = "Distance scale of the proximity term (m)",
     .ref = MDESC_REF(params.d0),
     .strictly_positive = true},
    {.name = "eps-v", .help = "Linear idle threshold (m/s)", .ref = MDESC_REF(thresholds.eps_v)},
    {.name = "eps-w", .help = "Angular idle threshold (rad/s)", .ref = MDESC_REF(thresholds.eps_w)},
    {.name = "eps-d",
     .help = "'Already there' distance of direction-of (m)",
     .ref = MDESC_REF(thresholds.eps_d)},
    {.name = "max-gap",
     .help = "A pause longer than this (s) is reported as a gap (it carries no evidence)",
     .ref = MDESC_REF(max_gap),
     .strictly_positive = true},
};

#undef MDESC_REF

}  // namespace

bool ParamSpec::accepts(double v) const {
  if (!std::isfinite(v) || v < min || (strictly_positive && v <= 0)) return false;
  return !max || v <= *max;
}

std::span<const ParamSpec> param_specs() { return kSpecs; }

const ParamSpec* find_param(std::string_view name) {
  for (const auto& p : kSpecs)
    if (p.name == name) return &p;
  return nullptr;
}

std::vector<const ParamSpec*> fitted_params(RecognizerKind kind) {
  std::vector<const ParamSpec*> out;
  for (const auto& p : kSpecs)
    if (p.fit_offset && (p.used_by & recognizer_bit(kind))) out.push_back(&p);
  return out;
}

ParamsFile read_params_file(const std::string& path) {
  ParamsFile f;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    f.error = fmt::format("cannot read '{}'", path);
    return f;
  }
  nlohmann::ordered_json j;
  try {
    j = nlohmann::ordered_json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    f.error = fmt::format("{}: not JSON: {}", path, e.what());
    return f;
  }
  auto fail = [&](std::string_view where, std::string what) {
    f.error = fmt::format("{}: {}: {}", path, where, what);
    return f;
  };
  if (!j.is_object()) return fail("/", "a PARAMS.json file is one JSON object");
  if (!j.contains("mdesc_params") || !j["mdesc_params"].is_number_integer() ||
      j["mdesc_params"] != 1)
    return fail("/mdesc_params", "must be 1 (the version of the format)");
  if (j.contains("recognizer")) {
    const auto& r = j["recognizer"];
    auto k = r.is_string() ? parse_recognizer(r.get<std::string>()) : std::nullopt;
    if (!k) return fail("/recognizer", fmt::format("unknown recognizer {}", r.dump()));
    f.recognizer = *k;
  }
  if (j.contains("params")) {
    const auto& p = j["params"];
    if (!p.is_object()) return fail("/params", "must be an object of NAME: number");
    for (const auto& [name, v] : p.items()) {
      const ParamSpec* spec = find_param(name);
      if (!spec) return fail(fmt::format("/params/{}", name), "unknown parameter");
      if (!v.is_number() || !spec->accepts(v.get<double>()))
        return fail(fmt::format("/params/{}", name),
                    fmt::format("{} is not a valid value", v.dump()));
      f.params.emplace_back(name, v.get<double>());
    }
  }
  return f;
}

void apply_params(const ParamsFile& f, EngineOptions& o, std::span<const std::string> keep) {
  o.recognizer = f.recognizer;
  for (const auto& [name, v] : f.params) {
    if (std::find(keep.begin(), keep.end(), name) != keep.end()) continue;
    if (const ParamSpec* p = find_param(name)) p->ref(o) = v;
  }
}

std::string_view params_schema() {
  static const std::string schema = [] {
    nlohmann::ordered_json props = nlohmann::ordered_json::object();
    for (const auto& p : kSpecs) {
      nlohmann::ordered_json s{{"type", "number"}, {"description", std::string(p.help)}};
      if (p.strictly_positive)
        s["exclusiveMinimum"] = p.min;
      else
        s["minimum"] = p.min;
      if (p.max) s["maximum"] = *p.max;
      props[std::string(p.name)] = s;
    }
    nlohmann::ordered_json names = nlohmann::ordered_json::array();
    for (auto k : kAllRecognizers) names.push_back(std::string(recognizer_name(k)));
    nlohmann::ordered_json j{
        {"$schema", "https://json-schema.org/draft/2020-12/schema"},
        {"title", "mdesc recognizer parameters (PARAMS.json, written by mdesc fit)"},
        {"type", "object"},
        {"required", {"mdesc_params"}},
        {"properties",
         {{"mdesc_params", {{"const", 1}}},
          {"recognizer", {{"enum", names}}},
          {"params", {{"type", "object"}, {"additionalProperties", false}, {"properties", props}}},
          {"fit",
           {{"type", "object"}, {"description", "what mdesc fit measured (informative)"}}}}}};
    return j.dump(2) + "\n";
  }();
  return schema;
}

}  // namespace mdesc::recognize
