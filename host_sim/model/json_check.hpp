// A structural pass over a JSON text before nlohmann parses it: nesting deeper
// than kMaxJsonDepth is refused at once (a 16 MiB file of "[" would otherwise
// take seconds and hundreds of MB to build), and a key repeated in one object is
// an error naming the key's path, its line and the line of the first one
// (nlohmann keeps the last silently). Syntax errors are left to the parser, which
// runs in between: a duplicate is only reported in a text that parses.
#pragma once

#include <string>

namespace fixel::host {

inline constexpr int kMaxJsonDepth = 64;

// Throws InputError "<path>:<line>:<col>: nesting deeper than ..." for too deep nesting.
// Returns the message for the first duplicate key ("<path>:<line>: <field>: duplicate
// key ..."), or "" when there is none.
std::string check_json_structure(const std::string& text, const std::string& path);

}  // namespace fixel::host
