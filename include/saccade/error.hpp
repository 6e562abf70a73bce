#pragma once
#include <stdexcept>
#include <string>

namespace saccade {

// The one exception the library throws. The message says what went wrong and where
// (a configuration key, a file, a frame); the program prints it as one line and exits with 2.
class Error : public std::runtime_error {
public:
    explicit Error(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace saccade
