#pragma once
// The configuration's spellings of enum values: each enum declares, beside itself, a function
// spellings(E) returning its table (found by argument-dependent lookup), written with
// BENDCAP_SPELL so that the names are the enumerators themselves.

#include <span>
#include <string_view>
#include <type_traits>

namespace bendcap {

template <class E>
struct Spelling {
  E value;
  std::string_view name;
};

#define BENDCAP_SPELL(E, v) ::bendcap::Spelling<E>{E::v, #v}

/// An enum with a spelling table.
template <class E>
concept Spelled = std::is_enum_v<E> && requires(E v) {
  { spellings(v) } -> std::convertible_to<std::span<const Spelling<E>>>;
};

/// Enum -> text, the spelling of the schema ("pozrikidis2001", "simple_shear", ...).
template <Spelled E>
constexpr std::string_view name_of(E v) {
  for (const auto& s : spellings(v))
    if (s.value == v) return s.name;
  return "(invalid)";  // only for a value cast from an out-of-range integer
}

}  // namespace bendcap
