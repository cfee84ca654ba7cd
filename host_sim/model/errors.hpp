// host_sim error type: every problem with user input (scene file, mesh file,
// option value, resource limit) is an InputError whose message is one line
// naming the file and, where there is one, the line or the JSON field. The CLI
// prints it as "fixel-sim: error: <message>" and exits with code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace fixel::host {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

// "file: field: what" with empty parts left out.
std::string located(const std::string& file, const std::string& field, const std::string& what);

// What a non-regular file is, from stat's st_mode: "is a directory", "is a fifo",
// "is a character device", "is a block device", "is a socket", "is not a regular file".
std::string file_kind(unsigned mode);

// The shortest decimal text that reads back as exactly v ("0.0009765625", "33000", "1e-06").
std::string shortest(double v);

// "file:line: what".
std::string located_line(const std::string& file, long line, const std::string& what);

}  // namespace fixel::host
