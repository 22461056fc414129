# intervote::io — scenario and ballot files, the decision as JSON, and the readers' helpers.
# The core knows no JSON; this library turns text into the core's objects and back.
find_package(nlohmann_json 3.10 REQUIRED)

add_library(intervote_io
  src/ballot_file.cpp
  src/json_input.cpp
  src/region_json.cpp
  src/registry.cpp
  src/scenario.cpp
)
add_library(intervote::io ALIAS intervote_io)
set_target_properties(intervote_io PROPERTIES EXPORT_NAME io OUTPUT_NAME intervote_io
                      POSITION_INDEPENDENT_CODE ON)
target_include_directories(intervote_io PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(intervote_io PUBLIC cxx_std_20)
# Public: the readers take and return nlohmann::json.
target_link_libraries(intervote_io PUBLIC intervote::core nlohmann_json::nlohmann_json
                      PRIVATE $<BUILD_INTERFACE:intervote_warnings>)

install(TARGETS intervote_io EXPORT intervote_ioTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/intervote/io DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/intervote)
