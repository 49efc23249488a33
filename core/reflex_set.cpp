#include "core/reflex_set.hpp"

#include <stdexcept>

#include "core/reflex_registry.hpp"

namespace walker {

ReflexSet::ReflexSet(const SettingValues& values) {
  for (const ReflexDecl& d : reflex_registry())
    if (values.flag(d.name)) reflexes_.push_back(d.make(values));
}

ReflexOutput ReflexSet::step(const ReflexInput& in) {
  if (!(in.dt_s > 0.0)) throw std::invalid_argument("ReflexSet::step: dt_s must be > 0");
  ReflexOutput out;  // all +0.0; contributions are added so that gain 0 == off, bit for bit
  for (auto& r : reflexes_) r->step(in, out);
  return out;
}

}  // namespace walker
