# Run by `make install` (install(SCRIPT) in CMakeLists.txt, after share_destination is set):
# replaces each link at the top of the installed share directory by a copy of what it leads to.
# setup.sh's workspace is a folder of links to the checkout, and CMake installs a link as a link
# (catkin_package()'s package.xml); an install space must stand without the checkout.
set(share "$ENV{DESTDIR}${CMAKE_INSTALL_PREFIX}/${share_destination}")
file(GLOB entries "${share}/*")
foreach(entry IN LISTS entries)
  if(IS_SYMLINK "${entry}")
    get_filename_component(target "${entry}" REALPATH)
    file(REMOVE "${entry}")
    if(IS_DIRECTORY "${target}")
      file(COPY "${target}/" DESTINATION "${entry}")
    else()
      configure_file("${target}" "${entry}" COPYONLY)
    endif()
    message(STATUS "Installing: ${entry} (a copy of ${target})")
  endif()
endforeach()
