#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

/// @file
/// The one list of names of each enum that appears in files, on the command line or in
/// reports. An enum E opts in with a specialization of EnumNames<E> (beside the enum's
/// definition) listing one name per enumerator, in the order of their values 0, 1, 2, ...
/// Design files serialize these enums through the same list (json_enums.h).

namespace armtune {

/// Specialize with `static constexpr std::array<const char*, N> names{...};`.
template <class E> struct EnumNames;

/// The name of `value` ("setpoint"); "?" for a value outside the list.
template <class E> const char* enumName(E value) {
    const auto i = static_cast<std::size_t>(value);
    return i < EnumNames<E>::names.size() ? EnumNames<E>::names[i] : "?";
}

/// The enumerator called `name`, or nothing.
template <class E> std::optional<E> enumFromName(std::string_view name) {
    for (std::size_t i = 0; i < EnumNames<E>::names.size(); ++i) {
        if (name == EnumNames<E>::names[i]) {
            return static_cast<E>(i);
        }
    }
    return std::nullopt;
}

/// The valid names joined by `separator` ("setpoint, theta0"), each wrapped in `quote`.
template <class E> std::string enumNameList(const char* separator = ", ", const char* quote = "") {
    std::string text;
    for (const char* n : EnumNames<E>::names) {
        text += (text.empty() ? "" : separator) + std::string(quote) + n + quote;
    }
    return text;
}

/// The enumerator called `name`; throws std::invalid_argument "<what>: unknown <kind> 'x'
/// (valid: a, b)".
template <class E> E parseEnum(std::string_view name, const char* what, const char* kind) {
    if (const std::optional<E> e = enumFromName<E>(name)) {
        return *e;
    }
    throw std::invalid_argument(std::string(what) + ": unknown " + kind + " '" + std::string(name) +
                                "' (valid: " + enumNameList<E>() + ")");
}

} // namespace armtune
