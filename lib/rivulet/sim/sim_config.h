/// @file sim_config.h
/// @brief The simulation's config keys (DESIGN.md "Simulation model"): the schema
/// with types, defaults and allowed ranges, the checks across keys, and the SimParams they
/// give (config units - mm, deg, uL, mm/h - turned into SI).
#pragma once

#include "rivulet/core/config.h"
#include "rivulet/sim/params.h"

namespace rivulet::sim {

/// Every key of `rivulet sim`'s config.
core::Schema sim_schema();

/// SimParams from a resolved config. Cross-key rules (receding <= advancing angle, minimum <=
/// maximum of ranges, integral grid sizes) throw ConfigError naming the key, its value and,
/// when `source` is given, its file:line.
SimParams params_from_config(const core::ResolvedConfig& config,
                             const core::Config* source = nullptr);

}  // namespace rivulet::sim
