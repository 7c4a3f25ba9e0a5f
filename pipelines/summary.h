#pragma once
// One-screen summaries of long jobs, for people.
#include "field/light_field.h"

#include <nlohmann/json.hpp>

#include <ostream>

namespace vlf::cli {

void printFieldSummary(const LightField& field, std::ostream& out);

// The units of the figures in a --report, as its "units" entry.
nlohmann::json unitsJson();

} // namespace vlf::cli
