// One line about a measured record (its Hs, Tp and mean direction) for the GUI's record picker and
// Sea dock, and the note a file without directional data needs: which direction and spreading
// SeaState assumed for it.
#pragma once

#include <seastate/core/measured/MeasuredSpectrum.h>
#include <seastate/core/session/Scenario.h>
#include <seastate/core/spectra/SeaParams.h>

#include <string>
#include <vector>

namespace seastate::app {

struct RecordSummary {
    std::string time; ///< "YYYY-MM-DD hh:mm", empty for a table
    double hs = 0.0;  ///< 4 sqrt(m0) over the record's bins (m)
    double tp = 0.0;  ///< peak period (s): 2 pi / the tabulated w of the largest S; 0 if none
    double meanDirection = 0.0; ///< mean direction the waves travel toward (rad); NaN: none
    bool directional = false;   ///< every bin with energy carries its own directions
};

RecordSummary summarizeRecord(const core::MeasuredSpectrum& record);

/// "Hs 1.23 m  Tp 8.3 s  from 159 deg true (SSE)", or "... no directional data" without a mean
/// direction.
std::string recordFacts(const RecordSummary& summary);

/// A direction theta (rad) as "toward 249 deg, from 159 deg true (SSE)".
std::string directionText(double theta);

/// Empty for a directional record; otherwise "<file> has no directional data: <spreading>
/// spreading assumed around toward 0 deg, from 270 deg true (W)" for the sea's
/// spreading model and direction. Throws nothing.
std::string assumedDirectionNote(const core::SeaParams& sea);
/// The note for the first record of a measured scenario that has no directional data (its
/// schedule's first direction and the scenario's spreading); empty if every record has them.
std::string assumedDirectionNote(const core::Scenario& scenario);

class MeasuredSource;

/// One line of a record picker: the record's time and "time  Hs .. Tp .. from ..".
struct RecordChoice {
    std::string time;
    std::string label;
};
/// The records of a source, in file order, each with its facts. Throws like
/// MeasuredSource::record for a malformed record.
std::vector<RecordChoice> recordChoices(const MeasuredSource& source);

} // namespace seastate::app
