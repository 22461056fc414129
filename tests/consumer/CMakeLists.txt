# A project of its own that uses an installed intervote, as a user's would.
# EXPECT_CORE_ONLY: the package was configured with the core alone, so it must define no other
# library and must not have looked for nlohmann_json or SQLite; otherwise it has intervote::io
# too, and the consumer also reads a scenario.
cmake_minimum_required(VERSION 3.25)
project(intervote_consumer LANGUAGES CXX)

option(EXPECT_CORE_ONLY "The installed intervote holds the core alone" OFF)

add_executable(consumer main.cpp)
if(EXPECT_CORE_ONLY)
  find_package(intervote CONFIG REQUIRED COMPONENTS core)
  foreach(target intervote::io intervote::builtins intervote::cgal intervote::linear intervote::nlopt
                 intervote::sim
                 intervote::experiment nlohmann_json::nlohmann_json SQLite::SQLite3)
    if(TARGET ${target})
      message(FATAL_ERROR "a core-only intervote package defines ${target}")
    endif()
  endforeach()
  if(DEFINED nlohmann_json_DIR OR DEFINED SQLite3_INCLUDE_DIR)
    message(FATAL_ERROR "a core-only intervote package looked for nlohmann_json or SQLite")
  endif()
  target_link_libraries(consumer PRIVATE intervote::core)
else()
  find_package(intervote CONFIG REQUIRED COMPONENTS core io)
  target_link_libraries(consumer PRIVATE intervote::core intervote::io)
  target_compile_definitions(consumer PRIVATE INTERVOTE_CONSUMER_IO)
endif()
