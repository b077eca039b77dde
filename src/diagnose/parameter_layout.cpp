#include "diagnose/parameter_layout.hpp"

#include <algorithm>
#include <array>

namespace armfit {

std::vector<Experiment> every_experiment() {
  return {Experiment::extension_vertical, Experiment::flexion_horizontal, Experiment::extension_leaned};
}

std::vector<Experiment> experiments_of(const std::vector<FitTarget>& targets) {
  std::vector<Experiment> out;
  for (Experiment e : every_experiment())
    if (std::any_of(targets.begin(), targets.end(), [&](const FitTarget& t) { return t.experiment == e; }))
      out.push_back(e);
  return out;
}

ParameterLayout::ParameterLayout(const std::vector<std::size_t>& effects, const std::vector<Experiment>& experiments) {
  const auto l = lower_bounds(), h = upper_bounds(), s = typical_scale();
  lo.assign(l.begin(), l.end());
  hi.assign(h.begin(), h.end());
  scale.assign(s.begin(), s.end());
  for (std::size_t k = 0; k < PassiveParams<>::size; ++k) {
    names.emplace_back(PassiveParams<>::names[k]);
    units.emplace_back(PassiveParams<>::units[k]);
  }
  for (std::size_t e : effects) {
    const EffectInfo& info = effect_catalogue()[e];
    for (std::size_t q = 0; q < info.n_params; ++q) {
      const EffectParameterInfo& p = info.params[q];
      if (p.experiment != 0 &&
          std::none_of(experiments.begin(), experiments.end(), [&](Experiment x) { return number(x) == p.experiment; })) {
        held.push_back(p.index);
        held_names.emplace_back(p.name);
        continue;
      }
      add_free(p);
    }
  }
}

void ParameterLayout::add_free(const EffectParameterInfo& p) {
  effect_params.push_back(p.index);
  lo.push_back(p.lower);
  hi.push_back(p.upper);
  scale.push_back(p.scale);
  names.emplace_back(p.name);
  units.emplace_back(p.unit);
}

void ParameterLayout::add_shapes(const std::vector<EffectParameterInfo>& shapes) {
  for (const EffectParameterInfo& p : shapes) add_free(p);
}

std::vector<double> ParameterLayout::pack(const ModelPoint& m) const {
  const auto a = m.passive.as_array();
  std::vector<double> x(a.begin(), a.end());
  const auto e = m.effects.as_array();
  for (std::size_t i : effect_params) x.push_back(e[i]);
  return x;
}

ModelPoint ParameterLayout::unpack(const std::vector<double>& x, const ModelPoint& base) const {
  ModelPoint m = base;
  std::array<double, PassiveParams<>::size> a{};
  std::copy(x.begin(), x.begin() + PassiveParams<>::size, a.begin());
  m.passive = PassiveParams<double>::from_array(a);
  auto e = m.effects.as_array();
  for (std::size_t k = 0; k < effect_params.size(); ++k) e[effect_params[k]] = x[PassiveParams<>::size + k];
  for (std::size_t i : held) e[i] = 0;
  m.effects = EffectParams<double>::from_array(e);
  return m;
}

std::vector<EffectParameterEstimate> ParameterLayout::with_intervals(const std::vector<double>& x,
                                                                     const std::vector<double>& se) const {
  std::vector<EffectParameterEstimate> out;
  for (std::size_t k = 0; k < x.size(); ++k) {
    EffectParameterEstimate e;
    e.name = names[k];
    e.unit = units[k];
    e.value = x[k];
    e.se = se[k];
    e.ci_low = std::max(e.value - 1.96 * e.se, lo[k]);
    e.ci_high = std::min(e.value + 1.96 * e.se, hi[k]);
    out.push_back(e);
  }
  return out;
}

std::vector<std::size_t> active_effects(const EffectParams<double>& e) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < effect_count; ++i)
    if (effect_active(e, i)) out.push_back(i);
  return out;
}

std::vector<std::size_t> with_effect(std::vector<std::size_t> base, std::size_t effect) {
  const std::size_t contained = effect_catalogue()[effect].contains;
  base.erase(std::remove(base.begin(), base.end(), contained), base.end());
  base.push_back(effect);
  std::sort(base.begin(), base.end());
  return base;
}

}  // namespace armfit
