#pragma once
// field_count<T>(): how many fields the aggregate T has, counted by the compiler (the most
// initialisers T{...} accepts, each convertible to any type). A struct that compares or
// serialises its fields through one members() list static_asserts that the list is as long,
// so a field added to the struct and not to the list stops the build instead of silently
// escaping the comparison (C++17 has no defaulted operator==).
#include <cstddef>
#include <type_traits>
#include <utility>

namespace sfgm {
namespace field_count_detail {

struct AnyField {
  template <class T>
  constexpr operator T() const noexcept;  // never defined: only named in unevaluated contexts
};

template <class T, class Indices, class = void>
struct Takes : std::false_type {};
template <class T, std::size_t... I>
struct Takes<T, std::index_sequence<I...>, std::void_t<decltype(T{(void(I), AnyField{})...})>> : std::true_type {};

template <class T, std::size_t N>
constexpr std::size_t count_from() {
  if constexpr (Takes<T, std::make_index_sequence<N + 1>>::value)
    return count_from<T, N + 1>();
  else
    return N;
}

}  // namespace field_count_detail

template <class T>
constexpr std::size_t field_count() {
  static_assert(std::is_aggregate_v<T>, "field_count counts the fields of an aggregate");
  return field_count_detail::count_from<T, 0>();
}

// True when T's members() lists as many references as T has fields.
template <class T>
constexpr bool members_cover_fields() {
  return std::tuple_size_v<decltype(std::declval<const T&>().members())> == field_count<T>();
}

}  // namespace sfgm
