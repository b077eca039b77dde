#include "diagnose/shape_grid.hpp"

namespace armfit {

std::vector<EffectParameterInfo> profiled_shapes(std::size_t effect) {
  std::vector<EffectParameterInfo> out;
  for (const EffectParameterInfo& p : effect_catalogue()[effect].all)
    if (profiled(p)) out.push_back(p);
  return out;
}

std::size_t counted_parameters(std::size_t effect) {
  return effect_catalogue()[effect].n_params + profiled_shapes(effect).size();
}

std::size_t counted_parameters(std::size_t effect, const EffectParams<double>& at) {
  return fixed_shapes(at, effect) ? effect_catalogue()[effect].n_params : counted_parameters(effect);
}

bool fixed_shapes(const EffectParams<double>& e, std::size_t effect) {
  for (const EffectParameterInfo& p : profiled_shapes(effect))
    if (e.v[p.index] != p.value) return false;
  return true;
}

std::vector<EffectParams<double>> shape_grid(const EffectParams<double>& base, std::size_t effect) {
  std::vector<EffectParams<double>> out{base};
  for (const EffectParameterInfo& p : profiled_shapes(effect)) {
    std::vector<EffectParams<double>> next;
    for (const EffectParams<double>& e : out)
      for (std::size_t g = 0; g < p.grid_size; ++g) {
        EffectParams<double> v = e;
        v.v[p.index] = p.grid[g];
        next.push_back(v);
      }
    out = std::move(next);
  }
  return out;
}

bool same_shapes(const EffectParams<double>& a, const EffectParams<double>& b, std::size_t effect) {
  for (const EffectParameterInfo& p : profiled_shapes(effect))
    if (a.v[p.index] != b.v[p.index]) return false;
  return true;
}

}  // namespace armfit
