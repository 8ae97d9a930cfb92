// Names of SeaState's enum values as files, the command line and the GUI spell them. Each enum
// keeps one table, next to its declaration (a NameTable specialisation); everything that turns a
// value into a name or a name into a value goes through the look-ups here.
#pragma once

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace seastate::core {

/// One row of a name table: the value, its name in files and on the command line, and a label
/// for people (the GUI's combo boxes).
template <typename E>
struct NamedValue {
    E value;
    const char* name;
    const char* label;
};

/// Specialised next to each enum E with
///   static constexpr const char* kWhat;  // what a value is, for messages ("spectrum")
///   static constexpr std::array<NamedValue<E>, N> kTable;  // every value once, in menu order
template <typename E>
struct NameTable;

namespace detail {

template <typename E, typename = void>
struct HasNameTable : std::false_type {};
template <typename E>
struct HasNameTable<E, std::void_t<decltype(NameTable<E>::kTable)>> : std::true_type {};

template <typename E>
const NamedValue<E>& rowOf(E value) {
    for (const NamedValue<E>& row : NameTable<E>::kTable) {
        if (row.value == value) {
            return row;
        }
    }
    throw std::invalid_argument(std::string(NameTable<E>::kWhat) + ": a value with no name");
}

} // namespace detail

/// The name of `value` ("pm"). Throws std::invalid_argument for a value outside the enum.
template <typename E, typename = std::enable_if_t<detail::HasNameTable<E>::value>>
std::string toString(E value) {
    return detail::rowOf(value).name;
}

/// The label of `value` for people ("Pierson-Moskowitz"). Throws as toString does.
template <typename E>
std::string labelOf(E value) {
    return detail::rowOf(value).label;
}

/// Every value of E, in table order.
template <typename E>
std::vector<E> valuesOf() {
    std::vector<E> values;
    values.reserve(NameTable<E>::kTable.size());
    for (const NamedValue<E>& row : NameTable<E>::kTable) {
        values.push_back(row.value);
    }
    return values;
}

/// Every name of E, in table order.
template <typename E>
std::vector<std::string> namesOf() {
    std::vector<std::string> names;
    for (const NamedValue<E>& row : NameTable<E>::kTable) {
        names.emplace_back(row.name);
    }
    return names;
}

namespace detail {

template <typename E>
bool isAmong(E value, const std::vector<E>& values) {
    for (const E v : values) {
        if (v == value) {
            return true;
        }
    }
    return false;
}

} // namespace detail

/// The names of E but those of `except`, joined by ", ", each between `quote`s:
/// `pm, jonswap` or `"pm", "jonswap"`.
template <typename E>
std::string joinedNames(std::string_view quote = "", const std::vector<E>& except = {}) {
    std::string joined;
    for (const NamedValue<E>& row : NameTable<E>::kTable) {
        if (!detail::isAmong(row.value, except)) {
            joined.append(joined.empty() ? "" : ", ").append(quote).append(row.name).append(quote);
        }
    }
    return joined;
}

/// The value named `name`, which must not be one of `except`. Throws std::invalid_argument
/// listing the accepted names: `spectrum must be one of pm, jonswap, measured, tma (got "x")`.
template <typename E>
E parseName(std::string_view name, const std::vector<E>& except = {}) {
    for (const NamedValue<E>& row : NameTable<E>::kTable) {
        if (name == row.name && !detail::isAmong(row.value, except)) {
            return row.value;
        }
    }
    throw std::invalid_argument(std::string(NameTable<E>::kWhat) + " must be one of " +
                                joinedNames<E>("", except) + " (got \"" + std::string(name) +
                                "\")");
}

} // namespace seastate::core
