# The installed package: find_package(intervote CONFIG [COMPONENTS ...]). Each library is a
# component with a targets file of its own, loaded only when that component, or one that needs
# it, is asked for; so are the packages it depends on (the table below). No COMPONENTS asks for
# every component the build has.
include(CMakePackageConfigHelpers)
install(DIRECTORY include/intervote DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})  # the core's headers
install(DIRECTORY ${PROJECT_BINARY_DIR}/include/intervote DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

set(INTERVOTE_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/intervote)
set(INTERVOTE_PACKAGE_COMPONENTS "")  # the config's table, written by intervote_component()
set(_intervote_built "")

# intervote_component(<name> TARGETS <target>... [EXPORT <set>] [PACKAGES <find args>...])
# Registers a component when its first target is built, in dependency order (a component's
# components come before it). PACKAGES are find_dependency() arguments, words joined by "|"
# ("Eigen3|3.3|NO_MODULE"): the packages its exported targets name. The components it needs
# are read from its targets' link libraries, so they follow the libraries' CMakeLists.
function(intervote_component name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "EXPORT" "TARGETS;PACKAGES")
  list(GET arg_TARGETS 0 first)
  if(NOT TARGET ${first})
    return()
  endif()
  if(NOT arg_EXPORT)
    set(arg_EXPORT intervote_${name}Targets)
  endif()
  set(needs "")
  foreach(target ${arg_TARGETS})
    set_property(GLOBAL PROPERTY INTERVOTE_COMPONENT_OF_${target} ${name})
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "EXECUTABLE")
      continue()  # an imported program carries no link libraries
    endif()
    set(libraries "")
    foreach(property LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
      get_target_property(value ${target} ${property})
      if(value)
        list(APPEND libraries ${value})
      endif()
    endforeach()
    # Static libraries: private links are the consumer's links too.
    string(REGEX MATCHALL "intervote::[A-Za-z0-9_]+" used "${libraries}")
    foreach(library ${used})
      string(REPLACE "intervote::" "intervote_" library ${library})
      get_property(component GLOBAL PROPERTY INTERVOTE_COMPONENT_OF_${library})
      if(NOT component)
        message(FATAL_ERROR "intervote_component(${name}): ${target} links ${library}, which no "
                            "component registered before it holds")
      endif()
      if(NOT component STREQUAL name)
        list(APPEND needs ${component})
      endif()
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES needs)
  install(EXPORT ${arg_EXPORT} NAMESPACE intervote:: FILE intervote-${name}-targets.cmake
          DESTINATION ${INTERVOTE_PACKAGE_DIR})
  string(APPEND INTERVOTE_PACKAGE_COMPONENTS
         "set(_intervote_needs_${name} \"${needs}\")\n"
         "set(_intervote_packages_${name} \"${arg_PACKAGES}\")\n")
  set(INTERVOTE_PACKAGE_COMPONENTS "${INTERVOTE_PACKAGE_COMPONENTS}" PARENT_SCOPE)
  list(APPEND _intervote_built ${name})
  set(_intervote_built "${_intervote_built}" PARENT_SCOPE)
endfunction()

intervote_component(core TARGETS intervote_core PACKAGES "Boost|1.74")
intervote_component(io TARGETS intervote_io PACKAGES "nlohmann_json|3.10")
intervote_component(linear TARGETS intervote_linear PACKAGES "Eigen3|3.3|NO_MODULE")
intervote_component(cgal TARGETS intervote_cgal intervote_cgal_exact PACKAGES CGAL)
intervote_component(nlopt TARGETS intervote_nlopt PACKAGES "NLopt|2.7")
intervote_component(builtins TARGETS intervote_builtins)
intervote_component(draw TARGETS intervote_draw)
intervote_component(sim TARGETS intervote_sim)
intervote_component(experiment TARGETS intervote_experiment PACKAGES SQLite3)
intervote_component(cli TARGETS intervote)  # the program, as intervote::intervote
string(PREPEND INTERVOTE_PACKAGE_COMPONENTS "set(_intervote_components ${_intervote_built})\n")

configure_package_config_file(cmake/intervoteConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/intervoteConfig.cmake
                              INSTALL_DESTINATION ${INTERVOTE_PACKAGE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/intervoteConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/intervoteConfig.cmake
              ${PROJECT_BINARY_DIR}/intervoteConfigVersion.cmake
        DESTINATION ${INTERVOTE_PACKAGE_DIR})
