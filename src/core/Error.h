#pragma once
// Errors that reach the user: each carries where it came from (file, line, key) in its text,
// so the top level only prints what() and exits non-zero.
#include <stdexcept>
#include <string>

namespace tabletsim {

class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A dictionary value the program cannot use: wrong type, out of range, unknown key or name.
class InputError : public Error {
public:
    using Error::Error;
};

} // namespace tabletsim
