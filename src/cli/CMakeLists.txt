find_package(CLI11 2.1 REQUIRED)

add_executable(intervote main.cpp input.cpp decide.cpp vote.cpp)
target_link_libraries(intervote PRIVATE intervote::core CLI11::CLI11 intervote_warnings)
install(TARGETS intervote EXPORT intervoteTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
