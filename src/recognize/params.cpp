#include "mdesc/recognize/params.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

namespace mdesc::recognize {
namespace {

constexpr std::uint8_t kArgmax = recognizer_bit(RecognizerKind::kArgmax);
constexpr std::uint8_t kBayes = recognizer_bit(RecognizerKind::kBayes);
constexpr std::uint8_t kMaxent = recognizer_bit(RecognizerKind::kMaxent);
constexpr std::uint8_t kFused = recognizer_bit(RecognizerKind::kFused);
constexpr std::uint8_t kAll = kAllRecognizerBits;

#define MDESC_REF(expr) [](EngineOptions& o) -> double& { return o.expr; }

// Where `mdesc fit` moves a parameter: log(v + offset). Most are scales far from 0; the
// seconds of look-ahead and switching are useful from near 0; fused-floor is a small share.
constexpr double kFitScale = 1e-3;
constexpr double kFitSeconds = 0.05;
constexpr double kFitShare = 1e-4;

const ParamSpec kSpecs[] = {
    {"beta", "argmax/bayes: evidence weight per unit cost, per sample", MDESC_REF(params.beta), 0,
     false, std::nullopt, kArgmax | kBayes, kFitScale},
    {"tau", "bayes: belief decay time constant, in moving time (s)", MDESC_REF(params.tau), 0, true,
     std::nullopt, kBayes, kFitScale},
    {"maxent-beta", "maxent: rationality per metre of detour (1/m)", MDESC_REF(params.maxent_beta),
     0, false, std::nullopt, kMaxent, kFitScale},
    {"maxent-tau", "maxent: decay time constant in moving time (s), 0 = none",
     MDESC_REF(params.maxent_tau), 0, false, std::nullopt, kMaxent, std::nullopt},
    {"horizon", "maxent: look-ahead (s) the command is projected over, 0 = one sample",
     MDESC_REF(params.horizon), 0, false, std::nullopt, kMaxent, kFitSeconds},
    {"fused-beta", "fused: evidence per unit descriptor cost, per 10 ms of motion",
     MDESC_REF(params.fused_beta), 0, false, std::nullopt, kFused, kFitScale},
    {"fused-beta-g", "fused: rationality per metre of detour of the projected step (1/m)",
     MDESC_REF(params.fused_beta_g), 0, false, std::nullopt, kFused, kFitScale},
    {"fused-horizon", "fused: look-ahead (s) of its path term, 0 = one sample",
     MDESC_REF(params.fused_horizon), 0, false, std::nullopt, kFused, kFitSeconds},
    {"switch-time", "fused: mean moving time between changes of intention (s), 0 = never",
     MDESC_REF(params.switch_time), 0, false, std::nullopt, kFused, kFitSeconds},
    {"fused-floor",
     "fused: share of probability spread evenly over the actions it reports, in [0, 1)",
     MDESC_REF(params.fused_floor), 0, false, 0.5, kFused, kFitShare},
    {"fused-lambda",
     "fused: weight of its proximity term fused-lambda*d/(d+d0), d the distance to the goal",
     MDESC_REF(params.fused_lambda), 0, false, std::nullopt, kFused, kFitScale},
    {"threshold", "Probability an action needs to be the intention (else 'uncertain')",
     MDESC_REF(params.threshold), 0, false, 1.0, kBayes | kMaxent | kFused, std::nullopt},
    {"lambda", "Weight of the proximity term lambda*d/(d+d0)", MDESC_REF(params.lambda), 0, false,
     std::nullopt, kAll, std::nullopt},
    {"d0", "Distance scale of the proximity term (m)", MDESC_REF(params.d0), 0, true, std::nullopt,
     kAll, std::nullopt},
    {"eps-v", "Linear idle threshold (m/s)", MDESC_REF(thresholds.eps_v), 0, false, std::nullopt,
     kAll, std::nullopt},
    {"eps-w", "Angular idle threshold (rad/s)", MDESC_REF(thresholds.eps_w), 0, false, std::nullopt,
     kAll, std::nullopt},
    {"eps-d", "'Already there' distance of direction-of (m)", MDESC_REF(thresholds.eps_d), 0, false,
     std::nullopt, kAll, std::nullopt},
    {"max-gap", "A pause longer than this (s) is reported as a gap (it carries no evidence)",
     MDESC_REF(max_gap), 0, true, std::nullopt, kAll, std::nullopt},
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

diag::Expected<ParamsFile> read_params_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return diag::failure(diag::DiagId::FileUnavailable,
                         fmt::format("cannot read '{}': {}", path, std::strerror(errno)));
  auto fail = [&](std::string_view where, std::string_view what) {
    return diag::failure(diag::DiagId::BadDataFile, fmt::format("{}: {}: {}", path, where, what));
  };
  nlohmann::ordered_json j;
  try {
    j = nlohmann::ordered_json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    return diag::failure(diag::DiagId::BadDataFile,
                         fmt::format("{}: not JSON: {}", path, e.what()));
  }
  if (!j.is_object()) return fail("/", "a PARAMS.json file is one JSON object");
  if (!j.contains("mdesc_params") || !j["mdesc_params"].is_number_integer() ||
      j["mdesc_params"] != 1)
    return fail("/mdesc_params", "must be 1 (the version of the format)");
  ParamsFile f;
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
