#pragma once
// Numbers in ODL written back in their shortest exact form (cohort::support reads them).

#include <string>

namespace cohort::sim::odl {

// The shortest text that reads back as exactly `value` ("50", "0.85", "-200").
std::string format_number(double value);

}  // namespace cohort::sim::odl
