find_package(CLI11 REQUIRED)
add_executable(handexo src/main.cpp src/Progress.cpp src/Registry.cpp src/RunCommand.cpp
    src/SchemaCommand.cpp src/ValidateCommand.cpp)
target_link_libraries(handexo PRIVATE handexo::studies CLI11::CLI11)
target_compile_definitions(handexo PRIVATE HANDEXO_VERSION="${PROJECT_VERSION}")
target_compile_options(handexo PRIVATE ${HANDEXO_WARNINGS})
install(TARGETS handexo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
