# The umbrella header <intervote/intervote.hpp> names every public header of the core
# (include/intervote/, but detail/), so a header added to the core cannot be left out of it.
# cmake -DINCLUDE_DIR=<source>/include -P umbrella_header.cmake
file(READ ${INCLUDE_DIR}/intervote/intervote.hpp umbrella)
file(GLOB_RECURSE headers RELATIVE ${INCLUDE_DIR} ${INCLUDE_DIR}/intervote/*.hpp)
set(missing)
foreach(h ${headers})
  if(h MATCHES "^intervote/detail/" OR h STREQUAL "intervote/intervote.hpp")
    continue()
  endif()
  string(FIND "${umbrella}" "#include \"${h}\"" at)
  if(at EQUAL -1)
    list(APPEND missing ${h})
  endif()
endforeach()
if(missing)
  list(JOIN missing "\n  " missing)
  message(FATAL_ERROR "include/intervote/intervote.hpp does not include:\n  ${missing}")
endif()
