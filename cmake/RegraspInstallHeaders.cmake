# Install-time script (cmake/RegraspInstall.cmake): copies each public header into
# ${CMAKE_INSTALL_PREFIX}/${REGRASP_INCLUDE_DESTINATION}/<folder>/ with its project includes
# `#include "core/..."` rewritten to `#include "regrasp/core/..."`.
# In: REGRASP_HEADERS ("<folder>|<source path>" items), REGRASP_HEADER_STAGE (a build-tree folder
# for the rewritten copies), REGRASP_INCLUDE_DESTINATION (relative to the prefix).
foreach(entry IN LISTS REGRASP_HEADERS)
  string(REPLACE "|" ";" entry "${entry}")
  list(GET entry 0 folder)
  list(GET entry 1 source)
  get_filename_component(name "${source}" NAME)
  file(READ "${source}" text)
  string(REGEX REPLACE "#include \"(core|collision|map|nlp|planners|sim|viz)/" "#include \"regrasp/\\1/"
         text "${text}")
  set(staged "${REGRASP_HEADER_STAGE}/${folder}/${name}")
  set(old "")
  if(EXISTS "${staged}")
    file(READ "${staged}" old)
  endif()
  if(NOT old STREQUAL text)  # keep the time stamp of an unchanged copy: "Up-to-date" on reinstall
    file(WRITE "${staged}" "${text}")
  endif()
  file(INSTALL DESTINATION "${CMAKE_INSTALL_PREFIX}/${REGRASP_INCLUDE_DESTINATION}/${folder}" TYPE FILE
       FILES "${staged}")
endforeach()
