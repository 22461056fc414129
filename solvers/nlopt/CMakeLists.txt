# intervote::nlopt — nonlinear restrictions (predicate strings parsed by intervote, interval
# classification, contractors, NLopt).

# Debian ships NLopt's package twice (lib/cmake/nlopt: NLopt::nlopt, lib/cmake/nlopt_cxx:
# NLopt::nlopt_cxx); nlopt.hpp is a header-only C++ layer over the C library, so either works.
find_package(NLopt 2.7 CONFIG REQUIRED)
if(TARGET NLopt::nlopt)
  set(INTERVOTE_NLOPT_TARGET NLopt::nlopt)
elseif(TARGET NLopt::nlopt_cxx)
  set(INTERVOTE_NLOPT_TARGET NLopt::nlopt_cxx)
else()
  message(FATAL_ERROR "NLopt's package defines neither NLopt::nlopt nor NLopt::nlopt_cxx")
endif()

add_library(intervote_nlopt
  src/consensus.cpp
  src/contract.cpp
  src/enclosure.cpp
  src/expression.cpp
  src/expression_tree.cpp
  src/hull.cpp
  src/parse.cpp
  src/polygonise.cpp
  src/predicate_restriction.cpp
  src/projections.cpp
  src/scenario.cpp
  src/search_space.cpp
  src/witness.cpp
)
add_library(intervote::nlopt ALIAS intervote_nlopt)
set_target_properties(intervote_nlopt PROPERTIES EXPORT_NAME nlopt OUTPUT_NAME intervote_nlopt
                      POSITION_INDEPENDENT_CODE ON)
target_include_directories(intervote_nlopt PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(intervote_nlopt PUBLIC cxx_std_20)
target_link_libraries(intervote_nlopt
  PUBLIC intervote::core intervote::io
  PRIVATE ${INTERVOTE_NLOPT_TARGET} Boost::headers
          $<BUILD_INTERFACE:intervote_warnings>)

install(TARGETS intervote_nlopt EXPORT intervote_nloptTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/intervote/nlopt DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/intervote)
