// Exception types for fillerpack. IoError is split out so callers can retry or
// report environment problems (disk full, permissions) differently from bad data.
#pragma once

#include <stdexcept>

namespace fpk {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct IoError : Error {
  using Error::Error;
};

}  // namespace fpk
