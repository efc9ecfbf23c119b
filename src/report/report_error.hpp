#pragma once
// The one exception type of the report module: a missing or invalid input file of a run
// directory, or a failure to write report.html. what() is "path[:line[:column]]: what was found,
// what was expected" (or "path: key.path: ..." for JSON), so a user can go straight to the fault.
#include <stdexcept>
#include <string>

namespace seatsim {

class ReportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace seatsim
