# A project of its own that uses an installed intervote, as a user's would.
cmake_minimum_required(VERSION 3.25)
project(intervote_consumer LANGUAGES CXX)

find_package(intervote CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE intervote::core)
