#pragma once
// Every reflex the controller knows, in the order their contributions are added (eq. 14).
// Adding a reflex: its own files (the unit and its ReflexDecl) and one line in
// reflex_registry.cpp.
#include <vector>

#include "core/reflex.hpp"
#include "core/setting.hpp"

namespace walker {

const std::vector<ReflexDecl>& reflex_registry();

// The settings of all reflexes: one switch each (section "reflexes", off by default), each
// reflex's own settings, and the scales they share (scale_gyro).
SettingList reflex_settings();

}  // namespace walker
