// The output folder's refusals (vis: a path that is not a folder, a non-empty folder without
// --force, an entry under one of SeaState's names that is not a regular file) as the command
// line's bad input: exit 2, with the folder untouched.
#pragma once

#include <seastate/app/cli/UsageError.h>
#include <seastate/vis/export/ExportWriter.h>

#include <string>
#include <utility>

namespace seastate::app {

/// Runs `step` (a folder check, or the open or write that repeats it) and returns what it
/// returns; its refusals are rethrown as UsageError, a non-empty folder's with the hint to
/// --force.
template <class Step>
decltype(auto) refusalsAsUsage(Step&& step) {
    try {
        return std::forward<Step>(step)();
    } catch (const vis::DirectoryNotEmpty& error) {
        throw UsageError(std::string(error.what()) + "; use --force to write there anyway");
    } catch (const vis::NotAFolder& error) {
        throw UsageError(error.what());
    } catch (const vis::ForeignFile& error) {
        throw UsageError(error.what());
    }
}

} // namespace seastate::app
