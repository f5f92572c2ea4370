#include "mdesc/descriptor/motion_table.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "kernel.hpp"

namespace mdesc::descriptor {

// ---- GeometryStore ---------------------------------------------------------------------

std::string GeometryStore::key(std::string_view object, std::string_view attribute) {
  std::string k;
  k.reserve(object.size() + attribute.size() + 1);
  k.append(object);
  k.push_back('\0');  // cannot occur in PDDL names, so the pair is unambiguous
  k.append(attribute);
  return k;
}

void GeometryStore::refresh(GeometryId id) {
  prepared_[id] = prepare(entries_[id].value);
  gate_open_[id] = descriptor::gate_open(reach_, prepared_[id]);
  ++version_;
}

GeometryId GeometryStore::add(std::string_view object, std::string_view attribute,
                              const AttributeValue& v) {
  auto [it, inserted] =
      index_.try_emplace(key(object, attribute), static_cast<GeometryId>(entries_.size()));
  if (inserted) {
    objects_.emplace(object);
    entries_.push_back(Entry{std::string(object), std::string(attribute), v});
    prepared_.emplace_back();
    gate_open_.push_back(1);
  }
  entries_[it->second].value = v;
  refresh(it->second);
  return it->second;
}

std::optional<GeometryId> GeometryStore::find(std::string_view object,
                                              std::string_view attribute) const {
  const auto it = index_.find(key(object, attribute));
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

bool GeometryStore::has_object(std::string_view object) const {
  return objects_.count(std::string(object)) != 0;
}

bool GeometryStore::update(GeometryId id, const AttributeValue& v) {
  if (id >= entries_.size() || kind_of(v) != prepared_[id].kind) return false;
  entries_[id].value = v;
  refresh(id);
  return true;
}

void GeometryStore::set_reachability(const ReachabilityModel& m) {
  reach_ = m;
  for (std::size_t k = 0; k < prepared_.size(); ++k)
    gate_open_[k] = descriptor::gate_open(reach_, prepared_[k]);
  ++version_;
}

// ---- MotionTable -----------------------------------------------------------------------

std::optional<std::string> check_call(const GeometryStore& geo, const GroundedCall& call) {
  if (call.geometry >= geo.size())
    return "geometry entry " + std::to_string(call.geometry) + " does not exist";
  const DescriptorInfo& d = info(call.id);
  const AttributeKind k = geo.kind(call.geometry);
  if (!accepts(d, k))
    return std::string(d.name) + " does not accept a " + std::string(kind_name(k)) + " (" +
           geo.object_name(call.geometry) + " " + geo.attribute_name(call.geometry) + ")";
  if (!std::isfinite(call.weight) || call.weight < 0.0)
    return "weight must be a finite number >= 0";
  if (!std::isfinite(call.number)) return "the number argument must be finite";
  return std::nullopt;
}

std::uint32_t MotionTable::intern(const GroundedCall& c) {
  // Key: the bytes of (id, geometry, number); -0.0 and 0.0 are made equal first.
  const double number = c.number == 0.0 ? 0.0 : c.number;
  char buf[sizeof(std::uint8_t) + sizeof(GeometryId) + sizeof(double)];
  const auto id = static_cast<std::uint8_t>(c.id);
  std::memcpy(buf, &id, sizeof id);
  std::memcpy(buf + sizeof id, &c.geometry, sizeof c.geometry);
  std::memcpy(buf + sizeof id + sizeof c.geometry, &number, sizeof number);
  auto [it, inserted] = slot_index_.try_emplace(std::string(buf, sizeof buf),
                                                static_cast<std::uint32_t>(slots_.size()));
  if (inserted) slots_.push_back(Slot{c.id, c.geometry, number});
  return it->second;
}

ActionIndex MotionTable::add_action(std::span<const GroundedCall> calls, const GeometryStore& geo) {
  for (const auto& c : calls)
    if (auto err = check_call(geo, c)) throw std::invalid_argument("mdesc: " + *err);
  ActionCalls a;
  a.begin = static_cast<std::uint32_t>(calls_.size());
  a.count = static_cast<std::uint32_t>(calls.size());
  for (const auto& c : calls) {
    const std::uint32_t slot = intern(c);
    if (c.id == DescriptorId::kDirectionOf && a.direction_slot < 0) {
      a.direction_slot = static_cast<std::int32_t>(slot);
      a.direction_call = static_cast<std::int32_t>(calls_.size());
    }
    calls_.push_back(c);
    compiled_.push_back(CompiledCall{slot, info(c.id).is_gate, c.weight});
  }
  actions_.push_back(a);
  return static_cast<ActionIndex>(actions_.size() - 1);
}

std::span<const GroundedCall> MotionTable::calls(ActionIndex a) const {
  return std::span(calls_).subspan(actions_[a].begin, actions_[a].count);
}

std::optional<GeometryId> MotionTable::first_direction_target(ActionIndex a) const {
  if (actions_[a].direction_call < 0) return std::nullopt;
  return calls_[static_cast<std::size_t>(actions_[a].direction_call)].geometry;
}

std::optional<Eigen::Vector3d> MotionTable::goal_W(const GeometryStore& geo, ActionIndex a,
                                                   const Eigen::Vector3d& p_WE) const {
  const auto target = first_direction_target(a);
  if (!target) return std::nullopt;
  return detail::closest_prepared(geo.prepared(*target), p_WE);
}

void MotionTable::cost_actions(const GeometryStore& geo, const MotionSample& sample,
                               const CostOptions& opt, std::span<const ActionIndex> actions,
                               std::span<ActionCost> out, CostScratch& scratch) const {
  cost_actions(geo, prepare(sample, opt.thresholds), opt, actions, out, scratch);
}

void MotionTable::cost_actions(const GeometryStore& geo, const PreparedSample& sample,
                               const CostOptions& opt, std::span<const ActionIndex> actions,
                               std::span<ActionCost> out, CostScratch& scratch) const {
  if (out.size() < actions.size())
    throw std::invalid_argument("mdesc: cost_actions output shorter than the action list");
  const std::size_t n_slots = slots_.size();
  if (scratch.stamp_.size() < n_slots) {  // the table grew: the only allocation
    scratch.value_.resize(n_slots);
    scratch.distance_.resize(n_slots);
    scratch.defined_.resize(n_slots);
    scratch.todo_.resize(n_slots);
    scratch.stamp_.resize(n_slots, 0);
  }
  // A new generation marks every slot stale without touching them; on wrap-around clear.
  if (++scratch.generation_ == 0) {
    std::fill(scratch.stamp_.begin(), scratch.stamp_.end(), 0u);
    scratch.generation_ = 1;
  }
  const std::uint32_t gen = scratch.generation_;
  double* const value = scratch.value_.data();
  double* const distance = scratch.distance_.data();
  std::uint8_t* const defined = scratch.defined_.data();
  std::uint32_t* const stamp = scratch.stamp_.data();
  std::uint32_t* const todo = scratch.todo_.data();
  const bool proximity = opt.lambda != 0.0;

  // Pass 1: the distinct calls the feasible set needs, each once. Pass 2: cost them in one
  // loop of independent iterations (the CPU overlaps them; an action-by-action loop would
  // wait on each result). Pass 3: combine per action.
  std::size_t n_todo = 0;
  for (const ActionIndex a : actions) {
    const ActionCalls& ac = actions_[a];
    const CompiledCall* c = compiled_.data() + ac.begin;
    for (std::uint32_t k = 0; k < ac.count; ++k) {
      const std::uint32_t slot = c[k].slot;
      if (stamp[slot] != gen) {
        stamp[slot] = gen;
        todo[n_todo++] = slot;
      }
    }
  }
  const PreparedGeometry* const prepared = geo.prepared_data();
  for (std::size_t n = 0; n < n_todo; ++n) {
    const std::uint32_t k = todo[n];
    const Slot& s = slots_[k];
    double cost = 0.0;
    distance[k] = 0.0;
    if (s.id == DescriptorId::kReachable) {
      defined[k] = geo.gate_open(s.geometry);  // a gate: "defined" means open
    } else {
      defined[k] = detail::evaluate_kernel<false>(s.id, prepared[s.geometry], s.number, sample,
                                                  opt.thresholds, cost, &distance[k],
                                                  nullptr) == Undefined::kNo;
    }
    value[k] = cost;
  }

  for (std::size_t n = 0; n < actions.size(); ++n) {
    const ActionCalls& a = actions_[actions[n]];
    double sum = 0.0, sum_w = 0.0;  // sum w_k c_k, sum w_k over defined calls
    bool excluded = false;
    const CompiledCall* c = compiled_.data() + a.begin;
    for (std::uint32_t k = 0; k < a.count; ++k) {
      const std::uint32_t slot = c[k].slot;
      if (c[k].gate) {
        excluded |= defined[slot] == 0;
      } else if (defined[slot]) {
        sum += c[k].weight * value[slot];
        sum_w += c[k].weight;
      }
    }
    ActionCost& r = out[n];
    if (excluded) {
      r = {1.0, Evidence::kExcluded};
    } else if (sum_w > 0.0) {
      double cost = sum / sum_w;
      if (proximity && a.direction_slot >= 0) {
        // lambda * d / (d + d0): 0 at the target, -> lambda far away (d0 in m).
        // d/(d + d0) is in [0, 1): an overflowed distance counts as 1, d = d0 = 0 as 0.
        const double d = distance[a.direction_slot];
        const double term = !std::isfinite(d) ? 1.0 : d + opt.d0 > 0.0 ? d / (d + opt.d0) : 0.0;
        cost += opt.lambda * term;
      }
      r = {cost, Evidence::kCost};
    } else {
      r = {0.0, Evidence::kNone};
    }
  }
}

}  // namespace mdesc::descriptor
