// Every exception type fillerpack throws, with the C ABI status each becomes (capi/handle.h, guard()). At the
// bottom of the layers so that any folder may throw them. Each message is one line that names what is wrong and
// where.
#pragma once

#include <stdexcept>

namespace fpk {

// Bad input or an impossible request: a malformed scene, an out-of-range parameter, a corrupt file's contents.
// C ABI: FPK_ERR_INVALID.
struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The random start could not place the bodies (model/setup_builder.h rethrows place_randomly's message as this),
// so that the scene reader can add which of the scene's keys to change. An Error, FPK_ERR_INVALID, to the C
// ABI, which has no random start today.
struct RandomStartError : Error {
  using Error::Error;
};

// The environment, not the data: a file that cannot be opened, read or written (disk full, permissions), so a
// caller can retry or report it differently. C ABI: FPK_ERR_IO.
struct IoError : Error {
  using Error::Error;
};

// The run stopped because its numbers went wrong; the two kinds below. C ABI: FPK_ERR_NUMERIC.
struct NumericError : Error {
  using Error::Error;
};

// A fixed-point force, torque or virial sum would overflow (force/pair_forces.cpp): the run stops, never wraps.
struct OverflowError : NumericError {
  using NumericError::NumericError;
};

// A guard stopped the run (sim/guards.h): a non-finite state, a runaway temperature, a time step too large for
// the stiffest contact, a collapsed box. The message gives the step, quantity, value, limit and remedy.
struct GuardError : NumericError {
  using NumericError::NumericError;
};

}  // namespace fpk
