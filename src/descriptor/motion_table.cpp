#include "mdesc/descriptor/motion_table.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "batch_kernel.hpp"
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

diag::Status check_call(const GeometryStore& geo, const GroundedCall& call) {
  using diag::DiagId;
  if (call.geometry >= geo.size())
    return diag::failure(DiagId::WorldMissingAttribute,
                         "geometry entry " + std::to_string(call.geometry) + " does not exist");
  const DescriptorInfo& d = info(call.id);
  const AttributeKind k = geo.kind(call.geometry);
  if (!accepts(d, k))
    return diag::failure(DiagId::AttributeKindNotAccepted,
                         std::string(d.name) + " does not accept a " + std::string(kind_name(k)) +
                             " (" + geo.object_name(call.geometry) + " " +
                             geo.attribute_name(call.geometry) + ")");
  if (!std::isfinite(call.weight) || call.weight < 0.0)
    return diag::failure(DiagId::BadWeight, "weight must be a finite number >= 0");
  if (!std::isfinite(call.number))
    return diag::failure(DiagId::BadNumberArgument, "the number argument must be finite");
  return {};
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
    if (auto checked = check_call(geo, c); !checked)
      throw std::invalid_argument("mdesc: " + checked.error().message);
  ActionCalls a;
  a.begin = static_cast<std::uint32_t>(calls_.size());
  a.count = static_cast<std::uint32_t>(calls.size());
  for (const auto& c : calls) {
    const std::uint32_t slot = intern(c);
    if (c.id == DescriptorId::kDirectionOf && a.direction_call < 0)
      a.direction_call = static_cast<std::int32_t>(calls_.size());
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
  plan(actions, scratch.plan_);
  scratch.plan_.cost(geo, sample, opt, out);
}

void MotionTable::plan(std::span<const ActionIndex> actions, CostPlan& p) const {
  for (const ActionIndex a : actions)
    if (a >= actions_.size())
      throw std::invalid_argument("mdesc: plan of an action the table does not have");
  p.distinct_.clear();
  p.calls_.clear();
  p.actions_.clear();
  p.laid_out_for_ = nullptr;  // lay out again at the next cost()
  const std::size_t n_slots = slots_.size();
  if (p.slot_stamp_.size() < n_slots) {
    p.slot_stamp_.resize(n_slots, 0);
    p.distinct_of_slot_.resize(n_slots);
  }
  // A new generation marks every slot unseen without touching them; on wrap-around clear.
  if (++p.generation_ == 0) {
    std::fill(p.slot_stamp_.begin(), p.slot_stamp_.end(), 0u);
    p.generation_ = 1;
  }
  for (const ActionIndex a : actions) {
    const ActionCalls& ac = actions_[a];
    CostPlan::Action pa;
    pa.begin = static_cast<std::uint32_t>(p.calls_.size());
    pa.count = ac.count;
    if (ac.direction_call >= 0)
      pa.direction_call = static_cast<std::int32_t>(pa.begin) + ac.direction_call -
                          static_cast<std::int32_t>(ac.begin);
    for (std::uint32_t k = ac.begin; k < ac.begin + ac.count; ++k) {
      const CompiledCall& c = compiled_[k];
      if (p.slot_stamp_[c.slot] != p.generation_) {
        p.slot_stamp_[c.slot] = p.generation_;
        p.distinct_of_slot_[c.slot] = static_cast<std::uint32_t>(p.distinct_.size());
        const Slot& s = slots_[c.slot];
        p.distinct_.push_back(CostPlan::Distinct{s.id, s.geometry, s.number});
      }
      p.calls_.push_back(CostPlan::Call{p.distinct_of_slot_[c.slot], c.gate, c.weight});
    }
    p.actions_.push_back(pa);
  }
}

// ---- CostPlan --------------------------------------------------------------------------

namespace {

using Kernel = CostPlan::Kernel;

// The kernel of (id, kind); kOneByOne for anything without a batch form.
Kernel kernel_of(DescriptorId id, AttributeKind kind) {
  using D = DescriptorId;
  using K = AttributeKind;
  const bool line_like = kind == K::kLine || kind == K::kFrame;
  const bool plane = kind == K::kPlane;
  switch (id) {
    case D::kParallelTo:
      return line_like ? Kernel::kAngleUnsigned
             : plane   ? Kernel::kAngleFromNormal
                       : Kernel::kOneByOne;
    case D::kPerpendicularTo:
      return line_like ? Kernel::kAngleFromNormal
             : plane   ? Kernel::kAngleUnsigned
                       : Kernel::kOneByOne;
    case D::kAngleBetween:
      return line_like ? Kernel::kAngleToLine : plane ? Kernel::kAngleToPlane : Kernel::kOneByOne;
    case D::kDirectionOf:
    case D::kOppositeTo: {
      const bool away = id == D::kOppositeTo;
      if (kind == K::kPoint || kind == K::kFrame)
        return away ? Kernel::kAwayFromAnchor : Kernel::kTowardAnchor;
      if (kind == K::kLine) return away ? Kernel::kAwayFromLine : Kernel::kTowardLine;
      return Kernel::kOneByOne;
    }
    default:
      return Kernel::kOneByOne;
  }
}

}  // namespace

std::array<std::size_t, CostPlan::kKernelCount> CostPlan::kernel_sizes() const {
  std::array<std::size_t, kKernelCount> n{};
  if (laid_out_for_)
    for (std::size_t k = 0; k < kKernelCount; ++k) n[k] = kernel_begin_[k + 1] - kernel_begin_[k];
  return n;
}

void CostPlan::lay_out(const GeometryStore& geo) {
  const std::size_t n = distinct_.size();
  for (const Distinct& d : distinct_)
    if (d.geometry >= geo.size())
      throw std::invalid_argument("mdesc: cost plan used with a store that lacks its geometry");
  // Counting sort of the distinct calls by kernel, stable (first appearance within a kernel).
  position_of_distinct_.resize(n);
  std::array<std::uint32_t, kKernelCount + 1> count{};
  for (const Distinct& d : distinct_)
    ++count[static_cast<std::size_t>(kernel_of(d.id, geo.kind(d.geometry))) + 1];
  for (std::size_t k = 0; k < kKernelCount; ++k) count[k + 1] += count[k];
  kernel_begin_ = count;
  order_.resize(n);
  for (std::uint32_t d = 0; d < n; ++d) {
    const auto k =
        static_cast<std::size_t>(kernel_of(distinct_[d].id, geo.kind(distinct_[d].geometry)));
    position_of_distinct_[d] = count[k]++;
    order_[position_of_distinct_[d]] = d;
  }
  position_of_call_.resize(calls_.size());
  for (std::size_t c = 0; c < calls_.size(); ++c)
    position_of_call_[c] = position_of_distinct_[calls_[c].distinct];

  // The columns each batch kernel reads (see the kernels in batch_kernel.hpp).
  for (auto& col : column_) col.resize(n);
  const PreparedGeometry* prepared = geo.prepared_data();
  for (std::size_t p = 0; p < kernel_begin_[static_cast<std::size_t>(Kernel::kOneByOne)]; ++p) {
    const Distinct& d = distinct_[order_[p]];
    const PreparedGeometry& g = prepared[d.geometry];
    const bool angle = p < kernel_begin_[static_cast<std::size_t>(Kernel::kTowardAnchor)];
    const Eigen::Vector3d& v = angle ? g.unit_W : g.anchor_W;
    column_[0][p] = v.x();
    column_[1][p] = v.y();
    column_[2][p] = v.z();
    column_[3][p] = angle ? d.number * detail::kRadPerDeg : g.edge1_W.x();
    column_[4][p] = g.edge1_W.y();
    column_[5][p] = g.edge1_W.z();
    column_[6][p] = g.inv11;
  }
  value_.resize(n);
  distance_.resize(n);
  for (auto& t : target_) t.resize(n);
  defined_.resize(n);
  laid_out_for_ = &geo;
  laid_out_version_ = geo.version();
}

namespace {

/// The kernels pass 1 runs over their columns, one loop each (the calls of kOneByOne, which
/// need per-call dispatch, are evaluated apart).
struct BatchKernel {
  CostPlan::Kernel kernel;
  void (*run)(const PreparedSample& s, double eps_d, const detail::Columns& col, std::size_t begin,
              std::size_t end, const detail::BatchOut& out);
};

template <detail::AngleForm kForm>
void run_angle(const PreparedSample& s, double, const detail::Columns& col, std::size_t begin,
               std::size_t end, const detail::BatchOut& out) {
  detail::angle_costs<kForm>(s, col, begin, end, out);
}

constexpr BatchKernel kBatchKernels[] = {
    {CostPlan::Kernel::kAngleUnsigned, run_angle<detail::AngleForm::kUnsigned>},
    {CostPlan::Kernel::kAngleFromNormal, run_angle<detail::AngleForm::kFromNormal>},
    {CostPlan::Kernel::kAngleToLine, run_angle<detail::AngleForm::kToLine>},
    {CostPlan::Kernel::kAngleToPlane, run_angle<detail::AngleForm::kToPlane>},
    {CostPlan::Kernel::kTowardAnchor, detail::toward_costs<false, false>},
    {CostPlan::Kernel::kAwayFromAnchor, detail::toward_costs<false, true>},
    {CostPlan::Kernel::kTowardLine, detail::toward_costs<true, false>},
    {CostPlan::Kernel::kAwayFromLine, detail::toward_costs<true, true>},
};
static_assert(std::size(kBatchKernels) + 1 == CostPlan::kKernelCount,
              "every kernel but kOneByOne has a batch loop");

}  // namespace

void CostPlan::cost(const GeometryStore& geo, const PreparedSample& sample, const CostOptions& opt,
                    std::span<ActionCost> out) {
  if (out.size() < actions_.size())
    throw std::invalid_argument("mdesc: cost output shorter than the planned action list");
  if (laid_out_for_ != &geo || laid_out_version_ != geo.version()) lay_out(geo);

  // Pass 1: every distinct call once, kernel by kernel, each a loop of independent
  // iterations over columns (no dispatch inside; the compiler may vectorize). Pass 2: combine
  // per action.
  double* const value = value_.data();
  double* const distance = distance_.data();
  std::uint8_t* const defined = defined_.data();
  auto range = [&](Kernel k) {
    const auto i = static_cast<std::size_t>(k);
    return std::pair<std::size_t, std::size_t>{kernel_begin_[i], kernel_begin_[i + 1]};
  };
  const std::array<const double*, kColumns> col = {
      column_[0].data(), column_[1].data(), column_[2].data(), column_[3].data(),
      column_[4].data(), column_[5].data(), column_[6].data()};
  const detail::BatchOut to{
      value, distance, defined, {target_[0].data(), target_[1].data(), target_[2].data()}};
  const double eps_d = opt.thresholds.eps_d;
  for (const BatchKernel& k : kBatchKernels) {
    const auto [b, e] = range(k.kernel);
    k.run(sample, eps_d, col, b, e, to);
  }
  {
    const PreparedGeometry* const prepared = geo.prepared_data();
    const auto [b, e] = range(Kernel::kOneByOne);
    for (std::size_t p = b; p < e; ++p) {
      const Distinct& d = distinct_[order_[p]];
      double c = 0.0;
      distance[p] = 0.0;
      if (d.id == DescriptorId::kReachable) {
        defined[p] = geo.gate_open(d.geometry);  // a gate: "defined" means open
      } else {
        if (d.id == DescriptorId::kDirectionOf || d.id == DescriptorId::kOppositeTo) {
          const Eigen::Vector3d x = detail::closest_prepared(prepared[d.geometry], sample.p_WE);
          for (int i = 0; i < 3; ++i) target_[static_cast<std::size_t>(i)][p] = x[i];
        }
        defined[p] = detail::evaluate_kernel<false>(d.id, prepared[d.geometry], d.number, sample,
                                                    opt.thresholds, c, &distance[p],
                                                    nullptr) == Undefined::kNo;
      }
      value[p] = c;
    }
  }

  const bool proximity = opt.lambda != 0.0;
  const std::uint32_t* const position = position_of_call_.data();
  for (std::size_t n = 0; n < actions_.size(); ++n) {
    const Action& a = actions_[n];
    double sum = 0.0, sum_w = 0.0;  // sum w_k c_k, sum w_k over defined calls
    bool excluded = false;
    for (std::uint32_t k = a.begin; k < a.begin + a.count; ++k) {
      const std::uint32_t p = position[k];
      const Call& c = calls_[k];
      if (c.gate) {
        excluded |= defined[p] == 0;
      } else if (defined[p]) {
        sum += c.weight * value[p];
        sum_w += c.weight;
      }
    }
    ActionCost& r = out[n];
    if (excluded) {
      r = {1.0, Evidence::kExcluded};
    } else if (sum_w > 0.0) {
      double cost = sum / sum_w;
      if (proximity && a.direction_call >= 0) {
        // lambda * d / (d + d0): 0 at the target, -> lambda far away (d0 in m).
        // d/(d + d0) is in [0, 1): an overflowed distance counts as 1, d = d0 = 0 as 0.
        const double d = distance[position[a.direction_call]];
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
