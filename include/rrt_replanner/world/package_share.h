// Where the package's data (urdf/, worlds/) is at run time, without a ROS environment: the share
// directory of the prefix the package's libraries are in, as catkin and colcon lay prefixes out.
#pragma once

#include <string>

namespace rrt_replanner {

// <prefix>/share/rrt_replanner, <prefix>/lib being the folder of the library that holds this
// function. In an install space (catkin_make install, colcon) it holds the installed data; in
// the devel space it holds links to the sources' folders (CMakeLists.txt makes them).
std::string packageShareDirectory();

}  // namespace rrt_replanner
