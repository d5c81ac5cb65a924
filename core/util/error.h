#pragma once
// Error types of SpudLab. The core never prints or exits: it throws one of these,
// and the front ends (CLI, GUI) show the message to the technician.
#include <stdexcept>
#include <string>

namespace spud {

// Base of all SpudLab errors; what() is a complete sentence for the user.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad user input. `where()` names the file, line or field ("session.json: rig.legs[1].E",
// "F01.csv line 812 column 3"); what() is "<where>: <problem>".
class InputError : public Error {
 public:
  InputError(std::string where, const std::string& problem)
      : Error(where.empty() ? problem : where + ": " + problem), where_(std::move(where)) {}
  const std::string& where() const noexcept { return where_; }

 private:
  std::string where_;
};

// A computation that cannot give a trustworthy number (singular matrix, divergence,
// NaN); the message names the quantity and the parameter values involved.
class NumericalError : public Error {
 public:
  using Error::Error;
};

}  // namespace spud
