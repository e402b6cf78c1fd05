// Error messages of the loaders are one line. Text quoted from a file (a key, a value, a link
// name) may hold line breaks and other control characters: they are written as escapes.
#pragma once

#include <string>

namespace rrt_replanner {

// `text` with its control characters as escapes: a line break as \n, a carriage return as \r, a
// tab as \t, any other byte below 0x20 (and 0x7f) as \xNN.
std::string oneLine(const std::string& text);

}  // namespace rrt_replanner
