#include "core/reflex_registry.hpp"

#include "core/ankle_reflex.hpp"
#include "core/hip_reflex.hpp"
#include "core/knee_reflex.hpp"
#include "core/reflex_scales.hpp"
#include "core/sagittal_reflex.hpp"
#include "core/torso_reflex.hpp"
#include "core/turning.hpp"

namespace walker {

const std::vector<ReflexDecl>& reflex_registry() {
  static const std::vector<ReflexDecl> registry = {
      ankle_reflex_decl(),
      hip_reflex_decl(),
      knee_reflex_decl(),
      sagittal_reflex_decl(),
      torso_reflex_decl(),
      turning_decl(),
  };
  return registry;
}

SettingList reflex_settings() {
  SettingList out;
  for (const ReflexDecl& d : reflex_registry())
    out.push_back(Setting::flag(d.name, false, "switch on the " + d.summary).in("reflexes"));
  for (const ReflexDecl& d : reflex_registry()) out.insert(out.end(), d.settings.begin(), d.settings.end());
  out.push_back(Setting::number("scale_gyro", "rad per unit", kThesisGyroUnit_rad, kThesisGyroUnitMin_rad,
                                kThesisGyroUnitMax_rad,
                                "the thesis's gyroscope value -> rad, for B1, B2 and B_torso (a calibration)")
                    .in("scales")
                    .rests_on("B a parameter that we have set to 800 (4.4), raised to 900 and 960 for 4 and 5 degrees"));
  return out;
}

}  // namespace walker
