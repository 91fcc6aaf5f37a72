// Error types and the macros that raise them.
//
// Two kinds of failure, after OpenCV's cv::Exception:
//  - InputError: the user's input is wrong (a file, a config key, a CLI argument). It carries
//    where in the input (file, line, column, key) and the program exits with code 2.
//  - Error: anything else (a failed invariant, a blow-up, an I/O failure). Exit code 1.
// Both carry where in the code they were raised, for bug reports.
#pragma once

#include <stdexcept>
#include <string>

namespace graintwin {

// Where in the user's input a problem was found. Empty fields are omitted when printed.
struct InputLocation {
  std::string file;    // path as given by the user
  int line = 0;        // 1-based, 0 = unknown
  int column = 0;      // 1-based, 0 = unknown
  std::string key;     // dotted config key, CSV column name, HDF5 path or CLI option

  // "file:line:column: key 'a.b'" with the unknown parts left out.
  std::string describe() const;
};

// Where in graintwin's source an error was raised.
struct CodeLocation {
  const char* file = "";
  int line = 0;
  const char* function = "";
};

class Error : public std::runtime_error {
 public:
  Error(const std::string& message, CodeLocation where = {});
  const CodeLocation& codeLocation() const { return where_; }

 private:
  CodeLocation where_;
};

// Bad user input. what() reads "<location>: <message>".
class InputError : public Error {
 public:
  InputError(InputLocation location, const std::string& message, CodeLocation where = {});
  const InputLocation& location() const { return location_; }
  // The message without the location prefix.
  const std::string& detail() const { return detail_; }

 private:
  InputLocation location_;
  std::string detail_;
};

// A simulation that went wrong at run time: NaN, energy jump, particle out of the domain.
class SimulationError : public Error {
 public:
  using Error::Error;
};

}  // namespace graintwin

#define GT_CODE_LOCATION \
  ::graintwin::CodeLocation { __FILE__, __LINE__, __func__ }

// Internal invariant: throws graintwin::Error naming the condition and the source location.
#define GT_ASSERT(cond)                                                                   \
  do {                                                                                    \
    if (!(cond)) throw ::graintwin::Error("internal check failed: " #cond, GT_CODE_LOCATION); \
  } while (0)

// Bad input: throws graintwin::InputError at `location` (an InputLocation) with `message`.
#define GT_INPUT_ERROR(location, message) \
  throw ::graintwin::InputError((location), (message), GT_CODE_LOCATION)

#define GT_REQUIRE_INPUT(cond, location, message) \
  do {                                            \
    if (!(cond)) GT_INPUT_ERROR(location, message); \
  } while (0)
