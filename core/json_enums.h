#pragma once

#include "design_input.h"
#include "enum_names.h"

/// @file
/// nlohmann_json serialization of ArmTune's enums by their EnumNames (the one list of names
/// per enum). For the file formats only: numerics never include nlohmann.

namespace armtune {

/// to_json/from_json for one enum, found by nlohmann through argument-dependent lookup.
/// from_json throws std::invalid_argument naming the valid values.
#define ARMTUNE_JSON_ENUM(E)                                                                       \
    template <class Json> void to_json(Json& j, const E& e) { j = enumName(e); }                   \
    template <class Json> void from_json(const Json& j, E& e) {                                    \
        e = parseEnum<E>(j.template get<std::string>(), #E, "value");                              \
    }

ARMTUNE_JSON_ENUM(Linearization)
ARMTUNE_JSON_ENUM(HoldingTorque)
ARMTUNE_JSON_ENUM(DisturbanceUnit)
ARMTUNE_JSON_ENUM(DisturbanceKind)
ARMTUNE_JSON_ENUM(RequirementKind)

#undef ARMTUNE_JSON_ENUM

} // namespace armtune
