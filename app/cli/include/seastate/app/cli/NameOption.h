// Command-line options whose value names a core enum value: the accepted names, the check and its
// message all come from the enum's core::NameTable.
#pragma once

#include <seastate/core/common/Names.h>

#include <CLI/CLI.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace seastate::app {

/// A CLI11 check accepting the names of E but those of `except`; any other value fails with
/// core's message, which lists the accepted names.
template <typename E>
CLI::Validator namesOf(const std::vector<E>& except = {}) {
    CLI::Validator check(
        [except](std::string& value) {
            try {
                (void)core::parseName<E>(value, except);
            } catch (const std::invalid_argument& error) {
                return std::string(error.what());
            }
            return std::string();
        },
        "{" + core::joinedNames<E>("", except) + "}");
    return check;
}

/// Registers `--name` for a value of E, stored as its name in `value` (default kept).
template <typename E>
CLI::Option* addNameOption(CLI::App& command, const std::string& name, std::string& value,
                           const std::string& description, const std::vector<E>& except = {}) {
    return command.add_option(name, value, description)
        ->check(namesOf<E>(except))
        ->capture_default_str();
}

} // namespace seastate::app
