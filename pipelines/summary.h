#pragma once
// One-screen summaries of long jobs, for people.
#include "field/light_field.h"

#include <ostream>

namespace vlf::cli {

void printFieldSummary(const LightField& field, std::ostream& out);

} // namespace vlf::cli
