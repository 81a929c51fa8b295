# Fails if a Catch2 TEST_CASE name under tests/ holds a ';': catch_discover_tests() splits the name
# there (CTest's list separator), and the pieces then run nothing while the suite still passes.
# Run by ctest as "Catch2 test case names contain no ';'" (tests/CMakeLists.txt); ROOT: the project root.
file(GLOB_RECURSE sources "${ROOT}/tests/*.cpp")
set(bad "")
foreach(f IN LISTS sources)
  file(READ "${f}" text)
  string(REPLACE ";" "<SEMICOLON>" text "${text}")  # none left: the MATCHALL list stays whole
  string(REGEX MATCHALL "TEST_CASE\\(\"[^\"\n]*<SEMICOLON>[^\"\n]*\"" hits "${text}")
  foreach(hit IN LISTS hits)
    string(APPEND bad "\n  ${f}: ${hit}")
  endforeach()
endforeach()
if(bad)
  message(FATAL_ERROR "TEST_CASE names with ';' (CTest splits them; use ',' or a word instead):${bad}")
endif()
list(LENGTH sources n)
message(STATUS "${n} test sources, no TEST_CASE name with ';'")
